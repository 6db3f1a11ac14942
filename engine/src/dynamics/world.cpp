// The world: factories for bodies and joints, the step's outer loop, and the switches (Section 6.5.1).
#include "tumble/world.h"

#include <new>

#include "../common/range_checks.h"
#include "../joints/joint_factory.h"
#include "../threads/worker_pool.h"
#include "callback_lock.h"
#include "tumble/contact.h"
#include "tumble/error.h"
#include "tumble/fixture.h"
#include "tumble/gear_joint.h"
#include "tumble/settings.h"
#include "tumble/timer.h"
#include "world_scratch.h"
#include "world_solver.h"

namespace tumble {

using checks::Between;
using checks::Within;

World::World(const Vec2& gravity) : m_scratch(new WorldScratch), m_gravity(gravity) {
    m_contactManager.m_allocator = &m_blockAllocator;
    m_contactManager.m_contactFilter = &m_defaultFilter;
    m_contactManager.m_defaultFilter = &m_defaultFilter;
    if (!Within(gravity, maxGravity)) {
        TUMBLE_ERROR("World::World", "gravity (%g, %g) must be finite and within +-%g; using zero", double(gravity.x),
                     double(gravity.y), double(maxGravity));
        m_gravity.SetZero();
    }
}

void DestroySnapshotScratch(SnapshotScratch* scratch); // world_snapshot.cpp

World::~World() {
    // Shapes may own memory (chains), and joints are polymorphic: run their destructors. Contacts and proxies
    // need none; the allocators release their chunks.
    Body* b = m_bodyList;
    while (b != nullptr) {
        Body* nextBody = b->m_next;
        Fixture* f = b->m_fixtureList;
        while (f != nullptr) {
            Fixture* nextFixture = f->m_next;
            f->m_proxyCount = 0;
            f->Destroy(&m_blockAllocator);
            f->~Fixture();
            f = nextFixture;
        }
        b->~Body();
        b = nextBody;
    }
    Joint* j = m_jointList;
    while (j != nullptr) {
        Joint* nextJoint = j->m_next;
        j->~Joint();
        j = nextJoint;
    }
    delete m_workerPool;
    delete m_scratch;
    DestroySnapshotScratch(m_snapshotScratch);
}

bool World::RefuseWhenLocked(const char* call) const {
    if (!m_locked) return false;
    TUMBLE_ERROR(call, "called during %s; refused (record it and do it afterwards)",
                 m_lockedBy != nullptr ? m_lockedBy : "a callback of World::Step");
    return true;
}

bool World::HasJoint(const Joint* joint) const {
    for (const Joint* j = m_jointList; j != nullptr; j = j->m_next)
        if (j == joint) return true;
    return false;
}

void World::SetContactFilter(ContactFilter* filter) {
    m_contactManager.m_contactFilter = filter != nullptr ? filter : &m_defaultFilter;
}

Body* World::CreateBody(const BodyDef* def) {
    if (RefuseWhenLocked("World::CreateBody")) return nullptr;
    if (def == nullptr) {
        TUMBLE_ERROR("World::CreateBody", "the definition is null; no body created");
        return nullptr;
    }
    if (!Within(def->position, maxWorldCoordinate) || !Within(def->angle, maxAngle)) {
        TUMBLE_ERROR("World::CreateBody",
                     "position (%g, %g) must be finite and within +-%g, angle %g within +-%g; no body created",
                     double(def->position.x), double(def->position.y), double(maxWorldCoordinate), double(def->angle),
                     double(maxAngle));
        return nullptr;
    }
    if (!Within(def->linearVelocity, maxBodySpeed) || !Within(def->angularVelocity, maxBodySpeed)) {
        TUMBLE_ERROR("World::CreateBody", "velocities (%g, %g) and %g must be finite and within +-%g; no body created",
                     double(def->linearVelocity.x), double(def->linearVelocity.y), double(def->angularVelocity),
                     double(maxBodySpeed));
        return nullptr;
    }
    if (!IsValid(def->linearDamping) || def->linearDamping < 0.0f || !IsValid(def->angularDamping) ||
        def->angularDamping < 0.0f) {
        TUMBLE_ERROR("World::CreateBody", "damping %g and %g must be finite and >= 0; no body created",
                     double(def->linearDamping), double(def->angularDamping));
        return nullptr;
    }
    if (!Within(def->gravityScale, maxGravityScale)) {
        TUMBLE_ERROR("World::CreateBody", "gravityScale %g must be finite and within +-%g; no body created",
                     double(def->gravityScale), double(maxGravityScale));
        return nullptr;
    }
    if (def->type != staticBody && def->type != kinematicBody && def->type != dynamicBody) {
        TUMBLE_ERROR("World::CreateBody", "type %d is not a BodyType; no body created", int(def->type));
        return nullptr;
    }

    void* memory = m_blockAllocator.Allocate(static_cast<int32_t>(sizeof(Body)));
    Body* b = new (memory) Body(def, this);
    b->m_prev = nullptr;
    b->m_next = m_bodyList;
    if (m_bodyList != nullptr) m_bodyList->m_prev = b;
    m_bodyList = b;
    b->m_worldIndex = static_cast<int32_t>(m_bodies.size());
    m_bodies.push_back(b);
    ++m_bodyCount;
    return b;
}

void World::DestroyBody(Body* b) {
    if (RefuseWhenLocked("World::DestroyBody")) return;
    if (b == nullptr) {
        TUMBLE_ERROR("World::DestroyBody", "the body is null; nothing destroyed");
        return;
    }
    if (!b->IsLive()) {
        TUMBLE_ERROR("World::DestroyBody", "the body was already destroyed; nothing destroyed");
        return;
    }
    if (b->m_world != this) {
        TUMBLE_ERROR("World::DestroyBody", "the body belongs to another world; nothing destroyed");
        return;
    }

    // Its joints go first (the listener hears of them, with the world locked: it must not destroy the joint, the
    // other body or anything else this walk is on). A joint's destruction may take a gear of this body with it,
    // so the walk restarts from the head of the list each time.
    while (JointEdge* je = b->m_jointList) {
        Joint* joint = je->joint;
        if (m_destructionListener != nullptr) {
            CallbackLock lock(this, "DestructionListener::SayGoodbye (from World::DestroyBody)");
            m_destructionListener->SayGoodbye(joint);
        }
        DestroyJointAndGears(joint);
    }

    // Then its contacts (EndContact for the touching ones).
    {
        CallbackLock lock(this, "ContactListener::EndContact (from World::DestroyBody)");
        b->DestroyContacts();
    }

    // Then its fixtures.
    Fixture* f = b->m_fixtureList;
    while (f != nullptr) {
        Fixture* next = f->m_next;
        if (m_destructionListener != nullptr) {
            CallbackLock lock(this, "DestructionListener::SayGoodbye (from World::DestroyBody)");
            m_destructionListener->SayGoodbye(f);
        }
        f->DestroyProxies(&m_contactManager.m_broadPhase);
        f->Destroy(&m_blockAllocator);
        MarkDestroyed(&f->m_liveTag);
        f->~Fixture();
        m_blockAllocator.Free(f, static_cast<int32_t>(sizeof(Fixture)));
        b->m_fixtureList = next;
        --b->m_fixtureCount;
        f = next;
    }
    b->m_fixtureList = nullptr;
    b->m_fixtureCount = 0;

    if (b->m_prev != nullptr) b->m_prev->m_next = b->m_next;
    if (b->m_next != nullptr) b->m_next->m_prev = b->m_prev;
    if (b == m_bodyList) m_bodyList = b->m_next;
    Body* last = m_bodies.back(); // the last body takes its place in the array
    m_bodies[static_cast<std::size_t>(b->m_worldIndex)] = last;
    last->m_worldIndex = b->m_worldIndex;
    m_bodies.pop_back();
    --m_bodyCount;
    MarkDestroyed(&b->m_liveTag);
    b->~Body();
    m_blockAllocator.Free(b, static_cast<int32_t>(sizeof(Body)));
}

Joint* World::CreateJoint(const JointDef* def) {
    if (RefuseWhenLocked("World::CreateJoint")) return nullptr;
    if (def != nullptr &&
        ((def->bodyA != nullptr && !def->bodyA->IsLive()) || (def->bodyB != nullptr && !def->bodyB->IsLive()))) {
        TUMBLE_ERROR("World::CreateJoint", "a body of the definition was destroyed; no joint created");
        return nullptr;
    }
    if (def != nullptr && def->type == e_gearJoint) {
        // The gear's joints are read through their pointers: they must be joints of this world now.
        const GearJointDef* gearDef = static_cast<const GearJointDef*>(def);
        const Joint* joints[2] = {gearDef->joint1, gearDef->joint2};
        for (int32_t i = 0; i < 2; ++i) {
            if (joints[i] != nullptr && !HasJoint(joints[i])) {
                TUMBLE_ERROR("World::CreateJoint",
                             "the gear's joint%d is not a joint of this world (destroyed, or of another world); no "
                             "joint created",
                             int(i + 1));
                return nullptr;
            }
        }
    }
    // The joints module checks the definition and its bodies (a gear finds its bodies from its joints).
    Joint* j = CreateJointOfType(def, this, &m_blockAllocator);
    if (j == nullptr) return nullptr;

    j->m_prev = nullptr;
    j->m_next = m_jointList;
    if (m_jointList != nullptr) m_jointList->m_prev = j;
    m_jointList = j;
    ++m_jointCount;

    Body* bodyA = j->m_bodyA;
    Body* bodyB = j->m_bodyB;
    j->m_edgeA.joint = j;
    j->m_edgeA.other = bodyB;
    j->m_edgeA.prev = nullptr;
    j->m_edgeA.next = bodyA->m_jointList;
    if (bodyA->m_jointList != nullptr) bodyA->m_jointList->prev = &j->m_edgeA;
    bodyA->m_jointList = &j->m_edgeA;

    j->m_edgeB.joint = j;
    j->m_edgeB.other = bodyA;
    j->m_edgeB.prev = nullptr;
    j->m_edgeB.next = bodyB->m_jointList;
    if (bodyB->m_jointList != nullptr) bodyB->m_jointList->prev = &j->m_edgeB;
    bodyB->m_jointList = &j->m_edgeB;

    // A joint that stops its bodies colliding: re-filter their contacts at the next step.
    if (!j->m_collideConnected) {
        for (ContactEdge* edge = bodyB->m_contactList; edge != nullptr; edge = edge->next) {
            if (edge->other == bodyA) edge->contact->m_flags |= Contact::e_filterFlag;
        }
    }
    return j;
}

void World::DestroyJoint(Joint* j) {
    if (RefuseWhenLocked("World::DestroyJoint")) return;
    if (j == nullptr) {
        TUMBLE_ERROR("World::DestroyJoint", "the joint is null; nothing destroyed");
        return;
    }
    // The joint list is the only safe test: joints may be too large for the block allocator's classes, so the
    // memory of a destroyed one may be back with the heap.
    if (!HasJoint(j)) {
        TUMBLE_ERROR("World::DestroyJoint",
                     "the joint is not in this world (already destroyed, with one of its bodies or as the gear of a "
                     "destroyed joint, or of another world); nothing destroyed");
        return;
    }
    DestroyJointAndGears(j);
}

void World::DestroyJointAndGears(Joint* j) {
    // A gear couples two revolute/prismatic joints and means nothing without either: it dies with them (Box2D
    // leaves this to the user). Implicit, so the destruction listener is told (with the world locked).
    while (Joint* gear = FirstDependentJoint(j)) {
        if (m_destructionListener != nullptr) {
            CallbackLock lock(this, "DestructionListener::SayGoodbye (from World::DestroyJoint)");
            m_destructionListener->SayGoodbye(gear);
        }
        DestroyJointAndGears(gear);
    }
    const bool collideConnected = j->m_collideConnected;

    if (j->m_prev != nullptr) j->m_prev->m_next = j->m_next;
    if (j->m_next != nullptr) j->m_next->m_prev = j->m_prev;
    if (j == m_jointList) m_jointList = j->m_next;

    Body* bodyA = j->m_bodyA;
    Body* bodyB = j->m_bodyB;
    bodyA->SetAwake(true);
    bodyB->SetAwake(true);

    if (j->m_edgeA.prev != nullptr) j->m_edgeA.prev->next = j->m_edgeA.next;
    if (j->m_edgeA.next != nullptr) j->m_edgeA.next->prev = j->m_edgeA.prev;
    if (&j->m_edgeA == bodyA->m_jointList) bodyA->m_jointList = j->m_edgeA.next;
    if (j->m_edgeB.prev != nullptr) j->m_edgeB.prev->next = j->m_edgeB.next;
    if (j->m_edgeB.next != nullptr) j->m_edgeB.next->prev = j->m_edgeB.prev;
    if (&j->m_edgeB == bodyB->m_jointList) bodyB->m_jointList = j->m_edgeB.next;

    const int32_t size = j->m_allocationSize;
    j->~Joint();
    m_blockAllocator.Free(j, size);
    --m_jointCount;

    // The bodies may collide again: look at their contacts at the next step, and touch body B's proxies so the
    // broad-phase reports the pairs the joint had suppressed (they would otherwise wait for a proxy to move).
    if (!collideConnected) {
        for (ContactEdge* edge = bodyB->m_contactList; edge != nullptr; edge = edge->next) {
            if (edge->other == bodyA) edge->contact->m_flags |= Contact::e_filterFlag;
        }
        BroadPhase* broadPhase = &m_contactManager.m_broadPhase;
        for (Fixture* f = bodyB->m_fixtureList; f != nullptr; f = f->m_next) {
            for (int32_t i = 0; i < f->m_proxyCount; ++i)
                broadPhase->TouchProxy(f->m_proxies[i].proxyId);
        }
        m_newContacts = true;
    }
}

void World::SetAllowSleeping(bool flag) {
    if (flag == m_allowSleep) return;
    m_allowSleep = flag;
    // The step keeps no sleep timers while sleeping is off (Box2D 2.4's rule), so they start again from zero: a
    // body sleeps once it has rested timeToSleep with sleeping allowed.
    for (Body* b = m_bodyList; b != nullptr; b = b->m_next) {
        if (!m_allowSleep) b->SetAwake(true);
        b->m_sleepTime = 0.0f;
    }
}

void World::SetGravity(const Vec2& gravity) {
    if (!Within(gravity, maxGravity)) {
        TUMBLE_ERROR("World::SetGravity", "gravity (%g, %g) must be finite and within +-%g; unchanged",
                     double(gravity.x), double(gravity.y), double(maxGravity));
        return;
    }
    m_gravity = gravity;
}

void World::Step(float timeStep, int32_t velocityIterations, int32_t positionIterations) {
    if (velocityIterations < 0 || positionIterations < 0) {
        TUMBLE_ERROR("World::Step", "iteration counts %d and %d must be >= 0; using 0", velocityIterations,
                     positionIterations);
        velocityIterations = Max(velocityIterations, int32_t(0));
    }
    // Box2D v3's mapping: two velocity iterations per substep (the book's 8 gives v3's default 4).
    const int32_t subSteps = Max(int32_t(1), Min((velocityIterations + 1) / 2, maxSubStepCount));
    Step(timeStep, subSteps);
}

void World::Step(float timeStep, int32_t subStepCount) {
    if (RefuseWhenLocked("World::Step")) return;
    if (!IsValid(timeStep) || timeStep < 0.0f || (timeStep > 0.0f && timeStep < minTimeStep) ||
        timeStep > maxTimeStep) {
        TUMBLE_ERROR("World::Step", "time step %g s must be 0 or in [%g, %g]; nothing done", double(timeStep),
                     double(minTimeStep), double(maxTimeStep));
        return;
    }
    if (subStepCount < 1 || subStepCount > maxSubStepCount) {
        TUMBLE_ERROR("World::Step", "substep count %d must be in [1, %d]; clamped", subStepCount, maxSubStepCount);
        subStepCount = Clamp(subStepCount, int32_t(1), maxSubStepCount);
    }

    // One stopwatch read per phase: the laps add up to the step's time.
    Timer lap;
    m_profile = Profile{};
    float stepTime = 0.0f;

    // Locked from here: the contact filter runs in the pair search, and the listener in the narrow phase.
    CallbackLock lock(this, "a callback of World::Step");

    // Fixtures created since the last step need their pairs.
    if (m_newContacts) {
        m_contactManager.FindNewContacts();
        m_newContacts = false;
        m_profile.broadphase += lap.Lap();
        stepTime += m_profile.broadphase;
    }

    // The narrow phase: update the contacts.
    m_contactManager.m_speculativeTime = timeStep;
    m_scratch->wokenInStep.clear();
    m_scratch->recordWoken = true;
    WorldSolver::Collide(this);
    ++m_contactManager.m_stepIndex;
    m_profile.collide = lap.Lap();
    stepTime += m_profile.collide;

    if (timeStep > 0.0f) {
        Solve(timeStep, subStepCount);
        m_profile.solve = lap.Lap();
        stepTime += m_profile.solve;
        m_inv_dt0 = 1.0f / timeStep;
    }

    // What PostSolve woke is not needed (the awake set was searched), nor what a query between steps wakes.
    m_scratch->recordWoken = false;
    m_scratch->wokenInStep.clear();

    if (m_clearForces) ClearForces();
    m_profile.step = stepTime + lap.Lap();
}

void World::Solve(float timeStep, int32_t subStepCount) {
    WorldSolver::Step(this, timeStep, subStepCount, &m_profile);
}

void World::SetContactTuning(float hertz, float dampingRatio, float pushSpeed) {
    if (!Between(hertz, minSpringHertz, maxSpringHertz) || !(dampingRatio > 0.0f && dampingRatio <= maxDampingRatio) ||
        !(pushSpeed > 0.0f && pushSpeed <= maxBodySpeed)) {
        TUMBLE_ERROR("World::SetContactTuning",
                     "hertz %g must be in [%g, %g], damping ratio %g in (0, %g] and push speed %g in (0, %g]; "
                     "unchanged",
                     double(hertz), double(minSpringHertz), double(maxSpringHertz), double(dampingRatio),
                     double(maxDampingRatio), double(pushSpeed), double(maxBodySpeed));
        return;
    }
    m_contactHertz = hertz;
    m_contactDampingRatio = dampingRatio;
    m_contactPushSpeed = pushSpeed;
}

void World::SetJointTuning(float hertz, float dampingRatio) {
    if (!Between(hertz, minSpringHertz, maxSpringHertz) || !(dampingRatio > 0.0f && dampingRatio <= maxDampingRatio)) {
        TUMBLE_ERROR("World::SetJointTuning", "hertz %g must be in [%g, %g] and damping ratio %g in (0, %g]; unchanged",
                     double(hertz), double(minSpringHertz), double(maxSpringHertz), double(dampingRatio),
                     double(maxDampingRatio));
        return;
    }
    m_jointHertz = hertz;
    m_jointDampingRatio = dampingRatio;
}

void World::SetRestitutionThreshold(float speed) {
    if (!IsValid(speed) || speed < 0.0f) {
        TUMBLE_ERROR("World::SetRestitutionThreshold", "speed %g must be finite and >= 0; unchanged", double(speed));
        return;
    }
    m_restitutionThreshold = speed;
    for (Body* b = m_bodyList; b != nullptr; b = b->GetNext())
        for (Fixture* f = b->GetFixtureList(); f != nullptr; f = f->GetNext())
            f->SetRestitutionThreshold(speed);
    for (Contact* c = GetContactList(); c != nullptr; c = c->GetNext())
        c->ResetRestitutionThreshold();
}

void World::ClearForces() {
    // Through the array, not the list: the bodies' loads are independent (and asked for ahead), and a body with no
    // force is only read, so its line is not written back.
    const std::size_t count = m_bodies.size();
    for (std::size_t i = 0; i < count; ++i) {
        if (i + 16 < count) __builtin_prefetch(&m_bodies[i + 16]->m_force);
        Body* b = m_bodies[i];
        if (b->m_force.x != 0.0f || b->m_force.y != 0.0f || b->m_torque != 0.0f) {
            b->m_force.SetZero();
            b->m_torque = 0.0f;
        }
    }
}

void World::ShiftOrigin(const Vec2& newOrigin) {
    if (RefuseWhenLocked("World::ShiftOrigin")) return;
    if (!Within(newOrigin, maxWorldCoordinate)) {
        TUMBLE_ERROR("World::ShiftOrigin", "origin (%g, %g) must be finite and within +-%g; unchanged",
                     double(newOrigin.x), double(newOrigin.y), double(maxWorldCoordinate));
        return;
    }
    for (Body* b = m_bodyList; b != nullptr; b = b->m_next) {
        b->m_xf.p -= newOrigin;
        b->m_xf0.p -= newOrigin;
        b->m_sweep.c0 -= newOrigin;
        b->m_sweep.c -= newOrigin;
        // The proxies' cached boxes too, so that Fixture::GetAABB stays right for bodies that do not move.
        for (Fixture* f = b->m_fixtureList; f != nullptr; f = f->m_next) {
            for (int32_t i = 0; i < f->m_proxyCount; ++i) {
                f->m_proxies[i].aabb.lowerBound -= newOrigin;
                f->m_proxies[i].aabb.upperBound -= newOrigin;
            }
        }
    }
    for (Joint* j = m_jointList; j != nullptr; j = j->m_next)
        j->ShiftOrigin(newOrigin);
    m_contactManager.m_broadPhase.ShiftOrigin(newOrigin);
}

int32_t World::GetProxyCount() const {
    return m_contactManager.m_broadPhase.GetProxyCount();
}
int32_t World::GetTreeHeight() const {
    return m_contactManager.m_broadPhase.GetTreeHeight();
}
int32_t World::GetTreeBalance() const {
    return m_contactManager.m_broadPhase.GetTreeBalance();
}
float World::GetTreeQuality() const {
    return m_contactManager.m_broadPhase.GetTreeQuality();
}

} // namespace tumble
