// bench-plot's command line, a function so that tests run it in-process:
//   bench-plot --csv FILE --out FILE.png [--title TEXT] [--size WxH] [--no-ratio]
#pragma once

namespace tumble::benchplot {

/// Runs the tool: 0 when the PNG is written, 2 (after one line on stderr) for bad arguments or input.
int RunBenchPlot(int argc, const char* const* argv);

} // namespace tumble::benchplot
