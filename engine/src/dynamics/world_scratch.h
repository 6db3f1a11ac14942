// The world's per-step working memory: the island lists and the solver's contiguous arrays. The buffers keep
// their capacity from step to step, so a warmed-up world's Step allocates nothing from the heap.
#pragma once

#include <cstdint>
#include <vector>

#include "contact_solver.h"
#include "tumble/time_step.h"

namespace tumble {

class Body;
class Contact;
class Joint;

/// One island: ranges into the step's arrays. Islands are built one after the other into the same arrays, so the
/// whole step's bodies and constraints are contiguous (ready for batching across islands later).
struct IslandRange {
    int32_t bodyBegin = 0;
    int32_t bodyCount = 0;
    int32_t contactBegin = 0;
    int32_t contactCount = 0;
    int32_t jointBegin = 0;
    int32_t jointCount = 0;
};

struct WorldScratch {
    std::vector<Body*> bodies;      // in island order; a static body appears once per island it touches
    std::vector<SolverBody> states; // parallel to bodies: the solver's hot state
    std::vector<Contact*> contacts; // touching, enabled, non-sensor contacts in island order
    std::vector<ContactVelocityConstraint> velocityConstraints; // parallel to contacts
    std::vector<ContactPositionConstraint> positionConstraints; // parallel to contacts
    std::vector<Joint*> joints;
    std::vector<IslandRange> islands;
    std::vector<Body*> stack; // the depth-first search of the island builder
};

} // namespace tumble
