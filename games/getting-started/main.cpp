// getting-started: the Getting Started toy (Chapter 5). See README.md.
#include "gs_game.h"

int main(int argc, char** argv) {
    return tumble::kit::RunGame(argc, argv, tumble::games::GettingStartedInfo());
}
