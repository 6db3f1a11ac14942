// CircleShape: point test, ray cast, AABB and mass against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "collision_test_helpers.h"
#include "tumble/circle_shape.h"

namespace {

using tumble::CircleShape;
using tumble::RayCastInput;
using tumble::RayCastOutput;
using tumble::Vec2;
using tumble::testing::XF;

CircleShape Circle(float r, const Vec2& p = Vec2()) {
    CircleShape c;
    c.m_radius = r;
    c.m_p = p;
    return c;
}

TEST(CircleShape, TestPointUsesTheTransformedCentre) {
    const CircleShape c = Circle(1.0f, Vec2(1, 0));
    const auto xf = XF(2, 0, 0.5f * tumble::pi); // centre at (2, 1)
    EXPECT_TRUE(c.TestPoint(xf, Vec2(2, 1.9f)));
    EXPECT_FALSE(c.TestPoint(xf, Vec2(3, 0)));
    EXPECT_EQ(c.GetChildCount(), 1);
    EXPECT_EQ(c.GetType(), tumble::Shape::e_circle);
}

TEST(CircleShape, RayCastHitsAtTheAnalyticEntryPoint) {
    const CircleShape c = Circle(1.0f, Vec2(2, 0));
    RayCastOutput out;
    ASSERT_TRUE(c.RayCast(&out, RayCastInput{Vec2(0, 0), Vec2(4, 0), 1.0f}, XF(0, 0), 0));
    EXPECT_NEAR(out.fraction, 0.25f, 1e-6f);
    EXPECT_NEAR(out.normal.x, -1.0f, 1e-6f);
    // Off-centre: at y = 0.6 the circle is entered at x = 2 - 0.8.
    ASSERT_TRUE(c.RayCast(&out, RayCastInput{Vec2(0, 0.6f), Vec2(4, 0.6f), 1.0f}, XF(0, 0), 0));
    EXPECT_NEAR(out.fraction, 0.3f, 1e-6f);
    EXPECT_NEAR(out.normal.x, -0.8f, 1e-5f);
    EXPECT_NEAR(out.normal.y, 0.6f, 1e-5f);
    EXPECT_FALSE(c.RayCast(&out, RayCastInput{Vec2(0, 1.1f), Vec2(4, 1.1f), 1.0f}, XF(0, 0), 0)) << "passes by";
    EXPECT_FALSE(c.RayCast(&out, RayCastInput{Vec2(0, 0), Vec2(4, 0), 0.2f}, XF(0, 0), 0)) << "too short";
    EXPECT_FALSE(c.RayCast(&out, RayCastInput{Vec2(2, 0), Vec2(4, 0), 1.0f}, XF(0, 0), 0)) << "starts inside";
    EXPECT_FALSE(c.RayCast(&out, RayCastInput{Vec2(1, 1), Vec2(1, 1), 1.0f}, XF(0, 0), 0)) << "zero-length ray";
}

TEST(CircleShape, AABBAndMass) {
    const CircleShape c = Circle(0.5f, Vec2(1, 2));
    tumble::AABB box;
    c.ComputeAABB(&box, XF(1, 0), 0);
    EXPECT_EQ(box.lowerBound, Vec2(1.5f, 1.5f));
    EXPECT_EQ(box.upperBound, Vec2(2.5f, 2.5f));
    tumble::MassData md;
    c.ComputeMass(&md, 4.0f);
    const float mass = 4.0f * tumble::pi * 0.25f;
    EXPECT_NEAR(md.mass, mass, 1e-5f);
    EXPECT_EQ(md.center, Vec2(1, 2));
    EXPECT_NEAR(md.I, mass * (0.5f * 0.25f + 5.0f), 1e-5f);
}

} // namespace
