// The scaling rows of bench-compare's CSV (bench.md "Scaling"): for each engine, ms per step against the number
// of boxes raining into a container. Rows whose scene is `rain_<N>` are read, every other row is skipped.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tumble::benchplot {

/// One engine's curve, points in increasing box count.
struct ScalingSeries {
    std::string engine;            ///< as bench-compare names it: "Tumble", "Box2D 2.4.1", ...
    std::vector<int> boxes;        ///< N of `rain_<N>`, increasing, each > 0
    std::vector<double> msPerStep; ///< CPU ms per step at each N, finite and > 0
};

/// Every engine's curve, in the order each engine first appears in the file.
struct ScalingData {
    std::vector<ScalingSeries> series;
};

/// Reads the CSV text. Needs the columns `scene`, `engine` and `cpu_ms_per_step` (any order; `bodies` is the
/// fallback for N when a scene's suffix is not a number: N = bodies - 1, the container being one body). On
/// failure returns false with one line in `error` naming the line and what is wrong, and leaves `out` unchanged.
bool ParseScalingCsv(std::string_view text, ScalingData& out, std::string& error);

/// The same from a file; the error names the file.
bool LoadScalingCsv(const std::string& file, ScalingData& out, std::string& error);

} // namespace tumble::benchplot
