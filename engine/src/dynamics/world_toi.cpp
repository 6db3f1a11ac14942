// Continuous collision (the book's Section 8.1, time of impact): after the discrete step, find the earliest
// time of impact among the contacts of fast bodies, move the two bodies back to it, solve a small island there
// and carry them through the rest of the step; repeat until no impact remains. Dynamic bodies are swept against
// static and kinematic ones always, bullets against dynamic ones too.
#include <algorithm>
#include <vector>

#include "tumble/contact.h"
#include "tumble/fixture.h"
#include "tumble/time_of_impact.h"
#include "tumble/world.h"
#include "world_solver.h"

namespace tumble {

void World::SolveTOI(const TimeStep& step) {
    WorldSolver::SolveTOI(this, step);
}

namespace {

// std::push_heap keeps the greatest element on top: "later" makes it a min-heap of (alpha, candidate index), so
// equal times are taken in contact-list order.
bool LaterEvent(const TOIEvent& a, const TOIEvent& b) {
    if (a.alpha != b.alpha) return a.alpha > b.alpha;
    return a.candidate > b.candidate;
}

} // namespace

bool WorldSolver::IsTOICandidate(const Contact* c) {
    if ((c->m_flags & Contact::e_sensorFlag) != 0) return false;
    const Body* bA = c->m_fixtureA->m_body;
    const Body* bB = c->m_fixtureB->m_body;
    // Dynamic against dynamic only when one is a bullet.
    const bool collideA = bA->IsBullet() || bA->m_type != dynamicBody;
    const bool collideB = bB->IsBullet() || bB->m_type != dynamicBody;
    return collideA || collideB;
}

float WorldSolver::EvaluateTOI(Contact* c) {
    if (!c->IsEnabled()) return 1.0f;
    // Too many sub-steps on this contact already: let the position solver handle it.
    if (c->m_toiCount > maxSubSteps) return 1.0f;
    if ((c->m_flags & Contact::e_toiFlag) != 0) return c->m_toi; // cached from an earlier sub-step

    Fixture* fA = c->m_fixtureA;
    Fixture* fB = c->m_fixtureB;
    Body* bA = fA->m_body;
    Body* bB = fB->m_body;
    const bool activeA = bA->IsAwake() && bA->m_type != staticBody;
    const bool activeB = bB->IsAwake() && bB->m_type != staticBody;
    if (!activeA && !activeB) return 1.0f; // not cached: an event that wakes a body invalidates its contacts

    // Put both sweeps on the same time interval.
    float alpha0 = bA->m_sweep.alpha0;
    if (bA->m_sweep.alpha0 < bB->m_sweep.alpha0) {
        alpha0 = bB->m_sweep.alpha0;
        bA->m_sweep.Advance(alpha0);
    } else if (bB->m_sweep.alpha0 < bA->m_sweep.alpha0) {
        alpha0 = bA->m_sweep.alpha0;
        bB->m_sweep.Advance(alpha0);
    }

    TOIInput input;
    input.proxyA.Set(fA->m_shape, c->m_indexA);
    input.proxyB.Set(fB->m_shape, c->m_indexB);
    input.sweepA = bA->m_sweep;
    input.sweepB = bB->m_sweep;
    input.tMax = 1.0f;
    TOIOutput output;
    TimeOfImpact(&output, &input);
    // output.t is a fraction of the remaining interval [alpha0, 1].
    float alpha = 1.0f;
    if (output.state == TOIOutput::e_touching) alpha = Min(alpha0 + (1.0f - alpha0) * output.t, 1.0f);
    c->m_toi = alpha;
    c->m_flags |= Contact::e_toiFlag;
    return alpha;
}

void WorldSolver::SolveTOI(World* world, const TimeStep& step) {
    WorldScratch& s = *world->m_scratch;
    ContactManager& cm = world->m_contactManager;

    const bool newStep = world->m_stepComplete;
    if (newStep) {
        for (Body* b = world->m_bodyList; b != nullptr; b = b->m_next) {
            b->m_flags &= ~Body::e_islandFlag;
            b->m_sweep.alpha0 = 0.0f;
        }
    }

    // Only the contacts of fast-moving kinds can have events, and after an event only the contacts of the bodies
    // it moved need a new time of impact: keep those few in an array and their times in a min-heap, instead of
    // rescanning every contact of the world for every event.
    std::vector<TOICandidate>& candidates = s.toiCandidates;
    std::vector<TOIEvent>& heap = s.toiHeap;
    std::vector<int32_t>& dirty = s.toiDirty;
    candidates.clear();
    heap.clear();
    dirty.clear();
    const auto addCandidate = [&candidates](Contact* c) {
        c->m_toiCandidate = static_cast<int32_t>(candidates.size());
        TOICandidate candidate;
        candidate.contact = c;
        candidates.push_back(candidate);
    };
    for (Contact* c = cm.m_contactList; c != nullptr; c = c->m_next) {
        if (newStep) {
            c->m_flags &= ~(Contact::e_toiFlag | Contact::e_islandFlag);
            c->m_toiCount = 0;
            c->m_toi = 1.0f;
        }
        c->m_toiCandidate = -1;
        if (IsTOICandidate(c)) addCandidate(c);
    }
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const float alpha = EvaluateTOI(candidates[i].contact);
        if (alpha < 1.0f) heap.push_back(TOIEvent{alpha, static_cast<int32_t>(i), 0});
    }
    std::make_heap(heap.begin(), heap.end(), LaterEvent);

    for (;;) {
        // The earliest live event: entries of recomputed candidates are stale, and a contact may have been
        // disabled since its time was taken.
        Contact* minContact = nullptr;
        float minAlpha = 1.0f;
        while (!heap.empty()) {
            const TOIEvent top = heap.front();
            std::pop_heap(heap.begin(), heap.end(), LaterEvent);
            heap.pop_back();
            const TOICandidate& candidate = candidates[static_cast<std::size_t>(top.candidate)];
            if (candidate.version != top.version) continue;
            Contact* c = candidate.contact;
            if (!c->IsEnabled() || c->m_toiCount > maxSubSteps) continue;
            minContact = c;
            minAlpha = top.alpha;
            break;
        }

        if (minContact == nullptr || 1.0f - 10.0f * 1.1920929e-7f < minAlpha) {
            world->m_stepComplete = true;
            break;
        }

        // Move the two bodies to the time of impact.
        Body* bA = minContact->m_fixtureA->m_body;
        Body* bB = minContact->m_fixtureB->m_body;
        const Sweep backupA = bA->m_sweep;
        const Sweep backupB = bB->m_sweep;
        bA->Advance(minAlpha);
        bB->Advance(minAlpha);

        // The contact may not actually touch there (the TOI target separation is not the manifold's).
        minContact->Update(cm.m_contactListener);
        minContact->m_flags &= ~Contact::e_toiFlag;
        ++minContact->m_toiCount;
        if (!minContact->IsEnabled() || !minContact->IsTouching()) {
            // Restore the sweeps and skip this contact for the rest of the step.
            minContact->SetEnabled(false);
            bA->m_sweep = backupA;
            bB->m_sweep = backupB;
            bA->SynchronizeTransform();
            bB->SynchronizeTransform();
            continue;
        }

        bA->SetAwake(true);
        bB->SetAwake(true);

        // The event's island: the two bodies, their touching contacts with static bodies (and, for bullets, with
        // dynamic ones), and the bodies on the other side of those, moved to the same time.
        s.bodies.clear();
        s.contacts.clear();
        bA->m_islandIndex = 0;
        s.bodies.push_back(bA);
        bB->m_islandIndex = 1;
        s.bodies.push_back(bB);
        s.contacts.push_back(minContact);
        bA->m_flags |= Body::e_islandFlag;
        bB->m_flags |= Body::e_islandFlag;
        minContact->m_flags |= Contact::e_islandFlag;

        Body* eventBodies[2] = {bA, bB};
        for (Body* body : eventBodies) {
            if (body->m_type != dynamicBody) continue;
            for (ContactEdge* ce = body->m_contactList; ce != nullptr; ce = ce->next) {
                if (static_cast<int32_t>(s.contacts.size()) == maxTOIContacts) break;
                Contact* contact = ce->contact;
                if ((contact->m_flags & Contact::e_islandFlag) != 0) continue;
                Body* other = ce->other;
                // Only bullets sub-step against other dynamic bodies.
                if (other->m_type == dynamicBody && !body->IsBullet() && !other->IsBullet()) continue;
                if ((contact->m_flags & Contact::e_sensorFlag) != 0) continue;

                // Move the other body to the time of impact (unless already there) and look at the contact.
                const Sweep backup = other->m_sweep;
                if ((other->m_flags & Body::e_islandFlag) == 0) other->Advance(minAlpha);
                contact->Update(cm.m_contactListener);
                if (!contact->IsEnabled() || !contact->IsTouching()) {
                    other->m_sweep = backup;
                    other->SynchronizeTransform();
                    continue;
                }
                contact->m_flags |= Contact::e_islandFlag;
                s.contacts.push_back(contact);
                if ((other->m_flags & Body::e_islandFlag) != 0) continue;
                other->m_flags |= Body::e_islandFlag;
                if (other->m_type != staticBody) other->SetAwake(true);
                other->m_islandIndex = static_cast<int32_t>(s.bodies.size());
                s.bodies.push_back(other);
            }
        }

        // The rest of the step, without warm starting (the impulses would be of the wrong scale).
        TimeStep subStep;
        subStep.dt = (1.0f - minAlpha) * step.dt;
        subStep.inv_dt = subStep.dt > 0.0f ? 1.0f / subStep.dt : 0.0f;
        subStep.dtRatio = 1.0f;
        subStep.positionIterations = 20;
        subStep.velocityIterations = step.velocityIterations;
        subStep.warmStarting = false;
        SolveTOIIsland(world, subStep, bA->m_islandIndex, bB->m_islandIndex);

        // Release the island's bodies; their contacts need new times of impact.
        for (Body* body : s.bodies) {
            body->m_flags &= ~Body::e_islandFlag;
            if (body->m_type != dynamicBody) continue;
            body->SynchronizeFixtures();
            for (ContactEdge* ce = body->m_contactList; ce != nullptr; ce = ce->next) {
                Contact* contact = ce->contact;
                contact->m_flags &= ~(Contact::e_toiFlag | Contact::e_islandFlag);
                if (contact->m_toiCandidate < 0) continue;
                TOICandidate& candidate = candidates[static_cast<std::size_t>(contact->m_toiCandidate)];
                if (candidate.dirty) continue;
                candidate.dirty = true;
                ++candidate.version;
                dirty.push_back(contact->m_toiCandidate);
            }
        }

        // The bodies moved: new contacts may be needed before the next event. The contact manager puts new
        // contacts at the head of its list.
        Contact* const oldHead = cm.m_contactList;
        cm.FindNewContacts();
        for (Contact* c = cm.m_contactList; c != oldHead; c = c->m_next) {
            if (!IsTOICandidate(c)) continue;
            addCandidate(c);
            candidates.back().dirty = true;
            dirty.push_back(c->m_toiCandidate);
        }

        for (const int32_t index : dirty) {
            TOICandidate& candidate = candidates[static_cast<std::size_t>(index)];
            candidate.dirty = false;
            const float alpha = EvaluateTOI(candidate.contact);
            if (alpha >= 1.0f) continue;
            heap.push_back(TOIEvent{alpha, index, candidate.version});
            std::push_heap(heap.begin(), heap.end(), LaterEvent);
        }
        dirty.clear();

        if (world->m_subStepping) {
            world->m_stepComplete = false;
            break;
        }
    }
}

void WorldSolver::SolveTOIIsland(World* world, const TimeStep& subStep, int32_t toiIndexA, int32_t toiIndexB) {
    WorldScratch& s = *world->m_scratch;
    const int32_t bodyCount = static_cast<int32_t>(s.bodies.size());
    const int32_t contactCount = static_cast<int32_t>(s.contacts.size());
    s.states.resize(s.bodies.size());
    s.velocityConstraints.resize(s.contacts.size());
    s.positionConstraints.resize(s.contacts.size());
    SolverBody* states = s.states.data();
    ContactVelocityConstraint* vcs = s.velocityConstraints.data();
    ContactPositionConstraint* pcs = s.positionConstraints.data();

    for (int32_t i = 0; i < bodyCount; ++i) {
        const Body* b = s.bodies[static_cast<std::size_t>(i)];
        SolverBody& state = states[i];
        state.c = b->m_sweep.c;
        state.a = b->m_sweep.a;
        state.v = b->m_linearVelocity;
        state.w = b->m_angularVelocity;
        state.invMass = b->m_invMass;
        state.invI = b->m_invI;
    }
    for (int32_t i = 0; i < contactCount; ++i) {
        const Contact* c = s.contacts[static_cast<std::size_t>(i)];
        vcs[i].indexA = c->m_fixtureA->m_body->m_islandIndex;
        vcs[i].indexB = c->m_fixtureB->m_body->m_islandIndex;
    }
    InitializeContactConstraints(subStep, s.contacts.data(), contactCount, states, vcs, pcs);

    // Push the two event bodies out of overlap first.
    for (int32_t i = 0; i < subStep.positionIterations; ++i) {
        if (SolveTOIContactPositions(states, pcs, contactCount, toiIndexA, toiIndexB)) break;
    }

    // That corrected position is the new start of their sweeps (a leap of faith to a safe state).
    Body* bA = s.bodies[static_cast<std::size_t>(toiIndexA)];
    Body* bB = s.bodies[static_cast<std::size_t>(toiIndexB)];
    bA->m_sweep.c0 = states[toiIndexA].c;
    bA->m_sweep.a0 = states[toiIndexA].a;
    bB->m_sweep.c0 = states[toiIndexB].c;
    bB->m_sweep.a0 = states[toiIndexB].a;

    // The velocity constraints at the corrected positions; no warm starting for an event.
    InitializeContactConstraints(subStep, s.contacts.data(), contactCount, states, vcs, pcs);
    for (int32_t i = 0; i < subStep.velocityIterations; ++i)
        SolveContactVelocities(states, vcs, contactCount);
    // The impulses are not stored: they belong to a partial step and would spoil the next warm start.

    const float h = subStep.dt;
    for (int32_t i = 0; i < bodyCount; ++i) {
        SolverBody& state = states[i];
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

        Body* b = s.bodies[static_cast<std::size_t>(i)];
        if (b->m_type == staticBody) continue;
        b->m_sweep.c = state.c;
        b->m_sweep.a = state.a;
        b->m_linearVelocity = v;
        b->m_angularVelocity = w;
        b->SynchronizeTransform();
    }

    Report(world->m_contactManager.m_contactListener, s.contacts.data(), vcs, contactCount);
}

} // namespace tumble
