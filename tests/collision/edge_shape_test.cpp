// EdgeShape: set, bad input, two-sided ray cast, AABB, no mass.
#include <gtest/gtest.h>

#include <limits>

#include "collision_test_helpers.h"
#include "error_capture.h"
#include "tumble/edge_shape.h"

namespace {

using tumble::EdgeShape;
using tumble::RayCastInput;
using tumble::RayCastOutput;
using tumble::Vec2;
using tumble::testing::ErrorCapture;
using tumble::testing::XF;

TEST(EdgeShape, SetStoresTheSegmentAndClearsGhosts) {
    EdgeShape edge;
    edge.m_hasVertex0 = true;
    edge.Set(Vec2(0, 0), Vec2(2, 0));
    EXPECT_EQ(edge.m_vertex1, Vec2(0, 0));
    EXPECT_EQ(edge.m_vertex2, Vec2(2, 0));
    EXPECT_FALSE(edge.m_hasVertex0);
    EXPECT_FALSE(edge.m_hasVertex3);
    EXPECT_EQ(edge.GetType(), tumble::Shape::e_edge);
    EXPECT_FLOAT_EQ(edge.m_radius, tumble::polygonRadius);
    EXPECT_FALSE(edge.TestPoint(XF(0, 0), Vec2(1, 0)));
}

TEST(EdgeShape, ZeroLengthAndNonFiniteEdgesAreRejected) {
    ErrorCapture capture;
    EdgeShape edge;
    edge.Set(Vec2(0, 0), Vec2(1, 0));
    edge.Set(Vec2(3, 3), Vec2(3, 3));
    EXPECT_TRUE(capture.Saw("zero-length"));
    edge.Set(Vec2(std::numeric_limits<float>::quiet_NaN(), 0), Vec2(1, 0));
    edge.Set(Vec2(0, 0), Vec2(std::numeric_limits<float>::infinity(), 0));
    EXPECT_EQ(capture.Count(), 3u);
    EXPECT_TRUE(capture.Saw("EdgeShape::Set"));
    EXPECT_EQ(edge.m_vertex1, Vec2(0, 0));
    EXPECT_EQ(edge.m_vertex2, Vec2(1, 0));
}

TEST(EdgeShape, RayCastHitsFromEitherSideWithTheNormalFacingTheRay) {
    EdgeShape edge;
    edge.Set(Vec2(-1, 0), Vec2(1, 0));
    const auto xf = XF(0, 1); // the segment from (-1, 1) to (1, 1)
    RayCastOutput out;
    ASSERT_TRUE(edge.RayCast(&out, RayCastInput{Vec2(0.5f, 3), Vec2(0.5f, -1), 1.0f}, xf, 0));
    EXPECT_NEAR(out.fraction, 0.5f, 1e-6f);
    EXPECT_NEAR(out.normal.y, 1.0f, 1e-6f);
    ASSERT_TRUE(edge.RayCast(&out, RayCastInput{Vec2(0.5f, -1), Vec2(0.5f, 3), 1.0f}, xf, 0));
    EXPECT_NEAR(out.fraction, 0.5f, 1e-6f);
    EXPECT_NEAR(out.normal.y, -1.0f, 1e-6f);
    EXPECT_FALSE(edge.RayCast(&out, RayCastInput{Vec2(1.5f, 3), Vec2(1.5f, -1), 1.0f}, xf, 0)) << "past the end";
    EXPECT_FALSE(edge.RayCast(&out, RayCastInput{Vec2(-2, 1), Vec2(2, 1), 1.0f}, xf, 0)) << "parallel";
}

TEST(EdgeShape, AABBIncludesTheSkinAndMassIsZero) {
    EdgeShape edge;
    edge.Set(Vec2(0, 0), Vec2(2, 1));
    tumble::AABB box;
    edge.ComputeAABB(&box, XF(1, 1), 0);
    const float r = tumble::polygonRadius;
    EXPECT_NEAR(box.lowerBound.x, 1 - r, 1e-6f);
    EXPECT_NEAR(box.upperBound.y, 2 + r, 1e-6f);
    tumble::MassData md;
    edge.ComputeMass(&md, 10.0f);
    EXPECT_EQ(md.mass, 0.0f);
    EXPECT_EQ(md.I, 0.0f);
    EXPECT_EQ(md.center, Vec2(1, 0.5f));
}

} // namespace
