// cannon-stars: the Cannon Game with a contact listener (Chapter 8). See README.md.
#include "cannon_stars.h"

int main(int argc, char** argv) {
    return tumble::kit::RunGame(argc, argv, tumble::games::CannonStarsInfo());
}
