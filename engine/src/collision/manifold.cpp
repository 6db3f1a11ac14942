// Manifold helpers shared by every shape pair (Section 8.1, Tables 8.1-8.2): the world-space view,
// point states between steps, segment clipping, and the shape overlap test.
#include "tumble/collision.h"
#include "tumble/distance.h"

namespace tumble {

void WorldManifold::Initialize(const Manifold* manifold, const Transform& xfA, float radiusA, const Transform& xfB,
                               float radiusB) {
    if (manifold->pointCount == 0) return;

    switch (manifold->type) {
        case Manifold::e_circles: {
            normal.Set(1.0f, 0.0f);
            const Vec2 pointA = Mul(xfA, manifold->localPoint);
            const Vec2 pointB = Mul(xfB, manifold->points[0].localPoint);
            if (DistanceSquared(pointA, pointB) > 1.1920929e-7f * 1.1920929e-7f) {
                normal = pointB - pointA;
                normal.Normalize();
            }
            const Vec2 cA = pointA + radiusA * normal;
            const Vec2 cB = pointB - radiusB * normal;
            points[0] = 0.5f * (cA + cB);
            separations[0] = Dot(cB - cA, normal);
            break;
        }
        case Manifold::e_faceA: {
            normal = Mul(xfA.q, manifold->localNormal);
            const Vec2 planePoint = Mul(xfA, manifold->localPoint);
            for (int32_t i = 0; i < manifold->pointCount; ++i) {
                const Vec2 clipPoint = Mul(xfB, manifold->points[i].localPoint);
                // Project the point on B onto A's face, then out by A's skin; B's surface is radiusB back.
                const Vec2 cA = clipPoint + (radiusA - Dot(clipPoint - planePoint, normal)) * normal;
                const Vec2 cB = clipPoint - radiusB * normal;
                points[i] = 0.5f * (cA + cB);
                separations[i] = Dot(cB - cA, normal);
            }
            break;
        }
        case Manifold::e_faceB: {
            normal = Mul(xfB.q, manifold->localNormal);
            const Vec2 planePoint = Mul(xfB, manifold->localPoint);
            for (int32_t i = 0; i < manifold->pointCount; ++i) {
                const Vec2 clipPoint = Mul(xfA, manifold->points[i].localPoint);
                const Vec2 cB = clipPoint + (radiusB - Dot(clipPoint - planePoint, normal)) * normal;
                const Vec2 cA = clipPoint - radiusA * normal;
                points[i] = 0.5f * (cA + cB);
                separations[i] = Dot(cA - cB, normal);
            }
            // The stored normal is B's face normal; the world normal always points from A to B.
            normal = -normal;
            break;
        }
    }
}

void GetPointStates(PointState state1[maxManifoldPoints], PointState state2[maxManifoldPoints],
                    const Manifold* manifold1, const Manifold* manifold2) {
    for (int32_t i = 0; i < maxManifoldPoints; ++i) {
        state1[i] = nullState;
        state2[i] = nullState;
    }
    // Looking back from the old manifold: each old point persists or was removed.
    for (int32_t i = 0; i < manifold1->pointCount; ++i) {
        const uint32_t key = manifold1->points[i].id.key;
        state1[i] = removeState;
        for (int32_t j = 0; j < manifold2->pointCount; ++j) {
            if (manifold2->points[j].id.key == key) {
                state1[i] = persistState;
                break;
            }
        }
    }
    // Looking forward from the new manifold: each new point persists or was added.
    for (int32_t i = 0; i < manifold2->pointCount; ++i) {
        const uint32_t key = manifold2->points[i].id.key;
        state2[i] = addState;
        for (int32_t j = 0; j < manifold1->pointCount; ++j) {
            if (manifold1->points[j].id.key == key) {
                state2[i] = persistState;
                break;
            }
        }
    }
}

bool TestOverlap(const Shape* shapeA, int32_t indexA, const Shape* shapeB, int32_t indexB, const Transform& xfA,
                 const Transform& xfB, CollisionStatistics* statistics) {
    DistanceInput input;
    input.proxyA.Set(shapeA, indexA);
    input.proxyB.Set(shapeB, indexB);
    input.transformA = xfA;
    input.transformB = xfB;
    input.useRadii = true;
    SimplexCache cache;
    DistanceOutput output;
    Distance(&output, &cache, &input, statistics);
    return output.distance < 10.0f * 1.1920929e-7f;
}

} // namespace tumble
