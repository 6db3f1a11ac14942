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
#include "../threads/stage_runner.h"
#include "tumble/collision.h"
#include "tumble/collision_statistics.h"

namespace tumble {

class Body;
class Contact;
class Joint;

/// Makes room for n elements, growing geometrically: a scratch buffer sized to a count each step stops allocating
/// once the count stops reaching new highs by more than it has grown.
template <typename T>
void ReserveScratch(std::vector<T>* v, std::size_t n) {
    if (v->capacity() < n) v->reserve(n > 2 * v->capacity() ? n : 2 * v->capacity());
}

/// A contact of the awake set with a body that was asleep when the step began (it may be woken by this step's
/// contacts and joints): its solver indices are known once the awake set is.
struct ContactFixup {
    int32_t constraint = 0;
};

/// The solver indices of a contact's bodies (-1: static, or asleep and not woken).
struct ContactEnds {
    int32_t indexA = -1;
    int32_t indexB = -1;
};

/// One colour's packed contacts: a range of the wide arrays.
struct ColourRange {
    int32_t begin = 0;
    int32_t count = 0;
};

struct WorldScratch {
    std::vector<Body*> bodies;               // awake non-static bodies: a body's solver index is its position
    std::vector<BodyState> states;           // parallel to bodies
    std::vector<BodySim> sims;               // parallel to bodies
    std::vector<ContactSide> contactSides;   // parallel to bodies: what the contacts' preparation reads of each
    std::vector<Contact*> contacts;          // enabled, non-sensor contacts with solver points of the awake set
    std::vector<ContactEnds> contactEnds;    // parallel to contacts
    std::vector<ContactFixup> contactFixups; // contacts with a body asleep as the step began
    std::vector<Joint*> joints;              // joints of the awake set
    std::vector<Joint*> anchoredJoints;      // those held by a static body, while the list is made
    // Islands, for sleep: a union-find forest over solver indices (an island sleeps as a whole).
    std::vector<int32_t> islandParent;
    std::vector<int32_t> islandSize;    // per root: its island's body count
    std::vector<float> islandSleepTime; // per root: the least sleep time of the island's bodies
    std::vector<Body*> stack;           // the search that wakes sleeping islands touched by the awake set
    std::vector<Body*> wokenInStep;     // bodies a listener woke during the narrow phase (Body::SetAwake)
    bool recordWoken = false;           // inside Step: only then does SetAwake record (not in a query's lock)

    ConstraintGraph graph;
    ColourRange colours[ConstraintGraph::colorCount];
    // Per contact: its packed place (wide index * width + lane), or -1 - its place in overflowConstraints.
    std::vector<int32_t> lanes;
    std::vector<int32_t> laneContacts; // per packed place: its contact, or -1 (a colour's unused last lanes)
    std::vector<ContactConstraint> overflowConstraints; // the graph's overflow, in its order
    // What the colours were made from, per contact (solver indices and dynamic bits): when a step's are the
    // previous step's, so are its colours and lanes, and they are kept (a resting pile re-colours nothing).
    std::vector<uint64_t> colourKeys;
    std::vector<uint64_t> previousColourKeys;
    int32_t colouredBodyCount = -1; // the previous colouring's; -1: none to keep
    bool colouredPortable = false;  // which lanes it planned
    std::vector<WideContact<simd::FloatW>> wide;
    std::vector<WideContact<simd::FloatWPortable>> widePortable; // when the portable lanes are chosen
    int32_t wideCount = 0;                                       // wide constraints of every colour

    StageList stages; // the soft step's stages (threads/stage_runner.h)
    // The narrow phase's (narrow_phase.cpp): the contacts as the step found them, what the first half found for
    // each, their manifolds before (for PreSolve, when there is a listener), each worker's query counters.
    StageList narrowStages;
    std::vector<Contact*> narrowContacts;
    std::vector<uint8_t> narrowFates;
    std::vector<Manifold> oldManifolds;
    std::vector<CollisionStatistics> workerStatistics;
    std::vector<uint8_t> continuousMarks; // per solver index: 1 fast, 2 fast bullet (FinalizeBodies)
    std::vector<uint8_t> moveMarks;       // per solver index: 1 when a proxy left its fat AABB (SynchronizeBodies)
    std::vector<uint8_t> touchingMarks;   // per solver index: 1 when the body has a touching contact (BuildIslands)

    std::vector<int32_t> fastBodies;   // solver indices of fast non-bullet bodies (continuous collision)
    std::vector<int32_t> bulletBodies; // solver indices of fast bullets
};

} // namespace tumble
