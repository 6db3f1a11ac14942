// Soft constraints for the soft step (spec/solver.md; Erin Catto's "Solver2D" study): a constraint row made a
// damped spring of natural frequency `hertz` and damping ratio `zeta`, written as three coefficients that the
// solve loop applies to a rigid row:
//   omega = 2 pi hertz, a1 = 2 zeta + h omega, a2 = h omega a1, a3 = 1 / (1 + a2)
//   biasRate = omega / a1, massScale = a2 a3, impulseScale = a3
// and the row's incremental impulse becomes
//   impulse = -m (massScale (Cdot + biasRate C)) - impulseScale * accumulated
// (m the row's effective mass). hertz = 0 is the rigid row: biasRate 0, massScale 1, impulseScale 0.
#pragma once

#include "tumble/math.h"

namespace tumble {

struct Softness {
    float biasRate = 0.0f;     ///< (1/s)
    float massScale = 1.0f;    ///< (1)
    float impulseScale = 0.0f; ///< (1)
};

/// The softness of a spring of `hertz` (Hz) and damping ratio `zeta` over a substep h (s).
inline Softness MakeSoft(float hertz, float zeta, float h) {
    if (hertz == 0.0f) return Softness{};
    const float omega = 2.0f * pi * hertz;
    const float a1 = 2.0f * zeta + h * omega;
    const float a2 = h * omega * a1;
    const float a3 = 1.0f / (1.0f + a2);
    return Softness{omega / a1, a2 * a3, a3};
}

} // namespace tumble
