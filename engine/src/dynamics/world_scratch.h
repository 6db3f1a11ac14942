// The world's per-step working memory: the island lists and the solver's contiguous arrays. The buffers keep
// their capacity from step to step, so a warmed-up world's Step allocates nothing from the heap.
#pragma once

#include <cstdint>
#include <vector>

#include "../joints/revolute_pins.h"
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

/// A contact that can have a time-of-impact event this step (a dynamic body against a static or kinematic one, or
/// a bullet's contact), with the version of its cached time of impact.
struct TOICandidate {
    Contact* contact = nullptr;
    uint32_t version = 0; // bumped when the contact's time of impact must be recomputed
    bool dirty = false;   // queued for recomputation after the current event
};

/// An entry of the time-of-impact min-heap; stale when its version is not the candidate's.
struct TOIEvent {
    float alpha = 1.0f;
    int32_t candidate = 0;
    uint32_t version = 0;
};

struct WorldScratch {
    std::vector<Body*> bodies;      // in island order; a static body appears once per island it touches
    std::vector<SolverBody> states; // parallel to bodies: the solver's hot state
    std::vector<Contact*> contacts; // touching, enabled, non-sensor contacts in island order
    std::vector<ContactVelocityConstraint> velocityConstraints; // parallel to contacts
    std::vector<ContactPositionConstraint> positionConstraints; // parallel to contacts
    std::vector<Joint*> joints;
    // The island being solved, its joints split: pins packed into rows, the rest through their virtual hooks.
    std::vector<Joint*> pinJoints;
    std::vector<RevolutePinRow> pinRows;
    std::vector<RevolutePinPositionRow> pinPositionRows;
    std::vector<Joint*> otherJoints;
    std::vector<IslandRange> islands;
    std::vector<Body*> stack;                // the depth-first search of the island builder
    std::vector<TOICandidate> toiCandidates; // the contacts that can have an event, in contact-list order
    std::vector<TOIEvent> toiHeap;           // min-heap of their times of impact (earliest, then lowest index)
    std::vector<int32_t> toiDirty;           // candidates to recompute after an event
};

} // namespace tumble
