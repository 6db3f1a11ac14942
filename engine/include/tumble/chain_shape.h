// A chain of segments, open or closed into a loop (the book's Section 6.4.4). Each segment is a child
// edge whose neighbours are its ghost vertices, so bodies slide across the joints without catching.
#pragma once

#include "tumble/edge_shape.h"

namespace tumble {

/// A polyline of m_count vertices with m_count - 1 child edges. A loop repeats its first vertex at the end.
/// The vertex array is owned by the chain (heap, allocated once at creation, never in the step).
class ChainShape : public Shape {
  public:
    ChainShape() {
        m_type = e_chain;
        m_radius = polygonRadius;
    }
    ~ChainShape() override;
    ChainShape(const ChainShape&) = delete;
    ChainShape& operator=(const ChainShape&) = delete;

    /// Frees the vertices; the chain becomes empty (no children).
    void Clear();

    /// Makes a closed loop through count >= 3 vertices (m). The ghost vertices wrap around. Fails (reports
    /// an error, returns false, leaves the chain unchanged) for too few points, non-finite coordinates,
    /// consecutive points closer than linearSlop (the last and first count as consecutive), or if the
    /// chain already holds vertices (call Clear first).
    bool CreateLoop(const Vec2* vertices, int32_t count);

    /// Makes an open chain through count >= 2 vertices (m); the same failures as CreateLoop (the first and
    /// last are not consecutive). Ghost vertices at the ends are set by SetPrevVertex / SetNextVertex. Two-sided
    /// (the book's chain).
    bool CreateChain(const Vec2* vertices, int32_t count);
    /// Box2D 2.4's chain: one-sided (each edge collides on its right side, so a chain wound clockwise is solid
    /// from above), with the ghost vertices before the first and after the last point given. Fails as
    /// CreateChain does, or for non-finite ghost vertices.
    bool CreateChain(const Vec2* vertices, int32_t count, const Vec2& prevVertex, const Vec2& nextVertex);

    /// A ghost vertex before the first one, to connect this chain to other geometry without ghost collisions.
    void SetPrevVertex(const Vec2& prevVertex);
    /// A ghost vertex after the last one.
    void SetNextVertex(const Vec2& nextVertex);

    /// Child edge index (0 .. GetChildCount() - 1) with its neighbours as ghost vertices, one-sided when the
    /// chain is.
    void GetChildEdge(EdgeShape* edge, int32_t index) const;

    Shape* Clone(BlockAllocator* allocator) const override;
    int32_t GetChildCount() const override { return m_count > 0 ? m_count - 1 : 0; }
    /// Always false: a chain contains no area.
    bool TestPoint(const Transform& xf, const Vec2& p) const override;
    bool RayCast(RayCastOutput* output, const RayCastInput& input, const Transform& transform,
                 int32_t childIndex) const override;
    void ComputeAABB(AABB* aabb, const Transform& xf, int32_t childIndex) const override;
    /// Zero mass and inertia, centre at the body origin.
    void ComputeMass(MassData* massData, float density) const override;

    Vec2* m_vertices = nullptr;   ///< the vertices (m); a loop's last equals its first
    int32_t m_count = 0;          ///< number of vertices in m_vertices
    Vec2 m_prevVertex;            ///< ghost before the first vertex (m)
    Vec2 m_nextVertex;            ///< ghost after the last vertex (m)
    bool m_hasPrevVertex = false; ///< whether m_prevVertex is set
    bool m_hasNextVertex = false; ///< whether m_nextVertex is set
    /// Whether the child edges are one-sided (Box2D 2.4's chains and loops are; the book's are not). Set by the
    /// four-argument CreateChain; set it by hand after CreateLoop for a 2.4 one-sided loop.
    bool m_oneSided = false;

  private:
    bool Create(const char* call, const Vec2* vertices, int32_t count, bool loop);
};

} // namespace tumble
