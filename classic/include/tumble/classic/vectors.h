// Vectors and angles by hand (Section 2.1): rotation with sine and cosine, orientation with atan2, and the
// angle between two vectors from the dot product.
#pragma once

#include "tumble/math.h"

namespace tumble::classic {

/// u rotated anticlockwise by beta radians: (ux cos b - uy sin b, ux sin b + uy cos b). No atan needed.
/// A non-finite u or beta is reported and u is returned unchanged.
Vec2 Rotate(Vec2 u, float beta);

/// The direction of v in radians, atan2(vy, vx), in (-pi, pi]. The zero vector has orientation 0.
/// A non-finite v is reported and 0 is returned.
float Orientation(Vec2 v);

/// The unsigned angle between u and v in radians, acos(u.v / (|u||v|)), in [0, pi]. The cosine is clamped
/// to [-1, 1] so rounding never makes NaN. A zero or non-finite vector has no direction: it is reported
/// and 0 is returned.
float Angle(Vec2 u, Vec2 v);

} // namespace tumble::classic
