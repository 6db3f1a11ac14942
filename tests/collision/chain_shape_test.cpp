// ChainShape: open chains and loops, child edges with ghost vertices, bad input.
#include <gtest/gtest.h>

#include <limits>

#include "collision_test_helpers.h"
#include "error_capture.h"
#include "tumble/chain_shape.h"

namespace {

using tumble::ChainShape;
using tumble::EdgeShape;
using tumble::Vec2;
using tumble::testing::ErrorCapture;
using tumble::testing::XF;

TEST(ChainShape, OpenChainChildrenHaveTheirNeighboursAsGhosts) {
    const Vec2 vs[] = {{0, 0}, {1, 0}, {2, 1}, {3, 1}};
    ChainShape chain;
    ASSERT_TRUE(chain.CreateChain(vs, 4));
    EXPECT_EQ(chain.GetChildCount(), 3);
    EXPECT_EQ(chain.GetType(), tumble::Shape::e_chain);
    EdgeShape edge;
    chain.GetChildEdge(&edge, 0);
    EXPECT_EQ(edge.m_vertex1, vs[0]);
    EXPECT_EQ(edge.m_vertex2, vs[1]);
    EXPECT_FALSE(edge.m_hasVertex0);
    EXPECT_TRUE(edge.m_hasVertex3);
    EXPECT_EQ(edge.m_vertex3, vs[2]);
    chain.GetChildEdge(&edge, 1);
    EXPECT_TRUE(edge.m_hasVertex0 && edge.m_hasVertex3);
    EXPECT_EQ(edge.m_vertex0, vs[0]);
    EXPECT_EQ(edge.m_vertex3, vs[3]);
    chain.GetChildEdge(&edge, 2);
    EXPECT_FALSE(edge.m_hasVertex3);

    chain.SetPrevVertex(Vec2(-1, 0));
    chain.SetNextVertex(Vec2(4, 1));
    chain.GetChildEdge(&edge, 0);
    EXPECT_TRUE(edge.m_hasVertex0);
    EXPECT_EQ(edge.m_vertex0, Vec2(-1, 0));
    chain.GetChildEdge(&edge, 2);
    EXPECT_TRUE(edge.m_hasVertex3);
    EXPECT_EQ(edge.m_vertex3, Vec2(4, 1));
}

TEST(ChainShape, LoopWrapsAround) {
    const Vec2 vs[] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    ChainShape chain;
    ASSERT_TRUE(chain.CreateLoop(vs, 4));
    EXPECT_EQ(chain.GetChildCount(), 4);
    EdgeShape edge;
    chain.GetChildEdge(&edge, 3);
    EXPECT_EQ(edge.m_vertex1, vs[3]);
    EXPECT_EQ(edge.m_vertex2, vs[0]);
    EXPECT_TRUE(edge.m_hasVertex0 && edge.m_hasVertex3);
    EXPECT_EQ(edge.m_vertex0, vs[2]);
    EXPECT_EQ(edge.m_vertex3, vs[1]);
    chain.GetChildEdge(&edge, 0);
    EXPECT_EQ(edge.m_vertex0, vs[3]);
}

TEST(ChainShape, RayCastAABBAndMassPerChild) {
    const Vec2 vs[] = {{0, 0}, {2, 0}, {2, 2}};
    ChainShape chain;
    ASSERT_TRUE(chain.CreateChain(vs, 3));
    tumble::RayCastOutput out;
    EXPECT_TRUE(chain.RayCast(&out, tumble::RayCastInput{Vec2(1, 1), Vec2(1, -1), 1.0f}, XF(0, 0), 0));
    EXPECT_NEAR(out.fraction, 0.5f, 1e-6f);
    EXPECT_FALSE(chain.RayCast(&out, tumble::RayCastInput{Vec2(1, 1), Vec2(1, -1), 1.0f}, XF(0, 0), 1));
    tumble::AABB box;
    chain.ComputeAABB(&box, XF(0, 0), 1);
    EXPECT_NEAR(box.lowerBound.x, 2 - tumble::polygonRadius, 1e-6f);
    EXPECT_NEAR(box.upperBound.y, 2 + tumble::polygonRadius, 1e-6f);
    tumble::MassData md;
    chain.ComputeMass(&md, 3.0f);
    EXPECT_EQ(md.mass, 0.0f);
    EXPECT_FALSE(chain.TestPoint(XF(0, 0), Vec2(1.5f, 0.5f)));
}

TEST(ChainShape, BadInputIsReportedAndLeavesTheChainUnchanged) {
    ErrorCapture capture;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const Vec2 one[] = {{0, 0}};
    const Vec2 two[] = {{0, 0}, {1, 0}};
    const Vec2 duplicate[] = {{0, 0}, {1, 0}, {1, 0}, {2, 0}};
    const Vec2 closing[] = {{0, 0}, {1, 0}, {1, 1}, {0, 0}}; // last repeats first: a zero edge in a loop
    const Vec2 withNaN[] = {{0, 0}, {nan, 0}, {2, 0}};

    ChainShape chain;
    EXPECT_FALSE(chain.CreateChain(one, 1));
    EXPECT_FALSE(chain.CreateChain(nullptr, 0));
    EXPECT_FALSE(chain.CreateLoop(two, 2));
    EXPECT_FALSE(chain.CreateChain(duplicate, 4));
    EXPECT_TRUE(capture.Saw("duplicates"));
    EXPECT_FALSE(chain.CreateLoop(closing, 4));
    EXPECT_FALSE(chain.CreateChain(withNaN, 3));
    EXPECT_TRUE(capture.Saw("not finite"));
    EXPECT_EQ(capture.Count(), 6u);
    EXPECT_EQ(chain.m_count, 0);
    EXPECT_EQ(chain.m_vertices, nullptr);
    EXPECT_EQ(chain.GetChildCount(), 0);

    ASSERT_TRUE(chain.CreateChain(two, 2));
    EXPECT_FALSE(chain.CreateChain(two, 2)) << "already created";
    EXPECT_TRUE(capture.Saw("Clear"));
    EdgeShape edge;
    edge.Set(Vec2(5, 5), Vec2(6, 5));
    chain.GetChildEdge(&edge, 1); // out of range
    EXPECT_EQ(edge.m_vertex1, Vec2(5, 5));
    chain.SetPrevVertex(Vec2(nan, 0));
    EXPECT_FALSE(chain.m_hasPrevVertex);
    EXPECT_EQ(capture.Count(), 9u);

    chain.Clear();
    EXPECT_EQ(chain.GetChildCount(), 0);
    EXPECT_TRUE(chain.CreateLoop(closing, 3)) << "the first three make a fine loop";
}

} // namespace
