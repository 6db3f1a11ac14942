// Counters of the distance (GJK) and time-of-impact queries, Box2D 2.4's b2_gjkCalls ... b2_toiRootMaxIters,
// which the 2.4 testbed prints. Box2D keeps them in globals; Tumble keeps one set per world
// (World::GetStatistics), and a query counts only into the set it is handed, so worlds on several threads never
// share them.
#pragma once

#include <cstdint>

namespace tumble {

/// What the queries of a world did since it was created or last reset (World::ResetStatistics).
struct CollisionStatistics {
    int32_t gjkCalls = 0;        ///< Distance calls (b2_gjkCalls)
    int32_t gjkIters = 0;        ///< GJK iterations, all calls together (b2_gjkIters)
    int32_t gjkMaxIters = 0;     ///< the most GJK iterations of one call (b2_gjkMaxIters)
    int32_t toiCalls = 0;        ///< TimeOfImpact calls (b2_toiCalls)
    int32_t toiIters = 0;        ///< advancement iterations, all calls together (b2_toiIters)
    int32_t toiMaxIters = 0;     ///< the most advancement iterations of one call (b2_toiMaxIters)
    int32_t toiRootIters = 0;    ///< root-finder iterations, all calls together (b2_toiRootIters)
    int32_t toiRootMaxIters = 0; ///< the most root-finder iterations of one root search (b2_toiRootMaxIters)
};

} // namespace tumble
