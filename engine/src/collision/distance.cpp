// GJK distance between convex point clouds with radii (the book's Section 8.1), warm started from the
// simplex of the previous call. The simplex (1 to 3 points of the Minkowski difference B - A) is moved
// towards the origin: each step finds the simplex's closest point by barycentric coordinates (Voronoi
// regions), drops the vertices that do not support it, and adds the support point in the direction of the
// origin; it stops when the support point repeats (no progress) or the simplex encloses the origin.
#include "tumble/distance.h"

#include "tumble/chain_shape.h"
#include "tumble/circle_shape.h"
#include "tumble/edge_shape.h"
#include "tumble/error.h"
#include "tumble/polygon_shape.h"

namespace tumble {

namespace {
constexpr float floatEpsilon = 1.1920929e-7f;
}

DistanceProxy& DistanceProxy::operator=(const DistanceProxy& other) {
    m_buffer[0] = other.m_buffer[0];
    m_buffer[1] = other.m_buffer[1];
    // A proxy that points into its own buffer must point into the copy's buffer, not the original's.
    m_vertices = other.m_vertices == other.m_buffer ? m_buffer : other.m_vertices;
    m_count = other.m_count;
    m_radius = other.m_radius;
    return *this;
}

void DistanceProxy::Set(const Shape* shape, int32_t index) {
    m_buffer[0].SetZero();
    m_vertices = m_buffer;
    m_count = 1;
    m_radius = 0.0f;
    if (shape == nullptr) {
        TUMBLE_ERROR("DistanceProxy::Set", "shape is null");
        return;
    }
    switch (shape->GetType()) {
        case Shape::e_circle: {
            const CircleShape* circle = static_cast<const CircleShape*>(shape);
            m_buffer[0] = circle->m_p;
            m_radius = circle->m_radius;
            break;
        }
        case Shape::e_polygon: {
            const PolygonShape* polygon = static_cast<const PolygonShape*>(shape);
            if (polygon->m_count < 1) {
                TUMBLE_ERROR("DistanceProxy::Set", "polygon has no vertices (was Set called?)");
                return;
            }
            m_vertices = polygon->m_vertices;
            m_count = polygon->m_count;
            m_radius = polygon->m_radius;
            break;
        }
        case Shape::e_edge: {
            const EdgeShape* edge = static_cast<const EdgeShape*>(shape);
            m_buffer[0] = edge->m_vertex1;
            m_buffer[1] = edge->m_vertex2;
            m_count = 2;
            m_radius = edge->m_radius;
            break;
        }
        case Shape::e_chain: {
            const ChainShape* chain = static_cast<const ChainShape*>(shape);
            if (index < 0 || index >= chain->GetChildCount()) {
                TUMBLE_ERROR("DistanceProxy::Set", "chain child index %d out of range [0, %d)", index,
                             chain->GetChildCount());
                return;
            }
            m_buffer[0] = chain->m_vertices[index];
            m_buffer[1] = chain->m_vertices[index + 1];
            m_count = 2;
            m_radius = chain->m_radius;
            break;
        }
        default:
            TUMBLE_ERROR("DistanceProxy::Set", "unknown shape type %d", static_cast<int>(shape->GetType()));
            break;
    }
}

void DistanceProxy::Set(const Vec2* vertices, int32_t count, float radius) {
    if (vertices == nullptr || count < 1 || count > maxPolygonVertices) {
        TUMBLE_ERROR("DistanceProxy::Set", "count %d is outside [1, %d] (or vertices is null)", count,
                     maxPolygonVertices);
        m_buffer[0].SetZero();
        m_vertices = m_buffer;
        m_count = 1;
        m_radius = 0.0f;
        return;
    }
    m_vertices = vertices;
    m_count = count;
    m_radius = radius;
}

namespace {

struct SimplexVertex {
    Vec2 wA;        // support point on A (world)
    Vec2 wB;        // support point on B (world)
    Vec2 w;         // wB - wA, a point of the Minkowski difference
    float a;        // barycentric coordinate of the closest point
    int32_t indexA; // vertex index on A
    int32_t indexB; // vertex index on B
};

struct Simplex {
    SimplexVertex v[3];
    int32_t count;

    void SetVertex(SimplexVertex* sv, const DistanceProxy& proxyA, const Transform& xfA, int32_t iA,
                   const DistanceProxy& proxyB, const Transform& xfB, int32_t iB) {
        sv->indexA = iA;
        sv->indexB = iB;
        sv->wA = Mul(xfA, proxyA.GetVertex(iA));
        sv->wB = Mul(xfB, proxyB.GetVertex(iB));
        sv->w = sv->wB - sv->wA;
        sv->a = 1.0f;
    }

    // Starts from the cached simplex unless it is stale (its size changed a lot, or it no longer fits the
    // proxies), else from the first vertices.
    void ReadCache(const SimplexCache* cache, const DistanceProxy& proxyA, const Transform& xfA,
                   const DistanceProxy& proxyB, const Transform& xfB) {
        count = cache->count <= 3 ? static_cast<int32_t>(cache->count) : 0;
        for (int32_t i = 0; i < count; ++i) {
            if (cache->indexA[i] >= proxyA.m_count || cache->indexB[i] >= proxyB.m_count) {
                count = 0;
                break;
            }
            SetVertex(&v[i], proxyA, xfA, cache->indexA[i], proxyB, xfB, cache->indexB[i]);
        }
        if (count > 1) {
            const float metric1 = cache->metric;
            const float metric2 = GetMetric();
            if (metric2 < 0.5f * metric1 || 2.0f * metric1 < metric2 || metric2 < floatEpsilon) count = 0;
        }
        if (count == 0) {
            SetVertex(&v[0], proxyA, xfA, 0, proxyB, xfB, 0);
            count = 1;
        }
    }

    void WriteCache(SimplexCache* cache) const {
        cache->metric = GetMetric();
        cache->count = static_cast<uint16_t>(count);
        for (int32_t i = 0; i < count; ++i) {
            cache->indexA[i] = static_cast<uint8_t>(v[i].indexA);
            cache->indexB[i] = static_cast<uint8_t>(v[i].indexB);
        }
    }

    Vec2 GetSearchDirection() const {
        if (count == 1) return -v[0].w;
        // Towards the origin, perpendicular to the segment.
        const Vec2 e12 = v[1].w - v[0].w;
        const float sgn = Cross(e12, -v[0].w);
        return sgn > 0.0f ? Cross(1.0f, e12) : Cross(e12, 1.0f);
    }

    void GetWitnessPoints(Vec2* pA, Vec2* pB) const {
        switch (count) {
            case 1:
                *pA = v[0].wA;
                *pB = v[0].wB;
                break;
            case 2:
                *pA = v[0].a * v[0].wA + v[1].a * v[1].wA;
                *pB = v[0].a * v[0].wB + v[1].a * v[1].wB;
                break;
            default:
                *pA = v[0].a * v[0].wA + v[1].a * v[1].wA + v[2].a * v[2].wA;
                *pB = *pA;
                break;
        }
    }

    float GetMetric() const {
        switch (count) {
            case 2:
                return Distance(v[0].w, v[1].w);
            case 3:
                return Cross(v[1].w - v[0].w, v[2].w - v[0].w);
            default:
                return 0.0f;
        }
    }

    // The closest point of segment w1-w2 to the origin, in barycentric coordinates: region w1, w2 or the
    // segment's interior. d12_1 and d12_2 are the unnormalised coordinates.
    void Solve2() {
        const Vec2 w1 = v[0].w;
        const Vec2 w2 = v[1].w;
        const Vec2 e12 = w2 - w1;
        const float d12_2 = -Dot(w1, e12);
        if (d12_2 <= 0.0f) {
            v[0].a = 1.0f;
            count = 1;
            return;
        }
        const float d12_1 = Dot(w2, e12);
        if (d12_1 <= 0.0f) {
            v[1].a = 1.0f;
            v[0] = v[1];
            count = 1;
            return;
        }
        const float inv = 1.0f / (d12_1 + d12_2);
        v[0].a = d12_1 * inv;
        v[1].a = d12_2 * inv;
        count = 2;
    }

    // The closest point of triangle w1 w2 w3 to the origin: one of 3 vertex regions, 3 edge regions or the
    // interior, tested with the edges' and the triangle's unnormalised barycentric coordinates.
    void Solve3() {
        const Vec2 w1 = v[0].w;
        const Vec2 w2 = v[1].w;
        const Vec2 w3 = v[2].w;

        const Vec2 e12 = w2 - w1;
        const float d12_1 = Dot(w2, e12);
        const float d12_2 = -Dot(w1, e12);
        const Vec2 e13 = w3 - w1;
        const float d13_1 = Dot(w3, e13);
        const float d13_2 = -Dot(w1, e13);
        const Vec2 e23 = w3 - w2;
        const float d23_1 = Dot(w3, e23);
        const float d23_2 = -Dot(w2, e23);

        const float n123 = Cross(e12, e13);
        const float d123_1 = n123 * Cross(w2, w3);
        const float d123_2 = n123 * Cross(w3, w1);
        const float d123_3 = n123 * Cross(w1, w2);

        if (d12_2 <= 0.0f && d13_2 <= 0.0f) { // vertex w1
            v[0].a = 1.0f;
            count = 1;
            return;
        }
        if (d12_1 > 0.0f && d12_2 > 0.0f && d123_3 <= 0.0f) { // edge w1-w2
            const float inv = 1.0f / (d12_1 + d12_2);
            v[0].a = d12_1 * inv;
            v[1].a = d12_2 * inv;
            count = 2;
            return;
        }
        if (d13_1 > 0.0f && d13_2 > 0.0f && d123_2 <= 0.0f) { // edge w1-w3
            const float inv = 1.0f / (d13_1 + d13_2);
            v[0].a = d13_1 * inv;
            v[2].a = d13_2 * inv;
            v[1] = v[2];
            count = 2;
            return;
        }
        if (d12_1 <= 0.0f && d23_2 <= 0.0f) { // vertex w2
            v[1].a = 1.0f;
            v[0] = v[1];
            count = 1;
            return;
        }
        if (d13_1 <= 0.0f && d23_1 <= 0.0f) { // vertex w3
            v[2].a = 1.0f;
            v[0] = v[2];
            count = 1;
            return;
        }
        if (d23_1 > 0.0f && d23_2 > 0.0f && d123_1 <= 0.0f) { // edge w2-w3
            const float inv = 1.0f / (d23_1 + d23_2);
            v[1].a = d23_1 * inv;
            v[2].a = d23_2 * inv;
            v[0] = v[2];
            count = 2;
            return;
        }
        // Interior: the origin is inside the triangle.
        const float inv = 1.0f / (d123_1 + d123_2 + d123_3);
        v[0].a = d123_1 * inv;
        v[1].a = d123_2 * inv;
        v[2].a = d123_3 * inv;
        count = 3;
    }
};

} // namespace

void Distance(DistanceOutput* output, SimplexCache* cache, const DistanceInput* input,
              CollisionStatistics* statistics) {
    if (statistics != nullptr) ++statistics->gjkCalls;
    const DistanceProxy& proxyA = input->proxyA;
    const DistanceProxy& proxyB = input->proxyB;
    const Transform& xfA = input->transformA;
    const Transform& xfB = input->transformB;
    if (proxyA.m_count < 1 || proxyB.m_count < 1) {
        // A proxy that was never Set: nothing to measure. Report the origins, touching, rather than crash.
        output->pointA = xfA.p;
        output->pointB = xfB.p;
        output->distance = 0.0f;
        output->iterations = 0;
        cache->count = 0;
        return;
    }

    Simplex simplex;
    simplex.ReadCache(cache, proxyA, xfA, proxyB, xfB);

    int32_t saveA[3], saveB[3];
    int32_t iteration = 0;
    while (iteration < maxGJKIterations) {
        const int32_t saveCount = simplex.count;
        for (int32_t i = 0; i < saveCount; ++i) {
            saveA[i] = simplex.v[i].indexA;
            saveB[i] = simplex.v[i].indexB;
        }

        if (simplex.count == 2)
            simplex.Solve2();
        else if (simplex.count == 3)
            simplex.Solve3();

        if (simplex.count == 3) break; // the origin is inside: overlap

        const Vec2 d = simplex.GetSearchDirection();
        // The origin is (numerically) on the simplex: touching or overlapping; no direction to search.
        if (d.LengthSquared() < floatEpsilon * floatEpsilon) break;

        SimplexVertex* vertex = &simplex.v[simplex.count];
        const int32_t iA = proxyA.GetSupport(MulT(xfA.q, -d));
        const int32_t iB = proxyB.GetSupport(MulT(xfB.q, d));
        simplex.SetVertex(vertex, proxyA, xfA, iA, proxyB, xfB, iB);
        ++iteration;

        // A support point already in the simplex means no more progress: converged.
        bool duplicate = false;
        for (int32_t i = 0; i < saveCount; ++i) {
            if (iA == saveA[i] && iB == saveB[i]) {
                duplicate = true;
                break;
            }
        }
        if (duplicate) break;
        ++simplex.count;
    }

    simplex.GetWitnessPoints(&output->pointA, &output->pointB);
    output->distance = Distance(output->pointA, output->pointB);
    output->iterations = iteration;
    simplex.WriteCache(cache);
    if (statistics != nullptr) {
        statistics->gjkIters += iteration;
        statistics->gjkMaxIters = Max(statistics->gjkMaxIters, iteration);
    }

    if (input->useRadii) {
        const float rA = proxyA.m_radius;
        const float rB = proxyB.m_radius;
        if (output->distance > rA + rB && output->distance > floatEpsilon) {
            // Move the witness points from the cores out to the surfaces.
            output->distance -= rA + rB;
            Vec2 normal = output->pointB - output->pointA;
            normal.Normalize();
            output->pointA += rA * normal;
            output->pointB -= rB * normal;
        } else {
            const Vec2 p = 0.5f * (output->pointA + output->pointB);
            output->pointA = p;
            output->pointB = p;
            output->distance = 0.0f;
        }
    }
}

} // namespace tumble
