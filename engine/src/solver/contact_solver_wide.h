// The contact solver on SIMD lanes (spec/solver.md "SIMD"): the contacts of one graph colour share no dynamic
// body, so W of them are solved at once, one per lane, and their bodies' states are gathered into wide registers
// and scattered back without conflicts. The arithmetic is contact_solver.cpp's, operation for operation; an
// empty lane has zero masses and points at the identity state, so it computes zeros and writes nothing.
#pragma once

#include <cstdint>
#include <vector>

#include "body_state.h"
#include "contact_constraint.h"
#include "simd.h"
#include "step_context.h"

namespace tumble {

/// One point of W lanes' constraints.
template <typename W>
struct WidePoint {
    W anchorAx, anchorAy, anchorBx, anchorBy;
    W baseSeparation;
    W relativeVelocity;
    W normalImpulse, tangentImpulse;
    W totalNormalImpulse, totalTangentImpulse;
    W normalMass, tangentMass;
};

/// W contact constraints, one per lane. indexA/indexB -1: no state (static body, or an empty lane).
template <typename W>
struct alignas(64) WideContact {
    int32_t indexA[W::width];
    int32_t indexB[W::width];
    W invMassA, invIA, invMassB, invIB;
    W normalX, normalY;
    W friction, tangentSpeed, restitution;
    W restitutionThreshold; ///< minus the approach speed below which a lane does not bounce (m/s)
    W biasRate, massScale, impulseScale;
    WidePoint<W> points[2];
};

/// The solver stages on packed lanes. Write packs W prepared constraints, ReadLane gives one's impulses back.
template <typename W>
struct WideContactSolver {
    static int32_t WideCount(int32_t count) { return (count + W::width - 1) / W::width; }
    /// Packs W prepared constraints, one per lane, into `out`, a register at a time (`out` is written whole, in
    /// order). An empty lane is a default ContactConstraint: no body, no mass, no impulse.
    static void Write(const ContactConstraint* constraints, WideContact<W>* out);
    /// The impulses of lane `lane` of a packed constraint.
    static ContactImpulses ReadLane(const WideContact<W>& in, int lane);
    static void WarmStart(StepContext* context, WideContact<W>* contacts, int32_t wideCount);
    static void Solve(StepContext* context, WideContact<W>* contacts, int32_t wideCount, bool useBias);
    static void Restitution(StepContext* context, WideContact<W>* contacts, int32_t wideCount);
};

extern template struct WideContactSolver<simd::FloatW>;
#if !TUMBLE_SIMD_IS_PORTABLE
extern template struct WideContactSolver<simd::FloatWPortable>;
#endif

} // namespace tumble
