// bench-plot's command line: read the CSV, draw, write; every failure is one line on stderr and exit code 2.
#include "bench_plot.h"

#include "scaling_csv.h"
#include "scaling_plot.h"

#include <cstdio>
#include <string>
#include <string_view>

namespace tumble::benchplot {

namespace {

constexpr const char* usage = "usage: bench-plot --csv FILE --out FILE.png [--title TEXT] [--size WxH] [--no-ratio]";

int Fail(const std::string& message) {
    std::fprintf(stderr, "bench-plot: %s\n", message.c_str());
    return 2;
}

// "900x600" to a width and a height.
bool ParseSize(std::string_view text, int& width, int& height) {
    const std::size_t x = text.find('x');
    if (x == std::string_view::npos || x == 0 || x + 1 == text.size() || x > 5 || text.size() - x - 1 > 5) return false;
    int values[2] = {0, 0};
    const std::string_view parts[2] = {text.substr(0, x), text.substr(x + 1)};
    for (int i = 0; i < 2; ++i)
        for (char c : parts[i]) {
            if (c < '0' || c > '9') return false;
            values[i] = values[i] * 10 + (c - '0');
        }
    width = values[0];
    height = values[1];
    return true;
}

} // namespace

int RunBenchPlot(int argc, const char* const* argv) {
    std::string csv, out;
    PlotOptions options;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i] ? argv[i] : "";
        if (arg == "--help" || arg == "-h") {
            std::printf("%s\n", usage);
            return 0;
        }
        if (arg == "--no-ratio") {
            options.ratios = false;
            continue;
        }
        if (arg != "--csv" && arg != "--out" && arg != "--title" && arg != "--size")
            return Fail("unknown argument '" + std::string(arg) + "'; " + usage);
        if (i + 1 >= argc || !argv[i + 1]) return Fail(std::string(arg) + " wants a value");
        const std::string value = argv[++i];
        if (arg == "--csv") {
            csv = value;
        } else if (arg == "--out") {
            out = value;
        } else if (arg == "--title") {
            options.title = value;
        } else if (!ParseSize(value, options.width, options.height)) {
            return Fail("--size wants WIDTHxHEIGHT in px, not '" + value + "'");
        }
    }
    if (csv.empty() || out.empty()) return Fail(std::string(csv.empty() ? "--csv" : "--out") + " is missing; " + usage);

    ScalingData data;
    std::string error;
    if (!LoadScalingCsv(csv, data, error)) return Fail(error);
    if (!RenderScalingPlot(data, options, out, error)) return Fail(error);
    return 0;
}

} // namespace tumble::benchplot
