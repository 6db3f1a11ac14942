// CollideCircles and CollidePolygonAndCircle against hand-worked cases.
#include <gtest/gtest.h>

#include "collision_test_helpers.h"
#include "tumble/circle_shape.h"
#include "tumble/collision.h"
#include "tumble/polygon_shape.h"

namespace {

using tumble::CircleShape;
using tumble::Manifold;
using tumble::PolygonShape;
using tumble::Vec2;
using tumble::WorldManifold;
using tumble::testing::XF;

CircleShape Circle(float radius) {
    CircleShape c;
    c.m_radius = radius;
    return c;
}

TEST(CollideCircles, OverlapGivesOnePointBetweenTheSurfaces) {
    const CircleShape a = Circle(1.0f), b = Circle(0.5f);
    Manifold m;
    tumble::CollideCircles(&m, &a, XF(0, 0), &b, XF(0.9f, 1.2f)); // centres 1.5 apart: just touching
    ASSERT_EQ(m.pointCount, 1);
    EXPECT_EQ(m.type, Manifold::e_circles);
    tumble::CollideCircles(&m, &a, XF(0, 0), &b, XF(0.6f, 0.8f)); // 1.0 apart: 0.5 overlap
    ASSERT_EQ(m.pointCount, 1);
    WorldManifold wm;
    wm.Initialize(&m, XF(0, 0), a.m_radius, XF(0.6f, 0.8f), b.m_radius);
    EXPECT_NEAR(wm.normal.x, 0.6f, 1e-6f);
    EXPECT_NEAR(wm.normal.y, 0.8f, 1e-6f);
    EXPECT_NEAR(wm.separations[0], -0.5f, 1e-6f);
    // A's surface at 1.0 along the normal, B's at 0.5: the point is at 0.75.
    EXPECT_NEAR(wm.points[0].x, 0.75f * 0.6f, 1e-6f);
    EXPECT_NEAR(wm.points[0].y, 0.75f * 0.8f, 1e-6f);
    tumble::CollideCircles(&m, &a, XF(0, 0), &b, XF(1.51f, 0));
    EXPECT_EQ(m.pointCount, 0);
}

TEST(CollidePolygonAndCircle, CircleOnAFace) {
    PolygonShape box;
    box.SetAsBox(1, 1);
    const CircleShape c = Circle(0.5f);
    Manifold m;
    tumble::CollidePolygonAndCircle(&m, &box, XF(0, 0), &c, XF(0.3f, 1.4f));
    ASSERT_EQ(m.pointCount, 1);
    EXPECT_EQ(m.type, Manifold::e_faceA);
    EXPECT_EQ(m.localNormal, Vec2(0, 1));
    WorldManifold wm;
    wm.Initialize(&m, XF(0, 0), box.m_radius, XF(0.3f, 1.4f), c.m_radius);
    EXPECT_NEAR(wm.separations[0], 0.4f - 0.5f - tumble::polygonRadius, 1e-5f);
    EXPECT_NEAR(wm.points[0].x, 0.3f, 1e-6f);
    EXPECT_NEAR(wm.points[0].y, 0.5f * ((1.0f + tumble::polygonRadius) + 0.9f), 1e-5f);
}

TEST(CollidePolygonAndCircle, CircleOnAVertexUsesTheDirectionFromTheVertex) {
    PolygonShape box;
    box.SetAsBox(1, 1);
    const CircleShape c = Circle(0.5f);
    Manifold m;
    tumble::CollidePolygonAndCircle(&m, &box, XF(0, 0), &c, XF(1.3f, 1.4f)); // 0.5 from the corner (1, 1)
    ASSERT_EQ(m.pointCount, 1);
    WorldManifold wm;
    wm.Initialize(&m, XF(0, 0), box.m_radius, XF(1.3f, 1.4f), c.m_radius);
    EXPECT_NEAR(wm.normal.x, 0.6f, 1e-5f);
    EXPECT_NEAR(wm.normal.y, 0.8f, 1e-5f);
    EXPECT_NEAR(wm.separations[0], -tumble::polygonRadius, 1e-5f);
    tumble::CollidePolygonAndCircle(&m, &box, XF(0, 0), &c, XF(1.31f, 1.42f)); // 0.52 > 0.51
    EXPECT_EQ(m.pointCount, 0);
    // Rotated polygon: the same contact seen in a turned frame.
    tumble::CollidePolygonAndCircle(&m, &box, XF(0, 0, 0.5f * tumble::pi), &c, XF(-1.4f, 1.3f));
    ASSERT_EQ(m.pointCount, 1);
    wm.Initialize(&m, XF(0, 0, 0.5f * tumble::pi), box.m_radius, XF(-1.4f, 1.3f), c.m_radius);
    EXPECT_NEAR(wm.normal.x, -0.8f, 1e-5f);
    EXPECT_NEAR(wm.normal.y, 0.6f, 1e-5f);
}

TEST(CollidePolygonAndCircle, CentreInsideThePolygonPushesOutOfTheNearestFace) {
    PolygonShape box;
    box.SetAsBox(1, 1);
    const CircleShape c = Circle(0.25f);
    Manifold m;
    tumble::CollidePolygonAndCircle(&m, &box, XF(0, 0), &c, XF(0.1f, -0.8f));
    ASSERT_EQ(m.pointCount, 1);
    EXPECT_EQ(m.localNormal, Vec2(0, -1));
    WorldManifold wm;
    wm.Initialize(&m, XF(0, 0), box.m_radius, XF(0.1f, -0.8f), c.m_radius);
    EXPECT_NEAR(wm.separations[0], -0.2f - 0.25f - tumble::polygonRadius, 1e-5f);
}

} // namespace
