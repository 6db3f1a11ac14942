// The shape interface (the book's Section 6.4): what every collision shape can answer about itself.
// Shapes are pure geometry in body coordinates; fixtures attach them to bodies.
#pragma once

#include <cstdint>

#include "tumble/aabb.h"
#include "tumble/math.h"
#include "tumble/settings.h"

namespace tumble {

class BlockAllocator; // tumble/block_allocator.h: void* Allocate(int32_t size); void Free(void* p, int32_t size);

/// The mass properties a shape gives its body for a density.
struct MassData {
    float mass = 0.0f; ///< kg
    Vec2 center;       ///< centre of mass in body coordinates (m)
    float I = 0.0f;    ///< rotational inertia about the body origin, not the centre (kg*m^2)
};

/// A collision shape. The narrow phase switches on m_type (no virtual calls in the hot path); the virtual
/// methods are for the world's cold paths (fixtures, queries, mass).
class Shape {
  public:
    enum Type { e_circle = 0, e_edge = 1, e_polygon = 2, e_chain = 3, e_typeCount = 4 };

    virtual ~Shape() = default;

    /// A copy of this shape placement-new'ed into allocator->Allocate(sizeof(Derived)). Destroy it with
    /// shape->~Shape() and then allocator->Free(shape, sizeof(Derived)). Returns nullptr if the allocator fails.
    virtual Shape* Clone(BlockAllocator* allocator) const = 0;

    Type GetType() const { return m_type; }

    /// The number of children: 1, except for chains (one child edge per segment).
    virtual int32_t GetChildCount() const = 0;

    /// True when the world point p lies inside the shape placed by xf (always false for edges and chains).
    virtual bool TestPoint(const Transform& xf, const Vec2& p) const = 0;

    /// Casts a ray (world coordinates) against child childIndex of the shape placed by transform.
    /// Returns true on a hit and writes the fraction along p1->p2 and the outward normal; a ray starting
    /// inside a solid shape does not hit it.
    virtual bool RayCast(RayCastOutput* output, const RayCastInput& input, const Transform& transform,
                         int32_t childIndex) const = 0;

    /// The world AABB of child childIndex placed by xf, including the radius.
    virtual void ComputeAABB(AABB* aabb, const Transform& xf, int32_t childIndex) const = 0;

    /// Mass, centroid and inertia about the body origin for a density in kg/m^2.
    virtual void ComputeMass(MassData* massData, float density) const = 0;

    Type m_type = e_circle;
    /// The circle radius, or the skin (polygonRadius) of polygons, edges and chains (m).
    float m_radius = 0.0f;
};

} // namespace tumble
