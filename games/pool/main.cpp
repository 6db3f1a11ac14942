// pool: the Eight-Ball Pool End Game (Chapter 3). See README.md.
#include "pool_game.h"

int main(int argc, char** argv) {
    return tumble::kit::RunGame(argc, argv, tumble::games::PoolInfo());
}
