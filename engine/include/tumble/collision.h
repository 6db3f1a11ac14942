// Narrow-phase contact manifolds (the book's Sections 6.3.1 and 8.1, Table 8.1): the points where two
// shapes touch, kept in local coordinates with feature IDs so that points keep their identity from one
// step to the next (warm starting), plus the world-space view and the add/persist/remove point states.
#pragma once

#include <cstdint>

#include "tumble/collision_statistics.h"
#include "tumble/math.h"
#include "tumble/settings.h"

namespace tumble {

class Shape;
class CircleShape;
class EdgeShape;
class PolygonShape;

/// The features (a vertex or a face of each shape) that meet at a contact point.
struct ContactFeature {
    enum Type : uint8_t { e_vertex = 0, e_face = 1 };
    uint8_t indexA; ///< feature index on shape A
    uint8_t indexB; ///< feature index on shape B
    uint8_t typeA;  ///< e_vertex or e_face
    uint8_t typeB;  ///< e_vertex or e_face
};

/// A contact point's identity: the features, or all four bytes as one key for fast comparison.
union ContactID {
    ContactFeature cf;
    uint32_t key;
};
static_assert(sizeof(ContactID) == 4, "a contact ID is one 32-bit key");

/// One contact point (Table 8.1). localPoint depends on the manifold type:
/// e_circles: the centre of circle B in B's frame; e_faceA: the clip point on B in B's frame;
/// e_faceB: the clip point on A in A's frame.
struct ManifoldPoint {
    Vec2 localPoint;             ///< m, see above
    float normalImpulse = 0.0f;  ///< the non-penetration impulse (N*s), kept for warm starting
    float tangentImpulse = 0.0f; ///< the friction impulse (N*s), kept for warm starting
    ContactID id{};              ///< uniquely identifies the point between two shapes
};

/// The contact manifold of two convex shapes (Table 8.1). pointCount 0 means not touching.
/// e_circles: localPoint is circle A's centre (A's frame), localNormal unused;
/// e_faceA: localPoint and localNormal are on a face of A (A's frame);
/// e_faceB: localPoint and localNormal are on a face of B (B's frame).
struct Manifold {
    enum Type { e_circles, e_faceA, e_faceB };
    ManifoldPoint points[maxManifoldPoints]; ///< the contact points
    Vec2 localNormal;                        ///< not used for e_circles
    Vec2 localPoint;                         ///< m, see Type
    Type type = e_circles;
    int32_t pointCount = 0; ///< number of valid points
};
static_assert(sizeof(ManifoldPoint) == 20, "hot contact data: keep ManifoldPoint at 20 bytes");
static_assert(sizeof(Manifold) == 64, "hot contact data: a manifold is one 64-byte cache line");

/// A manifold in world coordinates, for the user and the solver.
struct WorldManifold {
    /// Computes the world normal and points from a manifold and the shapes' transforms and radii. Each
    /// point lies midway between the two surfaces; separations are negative for overlap.
    void Initialize(const Manifold* manifold, const Transform& xfA, float radiusA, const Transform& xfB, float radiusB);

    Vec2 normal;                            ///< world unit vector from A to B
    Vec2 points[maxManifoldPoints];         ///< world contact points (m), midway between the surfaces
    float separations[maxManifoldPoints]{}; ///< negative when overlapping (m)
};

/// What happened to a contact point between two steps (Table 8.2).
enum PointState {
    nullState,    ///< the point does not exist
    addState,     ///< the point is new this step
    persistState, ///< the point existed last step and still does
    removeState   ///< the point existed last step and is gone
};

/// Compares two manifolds of the same pair by contact IDs (Table 8.2). state1 looks back from manifold1
/// (old): persistState or removeState for each of its points. state2 looks forward from manifold2 (new):
/// persistState or addState. Entries past a manifold's pointCount are nullState.
void GetPointStates(PointState state1[maxManifoldPoints], PointState state2[maxManifoldPoints],
                    const Manifold* manifold1, const Manifold* manifold2);

/// A vertex of a clipped segment, with the ID of the features that made it.
struct ClipVertex {
    Vec2 v;
    ContactID id;
};

/// Sutherland-Hodgman clipping of a segment against the half plane Dot(normal, x) - offset <= 0
/// (Section 8.1's reference-face clipping). Returns the number of points kept (0, 1 or 2); a point made
/// by the clip gets vertexIndexA as its A feature. vOut must not alias vIn.
/// (Inline: the polygon manifolds clip twice per contact per step.)
inline int32_t ClipSegmentToLine(ClipVertex vOut[2], const ClipVertex vIn[2], const Vec2& normal, float offset,
                                 int32_t vertexIndexA) {
    int32_t count = 0;
    const float distance0 = Dot(normal, vIn[0].v) - offset;
    const float distance1 = Dot(normal, vIn[1].v) - offset;
    if (distance0 <= 0.0f) vOut[count++] = vIn[0];
    if (distance1 <= 0.0f) vOut[count++] = vIn[1];
    if (distance0 * distance1 < 0.0f) {
        // The ends are on opposite sides: the new point is where the segment crosses the line. It is made
        // by A's clipping vertex and B's face.
        const float interp = distance0 / (distance0 - distance1);
        vOut[count].v = vIn[0].v + interp * (vIn[1].v - vIn[0].v);
        vOut[count].id.cf.indexA = static_cast<uint8_t>(vertexIndexA);
        vOut[count].id.cf.indexB = vIn[0].id.cf.indexB;
        vOut[count].id.cf.typeA = ContactFeature::e_vertex;
        vOut[count].id.cf.typeB = ContactFeature::e_face;
        ++count;
    }
    return count;
}

/// True when child indexA of shapeA and child indexB of shapeB overlap (GJK distance, radii included,
/// below 10 * float epsilon). Counts its Distance call into *statistics when given.
bool TestOverlap(const Shape* shapeA, int32_t indexA, const Shape* shapeB, int32_t indexB, const Transform& xfA,
                 const Transform& xfB, CollisionStatistics* statistics = nullptr);

// The shape-pair manifolds. Each keeps the points whose separation is at most `margin` (m): 0 gives the
// touching points only (the book's manifolds); the solver passes a positive margin for speculative points.

/// Two circles.
void CollideCircles(Manifold* manifold, const CircleShape* circleA, const Transform& xfA, const CircleShape* circleB,
                    const Transform& xfB, float margin = 0.0f);

/// A polygon (A) and a circle (B).
void CollidePolygonAndCircle(Manifold* manifold, const PolygonShape* polygonA, const Transform& xfA,
                             const CircleShape* circleB, const Transform& xfB, float margin = 0.0f);

/// Two polygons: separating axes with the skin, reference face, incident edge, clipping (Section 8.1).
void CollidePolygons(Manifold* manifold, const PolygonShape* polygonA, const Transform& xfA,
                     const PolygonShape* polygonB, const Transform& xfB, float margin = 0.0f);

/// CollidePolygons for a pair that has hardly moved since `previous` was made by it: the reference face, which
/// polygon holds it and the incident edge are read from previous's type and point ids instead of being searched
/// for, and the clip is the same (the same points, bit for bit, when the search would choose the same features).
/// Returns false, and leaves manifold unchanged, when previous does not name them unambiguously (no points, one
/// point on a side plane, ids of other shapes); then CollidePolygons is needed.
bool CollidePolygonsWithFeatures(Manifold* manifold, const Manifold& previous, const PolygonShape* polygonA,
                                 const Transform& xfA, const PolygonShape* polygonB, const Transform& xfB,
                                 float margin = 0.0f);

/// An edge (A) and a circle (B); the ghost vertices remove contacts a neighbouring edge owns.
void CollideEdgeAndCircle(Manifold* manifold, const EdgeShape* edgeA, const Transform& xfA, const CircleShape* circleB,
                          const Transform& xfB, float margin = 0.0f);

/// An edge (A) and a polygon (B); the ghost vertices keep normals out of the joints between edges so that
/// a box sliding across them does not catch (Figure 6.7).
void CollideEdgeAndPolygon(Manifold* manifold, const EdgeShape* edgeA, const Transform& xfA,
                           const PolygonShape* polygonB, const Transform& xfB, float margin = 0.0f);

} // namespace tumble
