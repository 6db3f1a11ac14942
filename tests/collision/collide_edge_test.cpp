// CollideEdgeAndCircle and CollideEdgeAndPolygon, and the ghost vertices that keep a box sliding along a
// chain free of ghost collisions (the book's Figure 6.7).
#include <gtest/gtest.h>

#include <cmath>

#include "collision_test_helpers.h"
#include "tumble/chain_shape.h"
#include "tumble/circle_shape.h"
#include "tumble/collision.h"
#include "tumble/edge_shape.h"
#include "tumble/polygon_shape.h"

namespace {

using tumble::ChainShape;
using tumble::CircleShape;
using tumble::EdgeShape;
using tumble::Manifold;
using tumble::PolygonShape;
using tumble::Transform;
using tumble::Vec2;
using tumble::WorldManifold;
using tumble::testing::XF;

constexpr float r = tumble::polygonRadius;

TEST(CollideEdgeAndCircle, FaceAndVertexRegions) {
    EdgeShape edge;
    edge.Set(Vec2(-1, 0), Vec2(1, 0));
    CircleShape c;
    c.m_radius = 0.5f;
    Manifold m;
    WorldManifold wm;

    tumble::CollideEdgeAndCircle(&m, &edge, XF(0, 0), &c, XF(0.2f, 0.4f));
    ASSERT_EQ(m.pointCount, 1);
    EXPECT_EQ(m.type, Manifold::e_faceA);
    wm.Initialize(&m, XF(0, 0), edge.m_radius, XF(0.2f, 0.4f), c.m_radius);
    EXPECT_NEAR(wm.normal.y, 1.0f, 1e-6f);
    EXPECT_NEAR(wm.separations[0], 0.4f - 0.5f - r, 1e-6f);

    tumble::CollideEdgeAndCircle(&m, &edge, XF(0, 0), &c, XF(0.2f, -0.4f));
    ASSERT_EQ(m.pointCount, 1) << "edges are two-sided";
    wm.Initialize(&m, XF(0, 0), edge.m_radius, XF(0.2f, -0.4f), c.m_radius);
    EXPECT_NEAR(wm.normal.y, -1.0f, 1e-6f);

    tumble::CollideEdgeAndCircle(&m, &edge, XF(0, 0), &c, XF(1.3f, 0.4f));
    ASSERT_EQ(m.pointCount, 1);
    EXPECT_EQ(m.type, Manifold::e_circles);
    EXPECT_EQ(m.points[0].id.cf.indexA, 1);
    wm.Initialize(&m, XF(0, 0), edge.m_radius, XF(1.3f, 0.4f), c.m_radius);
    EXPECT_NEAR(wm.normal.x, 0.6f, 1e-5f);
    EXPECT_NEAR(wm.normal.y, 0.8f, 1e-5f);

    tumble::CollideEdgeAndCircle(&m, &edge, XF(0, 0), &c, XF(0, 0.52f));
    EXPECT_EQ(m.pointCount, 0);
}

TEST(CollideEdgeAndCircle, AGhostVertexHandsTheJointToTheNeighbour) {
    // A circle rolling over the joint at (1, 0) between two flat edges must get its contact from the edge
    // it is over, never a vertex contact with a slanted normal.
    EdgeShape edge;
    edge.Set(Vec2(-1, 0), Vec2(1, 0));
    edge.m_vertex3 = Vec2(3, 0);
    edge.m_hasVertex3 = true;
    CircleShape c;
    c.m_radius = 0.5f;
    Manifold m;
    tumble::CollideEdgeAndCircle(&m, &edge, XF(0, 0), &c, XF(1.1f, 0.45f));
    EXPECT_EQ(m.pointCount, 0) << "the next edge owns this contact";
    edge.m_hasVertex3 = false;
    tumble::CollideEdgeAndCircle(&m, &edge, XF(0, 0), &c, XF(1.1f, 0.45f));
    EXPECT_EQ(m.pointCount, 1) << "without the ghost the corner catches";
}

PolygonShape Box(float hx, float hy) {
    PolygonShape box;
    box.SetAsBox(hx, hy);
    return box;
}

TEST(CollideEdgeAndPolygon, BoxRestingOnAnEdgeGetsTwoPoints) {
    EdgeShape edge;
    edge.Set(Vec2(-5, 0), Vec2(5, 0));
    const PolygonShape box = Box(0.5f, 0.5f);
    const Transform xfB = XF(0.7f, 0.49f);
    Manifold m;
    tumble::CollideEdgeAndPolygon(&m, &edge, XF(0, 0), &box, xfB);
    ASSERT_EQ(m.pointCount, 2);
    EXPECT_EQ(m.type, Manifold::e_faceA);
    WorldManifold wm;
    wm.Initialize(&m, XF(0, 0), edge.m_radius, xfB, box.m_radius);
    EXPECT_NEAR(wm.normal.x, 0.0f, 1e-6f);
    EXPECT_NEAR(wm.normal.y, 1.0f, 1e-6f);
    EXPECT_NEAR(wm.separations[0], -0.01f - 2 * r, 1e-5f);
    EXPECT_NEAR(wm.separations[1], -0.01f - 2 * r, 1e-5f);
    EXPECT_NEAR(std::fabs(wm.points[0].x - 0.7f), 0.5f, 1e-5f);

    tumble::CollideEdgeAndPolygon(&m, &edge, XF(0, 0), &box, XF(0.7f, 0.5f + 2 * r + 1e-3f));
    EXPECT_EQ(m.pointCount, 0);
    tumble::CollideEdgeAndPolygon(&m, &edge, XF(0, 0), &box, XF(6.0f, 0.49f));
    EXPECT_EQ(m.pointCount, 0) << "beyond the end";
}

TEST(CollideEdgeAndPolygon, ContactIdsStayTheSameWhileABoxSlidesAlongAChainEdge) {
    const Vec2 ground[] = {{6, 0}, {3, 0}, {-3, 0}, {-6, 0}};
    ChainShape chain;
    ASSERT_TRUE(chain.CreateChain(ground, 4));
    EdgeShape edge;
    chain.GetChildEdge(&edge, 1);
    const PolygonShape box = Box(0.5f, 0.5f);
    Manifold first;
    tumble::CollideEdgeAndPolygon(&first, &edge, XF(0, 0), &box, XF(-1.0f, 0.49f));
    ASSERT_EQ(first.pointCount, 2);
    EXPECT_NE(first.points[0].id.key, first.points[1].id.key);
    for (int step = 1; step <= 100; ++step) {
        const float x = -1.0f + 0.02f * static_cast<float>(step);
        Manifold m;
        tumble::CollideEdgeAndPolygon(&m, &edge, XF(0, 0), &box, XF(x, 0.49f, 0.001f * std::sin(float(step))));
        ASSERT_EQ(m.pointCount, 2) << step;
        tumble::PointState s1[2], s2[2];
        tumble::GetPointStates(s1, s2, &first, &m);
        EXPECT_EQ(s2[0], tumble::persistState) << step;
        EXPECT_EQ(s2[1], tumble::persistState) << step;
    }
}

TEST(CollideEdgeAndPolygon, BoxAgainstTheEndOfAnEdgeGetsTheSideNormal) {
    EdgeShape edge;
    edge.Set(Vec2(0, -1), Vec2(0, 1)); // a wall at x = 0
    const PolygonShape box = Box(0.5f, 0.5f);
    Manifold m;
    tumble::CollideEdgeAndPolygon(&m, &edge, XF(0, 0), &box, XF(-0.49f, 0.2f));
    ASSERT_EQ(m.pointCount, 2);
    WorldManifold wm;
    wm.Initialize(&m, XF(0, 0), edge.m_radius, XF(-0.49f, 0.2f), box.m_radius);
    EXPECT_NEAR(wm.normal.x, -1.0f, 1e-6f);
}

// Slides a box (bottom 1 cm into the ground skin) over a ground made of edges with joints at x = -2, 0, 2
// and collects the world normals of every touching manifold.
struct SlideResult {
    float minNormalY = 1.0f;
    float maxAbsNormalX = 0.0f;
    int positionsWithoutContact = 0;
};

SlideResult Slide(const EdgeShape* edges, int edgeCount, float angle = 0.0f) {
    const PolygonShape box = Box(0.5f, 0.5f);
    SlideResult result;
    for (int step = 0; step <= 3000; ++step) {
        const float x = -3.0f + 0.002f * static_cast<float>(step);
        const Transform xfB = XF(x, 0.5f - 0.01f, angle);
        int points = 0;
        for (int e = 0; e < edgeCount; ++e) {
            Manifold m;
            tumble::CollideEdgeAndPolygon(&m, &edges[e], XF(0, 0), &box, xfB);
            if (m.pointCount == 0) continue;
            points += m.pointCount;
            WorldManifold wm;
            wm.Initialize(&m, XF(0, 0), edges[e].m_radius, xfB, box.m_radius);
            result.minNormalY = std::min(result.minNormalY, wm.normal.y);
            result.maxAbsNormalX = std::max(result.maxAbsNormalX, std::fabs(wm.normal.x));
        }
        if (points == 0) ++result.positionsWithoutContact;
    }
    return result;
}

TEST(CollideEdgeAndPolygon, ChainGhostVerticesRemoveGhostCollisions) {
    const Vec2 ground[] = {{4, 0}, {2, 0}, {0, 0}, {-2, 0}, {-4, 0}}; // right to left: the front side is up
    ChainShape chain;
    ASSERT_TRUE(chain.CreateChain(ground, 5));
    EdgeShape withGhosts[4];
    for (int i = 0; i < 4; ++i)
        chain.GetChildEdge(&withGhosts[i], i);
    const SlideResult good = Slide(withGhosts, 4);
    EXPECT_EQ(good.positionsWithoutContact, 0);
    EXPECT_GT(good.minNormalY, 0.9999f) << "every normal points up";
    EXPECT_LT(good.maxAbsNormalX, 1e-4f);

    // The same ground as separate edges without ghosts: the box's leading corner catches on a joint.
    EdgeShape plain[4];
    for (int i = 0; i < 4; ++i)
        plain[i].Set(ground[i], ground[i + 1]);
    const SlideResult bad = Slide(plain, 4);
    EXPECT_GT(bad.maxAbsNormalX, 0.99f) << "a sideways (ghost) normal appears without ghost vertices";
}

TEST(CollideEdgeAndPolygon, GhostVerticesWorkForEitherWindingAndATiltedBox) {
    const Vec2 ground[] = {{-4, 0}, {-2, 0}, {0, 0}, {2, 0}, {4, 0}}; // left to right: the box is on the back
    ChainShape chain;
    ASSERT_TRUE(chain.CreateChain(ground, 5));
    EdgeShape edges[4];
    for (int i = 0; i < 4; ++i)
        chain.GetChildEdge(&edges[i], i);
    const SlideResult result = Slide(edges, 4, 0.002f);
    EXPECT_EQ(result.positionsWithoutContact, 0);
    EXPECT_GT(result.minNormalY, 0.999f);
}

// Collects the world normals of a box against every child of a chain.
int ChainNormals(const ChainShape& chain, const PolygonShape& box, const Transform& xfB, Vec2* normals) {
    int count = 0;
    for (int i = 0; i < chain.GetChildCount(); ++i) {
        EdgeShape edge;
        chain.GetChildEdge(&edge, i);
        Manifold m;
        tumble::CollideEdgeAndPolygon(&m, &edge, XF(0, 0), &box, xfB);
        if (m.pointCount == 0) continue;
        WorldManifold wm;
        wm.Initialize(&m, XF(0, 0), edge.m_radius, xfB, box.m_radius);
        normals[count++] = wm.normal;
    }
    return count;
}

TEST(CollideEdgeAndPolygon, BoxPushedIntoTheCornerOfARoomTouchesBothWallsSquarely) {
    // Inside a counter-clockwise loop every joint is concave: each wall keeps its own normal only.
    const Vec2 room[] = {{-5, -5}, {5, -5}, {5, 5}, {-5, 5}};
    ChainShape loop;
    ASSERT_TRUE(loop.CreateLoop(room, 4));
    const PolygonShape box = Box(0.5f, 0.5f);
    Vec2 normals[4];
    const int count = ChainNormals(loop, box, XF(-4.51f, -4.51f), normals);
    ASSERT_EQ(count, 2);
    for (int i = 0; i < count; ++i) {
        EXPECT_NEAR(std::fabs(normals[i].x) + std::fabs(normals[i].y), 1.0f, 1e-5f) << "axis-aligned";
        EXPECT_GT(normals[i].x + normals[i].y, 0.99f) << "pointing into the room";
    }
}

TEST(CollideEdgeAndPolygon, BoxInAValleyTouchesBothSlopesWithTheirOwnNormals) {
    // A V-shaped valley (front side up): the joint at the bottom is concave.
    const Vec2 valley[] = {{4, 4}, {0, 0}, {-4, 4}};
    ChainShape chain;
    ASSERT_TRUE(chain.CreateChain(valley, 3));
    const PolygonShape box = Box(0.5f, 0.5f);
    // A diamond sitting in the V: its two lower faces lie on the slopes, 1 cm deep.
    const float s2 = std::sqrt(2.0f);
    Vec2 normals[2];
    const int count = ChainNormals(chain, box, XF(0, 0.5f * s2 - 0.01f * s2, 0.25f * tumble::pi), normals);
    ASSERT_EQ(count, 2);
    for (int i = 0; i < count; ++i) {
        EXPECT_NEAR(std::fabs(normals[i].x), 1.0f / s2, 1e-4f);
        EXPECT_NEAR(normals[i].y, 1.0f / s2, 1e-4f);
    }
}

TEST(CollideEdgeAndPolygon, ConvexCornerOfALoopStillCollides) {
    // A box loop (counter-clockwise, solid inside) hit on its corner from outside gets a contact.
    const Vec2 square[] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    ChainShape loop;
    ASSERT_TRUE(loop.CreateLoop(square, 4));
    const PolygonShape box = Box(0.25f, 0.25f);
    const Transform xfB = XF(1.17f, 1.17f, 0.25f * tumble::pi); // a diamond 1 cm over the corner (1, 1)
    int points = 0;
    for (int i = 0; i < loop.GetChildCount(); ++i) {
        EdgeShape edge;
        loop.GetChildEdge(&edge, i);
        Manifold m;
        tumble::CollideEdgeAndPolygon(&m, &edge, XF(0, 0), &box, xfB);
        points += m.pointCount;
        if (m.pointCount > 0) {
            WorldManifold wm;
            wm.Initialize(&m, XF(0, 0), edge.m_radius, xfB, box.m_radius);
            EXPECT_GE(wm.normal.x, -1e-6f);
            EXPECT_GE(wm.normal.y, -1e-6f);
            EXPECT_GT(wm.normal.x + wm.normal.y, 0.99f) << "the normal points out of the corner";
        }
    }
    EXPECT_GT(points, 0);
}

} // namespace
