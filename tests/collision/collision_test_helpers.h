// Small helpers shared by the Collision module's tests: random convex polygons from a seeded RNG and
// transforms written in one line.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "tumble/collision.h"
#include "tumble/math.h"
#include "tumble/polygon_shape.h"

namespace tumble::testing {

inline Transform XF(float x, float y, float angle = 0.0f) {
    return Transform(Vec2(x, y), Rot(angle));
}

/// Two manifolds with the same type, points, local geometry and ids, bit for bit (impulses not compared).
inline bool SameManifold(const Manifold& a, const Manifold& b) {
    if (a.pointCount != b.pointCount || a.type != b.type) return false;
    if (a.pointCount == 0) return true;
    if (!(a.localNormal == b.localNormal) || !(a.localPoint == b.localPoint)) return false;
    for (int i = 0; i < a.pointCount; ++i) {
        if (!(a.points[i].localPoint == b.points[i].localPoint) || a.points[i].id.key != b.points[i].id.key)
            return false;
    }
    return true;
}

/// A random convex polygon: 3-8 points on a jittered ellipse around center (so the hull keeps most of
/// them), made with PolygonShape::Set.
inline PolygonShape RandomPolygon(std::mt19937& rng, const Vec2& center, float size) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::uniform_int_distribution<int> countDist(3, maxPolygonVertices);
    for (;;) {
        const int count = countDist(rng);
        const float rx = size * (0.5f + unit(rng));
        const float ry = size * (0.5f + unit(rng));
        Vec2 points[maxPolygonVertices];
        for (int i = 0; i < count; ++i) {
            const float angle = 2.0f * pi * unit(rng);
            const float r = 0.6f + 0.4f * unit(rng);
            points[i] = center + Vec2(r * rx * std::cos(angle), r * ry * std::sin(angle));
        }
        PolygonShape polygon;
        if (polygon.Set(points, count)) return polygon;
    }
}

/// Squared distance from point p to segment a-b.
inline float PointSegmentDistanceSquared(const Vec2& p, const Vec2& a, const Vec2& b) {
    const Vec2 e = b - a;
    const float ee = Dot(e, e);
    float t = ee > 0.0f ? Dot(p - a, e) / ee : 0.0f;
    t = Clamp(t, 0.0f, 1.0f);
    return DistanceSquared(p, a + t * e);
}

} // namespace tumble::testing
