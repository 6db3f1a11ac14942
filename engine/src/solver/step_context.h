// What one World::Step hands to every solver stage (spec/solver.md "The step"): the step and substep durations,
// the softness of rigid rows, and the awake bodies' state arrays. Contacts and joints work only on these.
#pragma once

#include <cstdint>

#include "body_state.h"
#include "softness.h"
#include "tumble/math.h"

namespace tumble {

class Body;

struct StepContext {
    float dt = 0.0f;          ///< the whole step (s)
    float inv_dt = 0.0f;      ///< 1 / dt, 0 when dt is 0 (1/s)
    float h = 0.0f;           ///< one substep: dt / subStepCount (s)
    float inv_h = 0.0f;       ///< 1 / h (1/s)
    int32_t subStepCount = 1; ///< substeps of this step (>= 1)
    float dtRatio = 1.0f;     ///< dt / previous dt: rescales warm-start impulses when the step changes
    bool enableWarmStarting = true;

    Softness jointSoftness;           ///< rigid joint rows (joint hertz 60, damping ratio 2 by default)
    Softness contactSoftness;         ///< contacts between two movable bodies
    Softness staticSoftness;          ///< contacts against a static body (stiffer: twice the hertz)
    float maxContactPushSpeed = 3.0f; ///< the fastest a contact pushes overlapping bodies apart (m/s)
    float maxLinearSpeed = 0.0f;      ///< velocity cap, maxTranslation / dt (m/s)

    BodyState* states = nullptr; ///< awake bodies, indexed by solver index
    BodySim* sims = nullptr;     ///< parallel to states
    int32_t bodyCount = 0;
};

/// What a joint's Prepare needs of one of its bodies: its solver index (-1 when it has no state: static, or
/// asleep while its partner is awake) and its mass and frame at the start of the step.
struct SolverBodyRef {
    int32_t index = -1;
    float invMass = 0.0f;
    float invI = 0.0f;
    Vec2 center;        ///< centre of mass, world (m)
    Rot q;              ///< rotation at the start of the step
    Vec2 localCenter;   ///< centre of mass, body coordinates (m)
    float angle = 0.0f; ///< sweep angle at the start of the step (rad)
};

/// Reads a body's solver reference (valid from the start of the step's solve until it ends).
SolverBodyRef GetSolverBodyRef(const Body* body);

/// The state array entry of a solver index, or `fallback` (which the caller keeps at identityBodyState) for -1.
inline BodyState* StateOf(StepContext* context, int32_t index, BodyState* fallback) {
    return index >= 0 ? context->states + index : fallback;
}

} // namespace tumble
