// The data of one time step (Sections 6.5.4-6.5.5): the step's durations and iteration counts, and the per-step
// profile. The solver's own state (body states, constraints) is internal: engine/src/solver/.
#pragma once

#include <cstdint>

#include "tumble/math.h"

namespace tumble {

/// Wall-clock timings of the last World::Step, in milliseconds.
struct Profile {
    float step = 0.0f;          ///< the whole step (ms)
    float collide = 0.0f;       ///< narrow phase: contact updates (ms)
    float solve = 0.0f;         ///< islands, velocity and position phases (ms)
    float solveInit = 0.0f;     ///< building constraints and warm starting (ms); this breakdown leaves out lone bodies
    float solveVelocity = 0.0f; ///< velocity iterations (ms)
    float solvePosition = 0.0f; ///< position iterations (ms)
    float broadphase = 0.0f;    ///< moving proxies and finding new pairs (ms)
    float solveTOI = 0.0f;      ///< continuous collision (ms)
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

} // namespace tumble
