// Relaxation by hand (Section 2.4): a stick of fixed length between two points is satisfied by moving each end
// half the error along the stick; many sticks sharing points are relaxed one after another, repeatedly
// (Gauss-Seidel). Few iterations behave like springs, many like rigid sticks.
#pragma once

#include <span>

#include "tumble/math.h"

namespace tumble::classic {

/// Moves a and b along the line between them, each by half the error, so that |b - a| becomes length.
/// Returns the error |b - a| - length before the move (positive when stretched). Coincident points have no
/// direction and are left alone (returns -length). Non-finite input is reported and nothing moves.
float StickRelax(Vec2& a, Vec2& b, float length);

/// The mass-weighted form (Exercise 4.1): each end moves in proportion to the other's mass, so a heavier
/// end moves less; equal masses give StickRelax above. Masses <= 0 are reported and treated as 1.
float StickRelax(Vec2& a, Vec2& b, float length, float massA, float massB);

/// A stick between two points of a point array.
struct Stick {
    int a = 0;           ///< index of one end
    int b = 0;           ///< index of the other end
    float length = 0.0f; ///< rest length
};

/// The largest |(|p[b] - p[a]| - length)| over the sticks. Out-of-range indices are skipped.
float MaxStickError(std::span<const Vec2> points, std::span<const Stick> sticks);

/// Gauss-Seidel relaxation: `iterations` passes, each relaxing every stick in order with StickRelax.
/// Returns MaxStickError afterwards. Sticks with an index outside `points` are reported and skipped.
float GaussSeidelRelax(std::span<Vec2> points, std::span<const Stick> sticks, int iterations);

} // namespace tumble::classic
