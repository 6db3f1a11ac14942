// The step's solver stages, declared together because they share the friends' access to Body, Contact, Joint and
// World internals. Implemented in world_solve.cpp (islands) and world_toi.cpp (continuous collision).
#pragma once

#include <cstdint>

#include "tumble/time_step.h"
#include "world_scratch.h"

namespace tumble {

class Body;
class Contact;
class ContactListener;
class World;

struct WorldSolver {
    /// Builds every island of the step into the scratch arrays (depth-first search, Section 6.5.4).
    static void BuildIslands(World* world);
    /// Integrates, solves velocities and positions, and puts the island to sleep when it rests.
    static void SolveIsland(World* world, const TimeStep& step, const IslandRange& island, Profile* profile);
    /// PostSolve for each solved contact.
    static void Report(ContactListener* listener, Contact* const* contacts, const ContactVelocityConstraint* vcs,
                       int32_t count);
    /// Whether a contact can have a time-of-impact event at all (a bullet's, or a dynamic body's against a static or
    /// kinematic one; never a sensor's).
    static bool IsTOICandidate(const Contact* contact);
    /// The contact's time of impact as a fraction of the step (1: none), computed or taken from its cache.
    static float EvaluateTOI(Contact* contact);
    /// Continuous collision for the whole step.
    static void SolveTOI(World* world, const TimeStep& step);
    /// Solves the small island of one time-of-impact event over the rest of the step.
    static void SolveTOIIsland(World* world, const TimeStep& subStep, int32_t toiIndexA, int32_t toiIndexB);
};

} // namespace tumble
