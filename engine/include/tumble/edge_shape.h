// A line segment (the book's Section 6.4.3) with optional ghost vertices, the neighbouring vertices of a
// chain that let an edge ignore contacts a neighbour handles better (Figures 6.7-6.8: no ghost collisions).
// Box2D 2.4's one-sided edge (SetOneSided) collides only with shapes whose centre is on its right of
// m_vertex1 -> m_vertex2 (the side its normal points to), so that bodies pass up through it: a one-way platform.
#pragma once

#include "tumble/shape.h"

namespace tumble {

/// A segment from m_vertex1 to m_vertex2 with a skin of polygonRadius. It has no area and no mass.
class EdgeShape : public Shape {
  public:
    EdgeShape() {
        m_type = e_edge;
        m_radius = polygonRadius;
    }

    /// Sets the segment (body coordinates, m) and clears the ghost vertices. A zero-length segment (shorter
    /// than 0.5 * linearSlop, the polygon weld distance) or a non-finite one is reported and leaves the shape
    /// unchanged.
    void Set(const Vec2& v1, const Vec2& v2);
    /// Box2D 2.4's two-sided segment: the same as Set.
    void SetTwoSided(const Vec2& v1, const Vec2& v2) { Set(v1, v2); }
    /// Box2D 2.4's one-sided segment v1 -> v2 with its neighbours v0 (before v1) and v3 (after v2) as ghost
    /// vertices; it collides on its right side only (normal (e.y, -e.x) for e = v2 - v1). Non-finite points or a
    /// zero-length segment are reported and leave the shape unchanged.
    void SetOneSided(const Vec2& v0, const Vec2& v1, const Vec2& v2, const Vec2& v3);

    Shape* Clone(BlockAllocator* allocator) const override;
    int32_t GetChildCount() const override { return 1; }
    /// Always false: a segment contains no area.
    bool TestPoint(const Transform& xf, const Vec2& p) const override;
    /// Hits either side of a two-sided segment, only the front of a one-sided one; the normal faces the ray's start.
    bool RayCast(RayCastOutput* output, const RayCastInput& input, const Transform& transform,
                 int32_t childIndex) const override;
    void ComputeAABB(AABB* aabb, const Transform& xf, int32_t childIndex) const override;
    /// Zero mass and inertia, centre at the middle of the segment.
    void ComputeMass(MassData* massData, float density) const override;

    Vec2 m_vertex1;            ///< first end (m)
    Vec2 m_vertex2;            ///< second end (m)
    Vec2 m_vertex0;            ///< ghost vertex before m_vertex1, valid when m_hasVertex0 (m)
    Vec2 m_vertex3;            ///< ghost vertex after m_vertex2, valid when m_hasVertex3 (m)
    bool m_hasVertex0 = false; ///< whether m_vertex0 is a real neighbour
    bool m_hasVertex3 = false; ///< whether m_vertex3 is a real neighbour
    bool m_oneSided = false;   ///< collides on the right of m_vertex1 -> m_vertex2 only (Box2D 2.4)
};

} // namespace tumble
