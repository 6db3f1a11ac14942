// testbed: every shape, joint, benchmark scene and book exercise as a sample to see, drag, pause, step and tune
// (docs/testbed.md).
#include "testbed_run.h"

int main(int argc, char** argv) {
    return tumble::testbed::RunTestbed(argc, argv);
}
