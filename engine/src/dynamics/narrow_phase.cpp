// The narrow phase (Section 6.3.2) in two halves. On any worker: each contact's fate (asleep, fat AABBs parted,
// re-filter) and, for those that stay and have an awake body, the new manifolds; this touches only the contact,
// and reads bodies and the broad-phase tree. Then on the stepping thread, in the contacts' order: the contact
// filter, destruction, waking, the listener's Begin/End/PreSolve and the solver's list. The listener and the filter
// run on the calling thread and in the same order for any worker count (docs/threads.md).
#include <algorithm>

#include "../common/prefetch.h"
#include "tumble/body.h"
#include "tumble/contact.h"
#include "tumble/contact_manager.h"
#include "tumble/fixture.h"
#include "tumble/world.h"
#include "tumble/world_callbacks.h"
#include "world_scratch.h"
#include "world_solver.h"

namespace tumble {

struct NarrowRun {
    World* world;
    bool keepOldManifolds;
};

namespace {

// What the first half found for one contact (WorldScratch::narrowFates).
enum Fate : uint8_t {
    e_refilter = 0x1,     // SetFilterData asked for the filter to run again
    e_active = 0x2,       // a body is awake and not static
    e_overlapping = 0x4,  // the fat AABBs still overlap (only tested when active)
    e_touchChanged = 0x8, // it began or stopped touching (its bodies wake)
    e_solver = 0x10,      // after the update, a contact the solver takes
};

void Add(CollisionStatistics* to, const CollisionStatistics& from) {
    to->gjkCalls += from.gjkCalls;
    to->gjkIters += from.gjkIters;
    to->gjkMaxIters = std::max(to->gjkMaxIters, from.gjkMaxIters);
    to->toiCalls += from.toiCalls;
    to->toiIters += from.toiIters;
    to->toiMaxIters = std::max(to->toiMaxIters, from.toiMaxIters);
    to->toiRootIters += from.toiRootIters;
    to->toiRootMaxIters = std::max(to->toiRootMaxIters, from.toiRootMaxIters);
}

} // namespace

void WorldSolver::NarrowBlock(const Stage& /*stage*/, int32_t begin, int32_t end, int32_t worker, void* context) {
    const NarrowRun& run = *static_cast<const NarrowRun*>(context);
    const ContactManager& manager = run.world->m_contactManager;
    WorldScratch& s = *run.world->m_scratch;
    CollisionStatistics* statistics = &s.workerStatistics[static_cast<std::size_t>(worker)];
    const float speculativeTime = manager.m_speculativeTime;
    const uint32_t stepIndex = manager.m_stepIndex;
    // Memory is asked early for what the update reads and writes, in two waves: a contact's head up to its world
    // manifold eight contacts ahead, then, once that head has arrived, its shapes and bodies four ahead. The walk's
    // time is mostly waiting for these to arrive.
    const auto prefetchContact = [](const Contact* c) {
        PrefetchBytes(c, reinterpret_cast<const char*>(&c->m_worldManifold + 1) - reinterpret_cast<const char*>(c));
    };
    const auto prefetchNeighbours = [](const Contact* c) {
        PrefetchBytes(c->m_bodyA, 2 * cacheLineBytes);
        PrefetchBytes(c->m_bodyB, 2 * cacheLineBytes);
        PrefetchBytes(c->m_shapeA, 2 * cacheLineBytes);
        PrefetchBytes(c->m_shapeB, 2 * cacheLineBytes);
    };
    constexpr int32_t contactDistance = 8;
    constexpr int32_t neighbourDistance = 4;
    for (int32_t i = begin; i < end; ++i) {
        if (i + contactDistance < end) prefetchContact(s.narrowContacts[static_cast<std::size_t>(i + contactDistance)]);
        if (i + neighbourDistance < end)
            prefetchNeighbours(s.narrowContacts[static_cast<std::size_t>(i + neighbourDistance)]);
        Contact* c = s.narrowContacts[static_cast<std::size_t>(i)];
        uint8_t fate = (c->m_flags & Contact::e_filterFlag) != 0 ? e_refilter : 0;
        const Body* bodyA = c->m_bodyA;
        const Body* bodyB = c->m_bodyB;
        const bool activeA = bodyA->IsAwake() && bodyA->GetType() != staticBody;
        const bool activeB = bodyB->IsAwake() && bodyB->GetType() != staticBody;
        if (activeA || activeB) {
            fate |= e_active;
            const int32_t proxyIdA = static_cast<int32_t>(c->m_pairKey >> 32);
            const int32_t proxyIdB = static_cast<int32_t>(c->m_pairKey & 0xffffffffu);
            if (manager.m_broadPhase.TestOverlap(proxyIdA, proxyIdB)) {
                fate |= e_overlapping;
                c->UpdateManifold(speculativeTime, stepIndex, statistics,
                                  run.keepOldManifolds ? &s.oldManifolds[static_cast<std::size_t>(i)] : nullptr);
                const uint32_t flags = c->m_flags;
                const bool touching = (flags & Contact::e_touchingFlag) != 0;
                const bool wasTouching = (flags & Contact::e_wasTouchingFlag) != 0;
                if (touching != wasTouching && (flags & Contact::e_sensorFlag) == 0) fate |= e_touchChanged;
                if ((flags & solverContactMask) == solverContactFlags) fate |= e_solver;
            }
        }
        s.narrowFates[static_cast<std::size_t>(i)] = fate;
    }
}

void WorldSolver::Collide(World* world) {
    ContactManager& manager = world->m_contactManager;
    WorldScratch& s = *world->m_scratch;
    manager.m_solverContacts.clear();
    const TaskSystem* tasks = world->m_taskSystem.workerCount > 1 ? &world->m_taskSystem : nullptr;
    const int32_t workers = tasks != nullptr ? tasks->workerCount : 1;

    // The contacts as the step found them: the second half destroys some (each moves the array's last contact into
    // its place), and visits the rest in this order.
    const int32_t count = static_cast<int32_t>(manager.m_contacts.size());
    ReserveScratch(&s.narrowContacts, manager.m_contacts.size());
    ReserveScratch(&s.narrowFates, manager.m_contacts.size());
    s.narrowContacts.assign(manager.m_contacts.begin(), manager.m_contacts.end());
    s.narrowFates.resize(static_cast<std::size_t>(count));
    ContactListener* listener = manager.m_contactListener;
    if (listener != nullptr) {
        ReserveScratch(&s.oldManifolds, manager.m_contacts.size());
        s.oldManifolds.resize(static_cast<std::size_t>(count));
    }
    s.workerStatistics.assign(static_cast<std::size_t>(WorkerSlots(tasks)), CollisionStatistics{});

    NarrowRun run{world, listener != nullptr};
    s.narrowStages.Clear();
    s.narrowStages.Add(0, 0, count, 64, workers);
    RunStages(s.narrowStages, &WorldSolver::NarrowBlock, nullptr, &run, tasks);
    for (const CollisionStatistics& statistics : s.workerStatistics)
        Add(&manager.m_statistics, statistics);

    // Without a listener most contacts need nothing more: the fates say which to visit, and the solver's list is
    // made from them without reading the contacts again (a second walk over them would wait on memory again).
    static const Manifold noManifold{};
    for (int32_t i = 0; i < count; ++i) {
        const uint8_t fate = s.narrowFates[static_cast<std::size_t>(i)];
        Contact* c = s.narrowContacts[static_cast<std::size_t>(i)];
        if (listener == nullptr && (fate & (e_refilter | e_touchChanged)) == 0 &&
            (fate & (e_active | e_overlapping)) != e_active) {
            if ((fate & e_solver) != 0) manager.m_solverContacts.push_back(c);
            continue;
        }
        if ((fate & e_refilter) != 0) {
            Body* bodyA = c->m_bodyA;
            Body* bodyB = c->m_bodyB;
            if (!bodyB->ShouldCollide(bodyA) ||
                (manager.m_contactFilter != nullptr &&
                 !manager.m_contactFilter->ShouldCollide(c->GetFixtureA(), c->GetFixtureB()))) {
                manager.Destroy(c);
                continue;
            }
            c->m_flags &= ~Contact::e_filterFlag;
        }
        if ((fate & e_active) == 0) continue; // contacts between sleeping or static bodies do not change
        if ((fate & e_overlapping) == 0) {
            manager.Destroy(c); // the fat AABBs parted
            continue;
        }
        if (listener != nullptr) {
            c->ReportUpdate(listener, s.oldManifolds[static_cast<std::size_t>(i)]);
            // PreSolve may have disabled it.
            if ((c->m_flags & solverContactMask) == solverContactFlags) manager.m_solverContacts.push_back(c);
            continue;
        }
        if ((fate & e_touchChanged) != 0) c->ReportUpdate(nullptr, noManifold);
        if ((fate & e_solver) != 0) manager.m_solverContacts.push_back(c);
    }
}

} // namespace tumble
