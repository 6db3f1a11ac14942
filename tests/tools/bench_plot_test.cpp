// bench-plot: reading bench-compare's scaling CSV, drawing it, and the command line's answers to bad input.
#include "bench_plot.h"
#include "scaling_csv.h"
#include "scaling_plot.h"

#include <tumble/kit/render_world.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

using namespace tumble::benchplot;

namespace {

const char* const header = "scene,engine,bodies,joints,timed_steps,runs,cpu_total_ms,cpu_ms_per_step,wall_total_ms\n";

// Rows in bench-compare's order (by N, then engine), with a non-scaling scene mixed in.
std::string GoodCsv() {
    return std::string(header) + "rain_1000,Tumble,1001,0,59,3,29.1,0.49378,29.2\n"
                                 "rain_1000,Box2D 2.4.1,1001,0,59,3,40.1,0.68037,40.2\n"
                                 "large_pyramid,Tumble,5051,0,499,3,900,1.8,901\n"
                                 "rain_4000,Tumble,4001,0,59,3,132.5,2.24638,132.6\n"
                                 "rain_4000,Box2D 2.4.1,4001,0,59,3,176.8,2.99694,176.9\n"
                                 "rain_2000,Tumble,2001,0,59,3,66.6,1.12897,66.7\n"
                                 "rain_2000,\"Box2D 2.4.1\",2001,0,59,3,91.1,1.54520,91.2\n";
}

std::string WriteTemp(const std::string& name, const std::string& text) {
    const std::string file = ::testing::TempDir() + name;
    std::ofstream(file, std::ios::binary) << text;
    return file;
}

std::string Parse(const std::string& text) {
    ScalingData data;
    data.series.push_back({"untouched", {1}, {1.0}});
    std::string error;
    EXPECT_FALSE(ParseScalingCsv(text, data, error));
    EXPECT_EQ(data.series.size(), 1u); // left unchanged on failure
    EXPECT_EQ(error.find('\n'), std::string::npos);
    return error;
}

int RunPlot(std::initializer_list<const char*> args) {
    std::vector<const char*> argv = {"bench-plot"};
    argv.insert(argv.end(), args.begin(), args.end());
    return RunBenchPlot(static_cast<int>(argv.size()), argv.data());
}

} // namespace

TEST(BenchPlotCsv, ReadsEachEngineSeriesSortedByBoxCount) {
    ScalingData data;
    std::string error;
    ASSERT_TRUE(ParseScalingCsv(GoodCsv(), data, error)) << error;
    ASSERT_EQ(data.series.size(), 2u);
    EXPECT_EQ(data.series[0].engine, "Tumble");
    EXPECT_EQ(data.series[1].engine, "Box2D 2.4.1"); // the quoted name reads the same
    EXPECT_EQ(data.series[0].boxes, (std::vector<int>{1000, 2000, 4000}));
    EXPECT_EQ(data.series[1].boxes, (std::vector<int>{1000, 2000, 4000}));
    EXPECT_EQ(data.series[0].msPerStep, (std::vector<double>{0.49378, 1.12897, 2.24638}));
    EXPECT_EQ(data.series[1].msPerStep, (std::vector<double>{0.68037, 1.54520, 2.99694}));
}

TEST(BenchPlotCsv, ColumnsFoundByNameAndCrLfAccepted) {
    ScalingData data;
    std::string error;
    ASSERT_TRUE(ParseScalingCsv("cpu_ms_per_step,engine,scene\r\n0.5,Chipmunk 7.0.3,rain_16000\r\n\r\n", data, error))
        << error;
    ASSERT_EQ(data.series.size(), 1u);
    EXPECT_EQ(data.series[0].engine, "Chipmunk 7.0.3");
    EXPECT_EQ(data.series[0].boxes, std::vector<int>{16000});
    EXPECT_EQ(data.series[0].msPerStep, std::vector<double>{0.5});
}

TEST(BenchPlotCsv, BoxCountFromBodiesWhenTheSceneHasNoNumber) {
    ScalingData data;
    std::string error;
    ASSERT_TRUE(ParseScalingCsv("scene,engine,bodies,cpu_ms_per_step\nrain_big,Tumble,8001,5.1\n", data, error))
        << error;
    EXPECT_EQ(data.series[0].boxes, std::vector<int>{8000}); // the container is the one extra body
}

TEST(BenchPlotCsv, BadInputIsRejectedWithALineNumber) {
    EXPECT_NE(Parse("").find("empty"), std::string::npos);
    EXPECT_NE(Parse("scene,engine,bodies\nrain_1000,Tumble,1001\n").find("'cpu_ms_per_step'"), std::string::npos);
    EXPECT_NE(Parse("engine,cpu_ms_per_step\nTumble,1\n").find("'scene'"), std::string::npos);
    EXPECT_NE(Parse(std::string(header) + "rain_1000,Tumble,1001,0\n").find("line 2: 4 fields"), std::string::npos);
    EXPECT_NE(Parse(std::string(header) + "rain_1000,\"Tumble,1001,0,59,3,29,0.5,29\n").find("line 2: unbalanced"),
              std::string::npos);
    EXPECT_NE(Parse(std::string(header) + "large_pyramid,Tumble,5051,0,499,3,900,1.8,901\n").find("no rain_"),
              std::string::npos);
    EXPECT_NE(Parse(std::string(header) + "rain_1000,Tumble,1001,0,59,3,29,nan,29\n").find("'nan'"), std::string::npos);
    EXPECT_NE(Parse(std::string(header) + "rain_1000,Tumble,1001,0,59,3,29,inf,29\n").find("positive"),
              std::string::npos);
    EXPECT_NE(Parse(std::string(header) + "rain_1000,Tumble,1001,0,59,3,29,0,29\n").find("positive"),
              std::string::npos);
    EXPECT_NE(Parse(std::string(header) + "rain_1000,Tumble,1001,0,59,3,29,-1.5,29\n").find("positive"),
              std::string::npos);
    EXPECT_NE(Parse(std::string(header) + "rain_1000,Tumble,1001,0,59,3,29,0.5ms,29\n").find("'0.5ms'"),
              std::string::npos);
    EXPECT_NE(Parse(std::string(header) + "rain_x,Tumble,abc,0,59,3,29,0.5,29\n").find("box count"), std::string::npos);
    EXPECT_NE(Parse(std::string(header) + "rain_0,Tumble,1,0,59,3,29,0.5,29\n").find("box count"), std::string::npos);
    EXPECT_NE(Parse(std::string(header) + "rain_1000,,1001,0,59,3,29,0.5,29\n").find("engine name"), std::string::npos);
    EXPECT_NE(Parse(std::string(header) + "rain_1000,Tumble,1001,0,59,3,29,0.5,29\n" +
                    "rain_1000,Tumble,1001,0,59,3,29,0.6,29\n")
                  .find("line 3: a second row"),
              std::string::npos);
}

TEST(BenchPlotCsv, MissingFileIsNamed) {
    ScalingData data;
    std::string error;
    EXPECT_FALSE(LoadScalingCsv("/nonexistent/compare_scaling.csv", data, error));
    EXPECT_NE(error.find("/nonexistent/compare_scaling.csv: cannot read"), std::string::npos);
}

TEST(BenchPlotRender, WritesAPngOfTheRequestedSizeWithEveryEnginesColour) {
    ScalingData data;
    std::string error;
    ASSERT_TRUE(ParseScalingCsv(GoodCsv(), data, error)) << error;
    PlotOptions options;
    options.width = 420;
    options.height = 300;
    const std::string png = ::testing::TempDir() + "bench_plot_render.png";
    ASSERT_TRUE(RenderScalingPlot(data, options, png, error)) << error;
    tumble::kit::Canvas image;
    ASSERT_TRUE(tumble::kit::ReadPng(png, image));
    EXPECT_EQ(image.Width(), 420);
    EXPECT_EQ(image.Height(), 300);
    const auto count = [&](tumble::kit::Color c) {
        int n = 0;
        for (const tumble::kit::Color& p : image.Pixels())
            n += p.r == c.r && p.g == c.g && p.b == c.b;
        return n;
    };
    EXPECT_GT(count({255, 255, 255, 255}), 420 * 300 / 2); // a white background
    for (int k = 0; k < 2; ++k)
        EXPECT_GT(count(SeriesColor(k)), 50) << "series " << k; // lines, dots and the legend's sample
    int dark = 0;                                               // the text's ink (titles, tick labels, legend)
    for (const tumble::kit::Color& p : image.Pixels())
        dark += p.r < 100 && p.g < 100 && p.b < 100;
    EXPECT_GT(dark, 200);
}

TEST(BenchPlotRender, RejectsEmptyDataBadSizesAndUnwritableFiles) {
    std::string error;
    const std::string png = ::testing::TempDir() + "bench_plot_bad.png";
    EXPECT_FALSE(RenderScalingPlot(ScalingData{}, PlotOptions{}, png, error));
    ScalingData data;
    data.series.push_back({"Tumble", {1000, 2000}, {0.5, 1.0}});
    PlotOptions tiny;
    tiny.width = 10;
    EXPECT_FALSE(RenderScalingPlot(data, tiny, png, error));
    EXPECT_NE(error.find("200..4000"), std::string::npos);
    EXPECT_FALSE(RenderScalingPlot(data, PlotOptions{}, "/nonexistent/dir/plot.png", error));
    EXPECT_NE(error.find("cannot write"), std::string::npos);
    data.series[0].msPerStep[1] = -1.0; // a series made by hand, not by the parser
    EXPECT_FALSE(RenderScalingPlot(data, PlotOptions{}, png, error));
}

TEST(BenchPlotCommandLine, BadArgumentsAndBadInputExitWithTwo) {
    const std::string good = WriteTemp("bench_plot_good.csv", GoodCsv());
    const std::string bad =
        WriteTemp("bench_plot_bad.csv", std::string(header) + "rain_1000,Tumble,1001,0,59,3,29,nan,29\n");
    const std::string out = ::testing::TempDir() + "bench_plot_cli.png";
    EXPECT_EQ(RunPlot({}), 2);
    EXPECT_EQ(RunPlot({"--csv", good.c_str()}), 2);                                  // no --out
    EXPECT_EQ(RunPlot({"--out", out.c_str()}), 2);                                   // no --csv
    EXPECT_EQ(RunPlot({"--csv", good.c_str(), "--out"}), 2);                         // --out without a value
    EXPECT_EQ(RunPlot({"--csv", good.c_str(), "--out", out.c_str(), "--bogus"}), 2); // unknown flag
    EXPECT_EQ(RunPlot({"--csv", good.c_str(), "--out", out.c_str(), "--size", "900by600"}), 2);
    EXPECT_EQ(RunPlot({"--csv", "/nonexistent.csv", "--out", out.c_str()}), 2);
    EXPECT_EQ(RunPlot({"--csv", bad.c_str(), "--out", out.c_str()}), 2);
}

TEST(BenchPlotCommandLine, GoodInputWritesThePng) {
    const std::string good = WriteTemp("bench_plot_good2.csv", GoodCsv());
    const std::string out = ::testing::TempDir() + "bench_plot_cli_ok.png";
    ASSERT_EQ(RunPlot({"--csv", good.c_str(), "--out", out.c_str(), "--title", "A title", "--size", "640x400"}), 0);
    tumble::kit::Canvas image;
    ASSERT_TRUE(tumble::kit::ReadPng(out, image));
    EXPECT_EQ(image.Width(), 640);
    EXPECT_EQ(image.Height(), 400);
}
