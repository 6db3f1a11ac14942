// Edge-circle and edge-polygon manifolds with ghost vertices (Section 8.1 and Figures 6.7-6.8).
//
// A body sliding along a chain of edges must not catch on the vertex where two edges meet: against the
// second edge alone, a box's leading corner looks like a side hit, and the normal it would get points
// sideways (a "ghost collision"). The ghost vertices m_vertex0 / m_vertex3 tell an edge about its
// neighbours, so that each edge only accepts contact normals inside the cone it owns: for a convex joint
// the cone between the two faces' normals, for a concave joint only its own normal. Normals a neighbour
// should produce are left to the neighbour. A one-sided edge (Box2D 2.4) ignores shapes whose centre is behind it.
#include "tumble/circle_shape.h"
#include "tumble/collision.h"
#include "tumble/edge_shape.h"
#include "tumble/polygon_shape.h"

namespace tumble {

// The circle's centre relative to the segment picks a Voronoi region: vertex 1, vertex 2 or the face.
// A vertex region that belongs to a neighbouring edge (per its ghost vertex) is left to that edge.
void CollideEdgeAndCircle(Manifold* manifold, const EdgeShape* edgeA, const Transform& xfA, const CircleShape* circleB,
                          const Transform& xfB, float margin) {
    manifold->pointCount = 0;
    const Vec2 Q = MulT(xfA, Mul(xfB, circleB->m_p));
    const Vec2 A = edgeA->m_vertex1;
    const Vec2 B = edgeA->m_vertex2;
    const Vec2 e = B - A;
    const float u = Dot(e, B - Q);                                     // > 0 when Q is before B along e
    const float v = Dot(e, Q - A);                                     // > 0 when Q is past A along e
    const float radius = edgeA->m_radius + circleB->m_radius + margin; // the cut-off, speculative margin included
    if (edgeA->m_oneSided && Dot(Vec2(e.y, -e.x), Q - A) < 0.0f) return;

    ContactFeature cf;
    cf.indexB = 0;
    cf.typeB = ContactFeature::e_vertex;

    ManifoldPoint& mp = manifold->points[0];
    mp.normalImpulse = 0.0f;
    mp.tangentImpulse = 0.0f;
    mp.localPoint = circleB->m_p;

    if (v <= 0.0f) {
        // Region of vertex A.
        if (DistanceSquared(Q, A) > radius * radius) return;
        if (edgeA->m_hasVertex0) {
            const Vec2 e1 = A - edgeA->m_vertex0;
            if (Dot(e1, A - Q) > 0.0f) return; // the previous edge's face region owns it
        }
        cf.indexA = 0;
        cf.typeA = ContactFeature::e_vertex;
        manifold->type = Manifold::e_circles;
        manifold->localNormal.SetZero();
        manifold->localPoint = A;
        mp.id.cf = cf;
        manifold->pointCount = 1;
        return;
    }
    if (u <= 0.0f) {
        // Region of vertex B.
        if (DistanceSquared(Q, B) > radius * radius) return;
        if (edgeA->m_hasVertex3) {
            const Vec2 e2 = edgeA->m_vertex3 - B;
            if (Dot(e2, Q - B) > 0.0f) return; // the next edge's face region owns it
        }
        cf.indexA = 1;
        cf.typeA = ContactFeature::e_vertex;
        manifold->type = Manifold::e_circles;
        manifold->localNormal.SetZero();
        manifold->localPoint = B;
        mp.id.cf = cf;
        manifold->pointCount = 1;
        return;
    }

    // Face region.
    const float den = Dot(e, e);
    const Vec2 P = (1.0f / den) * (u * A + v * B);
    if (DistanceSquared(Q, P) > radius * radius) return;
    Vec2 n(-e.y, e.x);
    if (Dot(n, Q - A) < 0.0f) n = -n;
    n.Normalize();
    cf.indexA = 0;
    cf.typeA = ContactFeature::e_face;
    manifold->type = Manifold::e_faceA;
    manifold->localNormal = n;
    manifold->localPoint = A;
    mp.id.cf = cf;
    manifold->pointCount = 1;
}

namespace {

// The polygon in the edge's frame.
struct TempPolygon {
    Vec2 vertices[maxPolygonVertices];
    Vec2 normals[maxPolygonVertices];
    int32_t count;
};

struct EPAxis {
    enum Type { e_unknown, e_edgeA, e_edgeB };
    Type type = e_unknown;
    int32_t index = 0;
    float separation = -3.4028235e38f;
};

struct ReferenceFace {
    int32_t i1, i2;
    Vec2 v1, v2;
    Vec2 normal;
    Vec2 sideNormal1;
    float sideOffset1;
    Vec2 sideNormal2;
    float sideOffset2;
};

} // namespace

// The edge-polygon collider. In the edge's frame: decide which side of the edge the polygon is on
// ("front"), and from the ghost vertices the cone [lowerLimit, upperLimit] of normals this edge may
// produce; then a separating-axis test over the edge normal and the polygon's face normals, skipping
// polygon normals outside the cone; then reference face, incident edge and clipping as for two polygons.
void CollideEdgeAndPolygon(Manifold* manifold, const EdgeShape* edgeA, const Transform& xfA,
                           const PolygonShape* polygonB, const Transform& xfB, float margin) {
    manifold->pointCount = 0;
    if (polygonB->m_count < 3) return; // a polygon whose Set failed has no geometry
    const Transform xf = MulT(xfA, xfB);
    const Vec2 centroidB = Mul(xf, polygonB->m_centroid);

    const Vec2 v0 = edgeA->m_vertex0;
    const Vec2 v1 = edgeA->m_vertex1;
    const Vec2 v2 = edgeA->m_vertex2;
    const Vec2 v3 = edgeA->m_vertex3;
    const bool hasVertex0 = edgeA->m_hasVertex0;
    const bool hasVertex3 = edgeA->m_hasVertex3;

    Vec2 edge1 = v2 - v1;
    edge1.Normalize();
    const Vec2 normal1(edge1.y, -edge1.x);
    const float offset1 = Dot(normal1, centroidB - v1);
    if (edgeA->m_oneSided && offset1 < 0.0f) return;

    Vec2 normal0, normal2;
    float offset0 = 0.0f, offset2 = 0.0f;
    bool convex1 = false, convex2 = false;
    if (hasVertex0) {
        Vec2 edge0 = v1 - v0;
        edge0.Normalize();
        normal0.Set(edge0.y, -edge0.x);
        convex1 = Cross(edge0, edge1) >= 0.0f;
        offset0 = Dot(normal0, centroidB - v0);
    }
    if (hasVertex3) {
        Vec2 edge2 = v3 - v2;
        edge2.Normalize();
        normal2.Set(edge2.y, -edge2.x);
        convex2 = Cross(edge1, edge2) > 0.0f;
        offset2 = Dot(normal2, centroidB - v2);
    }

    // The side the polygon's centroid is on, and the cone of normals this edge owns there.
    bool front;
    Vec2 normal, lowerLimit, upperLimit;
    if (hasVertex0 && hasVertex3) {
        if (convex1 && convex2) {
            front = offset0 >= 0.0f || offset1 >= 0.0f || offset2 >= 0.0f;
            if (front) {
                normal = normal1;
                lowerLimit = normal0;
                upperLimit = normal2;
            } else {
                normal = -normal1;
                lowerLimit = -normal1;
                upperLimit = -normal1;
            }
        } else if (convex1) {
            front = offset0 >= 0.0f || (offset1 >= 0.0f && offset2 >= 0.0f);
            if (front) {
                normal = normal1;
                lowerLimit = normal0;
                upperLimit = normal1;
            } else {
                normal = -normal1;
                lowerLimit = -normal2;
                upperLimit = -normal1;
            }
        } else if (convex2) {
            front = offset2 >= 0.0f || (offset0 >= 0.0f && offset1 >= 0.0f);
            if (front) {
                normal = normal1;
                lowerLimit = normal1;
                upperLimit = normal2;
            } else {
                normal = -normal1;
                lowerLimit = -normal1;
                upperLimit = -normal0;
            }
        } else {
            front = offset0 >= 0.0f && offset1 >= 0.0f && offset2 >= 0.0f;
            if (front) {
                normal = normal1;
                lowerLimit = normal1;
                upperLimit = normal1;
            } else {
                normal = -normal1;
                lowerLimit = -normal2;
                upperLimit = -normal0;
            }
        }
    } else if (hasVertex0) {
        if (convex1) {
            front = offset0 >= 0.0f || offset1 >= 0.0f;
            if (front) {
                normal = normal1;
                lowerLimit = normal0;
                upperLimit = -normal1;
            } else {
                normal = -normal1;
                lowerLimit = normal1;
                upperLimit = -normal1;
            }
        } else {
            front = offset0 >= 0.0f && offset1 >= 0.0f;
            if (front) {
                normal = normal1;
                lowerLimit = normal1;
                upperLimit = -normal1;
            } else {
                normal = -normal1;
                lowerLimit = normal1;
                upperLimit = -normal0;
            }
        }
    } else if (hasVertex3) {
        if (convex2) {
            front = offset1 >= 0.0f || offset2 >= 0.0f;
            if (front) {
                normal = normal1;
                lowerLimit = -normal1;
                upperLimit = normal2;
            } else {
                normal = -normal1;
                lowerLimit = -normal1;
                upperLimit = normal1;
            }
        } else {
            front = offset1 >= 0.0f && offset2 >= 0.0f;
            if (front) {
                normal = normal1;
                lowerLimit = -normal1;
                upperLimit = normal1;
            } else {
                normal = -normal1;
                lowerLimit = -normal2;
                upperLimit = normal1;
            }
        }
    } else {
        front = offset1 >= 0.0f;
        if (front) {
            normal = normal1;
            lowerLimit = -normal1;
            upperLimit = -normal1;
        } else {
            normal = -normal1;
            lowerLimit = normal1;
            upperLimit = normal1;
        }
    }

    TempPolygon polygon;
    polygon.count = polygonB->m_count;
    for (int32_t i = 0; i < polygon.count; ++i) {
        polygon.vertices[i] = Mul(xf, polygonB->m_vertices[i]);
        polygon.normals[i] = Mul(xf.q, polygonB->m_normals[i]);
    }
    const float radius = polygonB->m_radius + edgeA->m_radius + margin; // the cut-off, speculative margin included

    // The edge's axis.
    EPAxis edgeAxis;
    edgeAxis.type = EPAxis::e_edgeA;
    edgeAxis.index = front ? 0 : 1;
    edgeAxis.separation = 3.4028235e38f;
    for (int32_t i = 0; i < polygon.count; ++i) {
        const float s = Dot(normal, polygon.vertices[i] - v1);
        if (s < edgeAxis.separation) edgeAxis.separation = s;
    }
    if (edgeAxis.separation > radius) return;

    // The polygon's axes, restricted to the cone this edge owns.
    EPAxis polygonAxis;
    {
        const Vec2 perp(-normal.y, normal.x);
        for (int32_t i = 0; i < polygon.count; ++i) {
            const Vec2 n = -polygon.normals[i];
            const float s1 = Dot(n, polygon.vertices[i] - v1);
            const float s2 = Dot(n, polygon.vertices[i] - v2);
            const float s = Min(s1, s2);
            if (s > radius) {
                // A separating axis: no contact, whatever the cone says.
                polygonAxis.type = EPAxis::e_edgeB;
                polygonAxis.index = i;
                polygonAxis.separation = s;
                break;
            }
            // Outside the cone by more than the angular slop: a neighbour's business.
            if (Dot(n, perp) >= 0.0f) {
                if (Dot(n - upperLimit, normal) < -angularSlop) continue;
            } else {
                if (Dot(n - lowerLimit, normal) < -angularSlop) continue;
            }
            if (s > polygonAxis.separation) {
                polygonAxis.type = EPAxis::e_edgeB;
                polygonAxis.index = i;
                polygonAxis.separation = s;
            }
        }
    }
    if (polygonAxis.type != EPAxis::e_unknown && polygonAxis.separation > radius) return;

    // Prefer the edge's axis unless the polygon's is clearly better (hysteresis, for stable IDs).
    constexpr float relativeTolerance = 0.98f;
    constexpr float absoluteTolerance = 0.001f;
    EPAxis primaryAxis;
    if (polygonAxis.type == EPAxis::e_unknown) {
        primaryAxis = edgeAxis;
    } else if (polygonAxis.separation > relativeTolerance * edgeAxis.separation + absoluteTolerance) {
        primaryAxis = polygonAxis;
    } else {
        primaryAxis = edgeAxis;
    }

    ClipVertex ie[2];
    ReferenceFace rf;
    if (primaryAxis.type == EPAxis::e_edgeA) {
        manifold->type = Manifold::e_faceA;

        // The polygon face most anti-parallel to the edge normal is the incident edge.
        int32_t bestIndex = 0;
        float bestValue = Dot(normal, polygon.normals[0]);
        for (int32_t i = 1; i < polygon.count; ++i) {
            const float value = Dot(normal, polygon.normals[i]);
            if (value < bestValue) {
                bestValue = value;
                bestIndex = i;
            }
        }
        const int32_t i1 = bestIndex;
        const int32_t i2 = i1 + 1 < polygon.count ? i1 + 1 : 0;

        ie[0].v = polygon.vertices[i1];
        ie[0].id.cf.indexA = 0;
        ie[0].id.cf.indexB = static_cast<uint8_t>(i1);
        ie[0].id.cf.typeA = ContactFeature::e_face;
        ie[0].id.cf.typeB = ContactFeature::e_vertex;

        ie[1].v = polygon.vertices[i2];
        ie[1].id.cf.indexA = 0;
        ie[1].id.cf.indexB = static_cast<uint8_t>(i2);
        ie[1].id.cf.typeA = ContactFeature::e_face;
        ie[1].id.cf.typeB = ContactFeature::e_vertex;

        if (front) {
            rf.i1 = 0;
            rf.i2 = 1;
            rf.v1 = v1;
            rf.v2 = v2;
            rf.normal = normal1;
        } else {
            rf.i1 = 1;
            rf.i2 = 0;
            rf.v1 = v2;
            rf.v2 = v1;
            rf.normal = -normal1;
        }
    } else {
        manifold->type = Manifold::e_faceB;

        ie[0].v = v1;
        ie[0].id.cf.indexA = 0;
        ie[0].id.cf.indexB = static_cast<uint8_t>(primaryAxis.index);
        ie[0].id.cf.typeA = ContactFeature::e_vertex;
        ie[0].id.cf.typeB = ContactFeature::e_face;

        ie[1].v = v2;
        ie[1].id.cf.indexA = 0;
        ie[1].id.cf.indexB = static_cast<uint8_t>(primaryAxis.index);
        ie[1].id.cf.typeA = ContactFeature::e_vertex;
        ie[1].id.cf.typeB = ContactFeature::e_face;

        rf.i1 = primaryAxis.index;
        rf.i2 = rf.i1 + 1 < polygon.count ? rf.i1 + 1 : 0;
        rf.v1 = polygon.vertices[rf.i1];
        rf.v2 = polygon.vertices[rf.i2];
        rf.normal = polygon.normals[rf.i1];
    }

    rf.sideNormal1.Set(rf.normal.y, -rf.normal.x);
    rf.sideNormal2 = -rf.sideNormal1;
    rf.sideOffset1 = Dot(rf.sideNormal1, rf.v1);
    rf.sideOffset2 = Dot(rf.sideNormal2, rf.v2);

    ClipVertex clipPoints1[2];
    ClipVertex clipPoints2[2];
    if (ClipSegmentToLine(clipPoints1, ie, rf.sideNormal1, rf.sideOffset1, rf.i1) < maxManifoldPoints) return;
    if (ClipSegmentToLine(clipPoints2, clipPoints1, rf.sideNormal2, rf.sideOffset2, rf.i2) < maxManifoldPoints) return;

    if (primaryAxis.type == EPAxis::e_edgeA) {
        manifold->localNormal = rf.normal;
        manifold->localPoint = rf.v1;
    } else {
        manifold->localNormal = polygonB->m_normals[rf.i1];
        manifold->localPoint = polygonB->m_vertices[rf.i1];
    }

    int32_t pointCount = 0;
    for (int32_t i = 0; i < maxManifoldPoints; ++i) {
        const float separation = Dot(rf.normal, clipPoints2[i].v - rf.v1);
        if (separation > radius) continue;
        ManifoldPoint& cp = manifold->points[pointCount];
        cp.normalImpulse = 0.0f;
        cp.tangentImpulse = 0.0f;
        if (primaryAxis.type == EPAxis::e_edgeA) {
            cp.localPoint = MulT(xf, clipPoints2[i].v);
            cp.id = clipPoints2[i].id;
        } else {
            cp.localPoint = clipPoints2[i].v;
            cp.id.cf.typeA = clipPoints2[i].id.cf.typeB;
            cp.id.cf.typeB = clipPoints2[i].id.cf.typeA;
            cp.id.cf.indexA = clipPoints2[i].id.cf.indexB;
            cp.id.cf.indexB = clipPoints2[i].id.cf.indexA;
        }
        ++pointCount;
    }
    manifold->pointCount = pointCount;
}

} // namespace tumble
