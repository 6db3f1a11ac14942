// The sound manager: copies, the once-per-frame rule, voices ending, the recorder; and the synthesiser.
#include <tumble/kit/sound.h>
#include <tumble/kit/synth.h>

#include <gtest/gtest.h>

#include <cmath>

using tumble::kit::SoundManager;

namespace {

std::vector<float> Samples(int ticks) { // a tone lasting exactly `ticks` ticks
    std::vector<float> s(static_cast<std::size_t>(ticks * SoundManager::samplesPerTick));
    for (std::size_t i = 0; i < s.size(); ++i)
        s[i] = 0.5f * std::sin(0.05f * static_cast<float>(i));
    return s;
}

} // namespace

TEST(SoundManager, OncePerFrame) {
    SoundManager sm;
    ASSERT_TRUE(sm.Load("click", Samples(10), 4));
    sm.BeginFrame();
    sm.Play("click");
    sm.Play("click"); // same frame: ignored
    sm.Play("click");
    EXPECT_EQ(sm.PlayCount("click"), 1);
    EXPECT_EQ(sm.ActiveCopies("click"), 1);
    sm.BeginFrame();
    sm.Play("click");
    EXPECT_EQ(sm.PlayCount("click"), 2);
    EXPECT_EQ(sm.ActiveCopies("click"), 2);
}

TEST(SoundManager, CopiesCapTheVoicesAndTheOldestIsReused) {
    SoundManager sm;
    ASSERT_TRUE(sm.Load("thump", Samples(100), 3));
    for (int frame = 0; frame < 5; ++frame) {
        sm.BeginFrame();
        sm.Play("thump");
    }
    EXPECT_EQ(sm.PlayCount("thump"), 5) << "every start is recorded";
    EXPECT_EQ(sm.ActiveCopies("thump"), 3) << "never more voices than copies";
}

TEST(SoundManager, VoicesEndWhenTheirSamplesRunOut) {
    SoundManager sm;
    ASSERT_TRUE(sm.Load("tick", Samples(3), 2));
    sm.BeginFrame();
    sm.Play("tick");
    for (int i = 0; i < 2; ++i) {
        sm.BeginFrame();
        EXPECT_EQ(sm.ActiveCopies("tick"), 1) << i;
    }
    sm.BeginFrame(); // the third tick of samples is mixed: done
    EXPECT_EQ(sm.ActiveCopies("tick"), 0);
}

TEST(SoundManager, MixesIntoTheSinkAndStopsAll) {
    SoundManager sm;
    ASSERT_TRUE(sm.Load("tone", Samples(10), 1));
    int sunk = 0;
    long long energy = 0;
    sm.SetSink([&](const std::int16_t* s, int n) {
        sunk += n;
        for (int i = 0; i < n; ++i)
            energy += std::abs(s[i]);
    });
    sm.BeginFrame();
    EXPECT_EQ(sunk, SoundManager::samplesPerTick);
    EXPECT_EQ(energy, 0) << "silence before anything plays";
    sm.Play("tone");
    sm.BeginFrame();
    EXPECT_GT(energy, 0);
    sm.StopAll();
    EXPECT_EQ(sm.ActiveCopies("tone"), 0);
}

TEST(SoundManager, BadLoadsAndUnknownNames) {
    SoundManager sm;
    EXPECT_TRUE(sm.Load("a", Samples(1), 1));
    EXPECT_FALSE(sm.Load("a", Samples(1), 1)) << "name taken";
    EXPECT_FALSE(sm.Load("b", Samples(1), 0)) << "no copies";
    EXPECT_FALSE(sm.Load("c", {}, 1)) << "no samples";
    EXPECT_FALSE(sm.Has("b"));
    sm.Play("nosuch"); // reported on stderr, ignored
    EXPECT_EQ(sm.PlayCount("nosuch"), 0);
    EXPECT_EQ(sm.PlayCounts().size(), 1u);
    EXPECT_EQ(sm.PlayCounts().at("a"), 0) << "loaded sounds are in the record from the start";
}

TEST(Synth, EveryVoiceIsAudibleBoundedAndDeterministic) {
    const std::vector<std::string> voices = tumble::kit::SynthVoices();
    for (const char* name :
         {"cue", "ballclick", "thump", "pocket", "boing", "ow", "clang", "tick", "fire", "win", "lose"})
        EXPECT_NE(std::find(voices.begin(), voices.end(), name), voices.end()) << name;
    for (const std::string& voice : voices) {
        std::vector<float> a, b;
        ASSERT_TRUE(tumble::kit::Synthesize(voice, a)) << voice;
        ASSERT_TRUE(tumble::kit::Synthesize(voice, b));
        EXPECT_EQ(a, b) << voice;
        ASSERT_GT(a.size(), 1000u) << voice;
        EXPECT_LT(a.size(), static_cast<std::size_t>(2 * SoundManager::sampleRate)) << voice << " is short";
        float peak = 0.0f;
        for (float x : a)
            peak = std::max(peak, std::abs(x));
        EXPECT_GT(peak, 0.05f) << voice;
        EXPECT_LE(peak, 0.81f) << voice << " is normalised";
        EXPECT_LT(std::abs(a.front()), 0.01f) << voice << " starts without a click";
        EXPECT_LT(std::abs(a.back()), 0.01f) << voice << " ends without a click";
    }
    std::vector<float> none;
    EXPECT_FALSE(tumble::kit::Synthesize("kazoo", none));
}
