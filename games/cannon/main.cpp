// cannon: the Cannon Game (Chapter 7). See README.md.
#include "cannon_game.h"

int main(int argc, char** argv) {
    return tumble::kit::RunGame(argc, argv, tumble::games::CannonInfo());
}
