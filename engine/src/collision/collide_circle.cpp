// Circle-circle and polygon-circle manifolds (Section 8.1). A circle touches in one point, so these
// manifolds have pointCount 1 and a single ID.
#include "tumble/circle_shape.h"
#include "tumble/collision.h"
#include "tumble/polygon_shape.h"

namespace tumble {

void CollideCircles(Manifold* manifold, const CircleShape* circleA, const Transform& xfA, const CircleShape* circleB,
                    const Transform& xfB, float margin) {
    manifold->pointCount = 0;
    const Vec2 pA = Mul(xfA, circleA->m_p);
    const Vec2 pB = Mul(xfB, circleB->m_p);
    const float radius = circleA->m_radius + circleB->m_radius + margin;
    if (DistanceSquared(pA, pB) > radius * radius) return;

    manifold->type = Manifold::e_circles;
    manifold->localPoint = circleA->m_p;
    manifold->localNormal.SetZero();
    manifold->pointCount = 1;
    ManifoldPoint& mp = manifold->points[0];
    mp.localPoint = circleB->m_p;
    mp.normalImpulse = 0.0f;
    mp.tangentImpulse = 0.0f;
    mp.id.key = 0;
}

// The circle centre is found in the polygon's frame; the face of greatest separation decides whether the
// centre is over a face (face contact) or beyond one of its vertices (vertex contact, a circles manifold in
// all but name: faceA with the normal through the vertex).
void CollidePolygonAndCircle(Manifold* manifold, const PolygonShape* polygonA, const Transform& xfA,
                             const CircleShape* circleB, const Transform& xfB, float margin) {
    manifold->pointCount = 0;
    if (polygonA->m_count < 3) return; // a polygon whose Set failed has no geometry
    const Vec2 c = MulT(xfA, Mul(xfB, circleB->m_p));
    const float radius = polygonA->m_radius + circleB->m_radius + margin; // the cut-off, speculative margin included
    const int32_t count = polygonA->m_count;
    const Vec2* vertices = polygonA->m_vertices;
    const Vec2* normals = polygonA->m_normals;

    int32_t normalIndex = 0;
    float separation = -3.4028235e38f;
    for (int32_t i = 0; i < count; ++i) {
        const float s = Dot(normals[i], c - vertices[i]);
        if (s > radius) return; // a separating axis
        if (s > separation) {
            separation = s;
            normalIndex = i;
        }
    }

    const Vec2 v1 = vertices[normalIndex];
    const Vec2 v2 = vertices[normalIndex + 1 < count ? normalIndex + 1 : 0];

    manifold->type = Manifold::e_faceA;
    ManifoldPoint& mp = manifold->points[0];
    mp.localPoint = circleB->m_p;
    mp.normalImpulse = 0.0f;
    mp.tangentImpulse = 0.0f;
    mp.id.key = 0;

    if (separation < 1.1920929e-7f) {
        // The centre is inside the polygon: push out along the least-penetrated face.
        manifold->localNormal = normals[normalIndex];
        manifold->localPoint = 0.5f * (v1 + v2);
        manifold->pointCount = 1;
        return;
    }

    // Which Voronoi region of the face v1-v2 holds the centre?
    const float u1 = Dot(c - v1, v2 - v1);
    const float u2 = Dot(c - v2, v1 - v2);
    if (u1 <= 0.0f) {
        if (DistanceSquared(c, v1) > radius * radius) return;
        manifold->localNormal = c - v1;
        manifold->localNormal.Normalize();
        manifold->localPoint = v1;
    } else if (u2 <= 0.0f) {
        if (DistanceSquared(c, v2) > radius * radius) return;
        manifold->localNormal = c - v2;
        manifold->localNormal.Normalize();
        manifold->localPoint = v2;
    } else {
        const Vec2 faceCenter = 0.5f * (v1 + v2);
        if (Dot(c - faceCenter, normals[normalIndex]) > radius) return;
        manifold->localNormal = normals[normalIndex];
        manifold->localPoint = faceCenter;
    }
    manifold->pointCount = 1;
}

} // namespace tumble
