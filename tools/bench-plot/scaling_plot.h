// The scaling plot (bench.md "Scaling"): ms per step against box count on log-log axes, one line per engine,
// drawn with the kit (lines and dots on a Canvas, text through a headless Render World) and written as PNG.
#pragma once

#include "scaling_csv.h"

#include <tumble/kit/canvas.h>

#include <string>

namespace tumble::benchplot {

/// The title used when none is given.
inline constexpr const char* defaultTitle = "Scaling: boxes raining into a container, 60 Hz, 8/3 iterations";

struct PlotOptions {
    int width = 900;                  ///< PNG width, px (200..4000)
    int height = 600;                 ///< PNG height, px (200..4000)
    std::string title = defaultTitle; ///< drawn centred at the top
    bool ratios = true;               ///< the legend says Box2D's ms over each engine's at its largest N
};

/// The colour of the series at `index` (the order of ScalingData::series): a fixed palette, repeated.
kit::Color SeriesColor(int index);

/// Draws the plot and writes it to `pngFile`. False with one line in `error` when the data is empty, the
/// size is out of range or the file cannot be written.
bool RenderScalingPlot(const ScalingData& data, const PlotOptions& options, const std::string& pngFile,
                       std::string& error);

} // namespace tumble::benchplot
