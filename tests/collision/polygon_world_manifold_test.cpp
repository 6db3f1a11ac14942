// The narrow phase's polygon manifold with its world form (engine/src/collision/polygon_collision.h): the same
// manifold as CollidePolygons, and a world form that WorldManifold::Initialize gives from it within rounding,
// whichever polygon holds the reference face, for searched and for kept features.
#include <gtest/gtest.h>

#include <random>

#include "collision/polygon_collision.h"
#include "collision_test_helpers.h"
#include "tumble/collision.h"
#include "tumble/polygon_shape.h"

namespace {

using tumble::Manifold;
using tumble::PolygonShape;
using tumble::Transform;
using tumble::Vec2;
using tumble::WorldManifold;
using tumble::testing::SameManifold;
using tumble::testing::XF;

void ExpectWorldFormOf(const Manifold& m, const WorldManifold& direct, const PolygonShape& a, const Transform& xfA,
                       const PolygonShape& b, const Transform& xfB, int trial) {
    WorldManifold expected;
    expected.Initialize(&m, xfA, a.m_radius, xfB, b.m_radius);
    constexpr float tolerance = 2e-5f; // metres: a transform there and back on points a few metres out
    EXPECT_NEAR(direct.normal.x, expected.normal.x, 1e-6f) << trial;
    EXPECT_NEAR(direct.normal.y, expected.normal.y, 1e-6f) << trial;
    for (int32_t i = 0; i < m.pointCount; ++i) {
        EXPECT_NEAR(direct.points[i].x, expected.points[i].x, tolerance) << trial << " point " << i;
        EXPECT_NEAR(direct.points[i].y, expected.points[i].y, tolerance) << trial << " point " << i;
        EXPECT_NEAR(direct.separations[i], expected.separations[i], tolerance) << trial << " point " << i;
    }
}

TEST(PolygonWorldManifold, EqualsInitializeOfTheSameManifoldWhicheverPolygonHoldsTheFace) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int faceA = 0, faceB = 0, kept = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        const PolygonShape a = tumble::testing::RandomPolygon(rng, Vec2(), 0.8f);
        const PolygonShape b = tumble::testing::RandomPolygon(rng, Vec2(), 0.6f);
        const Transform xfA = XF(6.0f * unit(rng) - 3.0f, 6.0f * unit(rng) - 3.0f, 6.0f * unit(rng));
        const Transform xfB =
            XF(xfA.p.x + 2.4f * unit(rng) - 1.2f, xfA.p.y + 2.4f * unit(rng) - 1.2f, 6.0f * unit(rng));
        Manifold plain, withWorld;
        WorldManifold world;
        tumble::CollidePolygons(&plain, &a, xfA, &b, xfB, 0.05f);
        tumble::CollidePolygons(&withWorld, &world, &a, xfA, &b, xfB, 0.05f);
        ASSERT_TRUE(SameManifold(plain, withWorld)) << trial;
        if (withWorld.pointCount == 0) continue;
        (withWorld.type == Manifold::e_faceA ? faceA : faceB) += 1;
        ExpectWorldFormOf(withWorld, world, a, xfA, b, xfB, trial);

        // Kept features, after a small move: the re-clip's world form too.
        const Transform moved = XF(xfB.p.x + 0.002f, xfB.p.y - 0.001f, xfB.q.GetAngle() + 0.001f);
        Manifold reclipped;
        WorldManifold reclippedWorld;
        if (!tumble::CollidePolygonsWithFeatures(&reclipped, &reclippedWorld, withWorld, &a, xfA, &b, moved, 0.05f))
            continue;
        if (reclipped.pointCount == 0) continue;
        ExpectWorldFormOf(reclipped, reclippedWorld, a, xfA, b, moved, trial);
        ++kept;
    }
    EXPECT_GT(faceA, 100);
    EXPECT_GT(faceB, 100);
    EXPECT_GT(kept, 100);
}

TEST(PolygonWorldManifold, BoxOnBoxPointsLieMidwayBetweenTheSkins) {
    PolygonShape a, b;
    a.SetAsBox(1, 1);
    b.SetAsBox(1, 1);
    Manifold m;
    WorldManifold world;
    // B overlaps A by 0.03 m, surface to surface (the skins included).
    const float r = tumble::polygonRadius;
    const float gap = 2.0f + 2.0f * r - 0.03f;
    tumble::CollidePolygons(&m, &world, &a, XF(0, 0), &b, XF(0.25f, gap), 0.0f);
    ASSERT_EQ(m.pointCount, 2);
    EXPECT_FLOAT_EQ(world.normal.x, 0.0f);
    EXPECT_FLOAT_EQ(world.normal.y, 1.0f);
    for (int32_t i = 0; i < 2; ++i) {
        EXPECT_NEAR(world.separations[i], -0.03f, 1e-5f);
        // A's surface is at 1 + r, B's at gap - 1 - r: the point is midway.
        EXPECT_NEAR(world.points[i].y, 0.5f * ((1.0f + r) + (gap - 1.0f - r)), 1e-5f);
    }
}

} // namespace
