// Section 2.1: rotation, orientation and angle.
#include "tumble/classic/vectors.h"

#include <cmath>

#include "tumble/error.h"

namespace tumble::classic {

Vec2 Rotate(Vec2 u, float beta) {
    if (!u.IsValid() || !IsValid(beta)) {
        TUMBLE_ERROR("classic::Rotate", "non-finite input u = (%g, %g), beta = %g", static_cast<double>(u.x),
                     static_cast<double>(u.y), static_cast<double>(beta));
        return u;
    }
    const float c = std::cos(beta);
    const float s = std::sin(beta);
    return {u.x * c - u.y * s, u.x * s + u.y * c};
}

float Orientation(Vec2 v) {
    if (!v.IsValid()) {
        TUMBLE_ERROR("classic::Orientation", "non-finite vector (%g, %g)", static_cast<double>(v.x),
                     static_cast<double>(v.y));
        return 0.0f;
    }
    return std::atan2(v.y, v.x); // atan2(0, 0) is 0
}

float Angle(Vec2 u, Vec2 v) {
    const float lengths = u.Length() * v.Length();
    if (!u.IsValid() || !v.IsValid() || !(lengths > 0.0f) || !IsValid(lengths)) {
        TUMBLE_ERROR("classic::Angle", "a vector has no direction: u = (%g, %g), v = (%g, %g)",
                     static_cast<double>(u.x), static_cast<double>(u.y), static_cast<double>(v.x),
                     static_cast<double>(v.y));
        return 0.0f;
    }
    // Rounding can push the cosine a hair past 1 for parallel vectors; acos would then return NaN.
    const float cosine = Clamp(Dot(u, v) / lengths, -1.0f, 1.0f);
    return std::acos(cosine);
}

} // namespace tumble::classic
