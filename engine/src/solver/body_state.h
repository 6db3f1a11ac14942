// The solver's view of the awake bodies (spec/solver.md "Data"): a hot 32-byte BodyState that every constraint
// reads and writes in the substep loops, and a cold BodySim with what the step needs once (masses, forces, the
// transform at the start of the step). Both live in arrays indexed by a body's solver index, rebuilt each step
// for the awake bodies only: static bodies have no state (constraints see them as the identity state).
#pragma once

#include <cstdint>

#include "tumble/math.h"

namespace tumble {

class Body;

/// BodyState::flags.
enum BodyStateFlags : uint32_t {
    e_stateDynamic = 0x1,   ///< a dynamic body (constraints may write its velocity)
    e_stateKinematic = 0x2, ///< a kinematic body (moves by its velocity only)
    e_stateBullet = 0x4,    ///< continuous collision against dynamic bodies too
    e_stateFast = 0x8,      ///< moved far enough this step to need continuous collision
};

/// The hot state of one awake body during a step. Positions are not kept here: dp and dq are the motion of the
/// centre of mass since the start of the step, so that constraints measure their current error from the base
/// geometry computed once in Prepare (anchors relative to the centres of mass), without rebuilding transforms.
struct alignas(32) BodyState {
    Vec2 v;             ///< linear velocity of the centre of mass (m/s)
    float w = 0.0f;     ///< angular velocity (rad/s)
    uint32_t flags = 0; ///< BodyStateFlags
    Vec2 dp;            ///< translation of the centre of mass since the start of the step (m)
    Rot dq;             ///< rotation since the start of the step (identity at the start)
};
static_assert(sizeof(BodyState) == 32, "BodyState is the solver's hot state: two per cache line");

/// The state constraints see for a body that has none (static, asleep): at rest, never moved.
inline constexpr BodyState identityBodyState{};

/// The cold data of one awake body for one step.
struct BodySim {
    Transform xf0;                    ///< body origin transform at the start of the step
    Vec2 center0;                     ///< centre of mass at the start of the step (world, m)
    Vec2 localCenter;                 ///< centre of mass in body coordinates (m)
    float angle0 = 0.0f;              ///< the sweep angle at the start of the step (rad)
    float angleSum = 0.0f;            ///< sum of h * w over the substeps: picks the turn count of the final angle (rad)
    float invMass = 0.0f;             ///< 1 / mass, 0 for kinematic bodies (1/kg)
    float invI = 0.0f;                ///< 1 / rotational inertia about the centre of mass (1/(kg m^2))
    float minExtent = 0.0f;           ///< the smallest half-size of the body's shapes, for continuous collision (m)
    float maxExtent = 0.0f;           ///< the largest distance of a shape point from the centre of mass (m)
    Vec2 deltaV;                      ///< velocity change per substep from gravity and forces (m/s)
    float deltaW = 0.0f;              ///< angular velocity change per substep from torques (rad/s)
    float linearDampingFactor = 1.0f; ///< 1 / (1 + h linearDamping)
    float angularDampingFactor = 1.0f; ///< 1 / (1 + h angularDamping)
    Body* body = nullptr;
};

} // namespace tumble
