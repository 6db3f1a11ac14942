// tumble: the launcher of the book's programs. `make run` opens it.
#include "launcher.h"

int main(int argc, char** argv) {
    return tumble::kit::RunGame(argc, argv, tumble::games::LauncherInfo());
}
