// The command line every game built on the kit shares (docs/kit.md):
//   <game> [--headless] [--ticks N] [--keys SPEC] [--mouse SPEC] [--screenshot TICK:FILE]...
//          [--summary FILE|-] [--seed N] [--settings FILE] [--set NAME=VALUE]...
#pragma once

#include <tumble/kit/keys.h>
#include <tumble/kit/mouse.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace tumble::kit {

/// A PNG to write of the frame drawn after tick `tick`.
struct ScreenshotRequest {
    int tick = 0;     ///< tick whose frame is saved (ticks count from 0)
    std::string file; ///< PNG path
};

/// What the command line asked for.
struct RunOptions {
    bool headless = false;                                 ///< no window, no audio device
    int ticks = -1;                                        ///< ticks to run; -1: until quit (window) or the default
    KeyScript keys;                                        ///< scripted presses by tick
    MouseScript mouse;                                     ///< scripted mouse events by tick
    std::vector<ScreenshotRequest> screenshots;            ///< frames to save
    std::string summaryFile;                               ///< "" none, "-" stdout, else a file
    std::uint32_t seed = 1;                                ///< seeds all randomness
    std::string settingsFile;                              ///< "" = the game's own settings.xml
    std::vector<std::pair<std::string, std::string>> sets; ///< --set NAME=VALUE, in order
    bool help = false;                                     ///< --help was given
};

/// Ticks a headless run lasts when --ticks is not given: ten seconds.
inline constexpr int defaultHeadlessTicks = 600;

/// Parses argv[1..argc-1]. On failure returns false with one line in `error` naming the bad argument.
bool ParseCommandLine(int argc, const char* const* argv, RunOptions& options, std::string& error);

/// The usage text for `program`.
std::string Usage(const std::string& program);

} // namespace tumble::kit
