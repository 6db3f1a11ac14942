// Drawing the scaling plot. Lines, dots and the grid go on a kit Canvas (antialiased); the Canvas becomes a
// sprite of a headless Render World, which adds the text (the kit's TrueType font) and saves the PNG. The
// Render World only exists inside the kit's frame loop, so the plot is a one-frame "game" run headless.
#include "scaling_plot.h"

#include <tumble/kit/game.h>
#include <tumble/kit/render_world.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <vector>

namespace tumble::benchplot {

namespace {

constexpr kit::Color white{255, 255, 255, 255};
constexpr kit::Color ink{34, 34, 34, 255};
constexpr kit::Color quiet{110, 110, 110, 255};
constexpr kit::Color frame{150, 150, 150, 255};
constexpr kit::Color gridMajor{214, 214, 214, 255};
constexpr kit::Color gridMinor{238, 238, 238, 255};

std::string Printf(const char* format, double value) {
    char text[64];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

// "1k", "16k", "1.5k", "500", "2M": box counts the way the spec writes them.
std::string CountLabel(int n) {
    if (n >= 1000000 && n % 100000 == 0) return Printf("%gM", n / 1e6);
    if (n >= 1000 && n % 100 == 0) return Printf("%gk", n / 1e3);
    return std::to_string(n);
}

// Three significant digits, no exponent for the values a benchmark gives (0.001 ms .. 100 s).
std::string MsLabel(double ms) {
    if (ms >= 100.0) return Printf("%.0f", ms);
    if (ms >= 10.0) return Printf("%.1f", ms);
    if (ms >= 1.0) return Printf("%.2f", ms);
    return Printf("%.3g", ms);
}

struct Range {
    double lo = 0.0, hi = 1.0; // log10 of the axis ends
    void Fit(double minValue, double maxValue, double padFraction, double emptySpan) {
        lo = std::log10(minValue);
        hi = std::log10(maxValue);
        if (hi - lo < 1e-9) {
            lo -= 0.5 * emptySpan;
            hi += 0.5 * emptySpan;
        }
        const double pad = padFraction * (hi - lo);
        lo -= pad;
        hi += pad;
    }
    // Fraction along the axis of a (linear) value.
    double At(double value) const { return (std::log10(value) - lo) / (hi - lo); }
};

struct LegendRow {
    std::string engine, ms, ratio;
    kit::Color color;
};

class PlotGame : public kit::Game {
  public:
    PlotGame(const ScalingData& data, const PlotOptions& options) : data_(data), options_(options) {}
    void Update() override {}
    std::string State() const override { return "drawn"; }
    void Draw(kit::RenderWorld& render) override;

  private:
    // Text with its baseline at screen y (down from the top).
    void Text(kit::RenderWorld& render, const std::string& text, float x, float baseline,
              const kit::TextStyle& style) const {
        render.DrawText(text, {x, static_cast<float>(options_.height) - baseline}, style);
    }

    const ScalingData& data_;
    const PlotOptions& options_;
};

void PlotGame::Draw(kit::RenderWorld& render) {
    const float w = static_cast<float>(options_.width), h = static_cast<float>(options_.height);
    const float s = std::min(w / 900.0f, h / 600.0f); // sizes are designed at 900 x 600
    kit::TextStyle title{20.0f * s, ink, kit::Align::Center, true, false};
    kit::TextStyle label{14.0f * s, ink, kit::Align::Left, false, false};
    kit::TextStyle small{12.5f * s, quiet, kit::Align::Left, false, false};
    // Centre of digits above the baseline, for labels centred on a tick (DejaVu Sans: cap height ~0.63 px
    // per px of font size).
    const float digitHalf = 0.31f * label.size;

    // The data's extent and the axes.
    int minN = data_.series[0].boxes[0], maxN = minN;
    double minY = data_.series[0].msPerStep[0], maxY = minY;
    std::vector<int> ticksN;
    for (const ScalingSeries& series : data_.series)
        for (std::size_t i = 0; i < series.boxes.size(); ++i) {
            minN = std::min(minN, series.boxes[i]);
            maxN = std::max(maxN, series.boxes[i]);
            minY = std::min(minY, series.msPerStep[i]);
            maxY = std::max(maxY, series.msPerStep[i]);
            ticksN.push_back(series.boxes[i]);
        }
    std::sort(ticksN.begin(), ticksN.end());
    ticksN.erase(std::unique(ticksN.begin(), ticksN.end()), ticksN.end());
    Range xr, yr;
    xr.Fit(minN, maxN, 0.05, std::log10(4.0));
    yr.Fit(minY, maxY, 0.07, 1.0);

    // Y tick values: decades always; 2 and 5 (or 3) between them when there is room.
    const double decades = yr.hi - yr.lo;
    std::vector<double> mantissas = {1.0};
    if (decades <= 3.5)
        mantissas = {1.0, 2.0, 5.0};
    else if (decades <= 6.0)
        mantissas = {1.0, 3.0};
    std::vector<double> ticksY, minorY;
    for (int k = static_cast<int>(std::floor(yr.lo)) - 1; k <= static_cast<int>(std::ceil(yr.hi)); ++k)
        for (int m = 1; m <= 9; ++m) {
            const double v = m * std::pow(10.0, k);
            const double f = yr.At(v);
            if (f < 0.0 || f > 1.0) continue;
            if (std::find(mantissas.begin(), mantissas.end(), static_cast<double>(m)) != mantissas.end())
                ticksY.push_back(v);
            else if (decades <= 4.0)
                minorY.push_back(v);
        }
    std::vector<std::string> labelsY;
    float labelWidthY = 0.0f;
    for (double v : ticksY) {
        labelsY.push_back(Printf("%g", v));
        labelWidthY = std::max(labelWidthY, render.TextWidth(labelsY.back(), label));
    }

    // The plot area: room on the left for the y labels, above for the title and the y axis title, below for
    // the x labels and the x axis title.
    const float left = std::round(18.0f * s + labelWidthY + 10.0f * s);
    const float right = std::round(w - 28.0f * s);
    const float top = std::round(78.0f * s);
    const float bottom = std::round(h - 64.0f * s);
    const auto px = [&](double n) { return left + static_cast<float>(xr.At(n)) * (right - left); };
    const auto py = [&](double ms) { return bottom - static_cast<float>(yr.At(ms)) * (bottom - top); };

    kit::Canvas canvas(options_.width, options_.height);
    canvas.Fill(white);
    const float hair = std::max(1.0f, std::round(s));
    for (double v : minorY)
        canvas.FillRect(left, std::round(py(v)), right, std::round(py(v)) + hair, gridMinor);
    for (double v : ticksY)
        canvas.FillRect(left, std::round(py(v)), right, std::round(py(v)) + hair, gridMajor);
    for (int n : ticksN)
        canvas.FillRect(std::round(px(n)), top, std::round(px(n)) + hair, bottom, gridMajor);
    // Frame and outward tick marks.
    canvas.FillRect(left, top, right, top + hair, frame);
    canvas.FillRect(left, bottom, right + hair, bottom + hair, frame);
    canvas.FillRect(left, top, left + hair, bottom, frame);
    canvas.FillRect(right, top, right + hair, bottom, frame);
    const float tick = 5.0f * s;
    for (double v : ticksY)
        canvas.FillRect(left - tick, std::round(py(v)), left, std::round(py(v)) + hair, frame);
    for (int n : ticksN)
        canvas.FillRect(std::round(px(n)), bottom, std::round(px(n)) + hair, bottom + tick, frame);

    // The curves: a polyline and a dot per measurement.
    const float lineWidth = 2.5f * s, dot = 4.5f * s;
    for (std::size_t k = 0; k < data_.series.size(); ++k) {
        const ScalingSeries& series = data_.series[k];
        const kit::Color color = SeriesColor(static_cast<int>(k));
        for (std::size_t i = 1; i < series.boxes.size(); ++i)
            canvas.DrawLine(px(series.boxes[i - 1]), py(series.msPerStep[i - 1]), px(series.boxes[i]),
                            py(series.msPerStep[i]), lineWidth, color);
        for (std::size_t i = 0; i < series.boxes.size(); ++i)
            canvas.FillCircle(px(series.boxes[i]), py(series.msPerStep[i]), dot, color);
    }

    // The legend is a small table: engine, ms per step at its largest N, and Box2D's ms over it there.
    int box2d = -1;
    for (std::size_t k = 0; k < data_.series.size() && box2d < 0; ++k)
        if (data_.series[k].engine.rfind("Box2D", 0) == 0) box2d = static_cast<int>(k);
    const bool ratios = options_.ratios && box2d >= 0;
    bool sameEnd = true;
    for (const ScalingSeries& series : data_.series)
        sameEnd = sameEnd && series.boxes.back() == maxN;
    std::vector<LegendRow> rows;
    for (std::size_t k = 0; k < data_.series.size(); ++k) {
        const ScalingSeries& series = data_.series[k];
        LegendRow row{series.engine, MsLabel(series.msPerStep.back()) + " ms", "", SeriesColor(static_cast<int>(k))};
        if (!sameEnd) row.ms += " (" + CountLabel(series.boxes.back()) + ")";
        if (ratios) {
            const ScalingSeries& ref = data_.series[static_cast<std::size_t>(box2d)];
            const auto at = std::find(ref.boxes.begin(), ref.boxes.end(), series.boxes.back());
            row.ratio = at == ref.boxes.end()
                            ? "-"
                            : Printf("%.2f\u00d7", ref.msPerStep[static_cast<std::size_t>(at - ref.boxes.begin())] /
                                                       series.msPerStep.back());
        }
        rows.push_back(row);
    }
    const std::string headMs = sameEnd ? "ms/step at " + CountLabel(maxN) : "ms/step at largest N";
    const std::string headRatio = "Box2D / engine";
    const float pad = 10.0f * s, sample = 30.0f * s, gap = 16.0f * s, rowHeight = 22.0f * s;
    float engineWidth = 0.0f, msWidth = render.TextWidth(headMs, small), ratioWidth = 0.0f;
    if (ratios) ratioWidth = render.TextWidth(headRatio, small);
    for (const LegendRow& row : rows) {
        engineWidth = std::max(engineWidth, render.TextWidth(row.engine, label));
        msWidth = std::max(msWidth, render.TextWidth(row.ms, label));
        if (ratios) ratioWidth = std::max(ratioWidth, render.TextWidth(row.ratio, label));
    }
    const float legendW =
        pad + sample + 8.0f * s + engineWidth + gap + msWidth + (ratios ? gap + ratioWidth : 0.0f) + pad;
    const float legendH = pad + 0.9f * rowHeight + rowHeight * static_cast<float>(rows.size()) + 0.4f * pad;
    // The first corner of the plot area where no line or dot runs under the legend.
    const float inset = 12.0f * s;
    const float corners[4][2] = {{left + inset, top + inset},
                                 {right - inset - legendW, bottom - inset - legendH},
                                 {right - inset - legendW, top + inset},
                                 {left + inset, bottom - inset - legendH}};
    const auto blocked = [&](float x0, float y0) {
        const float margin = dot + 2.0f * s;
        for (const ScalingSeries& series : data_.series)
            for (std::size_t i = 0; i < series.boxes.size(); ++i) {
                const float ax = px(series.boxes[i]), ay = py(series.msPerStep[i]);
                const float bx = i + 1 < series.boxes.size() ? px(series.boxes[i + 1]) : ax;
                const float by = i + 1 < series.boxes.size() ? py(series.msPerStep[i + 1]) : ay;
                for (int j = 0; j <= 64; ++j) {
                    const float t = static_cast<float>(j) / 64.0f;
                    const float x = ax + t * (bx - ax), y = ay + t * (by - ay);
                    if (x > x0 - margin && x < x0 + legendW + margin && y > y0 - margin && y < y0 + legendH + margin)
                        return true;
                }
            }
        return false;
    };
    float lx = corners[0][0], ly = corners[0][1];
    for (const auto& corner : corners)
        if (!blocked(corner[0], corner[1])) {
            lx = corner[0];
            ly = corner[1];
            break;
        }
    lx = std::round(lx);
    ly = std::round(ly);
    canvas.FillRect(lx, ly, lx + legendW, ly + legendH, frame);
    canvas.FillRect(lx + hair, ly + hair, lx + legendW - hair, ly + legendH - hair, white);
    const float engineX = lx + pad + sample + 8.0f * s;
    const float msRight = engineX + engineWidth + gap + msWidth;
    const float ratioRight = msRight + gap + ratioWidth;
    const float headBaseline = ly + pad + 0.62f * rowHeight;
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const float centre = headBaseline + 0.3f * rowHeight + rowHeight * (static_cast<float>(k) + 0.5f);
        canvas.DrawLine(lx + pad, centre, lx + pad + sample, centre, lineWidth, rows[k].color);
        canvas.FillCircle(lx + pad + 0.5f * sample, centre, dot, rows[k].color);
    }

    render.AddSprite("bench-plot", canvas);
    render.DrawTop("bench-plot", {0.5f * w, 0.5f * h});

    // Text over the picture.
    Text(render, options_.title, 0.5f * w, std::round(32.0f * s), title);
    kit::TextStyle axisTitle = label;
    axisTitle.bold = true;
    Text(render, "ms per step (CPU)", left - labelWidthY - 10.0f * s + 2.0f, top - 12.0f * s, axisTitle);
    axisTitle.align = kit::Align::Center;
    Text(render, "boxes", 0.5f * (left + right), bottom + 50.0f * s, axisTitle);
    kit::TextStyle rightAligned = label;
    rightAligned.align = kit::Align::Right;
    for (std::size_t i = 0; i < ticksY.size(); ++i)
        Text(render, labelsY[i], left - 9.0f * s, py(ticksY[i]) + digitHalf, rightAligned);
    kit::TextStyle centred = label;
    centred.align = kit::Align::Center;
    float lastRight = -1e9f;
    for (int n : ticksN) {
        const std::string text = CountLabel(n);
        const float half = 0.5f * render.TextWidth(text, centred);
        if (px(n) - half < lastRight + 6.0f * s) continue; // too close to the previous label
        Text(render, text, px(n), bottom + 24.0f * s, centred);
        lastRight = px(n) + half;
    }
    kit::TextStyle smallRight = small;
    smallRight.align = kit::Align::Right;
    Text(render, headMs, msRight, headBaseline, smallRight);
    if (ratios) Text(render, headRatio, ratioRight, headBaseline, smallRight);
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const float baseline = headBaseline + 0.3f * rowHeight + rowHeight * (static_cast<float>(k) + 0.5f) + digitHalf;
        Text(render, rows[k].engine, engineX, baseline, label);
        Text(render, rows[k].ms, msRight, baseline, rightAligned);
        if (ratios) Text(render, rows[k].ratio, ratioRight, baseline, rightAligned);
    }
}

} // namespace

kit::Color SeriesColor(int index) {
    // Distinct hues that stay apart for the colour-blind as far as ten allow (the "tab10" order).
    static constexpr kit::Color palette[] = {
        {31, 119, 180, 255}, {214, 39, 40, 255},   {44, 160, 44, 255},   {255, 127, 14, 255}, {148, 103, 189, 255},
        {140, 86, 75, 255},  {227, 119, 194, 255}, {127, 127, 127, 255}, {188, 189, 34, 255}, {23, 190, 207, 255}};
    constexpr int count = static_cast<int>(sizeof palette / sizeof palette[0]);
    return palette[((index % count) + count) % count];
}

bool RenderScalingPlot(const ScalingData& data, const PlotOptions& options, const std::string& pngFile,
                       std::string& error) {
    if (data.series.empty()) {
        error = "nothing to plot";
        return false;
    }
    for (const ScalingSeries& series : data.series)
        if (series.boxes.empty() || series.boxes.size() != series.msPerStep.size()) {
            error = "the series of " + series.engine + " is empty or uneven";
            return false;
        } else {
            for (std::size_t i = 0; i < series.boxes.size(); ++i)
                if (series.boxes[i] <= 0 || !(series.msPerStep[i] > 0.0) || !std::isfinite(series.msPerStep[i])) {
                    error = "the series of " + series.engine + " has a non-positive value (log axes)";
                    return false;
                }
        }
    if (options.width < 200 || options.width > 4000 || options.height < 200 || options.height > 4000) {
        error = "the size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                " is outside 200..4000 px";
        return false;
    }
    if (pngFile.empty()) {
        error = "no output file";
        return false;
    }
    // Check the output can be written before starting the renderer, so the one error says why.
    if (!std::ofstream(pngFile, std::ios::binary)) {
        error = pngFile + ": cannot write";
        return false;
    }

    // The Render World's size comes from a settings file: a temporary one, removed afterwards.
    std::error_code ec;
    std::random_device random;
    const std::filesystem::path settings =
        std::filesystem::temp_directory_path(ec) / ("bench-plot-" + std::to_string(random()) + ".xml");
    {
        std::ofstream out(settings);
        out << "<settings><game name='bench-plot' width='" << options.width << "' height='" << options.height
            << "'/></settings>\n";
        if (!out) {
            error = settings.string() + ": cannot write the renderer's settings";
            return false;
        }
    }
    kit::GameInfo info;
    info.program = "bench-plot";
    info.settingsFile = settings.string();
    info.create = [&](kit::Context&) { return std::make_unique<PlotGame>(data, options); };
    const std::string settingsArg = settings.string();
    const std::string shot = "0:" + pngFile;
    const char* argv[] = {"bench-plot", "--headless",        "--ticks",      "1",
                          "--settings", settingsArg.c_str(), "--screenshot", shot.c_str()};
    const int rc = kit::RunGame(static_cast<int>(sizeof argv / sizeof argv[0]), argv, info);
    std::filesystem::remove(settings, ec);
    if (rc != 0) {
        error = pngFile + ": the renderer failed (see above)";
        std::filesystem::remove(pngFile, ec);
        return false;
    }
    return true;
}

} // namespace tumble::benchplot
