// The testbed's program: the kit's command line plus `--list` (every sample, one Category/Name a line) and
// `--sample NAME` (which sample to start; an unknown name exits 2 with the list).
#pragma once

#include <tumble/kit/game.h>

namespace tumble::testbed {

/// The kit's description of the testbed: options, settings file, the game's factory.
kit::GameInfo TestbedInfo();

/// Runs the testbed with argv's command line; returns the exit code (0, or 2 for bad arguments).
int RunTestbed(int argc, const char* const* argv);

} // namespace tumble::testbed
