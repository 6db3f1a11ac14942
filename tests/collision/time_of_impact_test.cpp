// TimeOfImpact against analytic times, its failure states, and an invariant over random rotating sweeps:
// nothing touches before the time reported.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <limits>

#include "collision_test_helpers.h"
#include "error_capture.h"
#include "tumble/circle_shape.h"
#include "tumble/polygon_shape.h"
#include "tumble/time_of_impact.h"

namespace {

using tumble::PolygonShape;
using tumble::Sweep;
using tumble::TOIInput;
using tumble::TOIOutput;
using tumble::Vec2;

constexpr float slop = tumble::linearSlop;

Sweep Linear(const Vec2& from, const Vec2& to, float a0 = 0.0f, float a = 0.0f) {
    Sweep s;
    s.c0 = from;
    s.c = to;
    s.a0 = a0;
    s.a = a;
    return s;
}

float CoreDistance(const TOIInput& input, float t) {
    tumble::DistanceInput d;
    d.proxyA = input.proxyA;
    d.proxyB = input.proxyB;
    input.sweepA.GetTransform(&d.transformA, t);
    input.sweepB.GetTransform(&d.transformB, t);
    d.useRadii = false;
    tumble::SimplexCache cache;
    tumble::DistanceOutput out;
    tumble::Distance(&out, &cache, &d);
    return out.distance;
}

TEST(TimeOfImpact, FastBoxAimedThroughAThinWallIsCaughtAtTheExactTime) {
    PolygonShape wall, bullet;
    wall.SetAsBox(0.05f, 2.0f);
    bullet.SetAsBox(0.25f, 0.25f);
    TOIInput input;
    input.proxyA.Set(&wall, 0);
    input.proxyB.Set(&bullet, 0);
    input.sweepA = Linear(Vec2(0, 0), Vec2(0, 0));
    input.sweepB = Linear(Vec2(-10, 0.3f), Vec2(10, 0.3f)); // 20 m in one step: far past the wall
    input.tMax = 1.0f;
    TOIOutput out;
    tumble::TimeOfImpact(&out, &input);
    ASSERT_EQ(out.state, TOIOutput::e_touching);
    // The target core separation for two polygons is max(slop, 2 * polygonRadius - 3 * slop) = slop.
    const float target = std::max(slop, 2.0f * tumble::polygonRadius - 3.0f * slop);
    const float exactX = -0.05f - target - 0.25f; // bullet centre when its face is target from the wall
    const float exactT = (exactX + 10.0f) / 20.0f;
    EXPECT_NEAR(20.0f * out.t, 20.0f * exactT, slop) << "position at impact within linearSlop";
    EXPECT_NEAR(CoreDistance(input, out.t), target, 0.25f * slop + 1e-5f);
    EXPECT_LE(out.iterations, tumble::maxTOIIterations);
}

TEST(TimeOfImpact, CirclesMeetAtTheAnalyticTime) {
    tumble::CircleShape a, b;
    a.m_radius = 0.5f;
    b.m_radius = 0.5f;
    TOIInput input;
    input.proxyA.Set(&a, 0);
    input.proxyB.Set(&b, 0);
    input.sweepA = Linear(Vec2(0, 0), Vec2(0, 0));
    input.sweepB = Linear(Vec2(-3, 0), Vec2(3, 0));
    TOIOutput out;
    tumble::TimeOfImpact(&out, &input);
    ASSERT_EQ(out.state, TOIOutput::e_touching);
    const float target = 1.0f - 3.0f * slop; // centres this far apart
    EXPECT_NEAR(6.0f * out.t, 3.0f - target, 0.25f * slop + 1e-5f);
}

TEST(TimeOfImpact, MissesOverlapsAndTMax) {
    PolygonShape box;
    box.SetAsBox(0.5f, 0.5f);
    TOIInput input;
    input.proxyA.Set(&box, 0);
    input.proxyB.Set(&box, 0);
    input.sweepA = Linear(Vec2(0, 0), Vec2(0, 0));
    TOIOutput out;

    input.sweepB = Linear(Vec2(-5, 2), Vec2(5, 2)); // passes above
    tumble::TimeOfImpact(&out, &input);
    EXPECT_EQ(out.state, TOIOutput::e_separated);
    EXPECT_EQ(out.t, 1.0f);

    input.sweepB = Linear(Vec2(-5, 0), Vec2(5, 0));
    input.tMax = 0.3f; // contact would be near t = 0.4
    tumble::TimeOfImpact(&out, &input);
    EXPECT_EQ(out.state, TOIOutput::e_separated);
    EXPECT_EQ(out.t, 0.3f);

    input.tMax = 1.0f;
    input.sweepB = Linear(Vec2(0.5f, 0), Vec2(5, 0)); // cores overlap at the start
    tumble::TimeOfImpact(&out, &input);
    EXPECT_EQ(out.state, TOIOutput::e_overlapped);
    EXPECT_EQ(out.t, 0.0f);

    input.sweepB = Linear(Vec2(1.0f + 0.5f * slop, 0), Vec2(5, 0)); // starts within the target
    tumble::TimeOfImpact(&out, &input);
    EXPECT_EQ(out.state, TOIOutput::e_touching);
    EXPECT_EQ(out.t, 0.0f);
}

TEST(TimeOfImpact, NonFiniteSweepsAreReportedAndFailSafely) {
    tumble::testing::ErrorCapture capture;
    PolygonShape box;
    box.SetAsBox(0.5f, 0.5f);
    TOIInput input;
    input.proxyA.Set(&box, 0);
    input.proxyB.Set(&box, 0);
    input.sweepA = Linear(Vec2(0, 0), Vec2(0, 0));
    input.sweepB = Linear(Vec2(-5, 0), Vec2(std::numeric_limits<float>::quiet_NaN(), 0));
    TOIOutput out;
    tumble::TimeOfImpact(&out, &input);
    EXPECT_EQ(out.state, TOIOutput::e_failed);
    EXPECT_EQ(out.t, 0.0f);
    input.sweepB = Linear(Vec2(-5, 0), Vec2(5, 0), 0.0f, std::numeric_limits<float>::infinity());
    tumble::TimeOfImpact(&out, &input);
    EXPECT_EQ(out.state, TOIOutput::e_failed);
    EXPECT_EQ(capture.Count(), 2u);
    EXPECT_TRUE(capture.Saw("TimeOfImpact"));
}

TEST(TimeOfImpact, SpinningSticksNeverTouchBeforeTheReportedTime) {
    std::mt19937 rng(2024);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int touching = 0, separated = 0, failed = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const PolygonShape a = tumble::testing::RandomPolygon(rng, Vec2(), 0.5f);
        PolygonShape stick;
        stick.SetAsBox(1.0f, 0.05f);
        TOIInput input;
        input.proxyA.Set(&a, 0);
        input.proxyB.Set(&stick, 0);
        input.sweepA = Linear(Vec2(0, 0), Vec2(0.2f * unit(rng), 0.2f * unit(rng)), 0.0f, unit(rng));
        const float angle = 6.0f * unit(rng);
        const Vec2 from(-4.0f, 3.0f * unit(rng) - 1.5f);
        const Vec2 to(4.0f, 3.0f * unit(rng) - 1.5f);
        input.sweepB = Linear(from, to, angle, angle + 8.0f * (unit(rng) - 0.5f));
        input.tMax = 1.0f;
        if (CoreDistance(input, 0.0f) < 0.1f) continue;

        TOIOutput out;
        tumble::TimeOfImpact(&out, &input);
        ASSERT_LE(out.iterations, tumble::maxTOIIterations);
        const float target = std::max(slop, 2.0f * tumble::polygonRadius - 3.0f * slop);
        // Before the reported time the shapes stay apart (sampled finely).
        for (int k = 0; k < 400; ++k) {
            const float t = out.t * static_cast<float>(k) / 400.0f;
            EXPECT_GT(CoreDistance(input, t), target - 0.5f * slop) << "trial " << trial << " t " << t;
        }
        if (out.state == TOIOutput::e_touching) {
            ++touching;
            EXPECT_NEAR(CoreDistance(input, out.t), target, 0.5f * slop) << trial;
        } else if (out.state == TOIOutput::e_separated) {
            ++separated;
            EXPECT_EQ(out.t, 1.0f);
        } else {
            ++failed;
        }
    }
    EXPECT_GT(touching, 50);
    EXPECT_GT(separated, 20);
    EXPECT_LE(failed, 12) << "near misses of spinning shapes may hit the iteration cap";
}

} // namespace
