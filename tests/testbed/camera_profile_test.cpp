// The testbed's camera (world to pixels and back, zooming about the cursor) and its profile statistics.
#include "camera.h"
#include "profile_stats.h"

#include <gtest/gtest.h>

using tumble::Profile;
using tumble::Vec2;
using tumble::testbed::Camera;
using tumble::testbed::ProfileStats;

TEST(Camera, WindowPixelsAndWorldPointsAreInverse) {
    Camera camera;
    camera.centre = Vec2(3.0f, -2.0f);
    camera.zoom = 25.0f;
    const Vec2 p(7.5f, 4.0f);
    const Vec2 render = camera.ToRender(p);
    // Render World is y up; the window is y down from the top.
    const Vec2 back = camera.FromWindow(render.x, camera.height - render.y);
    EXPECT_NEAR(back.x, p.x, 1e-4f);
    EXPECT_NEAR(back.y, p.y, 1e-4f);
    const Vec2 middle = camera.FromWindow(0.5f * camera.width, 0.5f * camera.height);
    EXPECT_NEAR(middle.x, 3.0f, 1e-5f);
    EXPECT_NEAR(middle.y, -2.0f, 1e-5f);
}

TEST(Camera, ZoomKeepsThePointUnderTheCursorAndStaysInRange) {
    Camera camera;
    const Vec2 before = camera.FromWindow(900.0f, 200.0f);
    camera.ZoomAt(900.0f, 200.0f, 2.0f);
    const Vec2 after = camera.FromWindow(900.0f, 200.0f);
    EXPECT_NEAR(after.x, before.x, 1e-4f);
    EXPECT_NEAR(after.y, before.y, 1e-4f);
    EXPECT_FLOAT_EQ(camera.zoom, 36.0f);
    camera.ZoomAt(0.0f, 0.0f, 1e9f);
    EXPECT_FLOAT_EQ(camera.zoom, 2000.0f);
    camera.ZoomAt(0.0f, 0.0f, 0.0f);
    EXPECT_FLOAT_EQ(camera.zoom, 0.5f);
}

TEST(ProfileStats, AveragesMaximaAndABoundedHistory) {
    ProfileStats stats;
    EXPECT_EQ(stats.Average().step, 0.0f) << "no steps yet";
    Profile a, b;
    a.step = 1.0f;
    a.collide = 0.25f;
    b.step = 3.0f;
    b.collide = 0.75f;
    stats.Add(a);
    stats.Add(b);
    EXPECT_EQ(stats.Count(), 2);
    EXPECT_FLOAT_EQ(stats.Average().step, 2.0f);
    EXPECT_FLOAT_EQ(stats.Average().collide, 0.5f);
    EXPECT_FLOAT_EQ(stats.Max().step, 3.0f);
    EXPECT_FLOAT_EQ(stats.Last().step, 3.0f);
    for (std::size_t i = 0; i < 2 * ProfileStats::historyLength; ++i)
        stats.Add(a);
    EXPECT_EQ(stats.StepHistory().size(), ProfileStats::historyLength);
    stats.Reset();
    EXPECT_EQ(stats.Count(), 0);
    EXPECT_TRUE(stats.StepHistory().empty());
    EXPECT_GE(ProfileStats::Phases().size(), 15u) << "every field of the engine's Profile";
}
