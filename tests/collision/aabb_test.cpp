#include <gtest/gtest.h>

#include <limits>

#include "tumble/aabb.h"

namespace {

using tumble::AABB;
using tumble::RayCastInput;
using tumble::RayCastOutput;
using tumble::Vec2;

AABB Box(float x0, float y0, float x1, float y1) {
    return AABB{Vec2(x0, y0), Vec2(x1, y1)};
}

TEST(AABB, OverlapIsTheBooksSeparatingTestAndCountsTouching) {
    EXPECT_TRUE(tumble::TestOverlap(Box(0, 0, 2, 2), Box(1, 1, 3, 3)));
    EXPECT_TRUE(tumble::TestOverlap(Box(0, 0, 2, 2), Box(2, 0, 3, 2)));
    EXPECT_FALSE(tumble::TestOverlap(Box(0, 0, 2, 2), Box(2.01f, 0, 3, 2)));
    EXPECT_FALSE(tumble::TestOverlap(Box(0, 0, 2, 2), Box(0, -3, 2, -0.5f)));
}

TEST(AABB, CenterExtentsPerimeterCombineContains) {
    AABB a = Box(-1, 2, 3, 4);
    EXPECT_EQ(a.GetCenter(), Vec2(1, 3));
    EXPECT_EQ(a.GetExtents(), Vec2(2, 1));
    EXPECT_FLOAT_EQ(a.GetPerimeter(), 12.0f);
    AABB c;
    c.Combine(a, Box(0, 0, 1, 1));
    EXPECT_EQ(c.lowerBound, Vec2(-1, 0));
    EXPECT_EQ(c.upperBound, Vec2(3, 4));
    EXPECT_TRUE(c.Contains(a));
    EXPECT_FALSE(a.Contains(c));
    EXPECT_TRUE(a.IsValid());
    EXPECT_FALSE(Box(1, 0, 0, 1).IsValid());
    EXPECT_FALSE(Box(0, 0, std::numeric_limits<float>::quiet_NaN(), 1).IsValid());
}

TEST(AABB, RayCastFindsEntryFractionAndFaceNormal) {
    const AABB box = Box(1, -1, 3, 1);
    RayCastOutput out;
    ASSERT_TRUE(box.RayCast(&out, RayCastInput{Vec2(0, 0), Vec2(4, 0), 1.0f}));
    EXPECT_FLOAT_EQ(out.fraction, 0.25f);
    EXPECT_EQ(out.normal, Vec2(-1, 0));
    ASSERT_TRUE(box.RayCast(&out, RayCastInput{Vec2(2, 5), Vec2(2, 1), 1.0f}));
    EXPECT_FLOAT_EQ(out.fraction, 1.0f);
    EXPECT_EQ(out.normal, Vec2(0, 1));
    EXPECT_FALSE(box.RayCast(&out, RayCastInput{Vec2(0, 0), Vec2(4, 0), 0.2f})) << "hit beyond maxFraction";
    EXPECT_FALSE(box.RayCast(&out, RayCastInput{Vec2(0, 2), Vec2(4, 2), 1.0f})) << "parallel miss";
    EXPECT_FALSE(box.RayCast(&out, RayCastInput{Vec2(2, 0), Vec2(5, 0), 1.0f})) << "start inside";
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(box.RayCast(&out, RayCastInput{Vec2(nan, 0), Vec2(4, 0), 1.0f}));
}

} // namespace
