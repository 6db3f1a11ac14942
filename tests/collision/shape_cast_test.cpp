// ShapeCast against analytic times of contact.
#include <gtest/gtest.h>

#include "collision_test_helpers.h"
#include "tumble/circle_shape.h"
#include "tumble/distance.h"
#include "tumble/polygon_shape.h"

namespace {

using tumble::ShapeCastInput;
using tumble::ShapeCastOutput;
using tumble::Vec2;
using tumble::testing::XF;

TEST(ShapeCast, CircleIntoCircleStopsWhereTheSurfacesTouch) {
    tumble::CircleShape a, b;
    a.m_radius = 0.5f;
    b.m_radius = 0.5f;
    ShapeCastInput input;
    input.proxyA.Set(&a, 0);
    input.proxyB.Set(&b, 0);
    input.transformA = XF(0, 0);
    input.transformB = XF(-5, 0);
    input.translationB = Vec2(10, 0);
    ShapeCastOutput out;
    ASSERT_TRUE(tumble::ShapeCast(&out, &input));
    // Centres 1 apart after travelling 4 of 10.
    EXPECT_NEAR(out.lambda, 0.4f, 0.25f * tumble::linearSlop / 10.0f + 1e-6f);
    EXPECT_NEAR(out.normal.x, -1.0f, 1e-5f);
    EXPECT_NEAR(out.point.x, -0.5f, 1e-3f);

    input.translationB = Vec2(3, 0);
    EXPECT_FALSE(tumble::ShapeCast(&out, &input)) << "stops short";
    input.translationB = Vec2(-10, 0);
    EXPECT_FALSE(tumble::ShapeCast(&out, &input)) << "moving away";
    input.transformB = XF(0.3f, 0);
    input.translationB = Vec2(1, 0);
    EXPECT_TRUE(tumble::ShapeCast(&out, &input)) << "the surfaces already overlap: contact at the start";
    EXPECT_EQ(out.lambda, 0.0f);
    EXPECT_NEAR(out.normal.x, 1.0f, 1e-6f);
}

TEST(ShapeCast, OverlappingCoresAreReportedAsNoCast) {
    tumble::PolygonShape box;
    box.SetAsBox(0.5f, 0.5f);
    ShapeCastInput input;
    input.proxyA.Set(&box, 0);
    input.proxyB.Set(&box, 0);
    input.transformA = XF(0, 0);
    input.transformB = XF(0.6f, 0.2f);
    input.translationB = Vec2(1, 0);
    ShapeCastOutput out;
    EXPECT_FALSE(tumble::ShapeCast(&out, &input));
    EXPECT_EQ(out.lambda, 0.0f);
    EXPECT_EQ(out.normal, Vec2(0, 0));
}

TEST(ShapeCast, BoxDroppedOntoABoxAtAnAngle) {
    tumble::PolygonShape ground, box;
    ground.SetAsBox(5, 0.5f);
    box.SetAsBox(0.5f, 0.5f);
    ShapeCastInput input;
    input.proxyA.Set(&ground, 0);
    input.proxyB.Set(&box, 0);
    input.transformA = XF(0, -0.5f);
    input.transformB = XF(1, 3);
    input.translationB = Vec2(2, -4); // the bottom face must come down 2.5 - 2 * skin
    ShapeCastOutput out;
    ASSERT_TRUE(tumble::ShapeCast(&out, &input));
    const float exact = (2.5f - 2.0f * tumble::polygonRadius) / 4.0f;
    EXPECT_NEAR(out.lambda, exact, 0.25f * tumble::linearSlop / 4.0f + 1e-6f);
    EXPECT_NEAR(out.normal.y, 1.0f, 1e-4f);
    EXPECT_NEAR(out.point.y, tumble::polygonRadius, 1e-3f);
    EXPECT_LE(out.iterations, 20);
}

} // namespace
