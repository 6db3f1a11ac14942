// GJK distance against analytic answers and brute force; the simplex cache.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "collision_test_helpers.h"
#include "error_capture.h"
#include "tumble/circle_shape.h"
#include "tumble/distance.h"
#include "tumble/edge_shape.h"
#include "tumble/polygon_shape.h"

namespace {

using tumble::DistanceInput;
using tumble::DistanceOutput;
using tumble::PolygonShape;
using tumble::SimplexCache;
using tumble::Transform;
using tumble::Vec2;
using tumble::testing::XF;

DistanceOutput Query(const tumble::Shape& a, const Transform& xfA, const tumble::Shape& b, const Transform& xfB,
                     bool useRadii, SimplexCache* cache = nullptr) {
    DistanceInput input;
    input.proxyA.Set(&a, 0);
    input.proxyB.Set(&b, 0);
    input.transformA = xfA;
    input.transformB = xfB;
    input.useRadii = useRadii;
    SimplexCache local;
    DistanceOutput out;
    tumble::Distance(&out, cache != nullptr ? cache : &local, &input);
    return out;
}

TEST(Distance, CirclesGiveTheCentreDistanceMinusTheRadii) {
    tumble::CircleShape a, b;
    a.m_radius = 1.0f;
    b.m_radius = 0.5f;
    const DistanceOutput out = Query(a, XF(0, 0), b, XF(3, 4), true);
    EXPECT_NEAR(out.distance, 3.5f, 1e-5f);
    EXPECT_NEAR(out.pointA.x, 0.6f, 1e-5f);
    EXPECT_NEAR(out.pointA.y, 0.8f, 1e-5f);
    EXPECT_NEAR(out.pointB.x, 2.7f, 1e-5f);
    EXPECT_NEAR(out.pointB.y, 3.6f, 1e-5f);
    EXPECT_NEAR(Query(a, XF(0, 0), b, XF(3, 4), false).distance, 5.0f, 1e-5f);
    EXPECT_EQ(Query(a, XF(0, 0), b, XF(1, 0), true).distance, 0.0f) << "overlapping";
}

TEST(Distance, AxisAlignedBoxesFaceToFaceAndCornerToCorner) {
    PolygonShape box;
    box.SetAsBox(1, 1);
    DistanceOutput out = Query(box, XF(0, 0), box, XF(5, 0.5f), false);
    EXPECT_NEAR(out.distance, 3.0f, 1e-5f);
    EXPECT_NEAR(out.pointA.x, 1.0f, 1e-5f);
    EXPECT_NEAR(out.pointB.x, 4.0f, 1e-5f);
    EXPECT_NEAR(out.pointA.y, out.pointB.y, 1e-5f);
    out = Query(box, XF(0, 0), box, XF(5, 0.5f), true);
    EXPECT_NEAR(out.distance, 3.0f - 2 * tumble::polygonRadius, 1e-5f);
    out = Query(box, XF(0, 0), box, XF(4, 4), false);
    EXPECT_NEAR(out.distance, std::sqrt(8.0f), 1e-5f);
    EXPECT_NEAR(out.pointA.x, 1.0f, 1e-5f);
    EXPECT_NEAR(out.pointB.y, 3.0f, 1e-5f);
    // A box turned 45 degrees, corner towards a face: distance from (5 - sqrt 2, 0) to x = 1.
    out = Query(box, XF(0, 0), box, XF(5, 0, 0.25f * tumble::pi), false);
    EXPECT_NEAR(out.distance, 4.0f - std::sqrt(2.0f), 1e-5f);
    EXPECT_EQ(Query(box, XF(0, 0), box, XF(1.5f, 0.3f, 0.4f), false).distance, 0.0f) << "overlapping";
}

TEST(Distance, EdgeAndCircle) {
    tumble::EdgeShape edge;
    edge.Set(Vec2(-1, 0), Vec2(1, 0));
    tumble::CircleShape c;
    c.m_radius = 0.25f;
    EXPECT_NEAR(Query(edge, XF(0, 0), c, XF(0.3f, 2), false).distance, 2.0f, 1e-5f);
    EXPECT_NEAR(Query(edge, XF(0, 0), c, XF(4, 4), false).distance, 5.0f, 1e-5f);
}

float SegmentSegmentDistance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
    using tumble::testing::PointSegmentDistanceSquared;
    // Crossing segments are 0 apart; otherwise the closest pair involves an end point.
    const float d1 = Cross(b - a, c - a), d2 = Cross(b - a, d - a);
    const float d3 = Cross(d - c, a - c), d4 = Cross(d - c, b - c);
    if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0))) return 0.0f;
    const float best = std::min(std::min(PointSegmentDistanceSquared(a, c, d), PointSegmentDistanceSquared(b, c, d)),
                                std::min(PointSegmentDistanceSquared(c, a, b), PointSegmentDistanceSquared(d, a, b)));
    return std::sqrt(best);
}

TEST(Distance, RandomPolygonsMatchBruteForceAndTheCacheSpeedsUpTheNextCall) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    int separated = 0;
    int warmIterations = 0, coldIterations = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const PolygonShape a = tumble::testing::RandomPolygon(rng, Vec2(), 1.0f);
        const PolygonShape b = tumble::testing::RandomPolygon(rng, Vec2(), 1.0f);
        const Transform xfA = XF(0, 0, 6.0f * unit(rng));
        const Transform xfB = XF(8.0f * unit(rng) - 4.0f, 8.0f * unit(rng) - 4.0f, 6.0f * unit(rng));
        SimplexCache cache;
        const DistanceOutput out = Query(a, xfA, b, xfB, false, &cache);
        EXPECT_LE(out.iterations, tumble::maxGJKIterations);

        // Brute force: separated convex polygons are closest between a pair of edges.
        float best = 1e9f;
        for (int i = 0; i < a.m_count; ++i) {
            const Vec2 a1 = Mul(xfA, a.m_vertices[i]), a2 = Mul(xfA, a.m_vertices[(i + 1) % a.m_count]);
            for (int j = 0; j < b.m_count; ++j) {
                const Vec2 b1 = Mul(xfB, b.m_vertices[j]), b2 = Mul(xfB, b.m_vertices[(j + 1) % b.m_count]);
                best = std::min(best, SegmentSegmentDistance(a1, a2, b1, b2));
            }
        }
        const bool overlapping =
            a.TestPoint(xfA, Mul(xfB, b.m_vertices[0])) || b.TestPoint(xfB, Mul(xfA, a.m_vertices[0]));
        if (overlapping || best < 1e-4f) {
            EXPECT_LT(out.distance, 1e-3f) << trial;
            continue;
        }
        ++separated;
        EXPECT_NEAR(out.distance, best, 1e-4f) << trial;
        EXPECT_NEAR(Distance(out.pointA, out.pointB), out.distance, 1e-4f);

        // Nudge B a little, as one step of motion would: the warm-started call needs fewer iterations.
        const Transform moved = XF(xfB.p.x + 0.01f, xfB.p.y, xfB.q.GetAngle() + 0.01f);
        SimplexCache cold;
        coldIterations += Query(a, xfA, b, moved, false, &cold).iterations;
        const DistanceOutput warm = Query(a, xfA, b, moved, false, &cache);
        warmIterations += warm.iterations;
        EXPECT_NEAR(warm.distance, Query(a, xfA, b, moved, false).distance, 1e-5f);
    }
    EXPECT_GT(separated, 150);
    EXPECT_LT(warmIterations, coldIterations);
}

TEST(Distance, ProxiesThatWereNeverSetDoNotCrash) {
    tumble::testing::ErrorCapture capture;
    DistanceInput input; // default proxies: no vertices
    SimplexCache cache;
    DistanceOutput out;
    tumble::Distance(&out, &cache, &input);
    EXPECT_EQ(out.distance, 0.0f);
    PolygonShape empty; // Set never called
    input.proxyA.Set(&empty, 0);
    EXPECT_TRUE(capture.Saw("DistanceProxy::Set"));
    EXPECT_EQ(input.proxyA.GetVertexCount(), 1) << "falls back to one point at the origin";
    input.proxyB.Set(static_cast<const tumble::Shape*>(nullptr), 0);
    EXPECT_EQ(capture.Count(), 2u);
    tumble::Distance(&out, &cache, &input);
    EXPECT_EQ(out.distance, 0.0f);
}

TEST(Distance, ProxyCopiesOfSmallShapesStayValid) {
    tumble::EdgeShape edge;
    edge.Set(Vec2(0, 0), Vec2(1, 0));
    tumble::DistanceProxy original;
    original.Set(&edge, 0);
    const tumble::DistanceProxy copy = original;
    EXPECT_EQ(copy.m_vertices, copy.m_buffer);
    EXPECT_EQ(copy.GetVertexCount(), 2);
    EXPECT_EQ(copy.GetSupportVertex(Vec2(1, 0)), Vec2(1, 0));
    PolygonShape box;
    box.SetAsBox(1, 1);
    original.Set(&box, 0);
    const tumble::DistanceProxy polygonCopy = original;
    EXPECT_EQ(polygonCopy.m_vertices, box.m_vertices);
    EXPECT_EQ(polygonCopy.GetSupport(Vec2(1, 1)), 2);
}

} // namespace
