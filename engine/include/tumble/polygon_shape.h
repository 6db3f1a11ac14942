// A solid convex polygon of 3 to maxPolygonVertices vertices (the book's Section 6.4.2), with a skin of
// polygonRadius so that contacts form just before the cores touch.
#pragma once

#include "tumble/shape.h"

namespace tumble {

/// A convex polygon, wound counter-clockwise, with outward unit normals: m_normals[i] belongs to the edge
/// from m_vertices[i] to m_vertices[i + 1].
class PolygonShape : public Shape {
  public:
    PolygonShape() {
        m_type = e_polygon;
        m_radius = polygonRadius;
    }

    Shape* Clone(BlockAllocator* allocator) const override;
    int32_t GetChildCount() const override { return 1; }
    bool TestPoint(const Transform& xf, const Vec2& p) const override;
    bool RayCast(RayCastOutput* output, const RayCastInput& input, const Transform& transform,
                 int32_t childIndex) const override;
    void ComputeAABB(AABB* aabb, const Transform& xf, int32_t childIndex) const override;
    void ComputeMass(MassData* massData, float density) const override;

    /// Makes the polygon the convex hull of points (any order, body coordinates, m). Points closer than
    /// 0.5 * linearSlop are welded into one. Fails (reports an error, returns false, leaves the shape
    /// unchanged) for count < 3 or > maxPolygonVertices, a non-finite coordinate, fewer than 3 distinct
    /// points, or collinear points (a hull of zero area).
    bool Set(const Vec2* points, int32_t count);

    /// Makes an axis-aligned box of half-widths hx, hy (m) centred on the body origin. Non-positive or
    /// non-finite half-widths are reported and leave the shape unchanged.
    void SetAsBox(float hx, float hy);

    /// Makes a box of half-widths hx, hy (m) centred at center (body coordinates, m), rotated by angle (rad).
    void SetAsBox(float hx, float hy, const Vec2& center, float angle);

    /// True when the polygon is convex and counter-clockwise (every vertex on the inner side of every edge).
    bool Validate() const;

    Vec2 m_centroid;                     ///< area centroid in body coordinates (m)
    Vec2 m_vertices[maxPolygonVertices]; ///< counter-clockwise vertices in body coordinates (m)
    Vec2 m_normals[maxPolygonVertices];  ///< outward unit normal of edge i -> i + 1
    int32_t m_count = 0;                 ///< number of vertices in use
};

} // namespace tumble
