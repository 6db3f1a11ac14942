// The distance between two convex shapes by GJK (the book's Section 8.1), warm started from a simplex
// cache, and the shape cast (how far one shape can move along a line before touching another).
#pragma once

#include <cstdint>

#include "tumble/collision_statistics.h"
#include "tumble/math.h"
#include "tumble/settings.h"

namespace tumble {

class Shape;

/// A convex shape as GJK sees it: a point cloud (1 to maxPolygonVertices points) and a radius.
/// Polygon proxies point at the shape's vertices, so the shape must outlive the proxy; circles, edges and
/// chain children copy their 1 or 2 vertices into m_buffer (copies of the proxy stay valid).
struct DistanceProxy {
    DistanceProxy() = default;
    DistanceProxy(const DistanceProxy& other) { *this = other; }
    DistanceProxy& operator=(const DistanceProxy& other);

    /// Child index of shape (only chains have more than one).
    void Set(const Shape* shape, int32_t index);
    /// A raw convex point cloud (kept by pointer: it must outlive the proxy) and radius (m).
    void Set(const Vec2* vertices, int32_t count, float radius);

    /// The index of the vertex farthest along d.
    int32_t GetSupport(const Vec2& d) const {
        int32_t best = 0;
        float bestValue = Dot(m_vertices[0], d);
        for (int32_t i = 1; i < m_count; ++i) {
            const float value = Dot(m_vertices[i], d);
            if (value > bestValue) {
                best = i;
                bestValue = value;
            }
        }
        return best;
    }
    /// The vertex farthest along d.
    const Vec2& GetSupportVertex(const Vec2& d) const { return m_vertices[GetSupport(d)]; }
    int32_t GetVertexCount() const { return m_count; }
    const Vec2& GetVertex(int32_t index) const { return m_vertices[index]; }

    Vec2 m_buffer[2];
    const Vec2* m_vertices = nullptr;
    int32_t m_count = 0;
    float m_radius = 0.0f; ///< m
};

/// The simplex of the last GJK call, to start the next one from (warm starting). Set count = 0 (or
/// value-initialise) before the first call.
struct SimplexCache {
    float metric = 0.0f; ///< length or area of the cached simplex, to detect a stale cache
    uint16_t count = 0;
    uint8_t indexA[3]{}; ///< vertex indices on shape A
    uint8_t indexB[3]{}; ///< vertex indices on shape B
};

/// The input of Distance. With useRadii the radii are subtracted from the core distance (never below 0).
struct DistanceInput {
    DistanceProxy proxyA;
    DistanceProxy proxyB;
    Transform transformA;
    Transform transformB;
    bool useRadii = false;
};

/// The result of Distance: the closest points (world, m) and the distance between them.
struct DistanceOutput {
    Vec2 pointA;            ///< closest point on A (m)
    Vec2 pointB;            ///< closest point on B (m)
    float distance = 0.0f;  ///< m; 0 when overlapping
    int32_t iterations = 0; ///< GJK iterations used
};

/// The most GJK iterations before Distance gives its best answer so far.
inline constexpr int32_t maxGJKIterations = 20;

/// Computes the closest points between two shapes by GJK, starting from and updating cache.
/// Allocates nothing; at most maxGJKIterations iterations. Counts the call into *statistics when given.
void Distance(DistanceOutput* output, SimplexCache* cache, const DistanceInput* input,
              CollisionStatistics* statistics = nullptr);

/// The input of ShapeCast: B moves by translationB (m) from transformB; A stays.
struct ShapeCastInput {
    DistanceProxy proxyA;
    DistanceProxy proxyB;
    Transform transformA;
    Transform transformB;
    Vec2 translationB;
};

/// The result of ShapeCast.
struct ShapeCastOutput {
    Vec2 point;             ///< world contact point at the time of contact (m)
    Vec2 normal;            ///< world normal at contact, pointing from A to B
    float lambda = 1.0f;    ///< fraction of translationB travelled before contact, in [0, 1]
    int32_t iterations = 0; ///< iterations used
};

/// Sweeps B along translationB against A (conservative advancement on GJK). Returns true when the surfaces
/// (radii included) come within linearSlop / 4 of touching within the translation, with lambda, the normal
/// and the point on A; lambda is 0 when the surfaces already overlap at the start. Returns false when they
/// never touch within the translation, or when the cores already overlap (lambda 0, no normal).
bool ShapeCast(ShapeCastOutput* output, const ShapeCastInput* input);

} // namespace tumble
