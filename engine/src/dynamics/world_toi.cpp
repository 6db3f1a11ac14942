// Continuous collision (the book's Section 8.1, time of impact): after the discrete step, find the earliest
// time of impact among the contacts of fast bodies, move the two bodies back to it, solve a small island there
// and carry them through the rest of the step; repeat until no impact remains. Dynamic bodies are swept against
// static and kinematic ones always, bullets against dynamic ones too.
#include "tumble/contact.h"
#include "tumble/fixture.h"
#include "tumble/time_of_impact.h"
#include "tumble/world.h"
#include "world_solver.h"

namespace tumble {

void World::SolveTOI(const TimeStep& step) {
    WorldSolver::SolveTOI(this, step);
}

void WorldSolver::SolveTOI(World* world, const TimeStep& step) {
    WorldScratch& s = *world->m_scratch;
    ContactManager& cm = world->m_contactManager;

    if (world->m_stepComplete) {
        for (Body* b = world->m_bodyList; b != nullptr; b = b->m_next) {
            b->m_flags &= ~Body::e_islandFlag;
            b->m_sweep.alpha0 = 0.0f;
        }
        for (Contact* c = cm.m_contactList; c != nullptr; c = c->m_next) {
            c->m_flags &= ~(Contact::e_toiFlag | Contact::e_islandFlag);
            c->m_toiCount = 0;
            c->m_toi = 1.0f;
        }
    }

    for (;;) {
        // Find the earliest time of impact.
        Contact* minContact = nullptr;
        float minAlpha = 1.0f;
        for (Contact* c = cm.m_contactList; c != nullptr; c = c->m_next) {
            if (!c->IsEnabled()) continue;
            // Too many sub-steps on this contact already: let the position solver handle it.
            if (c->m_toiCount > maxSubSteps) continue;

            float alpha = 1.0f;
            if ((c->m_flags & Contact::e_toiFlag) != 0) {
                alpha = c->m_toi; // cached from an earlier sub-step of this step
            } else {
                Fixture* fA = c->m_fixtureA;
                Fixture* fB = c->m_fixtureB;
                if (fA->m_isSensor || fB->m_isSensor) continue;
                Body* bA = fA->m_body;
                Body* bB = fB->m_body;
                const BodyType typeA = bA->m_type;
                const BodyType typeB = bB->m_type;
                const bool activeA = bA->IsAwake() && typeA != staticBody;
                const bool activeB = bB->IsAwake() && typeB != staticBody;
                if (!activeA && !activeB) continue;
                // Dynamic against dynamic only when one is a bullet.
                const bool collideA = bA->IsBullet() || typeA != dynamicBody;
                const bool collideB = bB->IsBullet() || typeB != dynamicBody;
                if (!collideA && !collideB) continue;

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
                if (output.state == TOIOutput::e_touching)
                    alpha = Min(alpha0 + (1.0f - alpha0) * output.t, 1.0f);
                else
                    alpha = 1.0f;
                c->m_toi = alpha;
                c->m_flags |= Contact::e_toiFlag;
            }
            if (alpha < minAlpha) {
                minContact = c;
                minAlpha = alpha;
            }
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
                if (contact->m_fixtureA->m_isSensor || contact->m_fixtureB->m_isSensor) continue;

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
            for (ContactEdge* ce = body->m_contactList; ce != nullptr; ce = ce->next)
                ce->contact->m_flags &= ~(Contact::e_toiFlag | Contact::e_islandFlag);
        }

        // The bodies moved: new contacts may be needed before the next event.
        cm.FindNewContacts();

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
