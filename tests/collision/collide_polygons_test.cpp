// CollidePolygons against hand-worked cases: box on box, rotated boxes, deep overlap, the skin, IDs.
#include <gtest/gtest.h>

#include <cmath>

#include "collision_test_helpers.h"
#include "error_capture.h"
#include "tumble/collision.h"
#include "tumble/distance.h"
#include "tumble/polygon_shape.h"

namespace {

using tumble::Manifold;
using tumble::PolygonShape;
using tumble::Transform;
using tumble::Vec2;
using tumble::WorldManifold;
using tumble::testing::SameManifold;
using tumble::testing::XF;

PolygonShape Box(float hx, float hy) {
    PolygonShape box;
    box.SetAsBox(hx, hy);
    return box;
}

constexpr float r = tumble::polygonRadius;

// Unit boxes, B above A overlapping by 0.05: A's top face (index 2) is the reference face, B's bottom face
// (vertices 0 and 1) is incident, both points survive the side planes.
TEST(CollidePolygons, BoxOnBoxGivesTwoPointsWithTheUpNormalAndDepth) {
    const PolygonShape a = Box(1, 1), b = Box(1, 1);
    const Transform xfA = XF(0, 0), xfB = XF(0, 1.95f);
    Manifold m;
    tumble::CollidePolygons(&m, &a, xfA, &b, xfB);
    ASSERT_EQ(m.pointCount, 2);
    EXPECT_EQ(m.type, Manifold::e_faceA);
    EXPECT_NEAR(m.localNormal.x, 0.0f, 1e-6f);
    EXPECT_NEAR(m.localNormal.y, 1.0f, 1e-6f);
    EXPECT_NEAR(m.localPoint.y, 1.0f, 1e-6f);
    EXPECT_EQ(m.points[0].localPoint, Vec2(-1, -1));
    EXPECT_EQ(m.points[1].localPoint, Vec2(1, -1));
    EXPECT_EQ(m.points[0].id.cf.indexA, 2);
    EXPECT_EQ(m.points[0].id.cf.typeA, tumble::ContactFeature::e_face);
    EXPECT_EQ(m.points[0].id.cf.indexB, 0);
    EXPECT_EQ(m.points[1].id.cf.indexB, 1);
    EXPECT_EQ(m.points[1].id.cf.typeB, tumble::ContactFeature::e_vertex);

    WorldManifold wm;
    wm.Initialize(&m, xfA, a.m_radius, xfB, b.m_radius);
    EXPECT_NEAR(wm.normal.y, 1.0f, 1e-6f);
    for (int i = 0; i < 2; ++i) {
        // Core overlap 0.05 plus both skins.
        EXPECT_NEAR(wm.separations[i], -0.05f - 2 * r, 1e-5f);
        // Midway between A's skin surface (1 + r) and B's (0.95 - r).
        EXPECT_NEAR(wm.points[i].y, 0.975f, 1e-5f);
        EXPECT_NEAR(std::fabs(wm.points[i].x), 1.0f, 1e-5f);
    }
}

TEST(CollidePolygons, ReferenceFaceOnBWhenBsFaceSeparatesMore) {
    // A small box hits a large one from below: B's bottom face is the better axis, so type is e_faceB and
    // the world normal still points from A to B.
    const PolygonShape a = Box(0.5f, 0.5f), b = Box(3, 1);
    const Transform xfA = XF(0.3f, 0, 0.3f), xfB = XF(0, 1.6f);
    Manifold m;
    tumble::CollidePolygons(&m, &a, xfA, &b, xfB);
    ASSERT_GE(m.pointCount, 1);
    EXPECT_EQ(m.type, Manifold::e_faceB);
    WorldManifold wm;
    wm.Initialize(&m, xfA, a.m_radius, xfB, b.m_radius);
    EXPECT_NEAR(wm.normal.x, 0.0f, 1e-5f);
    EXPECT_NEAR(wm.normal.y, 1.0f, 1e-5f);
    // A's highest corner: rotated (0.5, 0.5) has y = 0.5 (sin + cos) of 0.3 rad.
    const float top = 0.5f * (std::sin(0.3f) + std::cos(0.3f));
    EXPECT_NEAR(wm.separations[0], (0.6f - top) - 2 * r, 1e-5f);
    EXPECT_EQ(m.points[0].id.cf.typeA, tumble::ContactFeature::e_vertex);
    EXPECT_EQ(m.points[0].id.cf.typeB, tumble::ContactFeature::e_face);
}

TEST(CollidePolygons, RotatedBoxOnItsCornerGivesOnePointAtTheCorner) {
    const PolygonShape ground = Box(5, 0.5f), b = Box(1, 1);
    const float angle = tumble::pi / 6.0f;
    const float drop = std::cos(angle) + std::sin(angle); // lowest corner below B's centre
    const Transform xfA = XF(0, -0.5f), xfB = XF(0, drop - 0.03f, angle);
    Manifold m;
    tumble::CollidePolygons(&m, &ground, xfA, &b, xfB);
    ASSERT_EQ(m.pointCount, 1);
    WorldManifold wm;
    wm.Initialize(&m, xfA, ground.m_radius, xfB, b.m_radius);
    EXPECT_NEAR(wm.normal.y, 1.0f, 1e-5f);
    EXPECT_NEAR(wm.separations[0], -0.03f - 2 * r, 1e-5f);
    // The corner R(30 deg) (-1, -1): x = -cos + sin.
    EXPECT_NEAR(wm.points[0].x, -std::cos(angle) + std::sin(angle), 1e-5f);
}

TEST(CollidePolygons, DeepOverlapStillPicksTheLeastPenetratedFace) {
    const PolygonShape a = Box(1, 1), b = Box(1, 1);
    Manifold m;
    tumble::CollidePolygons(&m, &a, XF(0, 0), &b, XF(0.2f, 0.5f));
    ASSERT_EQ(m.pointCount, 2);
    WorldManifold wm;
    wm.Initialize(&m, XF(0, 0), r, XF(0.2f, 0.5f), r);
    EXPECT_NEAR(wm.normal.y, 1.0f, 1e-5f);
    EXPECT_NEAR(wm.separations[0], -1.5f - 2 * r, 1e-5f);
    EXPECT_NEAR(wm.separations[1], -1.5f - 2 * r, 1e-5f);
}

TEST(CollidePolygons, TouchingAtTheSkinCountsAndJustSeparatedDoesNot) {
    const PolygonShape a = Box(1, 1), b = Box(1, 1);
    Manifold m;
    tumble::CollidePolygons(&m, &a, XF(0, 0), &b, XF(0, 2.0f + 2 * r + 1e-3f));
    EXPECT_EQ(m.pointCount, 0) << "gap wider than the two skins";
    tumble::CollidePolygons(&m, &a, XF(0, 0), &b, XF(0, 2.0f + 2 * r - 1e-3f));
    ASSERT_EQ(m.pointCount, 2) << "skins overlap by 1 mm";
    WorldManifold wm;
    wm.Initialize(&m, XF(0, 0), r, XF(0, 2.0f + 2 * r - 1e-3f), r);
    EXPECT_NEAR(wm.separations[0], -1e-3f, 1e-5f);
    tumble::CollidePolygons(&m, &a, XF(0, 0), &b, XF(3.0f, 0.0f));
    EXPECT_EQ(m.pointCount, 0);
    tumble::CollidePolygons(&m, &a, XF(0, 0), &b, XF(2.0f + 2 * r + 1e-3f, 2.0f + 2 * r + 1e-3f));
    EXPECT_EQ(m.pointCount, 0) << "corner to corner, just apart";
}

TEST(CollidePolygons, ContactIdsStayTheSameWhileABoxSlides) {
    const PolygonShape ground = Box(5, 0.5f), b = Box(0.5f, 0.5f);
    Manifold first;
    tumble::CollidePolygons(&first, &ground, XF(0, -0.5f), &b, XF(-1.0f, 0.49f, 0.001f));
    ASSERT_EQ(first.pointCount, 2);
    for (int step = 1; step <= 100; ++step) {
        const float x = -1.0f + 0.02f * static_cast<float>(step);
        const float angle = 0.001f * std::sin(static_cast<float>(step));
        Manifold m;
        tumble::CollidePolygons(&m, &ground, XF(0, -0.5f), &b, XF(x, 0.49f, angle));
        ASSERT_EQ(m.pointCount, 2) << step;
        EXPECT_EQ(m.points[0].id.key, first.points[0].id.key) << step;
        EXPECT_EQ(m.points[1].id.key, first.points[1].id.key) << step;
    }
    EXPECT_NE(first.points[0].id.key, first.points[1].id.key);
}

TEST(CollidePolygons, APolygonWhoseSetFailedNeverTouches) {
    tumble::testing::ErrorCapture capture;
    PolygonShape empty;
    const Vec2 collinear[] = {{0, 0}, {1, 0}, {2, 0}};
    EXPECT_FALSE(empty.Set(collinear, 3));
    const PolygonShape box = Box(1, 1);
    Manifold m;
    tumble::CollidePolygons(&m, &empty, XF(0, 0), &box, XF(0, 0));
    EXPECT_EQ(m.pointCount, 0);
    tumble::CollidePolygons(&m, &box, XF(0, 0), &empty, XF(0, 0));
    EXPECT_EQ(m.pointCount, 0);
}

TEST(CollidePolygons, RandomPolygonsAgreeWithGJKOnWhetherTheyTouch) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int touching = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const PolygonShape a = tumble::testing::RandomPolygon(rng, Vec2(), 0.7f);
        const PolygonShape b = tumble::testing::RandomPolygon(rng, Vec2(), 0.7f);
        const Transform xfA = XF(0, 0, 6.0f * unit(rng));
        const Transform xfB = XF(4.0f * unit(rng) - 2.0f, 4.0f * unit(rng) - 2.0f, 6.0f * unit(rng));
        Manifold m;
        tumble::CollidePolygons(&m, &a, xfA, &b, xfB);
        tumble::DistanceInput input;
        input.proxyA.Set(&a, 0);
        input.proxyB.Set(&b, 0);
        input.transformA = xfA;
        input.transformB = xfB;
        input.useRadii = true;
        tumble::SimplexCache cache;
        tumble::DistanceOutput out;
        tumble::Distance(&out, &cache, &input);
        if (out.distance > 0.05f) {
            EXPECT_EQ(m.pointCount, 0) << trial;
        } else if (out.distance > 0.0f) {
            // Apart but within reach of the face axes: any points found report no penetration.
            WorldManifold wm;
            wm.Initialize(&m, xfA, a.m_radius, xfB, b.m_radius);
            for (int i = 0; i < m.pointCount; ++i)
                EXPECT_GE(wm.separations[i], -1e-4f) << trial;
        } else {
            // Skins overlap: a manifold with points and a normal along which the shapes separate.
            ASSERT_GE(m.pointCount, 1) << trial;
            WorldManifold wm;
            wm.Initialize(&m, xfA, a.m_radius, xfB, b.m_radius);
            EXPECT_LE(wm.separations[0], 1e-3f) << trial;
            EXPECT_NEAR(wm.normal.Length(), 1.0f, 1e-5f);
            ++touching;
        }
    }
    EXPECT_GT(touching, 50);
}

TEST(CollidePolygons, KeptFeaturesReclipToTheSameBitsAsTheSearchWhenItWouldChooseThem) {
    // Random touching pairs, then moved a little: wherever the full search picks the same reference face and
    // incident edge again (the same point ids), re-clipping the kept features gives its manifold bit for bit; a
    // manifold whose ids do not name the features unambiguously is refused and the output left alone.
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int kept = 0, refused = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        const PolygonShape a = tumble::testing::RandomPolygon(rng, Vec2(), 0.7f);
        const PolygonShape b = tumble::testing::RandomPolygon(rng, Vec2(), 0.7f);
        const Transform xfA = XF(0, 0, 6.0f * unit(rng));
        const Transform xfB = XF(2.0f * unit(rng) - 1.0f, 2.0f * unit(rng) - 1.0f, 6.0f * unit(rng));
        Manifold before;
        tumble::CollidePolygons(&before, &a, xfA, &b, xfB, 0.02f);
        if (before.pointCount == 0) continue;
        const Transform moved = XF(xfB.p.x + 0.002f * (unit(rng) - 0.5f), xfB.p.y + 0.002f * (unit(rng) - 0.5f),
                                   xfB.q.GetAngle() + 0.002f * (unit(rng) - 0.5f));
        Manifold searched, reclipped;
        tumble::CollidePolygons(&searched, &a, xfA, &b, moved, 0.02f);
        reclipped.pointCount = 7; // a marker: a refusal must leave it
        if (!tumble::CollidePolygonsWithFeatures(&reclipped, before, &a, xfA, &b, moved, 0.02f)) {
            EXPECT_EQ(reclipped.pointCount, 7) << trial;
            ++refused;
            continue;
        }
        bool sameFeatures = searched.type == before.type && searched.pointCount == before.pointCount;
        for (int i = 0; sameFeatures && i < searched.pointCount; ++i)
            sameFeatures = searched.points[i].id.key == before.points[i].id.key;
        if (sameFeatures) {
            EXPECT_TRUE(SameManifold(reclipped, searched)) << trial;
            ++kept;
        }
        // Unmoved, the features re-clip to exactly what the search gave.
        Manifold again;
        ASSERT_TRUE(tumble::CollidePolygonsWithFeatures(&again, before, &a, xfA, &b, xfB, 0.02f)) << trial;
        EXPECT_TRUE(SameManifold(again, before)) << trial;
    }
    EXPECT_GT(kept, 200);
    EXPECT_GT(refused, 0);

    // No points, or a circles manifold: nothing to keep.
    const PolygonShape box = Box(0.5f, 0.5f);
    Manifold empty, out;
    EXPECT_FALSE(tumble::CollidePolygonsWithFeatures(&out, empty, &box, XF(0, 0, 0), &box, XF(0, 1, 0)));
    Manifold circles;
    circles.type = Manifold::e_circles;
    circles.pointCount = 1;
    EXPECT_FALSE(tumble::CollidePolygonsWithFeatures(&out, circles, &box, XF(0, 0, 0), &box, XF(0, 1, 0)));
    // Ids of a polygon with more vertices than these have (another pair's manifold): refused, not read out of range.
    Manifold foreign;
    foreign.type = Manifold::e_faceA;
    foreign.pointCount = 2;
    foreign.points[0].id.cf = {6, 7, tumble::ContactFeature::e_face, tumble::ContactFeature::e_vertex};
    foreign.points[1].id.cf = {6, 0, tumble::ContactFeature::e_face, tumble::ContactFeature::e_vertex};
    EXPECT_FALSE(tumble::CollidePolygonsWithFeatures(&out, foreign, &box, XF(0, 0, 0), &box, XF(0, 1, 0)));
}

} // namespace
