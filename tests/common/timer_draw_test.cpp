#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "tumble/draw.h"
#include "tumble/timer.h"

namespace {

TEST(Timer, IsMonotonicAndMeasuresASleep) {
    tumble::Timer timer;
    float previous = timer.GetMilliseconds();
    EXPECT_GE(previous, 0.0f);
    for (int i = 0; i < 1000; ++i) {
        const float now = timer.GetMilliseconds();
        ASSERT_GE(now, previous);
        previous = now;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const float slept = timer.GetMilliseconds();
    EXPECT_GE(slept, 20.0f);
    EXPECT_LT(slept, 2000.0f); // generous: a loaded CI machine
}

TEST(Timer, ResetStartsAgainFromZero) {
    tumble::Timer timer;
    std::this_thread::sleep_for(std::chrono::milliseconds(15));
    ASSERT_GE(timer.GetMilliseconds(), 15.0f);
    timer.Reset();
    EXPECT_LT(timer.GetMilliseconds(), 15.0f);
    EXPECT_GE(timer.GetMilliseconds(), 0.0f);
}

TEST(Timer, LapMeasuresEachPhaseAndRestarts) {
    tumble::Timer timer;
    std::this_thread::sleep_for(std::chrono::milliseconds(15));
    const float first = timer.Lap();
    EXPECT_GE(first, 15.0f);
    // The next lap starts at the end of the first: an immediate lap is short, not the total.
    const float second = timer.Lap();
    EXPECT_GE(second, 0.0f);
    EXPECT_LT(second, first);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    EXPECT_GE(timer.Lap(), 10.0f);
}

TEST(Color, ConstructAndSet) {
    constexpr tumble::Color opaque(0.25f, 0.5f, 0.75f);
    EXPECT_EQ(opaque.r, 0.25f);
    EXPECT_EQ(opaque.g, 0.5f);
    EXPECT_EQ(opaque.b, 0.75f);
    EXPECT_EQ(opaque.a, 1.0f);
    tumble::Color c;
    c.Set(1.0f, 0.0f, 0.2f, 0.5f);
    EXPECT_EQ(c.r, 1.0f);
    EXPECT_EQ(c.g, 0.0f);
    EXPECT_EQ(c.b, 0.2f);
    EXPECT_EQ(c.a, 0.5f);
    c.Set(0.1f, 0.2f, 0.3f);
    EXPECT_EQ(c.a, 1.0f);
}

// A recorder proves the interface can be implemented and that every call reaches the implementation.
class RecordingDraw final : public tumble::Draw {
  public:
    std::vector<std::string> calls;
    void DrawPolygon(const tumble::Vec2*, int32_t n, const tumble::Color&) override {
        calls.push_back("polygon" + std::to_string(n));
    }
    void DrawSolidPolygon(const tumble::Vec2*, int32_t n, const tumble::Color&) override {
        calls.push_back("solidPolygon" + std::to_string(n));
    }
    void DrawCircle(const tumble::Vec2&, float, const tumble::Color&) override { calls.push_back("circle"); }
    void DrawSolidCircle(const tumble::Vec2&, float, const tumble::Vec2&, const tumble::Color&) override {
        calls.push_back("solidCircle");
    }
    void DrawSegment(const tumble::Vec2&, const tumble::Vec2&, const tumble::Color&) override {
        calls.push_back("segment");
    }
    void DrawTransform(const tumble::Transform&) override { calls.push_back("transform"); }
    void DrawPoint(const tumble::Vec2&, float, const tumble::Color&) override { calls.push_back("point"); }
};

TEST(Draw, FlagValuesAreTheBooks) {
    EXPECT_EQ(tumble::Draw::e_shapeBit, 0x0001u);
    EXPECT_EQ(tumble::Draw::e_jointBit, 0x0002u);
    EXPECT_EQ(tumble::Draw::e_aabbBit, 0x0004u);
    EXPECT_EQ(tumble::Draw::e_pairBit, 0x0008u);
    EXPECT_EQ(tumble::Draw::e_centerOfMassBit, 0x0010u);
    EXPECT_EQ(tumble::Draw::e_contactPointBit, 0x0020u);
    EXPECT_EQ(tumble::Draw::e_contactNormalBit, 0x0040u);
}

TEST(Draw, SetAppendAndClearFlags) {
    RecordingDraw draw;
    EXPECT_EQ(draw.GetFlags(), 0u);
    draw.SetFlags(tumble::Draw::e_shapeBit | tumble::Draw::e_jointBit);
    EXPECT_EQ(draw.GetFlags(), 0x0003u);
    draw.AppendFlags(tumble::Draw::e_aabbBit);
    EXPECT_EQ(draw.GetFlags(), 0x0007u);
    draw.ClearFlags(tumble::Draw::e_shapeBit | tumble::Draw::e_pairBit);
    EXPECT_EQ(draw.GetFlags(), 0x0006u);
    draw.SetFlags(tumble::Draw::e_contactNormalBit);
    EXPECT_EQ(draw.GetFlags(), 0x0040u);
}

TEST(Draw, CallsReachTheImplementationThroughTheInterface) {
    RecordingDraw recorder;
    tumble::Draw& draw = recorder;
    const tumble::Vec2 square[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const tumble::Color red(1, 0, 0);
    draw.DrawPolygon(square, 4, red);
    draw.DrawSolidPolygon(square, 3, red);
    draw.DrawCircle({0, 0}, 1.0f, red);
    draw.DrawSolidCircle({0, 0}, 1.0f, {1, 0}, red);
    draw.DrawSegment({0, 0}, {1, 1}, red);
    draw.DrawTransform(tumble::Transform());
    draw.DrawPoint({0, 0}, 4.0f, red);
    const std::vector<std::string> expected = {"polygon4", "solidPolygon3", "circle", "solidCircle",
                                               "segment",  "transform",     "point"};
    EXPECT_EQ(recorder.calls, expected);
}

} // namespace
