// Sections 2.1 and 2.2: rotation, angles, wall bounces, reflection, time of impact, BallBounce; the worked
// numbers of classic.md (Exercises 2.5(a), 2.6(a), (b)); bad input.
#include <cmath>

#include <gtest/gtest.h>

#include "error_capture.h"
#include "tumble/classic.h"

using namespace tumble;
using namespace tumble::classic;

TEST(ClassicVectors, RotateQuarterTurnAndBack) {
    const Vec2 r = Rotate({3.0f, 4.0f}, 0.5f * pi);
    EXPECT_NEAR(r.x, -4.0f, 1e-5f);
    EXPECT_NEAR(r.y, 3.0f, 1e-5f);
    const Vec2 back = Rotate(Rotate({3.0f, 4.0f}, 1.234f), -1.234f);
    EXPECT_NEAR(back.x, 3.0f, 1e-5f);
    EXPECT_NEAR(back.y, 4.0f, 1e-5f);
}

TEST(ClassicVectors, OrientationIsAtan2) {
    EXPECT_NEAR(Orientation({-1.0f, 0.0f}), pi, 1e-6f);
    EXPECT_NEAR(Orientation({0.0f, -2.0f}), -0.5f * pi, 1e-6f);
    EXPECT_NEAR(Orientation({1.0f, 1.0f}), 0.25f * pi, 1e-6f);
    EXPECT_EQ(Orientation({0.0f, 0.0f}), 0.0f);
}

TEST(ClassicVectors, AngleBetweenVectors) {
    EXPECT_NEAR(Angle({1.0f, 0.0f}, {0.0f, 5.0f}), 0.5f * pi, 1e-6f);
    EXPECT_NEAR(Angle({1.0f, 1.0f}, {-2.0f, -2.0f}), pi, 1e-3f);
    // Parallel vectors whose rounded cosine exceeds 1 must not give NaN.
    EXPECT_EQ(Angle({0.1f, 0.3f}, {0.3f, 0.9f}), Angle({0.1f, 0.3f}, {0.3f, 0.9f}));
    EXPECT_NEAR(Angle({0.1f, 0.3f}, {0.3f, 0.9f}), 0.0f, 1e-3f);
}

TEST(ClassicVectors, BadInputReportedWithoutNaN) {
    tumble::testing::ErrorCapture errors;
    EXPECT_EQ(Angle({0.0f, 0.0f}, {1.0f, 0.0f}), 0.0f);
    EXPECT_TRUE(errors.Saw("classic::Angle"));
    const Vec2 r = Rotate({1.0f, 2.0f}, NAN);
    EXPECT_EQ(r, Vec2(1.0f, 2.0f));
    EXPECT_TRUE(errors.Saw("classic::Rotate"));
    EXPECT_EQ(Orientation({NAN, 1.0f}), 0.0f);
    EXPECT_EQ(errors.Count(), 3u);
}

// Exercise 2.5(a): radius 75 at angle 1.855 overshoots the ceiling y = 768 to (141, 881).
TEST(ClassicReflection, Exercise2_5aCeilingBounce) {
    const Vec2 v(std::cos(1.855f), std::sin(1.855f));
    const WallBounce b = BounceOffCeiling({141.0f, 881.0f}, v, 75.0f, 768.0f, 1.0f);
    ASSERT_TRUE(b.hit);
    EXPECT_NEAR(b.impact.x, 196.0f, 0.5f);
    EXPECT_EQ(b.impact.y, 768.0f);
    EXPECT_EQ(b.position, Vec2(141.0f, 505.0f));
    EXPECT_NEAR(b.velocity.x, v.x, 1e-6f);
    EXPECT_NEAR(b.velocity.y, -v.y, 1e-6f);
}

TEST(ClassicReflection, FourWallsMirrorAndScale) {
    // Each: a ball of radius 10 that went 4 px past the wall, moving at 45 degrees.
    WallBounce f = BounceOffFloor({50.0f, 6.0f}, {2.0f, -2.0f}, 10.0f, 0.0f, 0.5f);
    ASSERT_TRUE(f.hit);
    EXPECT_EQ(f.impact, Vec2(46.0f, 0.0f));
    EXPECT_EQ(f.position, Vec2(50.0f, 14.0f));
    EXPECT_EQ(f.velocity, Vec2(1.0f, 1.0f));
    WallBounce l = BounceOffLeftWall({6.0f, 50.0f}, {-2.0f, 2.0f}, 10.0f, 0.0f, 1.0f);
    EXPECT_EQ(l.impact, Vec2(0.0f, 46.0f));
    EXPECT_EQ(l.position, Vec2(14.0f, 50.0f));
    EXPECT_EQ(l.velocity, Vec2(2.0f, 2.0f));
    WallBounce r = BounceOffRightWall({94.0f, 50.0f}, {2.0f, 2.0f}, 10.0f, 100.0f, 0.75f);
    EXPECT_EQ(r.impact, Vec2(100.0f, 46.0f));
    EXPECT_EQ(r.position, Vec2(86.0f, 50.0f));
    EXPECT_EQ(r.velocity, Vec2(-1.5f, 1.5f));
    WallBounce c = BounceOffCeiling({50.0f, 94.0f}, {0.0f, 3.0f}, 10.0f, 100.0f, 1.0f);
    EXPECT_EQ(c.impact, Vec2(50.0f, 100.0f));
    EXPECT_EQ(c.position, Vec2(50.0f, 86.0f));
    WallBounce miss = BounceOffFloor({50.0f, 60.0f}, {2.0f, -2.0f}, 10.0f, 0.0f, 1.0f);
    EXPECT_FALSE(miss.hit);
    EXPECT_EQ(miss.position, Vec2(50.0f, 60.0f));
}

TEST(ClassicReflection, ReflectInLineAndExchange) {
    EXPECT_EQ(Reflect({3.0f, -4.0f}, {0.0f, 1.0f}), Vec2(3.0f, 4.0f));
    const Vec2 r = Reflect({1.0f, 0.0f}, {1.0f, 1.0f}); // normal need not be unit
    EXPECT_NEAR(r.x, 0.0f, 1e-6f);
    EXPECT_NEAR(r.y, -1.0f, 1e-6f);
    Vec2 u(5.0f, 1.0f), v(-1.0f, 2.0f);
    Reflect(u, v, {1.0f, 0.0f});
    EXPECT_EQ(u, Vec2(-1.0f, 1.0f));
    EXPECT_EQ(v, Vec2(5.0f, 2.0f));
    // Restitution 0: both leave with the mean normal speed; momentum kept.
    Vec2 a(4.0f, 0.0f), b(0.0f, 0.0f);
    Reflect(a, b, {1.0f, 0.0f}, 0.0f);
    EXPECT_EQ(a, Vec2(2.0f, 0.0f));
    EXPECT_EQ(b, Vec2(2.0f, 0.0f));
}

// Exercise 2.6: a static ball of radius 128 at (680, 450); a ball of radius 75 was at (280, 250) last frame.
TEST(ClassicReflection, Exercise2_6aImpactDistanceAndBounce) {
    const Vec2 q(680.0f, 450.0f);
    Vec2 p(564.0f, 599.0f);
    Vec2 v = p - Vec2(280.0f, 250.0f);
    EXPECT_NEAR(ImpactDistance(p, v, q, 203.0f), 128.06f, 0.01f);
    ASSERT_TRUE(BounceOffFixedBall(p, v, 75.0f, q, 128.0f));
    EXPECT_NEAR(p.x, 459.0f, 1.0f);
    EXPECT_NEAR(p.y, 625.0f, 1.0f);
}

TEST(ClassicReflection, Exercise2_6bImpactDistanceAndBounce) {
    const Vec2 q(680.0f, 450.0f);
    Vec2 p(576.0f, 589.0f);
    Vec2 v = p - Vec2(280.0f, 250.0f);
    EXPECT_NEAR(ImpactDistance(p, v, q, 203.0f), 147.61f, 0.01f);
    ASSERT_TRUE(BounceOffFixedBall(p, v, 75.0f, q, 128.0f));
    EXPECT_NEAR(p.x, 416.0f, 1.0f);
    EXPECT_NEAR(p.y, 611.0f, 1.0f);
}

TEST(ClassicReflection, ImpactDistanceMissIsNegative) {
    EXPECT_LT(ImpactDistance({0.0f, 0.0f}, {1.0f, 0.0f}, {0.0f, 100.0f}, 50.0f), 0.0f);
    EXPECT_LT(ImpactDistance({0.0f, 0.0f}, {0.0f, 0.0f}, {10.0f, 0.0f}, 50.0f), 0.0f); // not moving
}

TEST(ClassicReflection, BallBounceWithBallOneAtRest) {
    // Ball 2 runs into ball 1, which is at rest: the book's code would divide by ball 1's zero speed.
    Vec2 p1(100.0f, 0.0f), v1(0.0f, 0.0f), p2(145.0f, 0.0f), v2(-10.0f, 0.0f);
    ASSERT_TRUE(BallBounce(p1, v1, 25.0f, p2, v2, 25.0f));
    EXPECT_NEAR(v1.x, -10.0f, 1e-5f);
    EXPECT_NEAR(v2.x, 0.0f, 1e-5f);
    EXPECT_NEAR(p2.x, 150.0f, 1e-4f); // backed up 0.5 time units to the touch, then stopped
    EXPECT_NEAR(p1.x, 95.0f, 1e-4f);  // set off at the touch and moved 0.5 time units
}

TEST(ClassicReflection, BallBounceObliqueKeepsMomentumAndEnergy) {
    Vec2 p1(0.0f, 0.0f), v1(30.0f, 0.0f), p2(40.0f, 15.0f), v2(0.0f, 0.0f);
    ASSERT_TRUE(BallBounce(p1, v1, 25.0f, p2, v2, 25.0f));
    EXPECT_NEAR(v1.x + v2.x, 30.0f, 1e-4f);
    EXPECT_NEAR(v1.y + v2.y, 0.0f, 1e-4f);
    EXPECT_NEAR(v1.LengthSquared() + v2.LengthSquared(), 900.0f, 1e-2f);
    EXPECT_NEAR(Dot(v1, v2), 0.0f, 1e-2f); // equal elastic balls, one at rest: they part at right angles
    EXPECT_GE(Distance(p1, p2), 50.0f - 1e-3f);
}

TEST(ClassicReflection, BallBounceDoesNothingWhenSeparatingOrApart) {
    Vec2 p1(0.0f, 0.0f), v1(-5.0f, 0.0f), p2(40.0f, 0.0f), v2(5.0f, 0.0f);
    EXPECT_FALSE(BallBounce(p1, v1, 25.0f, p2, v2, 25.0f));
    EXPECT_EQ(v1, Vec2(-5.0f, 0.0f));
    Vec2 q1(0.0f, 0.0f), w1(5.0f, 0.0f), q2(60.0f, 0.0f), w2(0.0f, 0.0f);
    EXPECT_FALSE(BallBounce(q1, w1, 25.0f, q2, w2, 25.0f));
}

TEST(ClassicReflection, BadInputReportedWithoutNaN) {
    tumble::testing::ErrorCapture errors;
    EXPECT_EQ(Reflect({1.0f, 2.0f}, {0.0f, 0.0f}), Vec2(1.0f, 2.0f));
    Vec2 u(1.0f, 0.0f), v(0.0f, 1.0f);
    Reflect(u, v, {NAN, 0.0f});
    EXPECT_EQ(u, Vec2(1.0f, 0.0f));
    EXPECT_EQ(ImpactDistance({NAN, 0.0f}, {1.0f, 0.0f}, {0.0f, 0.0f}, 1.0f), -1.0f);
    Vec2 p1(0.0f, 0.0f), v1(NAN, 0.0f), p2(10.0f, 0.0f), v2(0.0f, 0.0f);
    EXPECT_FALSE(BallBounce(p1, v1, 25.0f, p2, v2, 25.0f));
    EXPECT_TRUE(p2.IsValid() && v2.IsValid());
    const WallBounce b = BounceOffFloor({0.0f, NAN}, {0.0f, -1.0f}, 1.0f, 0.0f, 1.0f);
    EXPECT_FALSE(b.hit);
    EXPECT_EQ(errors.Count(), 5u);
}
