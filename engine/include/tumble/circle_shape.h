// A solid circle (the book's Section 6.4.1).
#pragma once

#include "tumble/shape.h"

namespace tumble {

/// A solid circle of radius m_radius centred at m_p.
class CircleShape : public Shape {
  public:
    CircleShape() {
        m_type = e_circle;
        m_radius = 0.0f;
    }

    Shape* Clone(BlockAllocator* allocator) const override;
    int32_t GetChildCount() const override { return 1; }
    bool TestPoint(const Transform& xf, const Vec2& p) const override;
    bool RayCast(RayCastOutput* output, const RayCastInput& input, const Transform& transform,
                 int32_t childIndex) const override;
    void ComputeAABB(AABB* aabb, const Transform& xf, int32_t childIndex) const override;
    void ComputeMass(MassData* massData, float density) const override;

    /// The centre in body coordinates (m).
    Vec2 m_p;
};

} // namespace tumble
