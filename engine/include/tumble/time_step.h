// The data one time step hands to the solver (Sections 6.5.4-6.5.5): the step's durations and iteration counts,
// the per-step profile, and the contiguous body-state array that contacts and joints solve on.
#pragma once

#include <cstdint>

#include "tumble/math.h"

namespace tumble {

/// Wall-clock timings of the last World::Step, in milliseconds. The solver's stages are those of the soft step
/// (docs/dynamics.md); the per-substep ones are summed over the substeps.
struct Profile {
    float step = 0.0f;                ///< the whole step (ms)
    float collide = 0.0f;             ///< narrow phase: contact updates (ms)
    float solve = 0.0f;               ///< everything after the narrow phase: the stages below (ms)
    float islands = 0.0f;             ///< finding the awake set (ms)
    float prepare = 0.0f;             ///< body states, contact and joint constraints, colours (ms)
    float integrateVelocities = 0.0f; ///< gravity, forces and damping (ms)
    float warmStart = 0.0f;           ///< applying the accumulated impulses (ms)
    float solveConstraints = 0.0f;    ///< the solve with bias (ms)
    float integratePositions = 0.0f;  ///< (ms)
    float relax = 0.0f;               ///< the solve without bias (ms)
    float restitution = 0.0f;         ///< (ms)
    float storeImpulses = 0.0f;       ///< impulses back to the manifolds for warm starting (ms)
    float finalize = 0.0f;            ///< transforms, PostSolve, sleep (ms)
    float continuous = 0.0f;          ///< continuous collision (ms)
    float broadphase = 0.0f;          ///< moving proxies and finding new pairs (ms)
};

/// One step's parameters.
struct TimeStep {
    float dt = 0.0f;      ///< the time step (s)
    float inv_dt = 0.0f;  ///< 1 / dt, or 0 when dt is 0 (1/s)
    float dtRatio = 1.0f; ///< dt * the previous step's inv_dt: rescales warm-start impulses when dt changes
    int32_t velocityIterations = 8;
    int32_t positionIterations = 3;
    bool warmStarting = true;
};

/// The hot state of one body in the solver: the contact and joint solvers read and write only these, in one
/// contiguous array per step, never the Body objects (STYLE.md point 1). 32 bytes: two fit a cache line.
/// Positions are of the centre of mass, as in the book's Section 6.5.4.
struct SolverBody {
    Vec2 v;               ///< linear velocity of the centre of mass (m/s)
    float w = 0.0f;       ///< angular velocity (rad/s)
    float invMass = 0.0f; ///< 1 / mass, 0 for static and kinematic bodies (1/kg)
    Vec2 c;               ///< world position of the centre of mass (m)
    float a = 0.0f;       ///< angle (rad)
    float invI = 0.0f;    ///< 1 / rotational inertia about the centre of mass (1/(kg m^2))
};
static_assert(sizeof(SolverBody) == 32, "SolverBody is the solver's hot state: keep it at 32 bytes");

/// What joints are given in their solver hooks: the step and the body states, indexed by the solver indices
/// the island builder gave the joint's bodies (Joint::m_indexA, m_indexB).
struct SolverData {
    TimeStep step;
    SolverBody* bodies = nullptr;
};

} // namespace tumble
