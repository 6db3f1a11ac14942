// Helpers for the games' scenario tests: run a program's GameInfo in-process with a command line and read
// its JSON summary, build a game's objects on a Context for step-by-step tests, compare screenshots.
#pragma once

#include <tumble/kit.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace tumble::testing {

/// A temporary file name for this test.
inline std::string TempFile(const std::string& name) {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return ::testing::TempDir() + "tumble_" + info->test_suite_name() + "_" + info->name() + "_" + name;
}

inline std::string ReadText(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The result of a run: exit code and summary text.
struct RunResult {
    int code = -1;
    std::string summary;

    /// The text after "key": up to the next ',' or '}' at the same depth (a number, bool or string).
    std::string Field(const std::string& key, std::size_t from = 0) const {
        const std::string pattern = "\"" + key + "\": ";
        const std::size_t at = summary.find(pattern, from);
        if (at == std::string::npos) return "";
        std::size_t start = at + pattern.size(), end = start;
        int depth = 0;
        for (; end < summary.size(); ++end) {
            const char c = summary[end];
            if (c == '{' || c == '[') ++depth;
            if (c == '}' || c == ']') {
                if (depth == 0) break;
                --depth;
            }
            if (c == ',' && depth == 0) break;
            if (c == '\n' && depth == 0) break;
        }
        std::string v = summary.substr(start, end - start);
        if (v.size() >= 2 && v.front() == '"') v = v.substr(1, v.size() - 2);
        return v;
    }
    /// A number field inside the object field `object` (e.g. Number("eight", "x")).
    double Number(const std::string& object, const std::string& key) const {
        const std::size_t at = summary.find("\"" + object + "\": ");
        return at == std::string::npos ? 1e300 : std::atof(Field(key, at).c_str());
    }
    double Number(const std::string& key) const { return std::atof(Field(key).c_str()); }
};

/// Runs the program with args (after argv[0]), the summary going to a temporary file.
inline RunResult RunProgram(const kit::GameInfo& info, std::vector<std::string> args) {
    const std::string summary = TempFile("summary.json");
    std::remove(summary.c_str());
    args.insert(args.end(), {"--summary", summary});
    std::vector<const char*> argv{info.program.c_str()};
    for (const std::string& a : args)
        argv.push_back(a.c_str());
    RunResult result;
    result.code = kit::RunGame(static_cast<int>(argv.size()), argv.data(), info);
    result.summary = ReadText(summary);
    return result;
}

/// Everything a Context refers to, for driving a game's objects tick by tick.
struct Harness {
    kit::GameSettings settings;
    kit::Options options;
    kit::SoundManager sound;
    kit::Timer timer;
    kit::Random random;
    bool quit = false;
    std::unique_ptr<kit::Context> context;

    Harness(const kit::GameInfo& info, const std::vector<std::pair<std::string, std::string>>& sets = {},
            std::uint32_t seed = 1)
        : options(info.options), random(seed) {
        std::string error;
        EXPECT_TRUE(kit::LoadSettings(info.settingsFile, settings, error)) << error;
        EXPECT_TRUE(options.Apply(sets, error)) << error;
        for (const kit::SoundSetting& s : settings.sounds) {
            std::vector<float> samples;
            kit::Synthesize(s.synth, samples);
            sound.Load(s.name, samples, s.copies, s.volume);
        }
        context.reset(new kit::Context{settings, options, sound, timer, random, seed, true, [this] { quit = true; },
                                       [](bool) {}});
    }

    /// One tick as the frame loop runs it: sounds, keys, update, clock.
    void Tick(kit::Game& game, std::initializer_list<kit::Key> keys = {}) {
        sound.BeginFrame();
        for (kit::Key k : keys)
            game.KeyPressed(k);
        game.Update();
        timer.Tick();
    }
};

/// Share of pixels whose largest channel difference exceeds `tolerance` (0..255); 1 when sizes differ.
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

/// Compares a fresh screenshot with a committed golden PNG: at most `budget` of the pixels may differ by
/// more than `tolerance`. On failure the fresh picture is kept next to the temporary files for a look.
inline void ExpectLikeGolden(const std::string& fresh, const std::string& golden, int tolerance = 24,
                             double budget = 0.005) {
    kit::Canvas a, b;
    ASSERT_TRUE(kit::ReadPng(fresh, a)) << fresh;
    ASSERT_TRUE(kit::ReadPng(golden, b)) << "missing golden " << golden;
    const double different = DifferentPixels(a, b, tolerance);
    EXPECT_LE(different, budget) << fresh << " differs from " << golden << " in " << 100.0 * different
                                 << "% of its pixels";
}

} // namespace tumble::testing
