// Section 2.4: stick relaxation and Gauss-Seidel over many sticks.
#include "tumble/classic/relaxation.h"

#include <cmath>

#include "tumble/error.h"

namespace tumble::classic {

float StickRelax(Vec2& a, Vec2& b, float length) {
    return StickRelax(a, b, length, 1.0f, 1.0f);
}

float StickRelax(Vec2& a, Vec2& b, float length, float massA, float massB) {
    if (!a.IsValid() || !b.IsValid() || !IsValid(length) || !IsValid(massA) || !IsValid(massB)) {
        TUMBLE_ERROR("classic::StickRelax", "non-finite input");
        return 0.0f;
    }
    if (!(massA > 0.0f) || !(massB > 0.0f)) {
        TUMBLE_ERROR("classic::StickRelax", "masses %g, %g must be > 0; using 1", static_cast<double>(massA),
                     static_cast<double>(massB));
        massA = massB = 1.0f;
    }
    Vec2 axis = b - a;
    const float current = axis.Normalize();
    const float error = current - length;
    if (current == 0.0f) return error; // coincident ends: no direction to push along
    // Each end takes a share of the error inversely proportional to its mass (1/2 each for equal masses).
    const float shareA = massB / (massA + massB);
    a += (shareA * error) * axis;
    b -= ((1.0f - shareA) * error) * axis;
    return error;
}

namespace {
bool InRange(const Stick& s, std::size_t count) {
    return s.a >= 0 && s.b >= 0 && static_cast<std::size_t>(s.a) < count && static_cast<std::size_t>(s.b) < count;
}
} // namespace

float MaxStickError(std::span<const Vec2> points, std::span<const Stick> sticks) {
    float worst = 0.0f;
    for (const Stick& s : sticks) {
        if (!InRange(s, points.size())) continue;
        const float error = std::fabs(
            Distance(points[static_cast<std::size_t>(s.a)], points[static_cast<std::size_t>(s.b)]) - s.length);
        worst = Max(worst, error);
    }
    return worst;
}

float GaussSeidelRelax(std::span<Vec2> points, std::span<const Stick> sticks, int iterations) {
    for (const Stick& s : sticks) {
        if (!InRange(s, points.size())) {
            TUMBLE_ERROR("classic::GaussSeidelRelax", "stick (%d, %d) outside %zu points; skipped", s.a, s.b,
                         points.size());
        }
    }
    for (int i = 0; i < iterations; ++i) {
        // Gauss-Seidel: each stick sees the points as the sticks before it in this pass left them.
        for (const Stick& s : sticks) {
            if (!InRange(s, points.size())) continue;
            StickRelax(points[static_cast<std::size_t>(s.a)], points[static_cast<std::size_t>(s.b)], s.length);
        }
    }
    return MaxStickError(points, sticks);
}

} // namespace tumble::classic
