#include "tumble/aabb.h"

#include <limits>

namespace tumble {

bool AABB::RayCast(RayCastOutput* output, const RayCastInput& input) const {
    const float maxFloat = std::numeric_limits<float>::max();
    float tmin = -maxFloat;
    float tmax = maxFloat;

    const Vec2 p = input.p1;
    const Vec2 d = input.p2 - input.p1;
    if (!p.IsValid() || !d.IsValid() || !tumble::IsValid(input.maxFraction)) return false;
    const Vec2 absD = Abs(d);
    Vec2 normal;

    for (int i = 0; i < 2; ++i) {
        const float lower = lowerBound(i);
        const float upper = upperBound(i);
        if (absD(i) < std::numeric_limits<float>::epsilon()) {
            // Parallel to this slab: a miss unless the start lies between its planes.
            if (p(i) < lower || upper < p(i)) return false;
        } else {
            const float invD = 1.0f / d(i);
            float t1 = (lower - p(i)) * invD;
            float t2 = (upper - p(i)) * invD;
            // The sign of the normal of the plane the ray enters through.
            float s = -1.0f;
            if (t1 > t2) {
                Swap(t1, t2);
                s = 1.0f;
            }
            if (t1 > tmin) {
                normal.SetZero();
                normal(i) = s;
                tmin = t1;
            }
            tmax = Min(tmax, t2);
            if (tmin > tmax) return false;
        }
    }

    // Starting inside the box, or the hit lies beyond the reach of the ray.
    if (tmin < 0.0f || input.maxFraction < tmin) return false;
    output->fraction = tmin;
    output->normal = normal;
    return true;
}

} // namespace tumble
