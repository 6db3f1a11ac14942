// Sections 2.3 and 2.4: the book's Tables 2.1 and 2.2 row by row, Verlet and its bounce, relaxation.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "error_capture.h"
#include "tumble/classic.h"

using namespace tumble;
using namespace tumble::classic;

namespace {
struct Row {
    float velocity; // after the frame
    float distance; // moved in the frame
    float total;    // since the start
};
} // namespace

// Table 2.1: a = 10, dt = 1, from rest, position updated before velocity.
TEST(ClassicIntegration, Table2_1PositionFirst) {
    const Row table[14] = {{10, 0, 0},      {20, 10, 10},    {30, 20, 30},    {40, 30, 60},   {50, 40, 100},
                           {60, 50, 150},   {70, 60, 210},   {80, 70, 280},   {90, 80, 360},  {100, 90, 450},
                           {110, 100, 550}, {120, 110, 660}, {130, 120, 780}, {140, 130, 910}};
    float s = 0.0f, v = 0.0f;
    for (const Row& row : table) {
        const float moved = EulerStep(s, v, 10.0f, 1.0f, EulerOrder::PositionFirst);
        EXPECT_EQ(v, row.velocity);
        EXPECT_EQ(moved, row.distance);
        EXPECT_EQ(s, row.total);
    }
    EXPECT_LT(s, 0.5f * 10.0f * 14.0f * 14.0f); // 910 < 980
}

// Table 2.2: velocity updated before position.
TEST(ClassicIntegration, Table2_2VelocityFirst) {
    const Row table[14] = {{10, 10, 10},    {20, 20, 30},    {30, 30, 60},    {40, 40, 100},   {50, 50, 150},
                           {60, 60, 210},   {70, 70, 280},   {80, 80, 360},   {90, 90, 450},   {100, 100, 550},
                           {110, 110, 660}, {120, 120, 780}, {130, 130, 910}, {140, 140, 1050}};
    float s = 0.0f, v = 0.0f;
    for (const Row& row : table) {
        const float moved = EulerStep(s, v, 10.0f, 1.0f, EulerOrder::VelocityFirst);
        EXPECT_EQ(v, row.velocity);
        EXPECT_EQ(moved, row.distance);
        EXPECT_EQ(s, row.total);
    }
    EXPECT_GT(s, 980.0f);
}

TEST(ClassicIntegration, EulerOnVectors) {
    Vec2 s(0.0f, 0.0f), v(1.0f, 0.0f);
    EulerStep(s, v, {0.0f, -2.0f}, 0.5f, EulerOrder::VelocityFirst);
    EXPECT_EQ(v, Vec2(1.0f, -1.0f));
    EXPECT_EQ(s, Vec2(0.5f, -0.5f));
}

TEST(ClassicIntegration, VerletPlainFrictionAndDtOne) {
    // The book's form with dt = 1 from rest: s(i+1) = 2 s(i) - s(i-1) + a/2, so s(n) = a n (n + 1) / 4.
    float s = 0.0f, old = 0.0f;
    for (int n = 1; n <= 10; ++n) {
        const float next = Verlet(s, old, 10.0f, 1.0f);
        old = s;
        s = next;
        EXPECT_EQ(s, 2.5f * static_cast<float>(n * (n + 1)));
    }
    // Uniform motion is kept exactly, and the 1.99 / 0.99 form loses 1 % of the speed per step.
    EXPECT_EQ(Verlet(3.0f, 2.0f, 0.0f, 1.0f), 4.0f);
    EXPECT_NEAR(Verlet(1.0f, 0.0f, 0.0f, 1.0f, verletFriction), 1.99f, 1e-6f);
    Vec2 p(1.0f, 0.0f), q(0.0f, 0.0f);
    for (int i = 0; i < 100; ++i)
        VerletStep(p, q, {0.0f, 0.0f}, 1.0f, verletFriction);
    EXPECT_NEAR((p - q).x, std::pow(0.99f, 100.0f), 1e-4f);
}

TEST(ClassicIntegration, VerletSeveralIterationsPerFrame) {
    // Four sub-steps of a quarter frame each are four VerletSteps of dt / 4.
    Vec2 a(0.0f, 0.0f), aOld(-0.25f, 0.0f), b = a, bOld = aOld;
    VerletFrame(a, aOld, {0.0f, -8.0f}, 1.0f, 4);
    for (int i = 0; i < 4; ++i)
        VerletStep(b, bOld, {0.0f, -8.0f}, 0.25f);
    EXPECT_EQ(a, b);
    EXPECT_EQ(aOld, bOld);
    EXPECT_NEAR(a.x, 1.0f, 1e-6f); // one frame at 1 per frame
    tumble::testing::ErrorCapture errors;
    VerletFrame(a, aOld, {0.0f, 0.0f}, 1.0f, 0);
    EXPECT_TRUE(errors.Saw("iterations"));
    EXPECT_TRUE(a.IsValid());
}

TEST(ClassicIntegration, VerletBounceWithRestitution) {
    // Floor at 0, radius 10: the particle went from (3, 14) to (5, 4).
    Vec2 pos(5.0f, 4.0f), old(3.0f, 14.0f);
    const VerletHit hit = VerletBounce(pos, old, Wall::Floor, 0.0f, 10.0f, 0.5f);
    ASSERT_TRUE(hit.hit);
    EXPECT_EQ(hit.speed, 10.0f);
    EXPECT_EQ(pos, Vec2(5.0f, 10.0f));
    EXPECT_EQ(old, Vec2(4.0f, 8.0f));
    EXPECT_EQ(pos - old, Vec2(1.0f, 2.0f)); // normal speed reversed and halved, tangential halved
    // Restitution 1 reflects the old position about the wall-tangent axis through pos.
    Vec2 p2(95.0f, 50.0f), o2(90.0f, 47.0f);
    EXPECT_EQ(VerletBounce(p2, o2, Wall::Right, 100.0f, 10.0f, 1.0f).speed, 5.0f);
    EXPECT_EQ(p2, Vec2(90.0f, 50.0f));
    EXPECT_EQ(p2 - o2, Vec2(0.0f, 3.0f)); // clamped back to where it was: the normal motion is gone
    Vec2 p3(50.0f, 50.0f), o3(50.0f, 51.0f);
    EXPECT_FALSE(VerletBounce(p3, o3, Wall::Floor, 0.0f, 10.0f, 0.8f).hit);
    EXPECT_EQ(o3, Vec2(50.0f, 51.0f));
}

TEST(ClassicRelaxation, StickRelaxMovesBothEndsHalfway) {
    Vec2 a(0.0f, 0.0f), b(12.0f, 0.0f);
    EXPECT_EQ(StickRelax(a, b, 10.0f), 2.0f);
    EXPECT_EQ(a, Vec2(1.0f, 0.0f));
    EXPECT_EQ(b, Vec2(11.0f, 0.0f));
    // Exercise 4.1: the heavier end moves less (mass 3 vs 1: a quarter and three quarters).
    Vec2 c(0.0f, 0.0f), d(0.0f, 14.0f);
    StickRelax(c, d, 10.0f, 3.0f, 1.0f);
    EXPECT_EQ(c, Vec2(0.0f, 1.0f));
    EXPECT_EQ(d, Vec2(0.0f, 11.0f));
}

TEST(ClassicRelaxation, GaussSeidelErrorFallsWithIterations) {
    // A braced square (4 sides, 2 diagonals) pulled out of shape.
    const float side = 100.0f, diagonal = side * std::sqrt(2.0f);
    const std::vector<Stick> sticks = {{0, 1, side}, {1, 2, side},     {2, 3, side},
                                       {3, 0, side}, {0, 2, diagonal}, {1, 3, diagonal}};
    const std::vector<Vec2> start = {{0.0f, 0.0f}, {130.0f, 10.0f}, {90.0f, 140.0f}, {-20.0f, 80.0f}};
    float previous = MaxStickError(start, sticks);
    for (int iterations : {1, 2, 4, 8, 16, 32, 64}) {
        std::vector<Vec2> points = start;
        const float error = GaussSeidelRelax(points, sticks, iterations);
        if (previous > 1e-4f)
            EXPECT_LT(error, previous) << iterations << " iterations";
        else
            EXPECT_LE(error, previous) << iterations << " iterations";
        previous = error;
    }
    EXPECT_LT(previous, 0.01f);
}

TEST(ClassicRelaxation, BadInputSurvives) {
    tumble::testing::ErrorCapture errors;
    std::vector<Vec2> points = {{0.0f, 0.0f}, {5.0f, 0.0f}};
    const std::vector<Stick> sticks = {{0, 7, 3.0f}, {0, 1, 3.0f}};
    GaussSeidelRelax(points, sticks, 3);
    EXPECT_TRUE(errors.Saw("GaussSeidelRelax"));
    EXPECT_NEAR(Distance(points[0], points[1]), 3.0f, 1e-5f);
    Vec2 a(1.0f, 1.0f), b(1.0f, 1.0f); // coincident: no direction, left alone
    StickRelax(a, b, 5.0f);
    EXPECT_TRUE(a.IsValid() && b.IsValid());
    Vec2 c(NAN, 0.0f), d(1.0f, 0.0f);
    StickRelax(c, d, 1.0f);
    EXPECT_EQ(d, Vec2(1.0f, 0.0f));
    EXPECT_EQ(errors.Count(), 2u);
}
