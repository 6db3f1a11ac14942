// The per-step profile of World::Step (Sections 6.5.4-6.5.5). The solver's own data (the step's durations, body
// states, constraints) is internal: engine/src/solver/.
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
    float islands = 0.0f;             ///< finding the awake set and preparing its contacts (ms)
    float prepare = 0.0f;             ///< body states, joint constraints, colours, SIMD lanes (ms)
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

} // namespace tumble
