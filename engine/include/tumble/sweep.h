// The motion of a body over one time step, for time of impact (Section 8.1's continuous collision).
#pragma once

#include "tumble/math.h"

namespace tumble {

/// How a body moves during a step: its centre of mass goes from c0 to c, its angle from a0 to a,
/// linearly in the fraction alpha of the step. The centre of mass sits at localCenter in body coordinates,
/// which may differ from the body origin that the transform describes.
struct Sweep {
    Vec2 localCenter; ///< centre of mass in body coordinates (m)
    Vec2 c0;          ///< world centre of mass at time alpha0 (m)
    Vec2 c;           ///< world centre of mass at the end of the step (m)
    float a0 = 0.0f;  ///< angle at time alpha0 (rad)
    float a = 0.0f;   ///< angle at the end of the step (rad)
    /// The fraction of the step that c0 and a0 belong to, in [0, 1).
    float alpha0 = 0.0f;

    /// The transform at fraction beta of the step, in [0, 1]; beta = 0 is the start.
    void GetTransform(Transform* xf, float beta) const {
        xf->p = (1.0f - beta) * c0 + beta * c;
        const float angle = (1.0f - beta) * a0 + beta * a;
        xf->q.Set(angle);
        // Move from the centre of mass back to the body origin.
        xf->p -= Mul(xf->q, localCenter);
    }

    /// Moves the start of the sweep forward to fraction alpha (alpha0 <= alpha < 1), keeping the end.
    void Advance(float alpha) {
        if (!(alpha0 < 1.0f)) return;
        const float beta = (alpha - alpha0) / (1.0f - alpha0);
        c0 += beta * (c - c0);
        a0 += beta * (a - a0);
        alpha0 = alpha;
    }

    /// Wraps a0 into [0, 2 pi) and shifts a by the same whole turns, so that angles stay small and keep
    /// their float precision over a long run.
    void Normalize() {
        constexpr float twoPi = 2.0f * pi;
        const float d = twoPi * std::floor(a0 / twoPi);
        a0 -= d;
        a -= d;
    }
};

} // namespace tumble
