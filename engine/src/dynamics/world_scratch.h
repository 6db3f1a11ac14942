// The world's per-step working memory: the awake set built from the islands, the solver's contiguous arrays and
// the colours. The buffers keep their capacity from step to step, so a warmed-up world's Step allocates nothing
// from the heap.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "../solver/body_state.h"
#include "../solver/constraint_graph.h"
#include "../solver/contact_constraint.h"
#include "../solver/contact_solver_wide.h"

namespace tumble {

class Body;
class Contact;
class Joint;

/// One island of the step: ranges into the step's arrays. Islands decide sleep: an island sleeps as a whole.
struct IslandRange {
    int32_t bodyBegin = 0;
    int32_t bodyCount = 0;
};

/// A contact met by the island search before one of its (awake) bodies was: that side's solver index is read once
/// the search is over. Only speculative contacts can be met so, since touching ones bring their bodies along.
struct ContactFixup {
    int32_t constraint = 0;
    bool sideB = false; ///< which side is missing
};
using ContactIndexFixup = ContactFixup;

/// One colour's packed contacts: a range of the wide arrays.
struct ColourRange {
    int32_t begin = 0;
    int32_t count = 0;
};

struct WorldScratch {
    std::vector<Body*> bodies;      // awake non-static bodies in island order: a body's solver index is its position
    std::vector<BodyState> states;  // parallel to bodies
    std::vector<BodySim> sims;      // parallel to bodies
    std::vector<Contact*> contacts; // touching, enabled, non-sensor contacts of the awake set
    std::vector<ContactConstraint> constraints;   // parallel to contacts
    std::vector<ContactIndexFixup> contactFixups; // contacts whose other body the search had not reached
    std::vector<Joint*> joints;                   // joints of the awake set
    std::vector<IslandRange> islands;
    std::vector<Body*> stack; // the depth-first search of the island builder

    ConstraintGraph graph;
    ColourRange colours[ConstraintGraph::colorCount];
    std::vector<WideContact<simd::FloatW>> wide;
    std::vector<WideContact<simd::FloatWPortable>> widePortable; // when the portable lanes are chosen

    std::vector<int32_t> fastBodies;   // solver indices of fast non-bullet bodies (continuous collision)
    std::vector<int32_t> bulletBodies; // solver indices of fast bullets
};

} // namespace tumble
