// Runs the testbed in-process with a command line and reads its summary; pixel helpers for its screenshots.
#pragma once

#include "testbed_run.h"

#include <tumble/kit/canvas.h>
#include <tumble/kit/render_world.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace tumble::testbed::testing {

/// A temporary file for this test (CTest runs tests in parallel processes: names must differ).
inline std::string Temp(const std::string& name) {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string test = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : test)
        if (c == '/') c = '_';
    return ::testing::TempDir() + "testbed_" + test + "_" + name;
}

inline std::string ReadFile(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

struct RunResult {
    int code = -1;
    std::string summary;
    std::string error; ///< what went to stderr

    /// The value after "key": (a number, or a string without its quotes), "" when absent.
    std::string Field(const std::string& key) const {
        const std::string pattern = "\"" + key + "\": ";
        const std::size_t at = summary.find(pattern);
        if (at == std::string::npos) return "";
        std::size_t start = at + pattern.size(), end = start;
        while (end < summary.size() && summary[end] != ',' && summary[end] != '\n' && summary[end] != '}')
            ++end;
        std::string v = summary.substr(start, end - start);
        if (v.size() >= 2 && v.front() == '"') v = v.substr(1, v.size() - 2);
        return v;
    }
    double Number(const std::string& key) const {
        const std::string v = Field(key);
        return v.empty() ? 1e300 : std::atof(v.c_str());
    }
};

/// Runs `testbed args...` with the summary in a temporary file.
inline RunResult RunTestbedWith(std::vector<std::string> args, bool captureErrors = false) {
    const std::string summary = Temp("summary.json");
    std::remove(summary.c_str());
    args.insert(args.end(), {"--summary", summary});
    std::vector<const char*> argv{"testbed"};
    for (const std::string& a : args)
        argv.push_back(a.c_str());
    RunResult run;
    if (captureErrors) ::testing::internal::CaptureStderr();
    run.code = RunTestbed(static_cast<int>(argv.size()), argv.data());
    if (captureErrors) run.error = ::testing::internal::GetCapturedStderr();
    run.summary = ReadFile(summary);
    return run;
}

/// Pixels of `picture` inside the box (x0, y0)-(x1, y1) (top-left origin) that differ from `colour`.
inline int PixelsUnlike(const kit::Canvas& picture, kit::Color colour, int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1 && y < picture.Height(); ++y)
        for (int x = x0; x < x1 && x < picture.Width(); ++x) {
            const kit::Color c = picture.Get(x, y);
            n += c.r != colour.r || c.g != colour.g || c.b != colour.b;
        }
    return n;
}

/// Share of pixels whose largest channel difference exceeds `tolerance`; 1 when the sizes differ.
inline double DifferentPixels(const kit::Canvas& a, const kit::Canvas& b, int tolerance) {
    if (a.Width() != b.Width() || a.Height() != b.Height() || a.Width() == 0) return 1.0;
    std::size_t bad = 0;
    for (std::size_t i = 0; i < a.Pixels().size(); ++i) {
        const kit::Color p = a.Pixels()[i], q = b.Pixels()[i];
        const int d = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
        bad += d > tolerance;
    }
    return static_cast<double>(bad) / static_cast<double>(a.Pixels().size());
}

/// The testbed's clear colour (testbed_game.cpp): what an empty part of the scene shows.
inline constexpr kit::Color background{22, 24, 30, 255};

} // namespace tumble::testbed::testing
