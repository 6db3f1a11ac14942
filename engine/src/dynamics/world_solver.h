// The step's solver stages (spec/solver.md "The step"), declared together because they share the friends' access
// to Body, Contact, Fixture, Joint and World internals. Implemented in world_solve.cpp (islands, the soft step,
// finalising and sleep) and world_continuous.cpp (continuous collision).
#pragma once

#include <cstdint>

#include "../solver/step_context.h"
#include "../threads/stage_runner.h"
#include "tumble/collision.h"
#include "tumble/contact.h"
#include "tumble/math.h"
#include "world_scratch.h"

namespace tumble {

class Body;
class Contact;
class World;
struct Profile;

/// The kinds of the soft step's stages (Stage::kind), in the order one substep runs them.
namespace SolverStageKind {
enum : int32_t {
    prepareBodies,
    prepareContacts,
    integrateVelocities,
    warmStartJoints, // the joints, then the overflow's contacts: one block
    warmStartColour,
    solveJoints,
    solveColour,
    integratePositions,
    relaxJoints,
    relaxColour,
    restitutionOverflow,
    restitutionColour,
    storeImpulses,
    finalizeBodies,
    synchronizeBodies, // the broad-phase update's proxy boxes
};
} // namespace SolverStageKind

struct WorldSolver {
    /// A contact the solver takes: (flags & solverContactMask) == solverContactFlags — enabled, with solver points
    /// (touching or speculative), not a sensor's. The narrow phase collects these; the awake set's search adds
    /// Contact::e_islandFlag to the mask to skip those already taken.
    static constexpr uint32_t solverContactFlags = Contact::e_enabledFlag | Contact::e_solverPointsFlag;
    static constexpr uint32_t solverContactMask = solverContactFlags | Contact::e_sensorFlag;

    /// A contact's body as the step starts, from the solver's arrays when it has a solver index (index >= 0).
    static ContactSide SideOf(const WorldScratch& s, const Body* body, int32_t index);
    static SolverBodyRef SolverBodyRefOf(const Body* body);

    /// The awake set: the awake bodies, the narrow phase's contacts with points and the joints between them,
    /// plus the sleeping islands that touching contacts and joints wake; gives each body its solver index and
    /// joins islands (a union-find forest, for sleep). The contacts' constraints are prepared once they are
    /// coloured (PrepareConstraints, then the PrepareContacts stage).
    static void BuildIslands(World* world);
    /// The narrow phase (narrow_phase.cpp): the contacts' new manifolds on every worker, then the filter,
    /// destruction, waking and the listener on the calling thread; leaves ContactManager::m_solverContacts.
    static void Collide(World* world);
    static void NarrowBlock(const Stage& stage, int32_t begin, int32_t end, int32_t worker, void* context);
    /// The soft step over the awake set, then sleep, continuous collision and the broad-phase update.
    static void Step(World* world, float dt, int32_t subStepCount, Profile* profile);

    // Stages of Step (world_solve.cpp). Those with a range run on blocks of solver indices (bodies) or of
    // constraints, on any worker; the others run on the calling thread.
    static void PrepareBodies(World* world, StepContext* context, int32_t begin, int32_t end);
    static void PrepareContacts(World* world, const StepContext& context, int32_t begin, int32_t end);
    /// The constraint of the awake set's contact k; what it reads of the contact and its bodies, prefetched.
    static void PrepareContact(World* world, const StepContext& context, std::size_t k, ContactConstraint* out);
    static void PrefetchContact(const World* world, std::size_t k);
    /// Contact k's impulses after the solve, from its lane or its overflow place.
    static ContactImpulses ImpulsesOfContact(const World* world, std::size_t k);
    /// Asks memory for what ImpulsesOfContact will read.
    static void PrefetchImpulsesOfContact(const World* world, std::size_t k);
    static void PrepareConstraints(World* world, StepContext* context);
    static void IntegrateVelocities(StepContext* context, int32_t begin, int32_t end);
    static void IntegratePositions(StepContext* context, int32_t begin, int32_t end);
    static void StoreImpulses(World* world, int32_t begin, int32_t end);
    static void FinalizeBodies(World* world, StepContext* context, int32_t begin, int32_t end);
    /// The continuous-collision lists from FinalizeBodies' marks, in solver order.
    static void CollectFastBodies(World* world, const StepContext& context);
    /// StageExecute and StageDone for RunStages: one block of a stage; the profile after a stage.
    static void ExecuteStage(const Stage& stage, int32_t begin, int32_t end, int32_t worker, void* runContext);
    static void StageComplete(const Stage& stage, void* runContext);
    static void ReportPostSolve(World* world, const StepContext& context);
    static void Sleep(World* world, const StepContext& context);
    /// The proxies' new boxes on the workers (SynchronizeBodies), the tree moves and the new pairs here.
    static void UpdateBroadPhase(World* world, const TaskSystem* tasks, void* stageRun);
    static void SynchronizeBodies(World* world, int32_t begin, int32_t end);

    // Continuous collision (world_continuous.cpp): a fast body is moved back to its first time of impact
    // against static bodies (a bullet: against any other body too); no second solve.
    static void SolveContinuous(World* world, StepContext* context);
    static void SweepBody(World* world, int32_t solverIndex, bool bullet);
    static bool ShouldCollide(const Body* a, const Body* b);
};

} // namespace tumble
