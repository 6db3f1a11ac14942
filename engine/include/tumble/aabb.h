// Axis-aligned bounding boxes (the book's Section 8.3) and the ray-cast input and output shared by shapes,
// the dynamic tree and the world.
#pragma once

#include "tumble/math.h"

namespace tumble {

/// A ray from p1 towards p2, cast up to maxFraction of the way (maxFraction may exceed 1).
struct RayCastInput {
    Vec2 p1;                  ///< start of the ray (m)
    Vec2 p2;                  ///< a second point fixing the direction and the unit of fraction (m)
    float maxFraction = 1.0f; ///< how far along p1->p2 to look, in units of |p2 - p1|
};

/// Where a ray hit: the hit point is p1 + fraction * (p2 - p1); normal is the surface normal there.
struct RayCastOutput {
    Vec2 normal;
    float fraction = 0.0f;
};

/// An axis-aligned bounding box.
struct AABB {
    Vec2 lowerBound; ///< the lower-left corner (m)
    Vec2 upperBound; ///< the upper-right corner (m)

    /// True when the bounds are finite and not inverted.
    bool IsValid() const {
        const Vec2 d = upperBound - lowerBound;
        return d.x >= 0.0f && d.y >= 0.0f && lowerBound.IsValid() && upperBound.IsValid();
    }
    Vec2 GetCenter() const { return 0.5f * (lowerBound + upperBound); }
    /// Half-widths.
    Vec2 GetExtents() const { return 0.5f * (upperBound - lowerBound); }
    /// The perimeter: the cost measure of the dynamic tree (Section 8.4.2).
    float GetPerimeter() const { return 2.0f * ((upperBound.x - lowerBound.x) + (upperBound.y - lowerBound.y)); }
    /// Grows this box to contain another.
    void Combine(const AABB& aabb) {
        lowerBound = Min(lowerBound, aabb.lowerBound);
        upperBound = Max(upperBound, aabb.upperBound);
    }
    /// Becomes the smallest box containing both.
    void Combine(const AABB& aabb1, const AABB& aabb2) {
        lowerBound = Min(aabb1.lowerBound, aabb2.lowerBound);
        upperBound = Max(aabb1.upperBound, aabb2.upperBound);
    }
    /// True when aabb lies inside this box (touching the boundary counts as inside).
    bool Contains(const AABB& aabb) const {
        return lowerBound.x <= aabb.lowerBound.x && lowerBound.y <= aabb.lowerBound.y &&
               aabb.upperBound.x <= upperBound.x && aabb.upperBound.y <= upperBound.y;
    }
    /// Slab-method ray cast against the box. Returns false for a miss, a start inside the box, or a
    /// degenerate ray; on a hit writes the entry fraction and the normal of the face entered.
    bool RayCast(RayCastOutput* output, const RayCastInput& input) const;
};

/// True when the boxes overlap or touch (the book's Section 8.3 test: separated on neither axis).
inline bool TestOverlap(const AABB& a, const AABB& b) {
    const Vec2 d1 = b.lowerBound - a.upperBound;
    const Vec2 d2 = a.lowerBound - b.upperBound;
    if (d1.x > 0.0f || d1.y > 0.0f) return false;
    if (d2.x > 0.0f || d2.y > 0.0f) return false;
    return true;
}

} // namespace tumble
