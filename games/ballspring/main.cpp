// ballspring: the Ball and Spring Toy (Chapter 4). See README.md.
#include "toy_game.h"

int main(int argc, char** argv) {
    return tumble::kit::RunGame(argc, argv, tumble::games::ToyInfo());
}
