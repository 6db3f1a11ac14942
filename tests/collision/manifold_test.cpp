// Manifold helpers: point states (the book's Table 8.2), segment clipping, shape overlap.
#include <gtest/gtest.h>

#include "collision_test_helpers.h"
#include "tumble/chain_shape.h"
#include "tumble/circle_shape.h"
#include "tumble/collision.h"
#include "tumble/polygon_shape.h"

namespace {

using tumble::Manifold;
using tumble::PointState;
using tumble::Vec2;
using tumble::testing::XF;

Manifold WithKeys(std::initializer_list<uint32_t> keys) {
    Manifold m;
    m.pointCount = 0;
    for (uint32_t key : keys)
        m.points[m.pointCount++].id.key = key;
    return m;
}

TEST(GetPointStates, NewContactAddsEveryPoint) {
    const Manifold before = WithKeys({});
    const Manifold after = WithKeys({7, 9});
    PointState s1[2], s2[2];
    tumble::GetPointStates(s1, s2, &before, &after);
    EXPECT_EQ(s1[0], tumble::nullState);
    EXPECT_EQ(s1[1], tumble::nullState);
    EXPECT_EQ(s2[0], tumble::addState);
    EXPECT_EQ(s2[1], tumble::addState);
}

TEST(GetPointStates, PersistingPointsPersistEvenWhenReordered) {
    const Manifold before = WithKeys({7, 9});
    const Manifold after = WithKeys({9, 7});
    PointState s1[2], s2[2];
    tumble::GetPointStates(s1, s2, &before, &after);
    EXPECT_EQ(s1[0], tumble::persistState);
    EXPECT_EQ(s1[1], tumble::persistState);
    EXPECT_EQ(s2[0], tumble::persistState);
    EXPECT_EQ(s2[1], tumble::persistState);
}

TEST(GetPointStates, OnePointReplacedByAnother) {
    const Manifold before = WithKeys({7, 9});
    const Manifold after = WithKeys({9, 11});
    PointState s1[2], s2[2];
    tumble::GetPointStates(s1, s2, &before, &after);
    EXPECT_EQ(s1[0], tumble::removeState);
    EXPECT_EQ(s1[1], tumble::persistState);
    EXPECT_EQ(s2[0], tumble::persistState);
    EXPECT_EQ(s2[1], tumble::addState);
}

TEST(GetPointStates, EndingContactRemovesEveryPoint) {
    const Manifold before = WithKeys({3});
    const Manifold after = WithKeys({});
    PointState s1[2], s2[2];
    tumble::GetPointStates(s1, s2, &before, &after);
    EXPECT_EQ(s1[0], tumble::removeState);
    EXPECT_EQ(s1[1], tumble::nullState);
    EXPECT_EQ(s2[0], tumble::nullState);
}

TEST(GetPointStates, BoxLandingSlidingAndLiftingOff) {
    tumble::PolygonShape ground, box;
    ground.SetAsBox(5, 0.5f);
    box.SetAsBox(0.5f, 0.5f);
    Manifold m0, m1, m2, m3;
    tumble::CollidePolygons(&m0, &ground, XF(0, -0.5f), &box, XF(0, 0.6f));           // in the air
    tumble::CollidePolygons(&m1, &ground, XF(0, -0.5f), &box, XF(0, 0.49f));          // landed
    tumble::CollidePolygons(&m2, &ground, XF(0, -0.5f), &box, XF(0.1f, 0.49f));       // slid
    tumble::CollidePolygons(&m3, &ground, XF(0, -0.5f), &box, XF(0.1f, 0.49f, 0.2f)); // tipped on a corner
    PointState s1[2], s2[2];
    tumble::GetPointStates(s1, s2, &m0, &m1);
    EXPECT_EQ(s2[0], tumble::addState);
    EXPECT_EQ(s2[1], tumble::addState);
    tumble::GetPointStates(s1, s2, &m1, &m2);
    EXPECT_EQ(s1[0], tumble::persistState);
    EXPECT_EQ(s1[1], tumble::persistState);
    ASSERT_EQ(m3.pointCount, 1);
    tumble::GetPointStates(s1, s2, &m2, &m3);
    EXPECT_EQ(s2[0], tumble::persistState) << "the corner still down";
    EXPECT_EQ((s1[0] == tumble::removeState) + (s1[1] == tumble::removeState), 1) << "the lifted corner";
}

TEST(ClipSegmentToLine, KeepsInsidePointsAndMakesTheCrossing) {
    tumble::ClipVertex in[2], out[2];
    in[0].v = Vec2(0, 0);
    in[0].id.key = 0;
    in[0].id.cf.indexB = 4;
    in[1].v = Vec2(2, 2);
    in[1].id.key = 0;
    EXPECT_EQ(tumble::ClipSegmentToLine(out, in, Vec2(1, 0), 1.0f, 3), 2); // keep x <= 1
    EXPECT_EQ(out[0].v, Vec2(0, 0));
    EXPECT_NEAR(out[1].v.x, 1.0f, 1e-6f);
    EXPECT_NEAR(out[1].v.y, 1.0f, 1e-6f);
    EXPECT_EQ(out[1].id.cf.indexA, 3);
    EXPECT_EQ(out[1].id.cf.indexB, 4);
    EXPECT_EQ(out[1].id.cf.typeA, tumble::ContactFeature::e_vertex);
    EXPECT_EQ(out[1].id.cf.typeB, tumble::ContactFeature::e_face);
    EXPECT_EQ(tumble::ClipSegmentToLine(out, in, Vec2(1, 0), 3.0f, 0), 2);
    EXPECT_EQ(out[1].v, Vec2(2, 2));
    EXPECT_EQ(tumble::ClipSegmentToLine(out, in, Vec2(1, 0), -1.0f, 0), 0);
}

TEST(TestOverlap, UsesTheDistanceWithRadii) {
    tumble::CircleShape a, b;
    a.m_radius = 1.0f;
    b.m_radius = 0.5f;
    EXPECT_TRUE(tumble::TestOverlap(&a, 0, &b, 0, XF(0, 0), XF(1.4f, 0)));
    EXPECT_FALSE(tumble::TestOverlap(&a, 0, &b, 0, XF(0, 0), XF(1.6f, 0)));

    tumble::PolygonShape box;
    box.SetAsBox(1, 1);
    EXPECT_TRUE(tumble::TestOverlap(&box, 0, &b, 0, XF(0, 0), XF(1.5f + 0.005f, 0))) << "inside the polygon's skin";
    EXPECT_FALSE(tumble::TestOverlap(&box, 0, &b, 0, XF(0, 0), XF(1.5f + 0.015f, 0)));

    const Vec2 vs[] = {{-3, 0}, {0, 0}, {3, 3}};
    tumble::ChainShape chain;
    ASSERT_TRUE(chain.CreateChain(vs, 3));
    EXPECT_FALSE(tumble::TestOverlap(&chain, 0, &box, 0, XF(0, 0), XF(1.5f, 1.1f)));
    EXPECT_TRUE(tumble::TestOverlap(&chain, 1, &box, 0, XF(0, 0), XF(1.5f, 1.1f)));
}

} // namespace
