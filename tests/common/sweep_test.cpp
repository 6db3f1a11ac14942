// Sweep (Section 8.1's continuous collision): the body's motion over a step, checked by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "tumble/sweep.h"

namespace {

using tumble::Sweep;
using tumble::Transform;
using tumble::Vec2;

constexpr float tol = 1e-6f;

// Centre of mass one metre along the body's x-axis, moving from (0, 0) to (2, 2) while turning a quarter turn.
Sweep MakeSweep() {
    Sweep s;
    s.localCenter.Set(1.0f, 0.0f);
    s.c0.Set(0.0f, 0.0f);
    s.c.Set(2.0f, 2.0f);
    s.a0 = 0.0f;
    s.a = tumble::pi / 2.0f;
    s.alpha0 = 0.0f;
    return s;
}

TEST(Sweep, GetTransformAtTheStartMiddleAndEnd) {
    const Sweep s = MakeSweep();
    Transform xf;
    s.GetTransform(&xf, 0.0f); // angle 0: origin = c0 - (1, 0)
    EXPECT_NEAR(xf.p.x, -1.0f, tol);
    EXPECT_NEAR(xf.p.y, 0.0f, tol);
    EXPECT_NEAR(xf.q.GetAngle(), 0.0f, tol);

    s.GetTransform(&xf, 0.5f); // centre (1, 1), angle pi/4: origin = (1, 1) - (sqrt(2)/2, sqrt(2)/2)
    const float h = 1.0f - std::sqrt(0.5f);
    EXPECT_NEAR(xf.p.x, h, tol);
    EXPECT_NEAR(xf.p.y, h, tol);
    EXPECT_NEAR(xf.q.GetAngle(), tumble::pi / 4.0f, tol);

    s.GetTransform(&xf, 1.0f); // centre (2, 2), angle pi/2: origin = (2, 2) - (0, 1)
    EXPECT_NEAR(xf.p.x, 2.0f, tol);
    EXPECT_NEAR(xf.p.y, 1.0f, tol);
    EXPECT_NEAR(xf.q.GetAngle(), tumble::pi / 2.0f, tol);
}

TEST(Sweep, TheTransformPutsTheCentreOfMassOnTheLine) {
    const Sweep s = MakeSweep();
    for (const float beta : {0.0f, 0.1f, 0.37f, 0.5f, 0.9f, 1.0f}) {
        Transform xf;
        s.GetTransform(&xf, beta);
        const Vec2 centre = tumble::Mul(xf, s.localCenter);
        EXPECT_NEAR(centre.x, 2.0f * beta, 1e-6f) << beta;
        EXPECT_NEAR(centre.y, 2.0f * beta, 1e-6f) << beta;
    }
}

TEST(Sweep, AdvanceMovesTheStartAndKeepsTheMotion) {
    Sweep s = MakeSweep();
    s.Advance(0.5f);
    EXPECT_EQ(s.alpha0, 0.5f);
    EXPECT_NEAR(s.c0.x, 1.0f, tol);
    EXPECT_NEAR(s.c0.y, 1.0f, tol);
    EXPECT_NEAR(s.a0, tumble::pi / 4.0f, tol);
    EXPECT_EQ(s.c, Vec2(2.0f, 2.0f)); // the end is unchanged
    EXPECT_EQ(s.a, tumble::pi / 2.0f);
    // From 0.5, moving to 0.75 is half of what is left: c0 = (1.5, 1.5), a0 = 3 pi / 8.
    s.Advance(0.75f);
    EXPECT_EQ(s.alpha0, 0.75f);
    EXPECT_NEAR(s.c0.x, 1.5f, tol);
    EXPECT_NEAR(s.c0.y, 1.5f, tol);
    EXPECT_NEAR(s.a0, 3.0f * tumble::pi / 8.0f, tol);
}

TEST(Sweep, AdvanceAtTheEndOfTheStepDoesNotDivideByZero) {
    Sweep s = MakeSweep();
    s.alpha0 = 1.0f;
    s.Advance(1.0f);
    EXPECT_TRUE(s.c0.IsValid());
    EXPECT_TRUE(std::isfinite(s.a0));
    EXPECT_EQ(s.c0, Vec2(0.0f, 0.0f));
}

TEST(Sweep, NormalizeWrapsA0IntoOneTurnAndShiftsA) {
    const float twoPi = 2.0f * tumble::pi;
    Sweep s;
    s.a0 = 7.0f;
    s.a = 8.0f;
    s.Normalize();
    EXPECT_NEAR(s.a0, 7.0f - twoPi, 1e-5f);
    EXPECT_NEAR(s.a, 8.0f - twoPi, 1e-5f);
    s.a0 = -1.0f;
    s.a = -0.5f;
    s.Normalize();
    EXPECT_NEAR(s.a0, -1.0f + twoPi, 1e-5f);
    EXPECT_NEAR(s.a, -0.5f + twoPi, 1e-5f);
    s.a0 = 0.5f;
    s.a = 20.0f;
    s.Normalize(); // already in [0, 2 pi): untouched, a keeps its distance from a0
    EXPECT_EQ(s.a0, 0.5f);
    EXPECT_EQ(s.a, 20.0f);
    s.a0 = 100.0f * twoPi + 1.0f;
    s.a = s.a0 + 0.25f;
    s.Normalize();
    EXPECT_GE(s.a0, 0.0f);
    EXPECT_LT(s.a0, twoPi);
    EXPECT_NEAR(s.a - s.a0, 0.25f, 1e-3f);
}

} // namespace
