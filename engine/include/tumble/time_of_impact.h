// Time of impact of two moving shapes over their sweeps (the book's Section 8.1, continuous collision):
// conservative advancement with separating-axis root finding, the basis of the solver's sub-stepping.
#pragma once

#include <cstdint>

#include "tumble/collision_statistics.h"
#include "tumble/distance.h"
#include "tumble/sweep.h"

namespace tumble {

/// The input of TimeOfImpact: two shapes moving along their sweeps over [0, tMax].
struct TOIInput {
    DistanceProxy proxyA;
    DistanceProxy proxyB;
    Sweep sweepA;
    Sweep sweepB;
    float tMax = 1.0f; ///< the sweep interval is [0, tMax], tMax in [0, 1]
};

/// The result of TimeOfImpact.
struct TOIOutput {
    enum State {
        e_unknown,    ///< not computed
        e_failed,     ///< gave up (iteration cap or numerical trouble); nothing touches before t
        e_overlapped, ///< already deeper than the target at the start; t = 0
        e_touching,   ///< reached the target separation at t
        e_separated   ///< never within the target separation before tMax; t = tMax
    };
    State state = e_unknown;
    float t = 0.0f;         ///< the time of impact, in [0, tMax]
    int32_t iterations = 0; ///< outer (advancement) iterations used
};

/// The most advancement iterations, and the most root-finder iterations per advancement.
inline constexpr int32_t maxTOIIterations = 20;
inline constexpr int32_t maxTOIRootIterations = 50;

/// Finds the first time in [0, tMax] at which the shapes come within the target separation
/// max(linearSlop, totalRadius - 3 * linearSlop) of their cores (to within linearSlop / 4). Local
/// separating-axis root finding as in Box2D; when the sweeps rotate, a "never touch" verdict is only trusted
/// after conservative advancement (bounded point speeds) confirms it, so a spinning shape cannot pass through
/// the other unseen. Allocates nothing; never loops forever (the caps above; e_failed when reached).
/// Counts the call, and the Distance calls it makes, into *statistics when given.
void TimeOfImpact(TOIOutput* output, const TOIInput* input, CollisionStatistics* statistics = nullptr);

} // namespace tumble
