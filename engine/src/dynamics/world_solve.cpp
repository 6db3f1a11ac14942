// The solver's outer loop (the book's Sections 6.5.4-6.5.5): islands of awake bodies connected by touching
// contacts and joints, each solved on the step's contiguous arrays (velocity phase, integration, position phase),
// then put to sleep when all its bodies have rested long enough.
#include <optional>

#include "tumble/contact.h"
#include "tumble/error.h"
#include "tumble/fixture.h"
#include "tumble/timer.h"
#include "tumble/world.h"
#include "world_solver.h"

namespace tumble {

namespace {

template <typename T>
void Reserve(std::vector<T>* v, std::size_t n) {
    if (v->capacity() < n) v->reserve(Max(n, 2 * v->capacity()));
}

SolverBody MakeSolverBody(const Body* b, const Vec2& v, float w) {
    SolverBody s;
    s.v = v;
    s.w = w;
    s.c = b->GetWorldCenter();
    s.a = b->GetAngle();
    return s;
}

} // namespace

void WorldSolver::BuildIslands(World* world) {
    WorldScratch& s = *world->m_scratch;
    // Reserve for the worst case of this world's counts (a static body is repeated at most once per contact or
    // joint), growing geometrically: the buffers stop allocating once the world's counts stop growing, not
    // only once the number of touching contacts has peaked.
    const std::size_t maxContacts = static_cast<std::size_t>(world->m_contactManager.m_contactCount);
    const std::size_t maxJoints = static_cast<std::size_t>(world->m_jointCount);
    const std::size_t maxBodies = static_cast<std::size_t>(world->m_bodyCount) + maxContacts + maxJoints;
    Reserve(&s.bodies, maxBodies);
    Reserve(&s.states, maxBodies);
    Reserve(&s.contacts, maxContacts);
    Reserve(&s.velocityConstraints, maxContacts);
    Reserve(&s.positionConstraints, maxContacts);
    Reserve(&s.joints, maxJoints);
    Reserve(&s.pinJoints, maxJoints);
    Reserve(&s.pinRows, maxJoints);
    Reserve(&s.pinPositionRows, maxJoints);
    Reserve(&s.otherJoints, maxJoints);
    Reserve(&s.islands, static_cast<std::size_t>(world->m_bodyCount));
    Reserve(&s.stack, maxBodies);
    s.bodies.clear();
    s.states.clear();
    s.contacts.clear();
    s.joints.clear();
    s.islands.clear();
    s.stack.clear();
    s.velocityConstraints.clear();

    // No body, contact or joint carries an island flag here: World::Solve clears the flags of the previous
    // build from its arrays, and the time-of-impact pass leaves none set. That saves three walks over the whole
    // world (sleeping bodies included) every step.

    // Depth-first search from every awake, enabled, non-static body not yet in an island.
    for (Body* seed = world->m_bodyList; seed != nullptr; seed = seed->m_next) {
        if ((seed->m_flags & Body::e_islandFlag) != 0) continue;
        if (!seed->IsAwake() || !seed->IsEnabled()) continue;
        if (seed->GetType() == staticBody) continue;

        IslandRange island;
        island.bodyBegin = static_cast<int32_t>(s.bodies.size());
        island.contactBegin = static_cast<int32_t>(s.contacts.size());
        island.jointBegin = static_cast<int32_t>(s.joints.size());

        s.stack.push_back(seed);
        seed->m_flags |= Body::e_islandFlag;
        while (!s.stack.empty()) {
            Body* b = s.stack.back();
            s.stack.pop_back();
            b->m_islandIndex = static_cast<int32_t>(s.bodies.size());
            s.bodies.push_back(b);
            // Joining an awake island wakes a body (without restarting its sleep timer).
            b->m_flags |= Body::e_awakeFlag;

            // Static bodies do not connect islands: a pile on the ground is not one island with every other pile.
            if (b->GetType() == staticBody) continue;

            for (ContactEdge* ce = b->m_contactList; ce != nullptr; ce = ce->next) {
                Contact* contact = ce->contact;
                if ((contact->m_flags & Contact::e_islandFlag) != 0) continue;
                if (!contact->IsEnabled() || !contact->IsTouching()) continue;
                if ((contact->m_flags & Contact::e_sensorFlag) != 0) continue;
                s.contacts.push_back(contact);
                contact->m_flags |= Contact::e_islandFlag;
                Body* other = ce->other;
                if ((other->m_flags & Body::e_islandFlag) != 0) continue;
                s.stack.push_back(other);
                other->m_flags |= Body::e_islandFlag;
            }

            for (JointEdge* je = b->m_jointList; je != nullptr; je = je->next) {
                Joint* joint = je->joint;
                if (joint->m_islandFlag) continue;
                Body* other = je->other;
                if (!other->IsEnabled()) continue;
                s.joints.push_back(joint);
                joint->m_islandFlag = true;
                if ((other->m_flags & Body::e_islandFlag) != 0) continue;
                s.stack.push_back(other);
                other->m_flags |= Body::e_islandFlag;
            }
        }

        island.bodyCount = static_cast<int32_t>(s.bodies.size()) - island.bodyBegin;
        island.contactCount = static_cast<int32_t>(s.contacts.size()) - island.contactBegin;
        island.jointCount = static_cast<int32_t>(s.joints.size()) - island.jointBegin;

        // Record the solver slots now: a static body gets a new slot in each island it belongs to.
        s.velocityConstraints.resize(s.contacts.size());
        for (int32_t i = island.contactBegin; i < island.contactBegin + island.contactCount; ++i) {
            const Contact* c = s.contacts[static_cast<std::size_t>(i)];
            ContactVelocityConstraint& vc = s.velocityConstraints[static_cast<std::size_t>(i)];
            vc.indexA = c->m_fixtureA->m_body->m_islandIndex;
            vc.indexB = c->m_fixtureB->m_body->m_islandIndex;
        }
        for (int32_t i = island.jointBegin; i < island.jointBegin + island.jointCount; ++i) {
            Joint* j = s.joints[static_cast<std::size_t>(i)];
            j->m_indexA = j->m_bodyA->m_islandIndex;
            j->m_indexB = j->m_bodyB->m_islandIndex;
        }

        // Static bodies may join other islands too.
        for (int32_t i = island.bodyBegin; i < island.bodyBegin + island.bodyCount; ++i) {
            Body* b = s.bodies[static_cast<std::size_t>(i)];
            if (b->GetType() == staticBody) b->m_flags &= ~Body::e_islandFlag;
        }
        s.islands.push_back(island);
    }

    s.states.resize(s.bodies.size());
    s.positionConstraints.resize(s.contacts.size());
}

void WorldSolver::Report(ContactListener* listener, Contact* const* contacts, const ContactVelocityConstraint* vcs,
                         int32_t count) {
    if (listener == nullptr) return;
    for (int32_t i = 0; i < count; ++i) {
        const ContactVelocityConstraint& vc = vcs[i];
        ContactImpulse impulse;
        impulse.count = vc.pointCount;
        for (int32_t j = 0; j < vc.pointCount; ++j) {
            impulse.normalImpulses[j] = vc.points[j].normalImpulse;
            impulse.tangentImpulses[j] = vc.points[j].tangentImpulse;
        }
        listener->PostSolve(contacts[vc.contactIndex], &impulse);
    }
}

void WorldSolver::SolveIsland(World* world, const TimeStep& step, const IslandRange& island, Profile* profile) {
    WorldScratch& s = *world->m_scratch;
    Body** bodies = s.bodies.data() + island.bodyBegin;
    SolverBody* states = s.states.data(); // indexed by global slot
    Contact** contacts = s.contacts.data() + island.contactBegin;
    ContactVelocityConstraint* vcs = s.velocityConstraints.data() + island.contactBegin;
    ContactPositionConstraint* pcs = s.positionConstraints.data() + island.contactBegin;
    Joint** joints = s.joints.data() + island.jointBegin;
    const int32_t bodyCount = island.bodyCount;
    const int32_t contactCount = island.contactCount;
    const int32_t jointCount = island.jointCount;
    const float h = step.dt;
    const Vec2 gravity = world->m_gravity;

    // A lone body (no contact, no joint) costs less than reading the clock, and open scenes have thousands: its
    // time counts in Profile::solve but not in the init / velocity / position breakdown.
    std::optional<Timer> timer;
    if (contactCount > 0 || jointCount > 0) timer.emplace();
    const auto lap = [&timer]() { return timer ? timer->Lap() : 0.0f; };

    // Integrate velocities: gravity, forces and damping (semi-implicit Euler, Section 6.5.4).
    for (int32_t i = 0; i < bodyCount; ++i) {
        Body* b = bodies[i];
        Vec2 v = b->m_linearVelocity;
        float w = b->m_angularVelocity;
        b->m_sweep.c0 = b->m_sweep.c;
        b->m_sweep.a0 = b->m_sweep.a;
        if (b->m_type == dynamicBody) {
            v += h * b->m_invMass * (b->m_gravityScale * b->m_mass * gravity + b->m_force);
            w += h * b->m_invI * b->m_torque;
            // Damping as the Pade approximation 1 / (1 + h c) of exp(-h c): stable for any step.
            v *= 1.0f / (1.0f + h * b->m_linearDamping);
            w *= 1.0f / (1.0f + h * b->m_angularDamping);
        }
        SolverBody& state = states[island.bodyBegin + i];
        state = MakeSolverBody(b, v, w);
        state.invMass = b->m_invMass;
        state.invI = b->m_invI;
    }

    const SolverData data{step, states};

    InitializeContactConstraints(step, contacts, contactCount, states, vcs, pcs);
    if (step.warmStarting) WarmStartContacts(states, vcs, contactCount);
    for (int32_t i = 0; i < jointCount; ++i) {
        joints[i]->InitVelocityConstraints(data);
        if (step.warmStarting) joints[i]->WarmStart(data);
    }
    // Pins go into contiguous rows; the order among the pins and among the other joints is the island's.
    s.pinJoints.clear();
    s.pinRows.clear();
    s.pinPositionRows.clear();
    s.otherJoints.clear();
    for (int32_t i = 0; i < jointCount; ++i) {
        Joint* joint = joints[i];
        if (!RevolutePins::IsPin(joint)) {
            s.otherJoints.push_back(joint);
            continue;
        }
        s.pinJoints.push_back(joint);
        s.pinRows.emplace_back();
        s.pinPositionRows.emplace_back();
        RevolutePins::Pack(joint, &s.pinRows.back(), &s.pinPositionRows.back());
    }
    const int32_t pinCount = static_cast<int32_t>(s.pinRows.size());
    const int32_t otherCount = static_cast<int32_t>(s.otherJoints.size());
    Joint** others = s.otherJoints.data();
    profile->solveInit += lap();

    // The velocity phase: sequential impulses.
    for (int32_t it = 0; it < step.velocityIterations; ++it) {
        RevolutePins::SolveVelocities(states, s.pinRows.data(), pinCount);
        for (int32_t i = 0; i < otherCount; ++i)
            others[i]->SolveVelocityConstraints(data);
        SolveContactVelocities(states, vcs, contactCount);
    }
    RevolutePins::Store(s.pinRows.data(), s.pinJoints.data(), pinCount);
    StoreContactImpulses(vcs, contactCount, contacts);
    profile->solveVelocity += lap();

    // Integrate positions, capping the motion per step for numerical safety.
    for (int32_t i = 0; i < bodyCount; ++i) {
        SolverBody& state = states[island.bodyBegin + i];
        Vec2 v = state.v;
        float w = state.w;
        const Vec2 translation = h * v;
        if (Dot(translation, translation) > maxTranslationSquared) v *= maxTranslation / translation.Length();
        const float rotation = h * w;
        if (rotation * rotation > maxRotationSquared) w *= maxRotation / Abs(rotation);
        state.c += h * v;
        state.a += h * w;
        state.v = v;
        state.w = w;
    }

    // The position phase (its time includes the integration above): non-linear Gauss-Seidel, stopping as soon
    // as the overlap is within tolerance.
    bool positionSolved = false;
    for (int32_t it = 0; it < step.positionIterations; ++it) {
        const bool contactsOkay = SolveContactPositions(states, pcs, contactCount);
        bool jointsOkay = RevolutePins::SolvePositions(states, s.pinPositionRows.data(), pinCount);
        for (int32_t i = 0; i < otherCount; ++i)
            jointsOkay = others[i]->SolvePositionConstraints(data) && jointsOkay;
        if (contactsOkay && jointsOkay) {
            positionSolved = true;
            break;
        }
    }
    profile->solvePosition += lap();

    // Back to the bodies.
    for (int32_t i = 0; i < bodyCount; ++i) {
        Body* b = bodies[i];
        if (b->m_type == staticBody) continue;
        const SolverBody& state = states[island.bodyBegin + i];
        b->m_sweep.c = state.c;
        b->m_sweep.a = state.a;
        b->m_linearVelocity = state.v;
        b->m_angularVelocity = state.w;
        b->SynchronizeTransform();
    }

    Report(world->m_contactManager.m_contactListener, contacts, vcs, contactCount);

    // Sleep: the island sleeps when every body in it has rested for timeToSleep.
    if (world->m_allowSleep) {
        float minSleepTime = 3.4e38f;
        constexpr float linTolSqr = linearSleepTolerance * linearSleepTolerance;
        constexpr float angTolSqr = angularSleepTolerance * angularSleepTolerance;
        for (int32_t i = 0; i < bodyCount; ++i) {
            Body* b = bodies[i];
            if (b->m_type == staticBody) continue;
            if ((b->m_flags & Body::e_autoSleepFlag) == 0 || b->m_angularVelocity * b->m_angularVelocity > angTolSqr ||
                Dot(b->m_linearVelocity, b->m_linearVelocity) > linTolSqr) {
                b->m_sleepTime = 0.0f;
                minSleepTime = 0.0f;
            } else {
                b->m_sleepTime += h;
                minSleepTime = Min(minSleepTime, b->m_sleepTime);
            }
        }
        if (minSleepTime >= timeToSleep && positionSolved) {
            for (int32_t i = 0; i < bodyCount; ++i)
                bodies[i]->SetAwake(false);
        }
    }
}

void World::Solve(const TimeStep& step) {
    WorldSolver::BuildIslands(this);
    WorldScratch& s = *m_scratch;
    for (const IslandRange& island : s.islands)
        WorldSolver::SolveIsland(this, step, island, &m_profile);

    // Move the broad-phase proxies of the bodies that moved (exactly the island bodies), then look for new pairs.
    // Clear the island flags on the way, for the time-of-impact pass and the next step's build.
    Timer timer;
    for (Body* b : s.bodies) {
        b->m_flags &= ~Body::e_islandFlag;
        if (b->GetType() == staticBody) continue;
        b->SynchronizeFixtures();
    }
    for (Contact* c : s.contacts)
        c->m_flags &= ~Contact::e_islandFlag;
    for (Joint* j : s.joints)
        j->m_islandFlag = false;
    m_contactManager.FindNewContacts();
    m_profile.broadphase += timer.GetMilliseconds();
}

} // namespace tumble
