// The polygon-polygon manifold with its world form, for the narrow phase. The clip already has the points in world
// coordinates and their distances from the reference face; WorldManifold::Initialize would take the points back
// from the manifold's local ones (a transform out and one back per point), so the narrow phase asks for both at
// once. `world` is written when the manifold has points, and is then what Initialize gives within rounding.
#pragma once

#include "tumble/collision.h"

namespace tumble {

class PolygonShape;

void CollidePolygons(Manifold* manifold, WorldManifold* world, const PolygonShape* polygonA, const Transform& xfA,
                     const PolygonShape* polygonB, const Transform& xfB, float margin);

bool CollidePolygonsWithFeatures(Manifold* manifold, WorldManifold* world, const Manifold& previous,
                                 const PolygonShape* polygonA, const Transform& xfA, const PolygonShape* polygonB,
                                 const Transform& xfB, float margin);

} // namespace tumble
