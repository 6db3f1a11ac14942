// The soft step (spec/solver.md "The step"; the book's Sections 6.5.4-6.5.5 are what it replaces, see
// docs/dynamics.md): islands of awake bodies give the awake set; its bodies' states go into contiguous arrays,
// contacts and joints are prepared once, and each of the step's substeps integrates velocities, warm starts,
// solves with bias, integrates positions and relaxes. Restitution and the impulses for warm starting follow,
// then the bodies are finalised, islands that rest fall asleep, fast bodies get continuous collision and the
// broad-phase learns where everything went.
#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>

#include "../common/prefetch.h"
#include "../joints/joint_solver.h"
#include "tumble/contact.h"
#include "tumble/contact_manager.h"
#include "tumble/fixture.h"
#include "tumble/joint.h"
#include "tumble/timer.h"
#include "tumble/world.h"
#include "world_solver.h"

namespace tumble {

namespace {

/// How far body i's proxies' fat boxes are stretched along its motion: the step's displacement from its pose at the
/// start, unless the body touches something (then it is in a pile or on the ground, whose bodies move with it, and a
/// stretch would only pair it with those ahead of it: docs/dynamic-tree.md, "Fat AABBs and motion").
inline Vec2 ProxyDisplacement(const WorldScratch& s, std::size_t i) {
    if (s.touchingMarks[i] != 0) return Vec2(0.0f, 0.0f);
    return s.bodies[i]->GetTransform().p - s.sims[i].xf0.p;
}

/// A rotation advanced by angle h w: q + h w q_perp, normalised (exact enough for the small angles of a substep,
/// and no trigonometry).
inline Rot IntegrateRotation(const Rot& q, float deltaAngle) {
    const float s = q.s + deltaAngle * q.c;
    const float c = q.c - deltaAngle * q.s;
    const float length = std::sqrt(s * s + c * c);
    const float inv = length > 0.0f ? 1.0f / length : 0.0f;
    Rot r;
    r.s = s * inv;
    r.c = c * inv;
    return r;
}

/// The fastest rotation per substep (rad): a quarter turn keeps IntegrateRotation's error small.
constexpr float maxRotationPerSubstep = 0.25f * pi;

} // namespace

SolverBodyRef GetSolverBodyRef(const Body* body) {
    return WorldSolver::SolverBodyRefOf(body);
}

SolverBodyRef WorldSolver::SolverBodyRefOf(const Body* body) {
    SolverBodyRef ref;
    ref.index = body->m_islandIndex;
    ref.center = body->m_sweep.c;
    ref.localCenter = body->m_sweep.localCenter;
    ref.q = body->m_xf.q;
    ref.angle = body->m_sweep.a;
    if (body->m_type == dynamicBody) {
        ref.invMass = body->m_invMass;
        ref.invI = body->m_invI;
    }
    return ref;
}

ContactSide WorldSolver::SideOf(const WorldScratch& s, const Body* body, int32_t index) {
    // An awake body's copy made by PrepareBodies: contiguous, where the body is not.
    if (index >= 0) return s.contactSides[static_cast<std::size_t>(index)];
    ContactSide side;
    side.center = body->m_sweep.c; // static or asleep: immovable here, at rest
    return side;
}

namespace {

/// The island root of solver index i (path halving: each visit shortens the path for the next).
int32_t FindIsland(std::vector<int32_t>& parent, int32_t i) {
    while (parent[static_cast<std::size_t>(i)] != i) {
        const int32_t grand = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
        parent[static_cast<std::size_t>(i)] = grand;
        i = grand;
    }
    return i;
}

/// Joins the islands of solver indices a and b: the smaller island goes under the larger one's root, which keeps
/// the trees shallow (a pyramid is one island of thousands); between equal sizes the smaller root wins, so the
/// forest does not depend on the order of the calls' arguments.
void JoinIslands(std::vector<int32_t>& parent, std::vector<int32_t>& size, int32_t a, int32_t b) {
    a = FindIsland(parent, a);
    b = FindIsland(parent, b);
    if (a == b) return;
    const int32_t sizeA = size[static_cast<std::size_t>(a)], sizeB = size[static_cast<std::size_t>(b)];
    if (sizeA < sizeB || (sizeA == sizeB && b < a)) std::swap(a, b);
    parent[static_cast<std::size_t>(b)] = a;
    size[static_cast<std::size_t>(a)] = sizeA + sizeB;
}

} // namespace

void WorldSolver::BuildIslands(World* world) {
    WorldScratch& s = *world->m_scratch;
    ContactManager& manager = world->m_contactManager;
    // Reserve for this world's counts, growing geometrically: the buffers stop allocating once the counts stop
    // growing.
    const std::size_t maxContacts = static_cast<std::size_t>(manager.m_contactCount);
    const std::size_t maxJoints = static_cast<std::size_t>(world->m_jointCount);
    const std::size_t maxBodies = static_cast<std::size_t>(world->m_bodyCount);
    ReserveScratch(&s.bodies, maxBodies);
    ReserveScratch(&s.states, maxBodies);
    ReserveScratch(&s.sims, maxBodies);
    ReserveScratch(&s.contactSides, maxBodies);
    ReserveScratch(&s.contacts, maxContacts);
    ReserveScratch(&s.contactEnds, maxContacts);
    ReserveScratch(&s.contactFixups, maxContacts);
    ReserveScratch(&s.lanes, maxContacts);
    ReserveScratch(&s.joints, maxJoints);
    ReserveScratch(&s.anchoredJoints, maxJoints);
    ReserveScratch(&s.islandParent, maxBodies);
    ReserveScratch(&s.islandSize, maxBodies);
    ReserveScratch(&s.touchingMarks, maxBodies);
    ReserveScratch(&s.islandSleepTime, maxBodies);
    ReserveScratch(&s.stack, maxBodies);
    ReserveScratch(&s.fastBodies, maxBodies);
    ReserveScratch(&s.bulletBodies, maxBodies);
    s.bodies.clear();
    s.contacts.clear();
    s.contactEnds.clear();
    s.contactFixups.clear();
    s.joints.clear();
    s.islandParent.clear();
    s.islandSize.clear();
    s.touchingMarks.clear();
    s.stack.clear();

    // A body gets its solver index, and its own island, when it joins the awake set; joining wakes it (without
    // restarting its sleep timer).
    const auto join = [&s](Body* body) {
        body->m_flags |= Body::e_islandFlag | Body::e_awakeFlag;
        const int32_t index = static_cast<int32_t>(s.bodies.size());
        body->m_islandIndex = index;
        s.bodies.push_back(body);
        s.islandParent.push_back(index);
        s.islandSize.push_back(1);
        s.touchingMarks.push_back(0);
    };
    const auto inAwakeSet = [](const Body* body) { return body->m_islandIndex >= 0; };
    // A sleeping body that a touching contact or a joint ties to the awake set wakes, with its island.
    const auto wakeIfTied = [&s, &join, &inAwakeSet](Body* body) {
        if (inAwakeSet(body) || body->GetType() == staticBody || !body->IsEnabled()) return;
        join(body);
        s.stack.push_back(body);
    };
    // Islands are only for sleep: a world that does not sleep joins none.
    const bool islands = world->m_allowSleep;
    const auto link = [&s, islands](const Body* a, const Body* b) {
        if (islands) JoinIslands(s.islandParent, s.islandSize, a->m_islandIndex, b->m_islandIndex);
    };
    // A body with a touching contact: its proxies' fat boxes are not stretched along its motion (UpdateBroadPhase).
    const auto markTouching = [&s](const Body* a, const Body* b) {
        if (a->m_islandIndex >= 0) s.touchingMarks[static_cast<std::size_t>(a->m_islandIndex)] = 1;
        if (b->m_islandIndex >= 0) s.touchingMarks[static_cast<std::size_t>(b->m_islandIndex)] = 1;
    };
    // A contact's solver indices are those of its bodies now; a fixup brings them up to date at the end.
    const auto addContact = [&s](Contact* contact) {
        contact->m_flags |= Contact::e_islandFlag;
        s.contacts.push_back(contact);
        s.contactEnds.push_back({contact->m_bodyA->m_islandIndex, contact->m_bodyB->m_islandIndex});
    };

    // The awake set as the step begins: every awake, enabled, non-static body. Static bodies have no state and do
    // not connect islands: a pile on the ground is not one island with every other pile.
    // Newest first, as the world's list: the order in which the bodies' proxies move decides the order in which
    // new contacts are made, and so the colours (see PrepareConstraints).
    const std::vector<Body*>& worldBodies = world->m_bodies;
    for (std::size_t i = worldBodies.size(); i-- > 0;) {
        if (i >= 8) __builtin_prefetch(worldBodies[i - 8]);
        Body* b = worldBodies[i];
        if (b->IsAwake() && b->IsEnabled() && b->GetType() != staticBody) join(b);
    }
    const int32_t awakeAtStart = static_cast<int32_t>(s.bodies.size());
    const auto awakeBefore = [awakeAtStart](const Body* body) {
        return body->m_islandIndex >= 0 && body->m_islandIndex < awakeAtStart;
    };

    // The narrow phase's contacts with points (speculative points are solved too). Touching ones join islands and
    // wake what they touch; one with a body that was asleep joins its islands at the end, once it is known whether
    // that body wakes. The constraints are prepared once the colours are known (PrepareContacts).
    const std::vector<Contact*>& solverContacts = manager.m_solverContacts;
    const std::size_t solverContactCount = solverContacts.size();
    for (std::size_t i = 0; i < solverContactCount; ++i) {
        if (i + 32 < solverContactCount) PrefetchBytes(solverContacts[i + 32], cacheLineBytes);
        if (i + 16 < solverContactCount) {
            PrefetchBytes(solverContacts[i + 16]->m_bodyA, cacheLineBytes);
            PrefetchBytes(solverContacts[i + 16]->m_bodyB, cacheLineBytes);
        }
        Contact* contact = solverContacts[i];
        // A listener may have changed it after the narrow phase.
        if ((contact->m_flags & (solverContactMask | Contact::e_islandFlag)) != solverContactFlags) continue;
        Body* bodyA = contact->m_bodyA;
        Body* bodyB = contact->m_bodyB;
        const bool awakeA = awakeBefore(bodyA), awakeB = awakeBefore(bodyB);
        if (!awakeA && !awakeB) continue; // a listener put its body to sleep
        addContact(contact);
        const bool settledA = awakeA || bodyA->GetType() == staticBody;
        const bool settledB = awakeB || bodyB->GetType() == staticBody;
        if (settledA && settledB) {
            if (contact->IsTouching()) {
                markTouching(bodyA, bodyB);
                if (awakeA && awakeB) link(bodyA, bodyB);
            }
            continue;
        }
        s.contactFixups.push_back({static_cast<int32_t>(s.contacts.size()) - 1});
        if (contact->IsTouching()) {
            wakeIfTied(bodyA);
            wakeIfTied(bodyB);
        }
    }

    // Joints of the awake set (either body in it, the other enabled) wake their other body. Those held by a static
    // body are solved last, so that in each iteration the anchor has the last word: Gauss-Seidel then carries
    // the other joints' errors to where they are absorbed (a barrel with a weight on its end rests on its limit;
    // the joint grid holds best).
    s.anchoredJoints.clear();
    for (Joint* joint = world->m_jointList; joint != nullptr; joint = joint->m_next) {
        Body* bodyA = joint->m_bodyA;
        Body* bodyB = joint->m_bodyB;
        if (!bodyA->IsEnabled() || !bodyB->IsEnabled()) continue;
        if (!awakeBefore(bodyA) && !awakeBefore(bodyB)) continue;
        joint->m_islandFlag = true;
        const bool anchored = bodyA->GetType() == staticBody || bodyB->GetType() == staticBody;
        (anchored ? s.anchoredJoints : s.joints).push_back(joint);
    }
    std::reverse(s.joints.begin(), s.joints.end()); // oldest first
    s.joints.insert(s.joints.end(), s.anchoredJoints.begin(), s.anchoredJoints.end());
    for (const Joint* joint : s.joints) {
        wakeIfTied(joint->m_bodyA);
        wakeIfTied(joint->m_bodyB);
    }

    // Bodies a listener woke during the narrow phase: their contacts with sleeping and static bodies were passed
    // over there.
    for (Body* b : s.wokenInStep) {
        if (awakeBefore(b)) s.stack.push_back(b);
    }
    s.wokenInStep.clear();

    // The islands that wake: a depth-first search from each woken body over its contacts and joints that are not
    // in the awake set's lists yet (those with a body that was asleep, or static).
    while (!s.stack.empty()) {
        Body* b = s.stack.back();
        s.stack.pop_back();
        for (ContactEdge* ce = b->m_contactList; ce != nullptr; ce = ce->next) {
            Contact* contact = ce->contact;
            if ((contact->m_flags & (solverContactMask | Contact::e_islandFlag)) != solverContactFlags) continue;
            addContact(contact);
            s.contactFixups.push_back({static_cast<int32_t>(s.contacts.size()) - 1});
            if (contact->IsTouching()) wakeIfTied(ce->other);
        }
        for (JointEdge* je = b->m_jointList; je != nullptr; je = je->next) {
            Joint* joint = je->joint;
            if (joint->m_islandFlag || !je->other->IsEnabled()) continue;
            joint->m_islandFlag = true;
            s.joints.push_back(joint);
            wakeIfTied(je->other);
        }
    }

    // Now every body's place is known.
    for (const ContactFixup& fixup : s.contactFixups) {
        const std::size_t k = static_cast<std::size_t>(fixup.constraint);
        Contact* contact = s.contacts[k];
        const Body* bodyA = contact->m_bodyA;
        const Body* bodyB = contact->m_bodyB;
        s.contactEnds[k] = {bodyA->m_islandIndex, bodyB->m_islandIndex};
        if (!contact->IsTouching()) continue;
        markTouching(bodyA, bodyB);
        if (inAwakeSet(bodyA) && inAwakeSet(bodyB)) link(bodyA, bodyB);
    }
    for (const Joint* joint : s.joints) {
        if (inAwakeSet(joint->m_bodyA) && inAwakeSet(joint->m_bodyB)) link(joint->m_bodyA, joint->m_bodyB);
    }
}

void WorldSolver::PrepareBodies(World* world, StepContext* context, int32_t begin, int32_t end) {
    WorldScratch& s = *world->m_scratch;
    const int32_t count = context->bodyCount;
    const float h = context->h;
    const Vec2 gravity = world->m_gravity;
    for (int32_t i = begin; i < end; ++i) {
        if (i + 8 < count) PrefetchBytes(s.bodies[static_cast<std::size_t>(i + 8)], sizeof(Body));
        Body* b = s.bodies[static_cast<std::size_t>(i)];
        BodySim& sim = s.sims[static_cast<std::size_t>(i)];
        BodyState& state = s.states[static_cast<std::size_t>(i)];
        b->m_sweep.c0 = b->m_sweep.c;
        b->m_sweep.a0 = b->m_sweep.a;
        b->m_sweep.alpha0 = 0.0f;
        sim.xf0 = b->m_xf;
        sim.center0 = b->m_sweep.c;
        sim.localCenter = b->m_sweep.localCenter;
        sim.angle0 = b->m_sweep.a;
        sim.angleSum = 0.0f;
        sim.minExtent = b->m_minExtent;
        sim.maxExtent = b->m_maxExtent;
        sim.body = b;
        state.v = b->m_linearVelocity;
        state.w = b->m_angularVelocity;
        state.dp.SetZero();
        state.dq.SetIdentity();
        if (b->m_type == dynamicBody) {
            sim.invMass = b->m_invMass;
            sim.invI = b->m_invI;
            state.flags = e_stateDynamic | (b->IsBullet() ? e_stateBullet : 0u);
            // The per-substep velocity change from gravity and the forces, and the damping factor 1 / (1 + h c)
            // (the Pade approximation of exp(-h c): stable for any step) are the same for every substep.
            sim.deltaV = h * (b->m_invMass * b->m_force + b->m_gravityScale * gravity);
            sim.deltaW = h * b->m_invI * b->m_torque;
            sim.linearDampingFactor = 1.0f / (1.0f + h * b->m_linearDamping);
            sim.angularDampingFactor = 1.0f / (1.0f + h * b->m_angularDamping);
        } else {
            sim.invMass = 0.0f;
            sim.invI = 0.0f;
            state.flags = e_stateKinematic;
            sim.deltaV.SetZero();
            sim.deltaW = 0.0f;
            sim.linearDampingFactor = 1.0f;
            sim.angularDampingFactor = 1.0f;
        }
        ContactSide& side = s.contactSides[static_cast<std::size_t>(i)];
        side.center = sim.center0;
        side.v = state.v;
        side.w = state.w;
        side.invMass = sim.invMass; // zero for a kinematic body
        side.invI = sim.invI;
        side.inAwakeSet = true;
    }
}

void WorldSolver::PrepareContact(World* world, const StepContext& context, std::size_t k, ContactConstraint* out) {
    const WorldScratch& s = *world->m_scratch;
    const Contact* contact = s.contacts[k];
    const ContactEnds ends = s.contactEnds[k];
    // A body is read only when it has no solver index (the contact's line with the body pointers is not needed
    // otherwise).
    const Body* bodyA = ends.indexA >= 0 ? nullptr : contact->m_bodyA;
    const Body* bodyB = ends.indexB >= 0 ? nullptr : contact->m_bodyB;
    PrepareContactConstraint(contact, contact->m_solverManifold, contact->m_worldManifold, context,
                             SideOf(s, bodyA, ends.indexA), ends.indexA, SideOf(s, bodyB, ends.indexB), ends.indexB,
                             out);
}

void WorldSolver::PrefetchContact(const World* world, std::size_t k) {
    const WorldScratch& s = *world->m_scratch;
    const Contact* contact = s.contacts[k];
    // The two lines the preparation reads (contact.h): the solver manifold, the world manifold and the material.
    PrefetchBytes(&contact->m_solverManifold, reinterpret_cast<const char*>(&contact->m_tangentSpeed + 1) -
                                                  reinterpret_cast<const char*>(&contact->m_solverManifold));
    // Each awake body's side; the line with the body pointers only for a body without one.
    const ContactEnds ends = s.contactEnds[k];
    if (ends.indexA >= 0) __builtin_prefetch(&s.contactSides[static_cast<std::size_t>(ends.indexA)]);
    if (ends.indexB >= 0) __builtin_prefetch(&s.contactSides[static_cast<std::size_t>(ends.indexB)]);
    if (ends.indexA < 0 || ends.indexB < 0) __builtin_prefetch(contact);
}

namespace {

/// Items [begin, end) of the PrepareContacts stage: first the wide constraints, each lane's contact prepared and
/// the W of them packed at once (so that the wide array is written in order, whole); then the overflow's.
template <typename W>
void PrepareContactsInto(World* world, WorldScratch& s, std::vector<WideContact<W>>& wide, const StepContext& context,
                         int32_t begin, int32_t end) {
    constexpr int32_t width = W::width;
    const int32_t wideCount = s.wideCount;
    const int32_t* laneContacts = s.laneContacts.data();
    // The contacts (and bodies) of the wide constraint `ahead` places on.
    const auto prefetch = [world, laneContacts](int32_t wi) {
        for (int32_t lane = 0; lane < width; ++lane) {
            const int32_t k = laneContacts[wi * width + lane];
            if (k >= 0) WorldSolver::PrefetchContact(world, static_cast<std::size_t>(k));
        }
    };
    constexpr int32_t ahead = 2;
    const int32_t wideEnd = Min(end, wideCount);
    for (int32_t item = begin; item < wideEnd; ++item) {
        if (item + ahead < wideEnd) prefetch(item + ahead);
        ContactConstraint lanes[W::width];
        for (int32_t lane = 0; lane < width; ++lane) {
            const int32_t k = laneContacts[item * width + lane];
            if (k >= 0) WorldSolver::PrepareContact(world, context, static_cast<std::size_t>(k), &lanes[lane]);
        }
        WideContactSolver<W>::Write(lanes, wide.data() + item);
    }
    const std::vector<int32_t>& overflow = s.graph.Overflow();
    for (int32_t item = Max(begin, wideCount); item < end; ++item) {
        const std::size_t k = static_cast<std::size_t>(item - wideCount);
        WorldSolver::PrepareContact(world, context, static_cast<std::size_t>(overflow[k]), &s.overflowConstraints[k]);
    }
}

/// The solve's impulses of contact k, from its lane or its overflow place.
template <typename W>
ContactImpulses ImpulsesOfContact(const WorldScratch& s, const std::vector<WideContact<W>>& wide, std::size_t k) {
    constexpr int32_t width = W::width;
    const int32_t place = s.lanes[k];
    if (place < 0) return ImpulsesOf(s.overflowConstraints[static_cast<std::size_t>(-1 - place)]);
    return WideContactSolver<W>::ReadLane(wide[static_cast<std::size_t>(place / width)], place % width);
}

/// What ImpulsesOfContact reads of contact k's lane, asked for: each point's impulses (the overflow's are few).
template <typename W>
void PrefetchImpulsesOfContact(const WorldScratch& s, const std::vector<WideContact<W>>& wide, std::size_t k) {
    const int32_t place = s.lanes[k];
    if (place < 0) return;
    for (const WidePoint<W>& point : wide[static_cast<std::size_t>(place / W::width)].points)
        PrefetchBytes(&point.normalImpulse, reinterpret_cast<const char*>(&point.totalTangentImpulse + 1) -
                                                reinterpret_cast<const char*>(&point.normalImpulse));
}

} // namespace

ContactImpulses WorldSolver::ImpulsesOfContact(const World* world, std::size_t k) {
    const WorldScratch& s = *world->m_scratch;
    return world->m_portableLanes ? tumble::ImpulsesOfContact(s, s.widePortable, k)
                                  : tumble::ImpulsesOfContact(s, s.wide, k);
}

void WorldSolver::PrefetchImpulsesOfContact(const World* world, std::size_t k) {
    const WorldScratch& s = *world->m_scratch;
    if (world->m_portableLanes)
        tumble::PrefetchImpulsesOfContact(s, s.widePortable, k);
    else
        tumble::PrefetchImpulsesOfContact(s, s.wide, k);
}

void WorldSolver::PrepareContacts(World* world, const StepContext& context, int32_t begin, int32_t end) {
    WorldScratch& s = *world->m_scratch;
    if (world->m_portableLanes)
        PrepareContactsInto(world, s, s.widePortable, context, begin, end);
    else
        PrepareContactsInto(world, s, s.wide, context, begin, end);
}

void WorldSolver::PrepareConstraints(World* world, StepContext* context) {
    WorldScratch& s = *world->m_scratch;
    for (Joint* joint : s.joints)
        PrepareJoint(joint, context);

    // Colour the contacts (the states say which bodies are dynamic), then plan each colour's SIMD lanes. Newest
    // first: colours are solved in turn, and a structure built from the ground up has its top contacts newest, so
    // the ground's come last in each iteration (the large pyramid's top box drifts 0.059 m so, 0.134 m oldest
    // first). The colours depend on nothing but each contact's solver indices and dynamic bits, in order: when
    // those are the previous step's, so are the colours and lanes, and they are kept.
    const int32_t contactCount = static_cast<int32_t>(s.contacts.size());
    const auto dynamicBit = [context](int32_t index) -> uint64_t {
        return index >= 0 && (context->states[index].flags & e_stateDynamic) != 0 ? 1u : 0u;
    };
    s.colourKeys.resize(static_cast<std::size_t>(contactCount));
    for (int32_t i = 0; i < contactCount; ++i) {
        const ContactEnds ends = s.contactEnds[static_cast<std::size_t>(i)];
        s.colourKeys[static_cast<std::size_t>(i)] =
            uint64_t(static_cast<uint32_t>(ends.indexA)) << 33 | dynamicBit(ends.indexA) << 32 |
            uint64_t(static_cast<uint32_t>(ends.indexB)) << 1 | dynamicBit(ends.indexB);
    }
    const bool portable = world->m_portableLanes;
    const bool keep = s.colouredBodyCount == context->bodyCount && s.colouredPortable == portable &&
                      s.colourKeys == s.previousColourKeys;
    s.colourKeys.swap(s.previousColourKeys);
    if (!keep) {
        s.graph.Reset(context->bodyCount);
        // The keys (swapped into previousColourKeys) hold the dynamic bits.
        for (int32_t i = contactCount - 1; i >= 0; --i) {
            const ContactEnds ends = s.contactEnds[static_cast<std::size_t>(i)];
            const uint64_t key = s.previousColourKeys[static_cast<std::size_t>(i)];
            s.graph.Add(i, ends.indexA, (key >> 32 & 1u) != 0, ends.indexB, (key & 1u) != 0);
        }
        s.colouredBodyCount = context->bodyCount;
        s.colouredPortable = portable;
    }

    // Each contact's packed place (wide index * width + lane), or its place in the overflow's array, and each
    // lane's contact: the PrepareContacts stage goes through the lanes.
    const auto plan = [&s, contactCount, keep](auto* wide) {
        using Wide = typename std::remove_reference_t<decltype(*wide)>::value_type;
        using Solver = WideContactSolver<decltype(Wide::invMassA)>;
        constexpr int32_t width = decltype(Wide::invMassA)::width;
        if (!keep) {
            s.lanes.assign(static_cast<std::size_t>(contactCount), -1);
            int32_t begin = 0;
            for (int32_t c = 0; c < ConstraintGraph::colorCount; ++c) {
                const std::vector<int32_t>& order = s.graph.Colour(c);
                const int32_t count = static_cast<int32_t>(order.size());
                s.colours[c].begin = begin;
                s.colours[c].count = Solver::WideCount(count);
                for (int32_t k = 0; k < count; ++k)
                    s.lanes[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])] = begin * width + k;
                begin += s.colours[c].count;
            }
            const std::vector<int32_t>& overflow = s.graph.Overflow();
            for (std::size_t k = 0; k < overflow.size(); ++k)
                s.lanes[static_cast<std::size_t>(overflow[k])] = -1 - static_cast<int32_t>(k);
            ReserveScratch(wide, static_cast<std::size_t>(begin));
            wide->resize(static_cast<std::size_t>(begin));
            s.wideCount = begin;
            // And the other way: each lane's contact, -1 for a colour's unused last lanes.
            ReserveScratch(&s.laneContacts, static_cast<std::size_t>(begin * width));
            s.laneContacts.assign(static_cast<std::size_t>(begin * width), -1);
            for (int32_t k = 0; k < contactCount; ++k) {
                const int32_t place = s.lanes[static_cast<std::size_t>(k)];
                if (place >= 0) s.laneContacts[static_cast<std::size_t>(place)] = k;
            }
        }
    };
    if (portable)
        plan(&s.widePortable);
    else
        plan(&s.wide);
    ReserveScratch(&s.overflowConstraints, s.graph.Overflow().size());
    s.overflowConstraints.resize(s.graph.Overflow().size());
}

void WorldSolver::IntegrateVelocities(StepContext* context, int32_t begin, int32_t end) {
    const float maxSpeed = context->maxLinearSpeed;
    const float maxSpeedSquared = maxSpeed * maxSpeed;
    // The book's caps per step (maxTranslation, maxRotation), and a quarter turn per substep.
    const float maxW = Min(maxRotationPerSubstep * context->inv_h, maxRotation * context->inv_dt);
    for (int32_t i = begin; i < end; ++i) {
        BodyState& state = context->states[i];
        if ((state.flags & e_stateDynamic) == 0) continue; // kinematic bodies keep their velocity
        const BodySim& sim = context->sims[i];
        Vec2 v = sim.linearDampingFactor * (state.v + sim.deltaV);
        float w = sim.angularDampingFactor * (state.w + sim.deltaW);
        if (Dot(v, v) > maxSpeedSquared) v *= maxSpeed / v.Length();
        if (w * w > maxW * maxW) w = w > 0.0f ? maxW : -maxW;
        state.v = v;
        state.w = w;
    }
}

void WorldSolver::IntegratePositions(StepContext* context, int32_t begin, int32_t end) {
    const float h = context->h;
    for (int32_t i = begin; i < end; ++i) {
        BodyState& state = context->states[i];
        state.dq = IntegrateRotation(state.dq, h * state.w);
        state.dp += h * state.v;
        context->sims[i].angleSum += h * state.w;
    }
}

namespace {

// The joints, then the overflow's contacts: one block, before the colours, as they may share bodies.
void JointsAndOverflow(WorldScratch& s, StepContext* context, int32_t pass) {
    ContactConstraint* overflow = s.overflowConstraints.data();
    const int32_t overflowCount = static_cast<int32_t>(s.overflowConstraints.size());
    switch (pass) {
        case 0:
            for (Joint* joint : s.joints)
                WarmStartJoint(joint, context);
            WarmStartContacts(context, overflow, overflowCount);
            break;
        case 1:
        case 2:
            for (Joint* joint : s.joints)
                SolveJoint(joint, context, pass == 1);
            SolveContacts(context, overflow, overflowCount, pass == 1);
            break;
        default:
            ApplyContactRestitution(context, overflow, overflowCount);
            break;
    }
}

// Items [begin, end) of a colour: its wide constraints from begin.
template <typename W>
void ColourBlock(WorldScratch& s, std::vector<WideContact<W>>& wide, StepContext* context, int32_t kind, int32_t colour,
                 int32_t begin, int32_t end) {
    WideContact<W>* block = wide.data() + s.colours[colour].begin + begin;
    const int32_t count = end - begin;
    switch (kind) {
        case SolverStageKind::warmStartColour:
            WideContactSolver<W>::WarmStart(context, block, count);
            break;
        case SolverStageKind::solveColour:
            WideContactSolver<W>::Solve(context, block, count, true);
            break;
        case SolverStageKind::relaxColour:
            WideContactSolver<W>::Solve(context, block, count, false);
            break;
        default:
            WideContactSolver<W>::Restitution(context, block, count);
            break;
    }
}

} // namespace

void WorldSolver::StoreImpulses(World* world, int32_t begin, int32_t end) {
    WorldScratch& s = *world->m_scratch;
    for (int32_t n = begin; n < end; ++n) {
        const std::size_t i = static_cast<std::size_t>(n);
        if (n + 8 < end) PrefetchBytes(s.contacts[i + 8], sizeof(Contact));
        // The lanes are in colour order, not the contacts': their impulses are asked for well ahead.
        if (n + 16 < end) PrefetchImpulsesOfContact(world, i + 16);
        Contact* contact = s.contacts[i];
        contact->m_flags &= ~Contact::e_islandFlag; // here rather than in a pass of its own: one visit per contact
        Manifold& manifold = contact->m_solverManifold;
        const ContactImpulses impulses = ImpulsesOfContact(world, i);
        for (int32_t j = 0; j < manifold.pointCount; ++j) {
            manifold.points[j].normalImpulse = impulses.normal[j];
            manifold.points[j].tangentImpulse = impulses.tangent[j];
        }
        // The program's manifold holds the touching subset, in the same order.
        Manifold& touching = contact->m_manifold;
        if (touching.pointCount == manifold.pointCount) {
            for (int32_t j = 0; j < manifold.pointCount; ++j) {
                touching.points[j].normalImpulse = manifold.points[j].normalImpulse;
                touching.points[j].tangentImpulse = manifold.points[j].tangentImpulse;
            }
            continue;
        }
        for (int32_t k = 0, j = 0; k < touching.pointCount; ++k) {
            while (j < manifold.pointCount && manifold.points[j].id.key != touching.points[k].id.key)
                ++j;
            if (j == manifold.pointCount) break;
            touching.points[k].normalImpulse = manifold.points[j].normalImpulse;
            touching.points[k].tangentImpulse = manifold.points[j].tangentImpulse;
        }
    }
}

void WorldSolver::FinalizeBodies(World* world, StepContext* context, int32_t begin, int32_t end) {
    WorldScratch& s = *world->m_scratch;
    const bool continuous = world->m_continuousPhysics;
    const float dt = context->dt;
    constexpr float twoPi = 2.0f * pi;
    for (int32_t i = begin; i < end; ++i) {
        if (i + 8 < end) PrefetchBytes(context->sims[i + 8].body, sizeof(Body));
        const BodyState& state = context->states[i];
        const BodySim& sim = context->sims[i];
        Body* b = sim.body;
        // The new pose from the motion since the start of the step. The angle is the rotation's, taken to the
        // turn that the summed substep angles reached (a fast spinner may pass half a turn in one step).
        const Vec2 center = sim.center0 + state.dp;
        Rot q = Mul(sim.xf0.q, state.dq);
        const float mag = std::sqrt(q.s * q.s + q.c * q.c);
        q.s /= mag;
        q.c /= mag;
        float delta = Atan2(state.dq.s, state.dq.c);
        delta += twoPi * std::round((sim.angleSum - delta) / twoPi);
        b->m_sweep.c = center;
        b->m_sweep.a = sim.angle0 + delta;
        b->m_xf.q = q;
        b->m_xf.p = center - Mul(q, sim.localCenter);
        b->m_linearVelocity = state.v;
        b->m_angularVelocity = state.w;

        // Fast enough to pass half its smallest size in a step: continuous collision (the lists are made from
        // these marks in solver order once every block is done, so they do not depend on the blocks).
        uint8_t& mark = s.continuousMarks[static_cast<std::size_t>(i)];
        mark = 0;
        if (!continuous || (state.flags & e_stateDynamic) == 0) continue;
        const float travel = dt * (state.v.Length() + Abs(state.w) * sim.maxExtent);
        if (0.5f * sim.minExtent >= travel) continue;
        mark = (state.flags & e_stateBullet) != 0 ? 2 : 1;
    }
}

void WorldSolver::CollectFastBodies(World* world, const StepContext& context) {
    WorldScratch& s = *world->m_scratch;
    s.fastBodies.clear();
    s.bulletBodies.clear();
    for (int32_t i = 0; i < context.bodyCount; ++i) {
        const uint8_t mark = s.continuousMarks[static_cast<std::size_t>(i)];
        if (mark == 1) s.fastBodies.push_back(i);
        if (mark == 2) s.bulletBodies.push_back(i);
    }
}

namespace {

struct StageRun {
    World* world;
    StepContext* context;
    Profile* profile;
    Timer* timer;
};

} // namespace

void WorldSolver::ExecuteStage(const Stage& stage, int32_t begin, int32_t end, int32_t /*worker*/, void* runContext) {
    const StageRun& run = *static_cast<const StageRun*>(runContext);
    World* world = run.world;
    StepContext* context = run.context;
    WorldScratch& s = *world->m_scratch;
    const bool portable = world->m_portableLanes;
    switch (stage.kind) {
        case SolverStageKind::prepareBodies:
            PrepareBodies(world, context, begin, end);
            break;
        case SolverStageKind::prepareContacts:
            PrepareContacts(world, *context, begin, end);
            break;
        case SolverStageKind::integrateVelocities:
            IntegrateVelocities(context, begin, end);
            break;
        case SolverStageKind::warmStartJoints:
            JointsAndOverflow(s, context, 0);
            break;
        case SolverStageKind::solveJoints:
            JointsAndOverflow(s, context, 1);
            break;
        case SolverStageKind::relaxJoints:
            JointsAndOverflow(s, context, 2);
            break;
        case SolverStageKind::restitutionOverflow:
            JointsAndOverflow(s, context, 3);
            break;
        case SolverStageKind::warmStartColour:
        case SolverStageKind::solveColour:
        case SolverStageKind::relaxColour:
        case SolverStageKind::restitutionColour:
            if (portable)
                ColourBlock(s, s.widePortable, context, stage.kind, stage.colour, begin, end);
            else
                ColourBlock(s, s.wide, context, stage.kind, stage.colour, begin, end);
            break;
        case SolverStageKind::integratePositions:
            IntegratePositions(context, begin, end);
            break;
        case SolverStageKind::storeImpulses:
            StoreImpulses(world, begin, end);
            break;
        case SolverStageKind::synchronizeBodies:
            SynchronizeBodies(world, begin, end);
            break;
        default:
            FinalizeBodies(world, context, begin, end);
            break;
    }
}

void WorldSolver::StageComplete(const Stage& stage, void* runContext) {
    const StageRun& run = *static_cast<const StageRun*>(runContext);
    Profile* p = run.profile;
    const float ms = run.timer->Lap();
    switch (stage.kind) {
        case SolverStageKind::prepareBodies:
        case SolverStageKind::prepareContacts:
            p->prepare += ms;
            break;
        case SolverStageKind::integrateVelocities:
            p->integrateVelocities += ms;
            break;
        case SolverStageKind::warmStartJoints:
        case SolverStageKind::warmStartColour:
            p->warmStart += ms;
            break;
        case SolverStageKind::solveJoints:
        case SolverStageKind::solveColour:
            p->solveConstraints += ms;
            break;
        case SolverStageKind::integratePositions:
            p->integratePositions += ms;
            break;
        case SolverStageKind::relaxJoints:
        case SolverStageKind::relaxColour:
            p->relax += ms;
            break;
        case SolverStageKind::restitutionOverflow:
        case SolverStageKind::restitutionColour:
            p->restitution += ms;
            break;
        case SolverStageKind::storeImpulses:
            p->storeImpulses += ms;
            break;
        case SolverStageKind::synchronizeBodies:
            p->broadphase += ms;
            break;
        default:
            p->finalize += ms;
            break;
    }
}

void WorldSolver::ReportPostSolve(World* world, const StepContext& context) {
    (void)context;
    ContactListener* listener = world->m_contactManager.m_contactListener;
    if (listener == nullptr) return;
    WorldScratch& s = *world->m_scratch;
    const std::size_t count = s.contacts.size();
    for (std::size_t i = 0; i < count; ++i) {
        Contact* contact = s.contacts[i];
        if (!contact->IsTouching()) continue; // speculative only: the program never saw it begin
        const ContactImpulses impulses = ImpulsesOfContact(world, i);
        const Manifold& all = contact->m_solverManifold;
        const Manifold& touching = contact->m_manifold;
        // The impulses of the touching points, over the whole step.
        ContactImpulse impulse;
        impulse.count = touching.pointCount;
        for (int32_t k = 0, j = 0; k < touching.pointCount; ++k) {
            while (j < all.pointCount && all.points[j].id.key != touching.points[k].id.key)
                ++j;
            const bool found = j < all.pointCount;
            impulse.normalImpulses[k] = found ? impulses.totalNormal[j] : 0.0f;
            impulse.tangentImpulses[k] = found ? impulses.totalTangent[j] : 0.0f;
        }
        listener->PostSolve(contact, &impulse);
    }
}

void WorldSolver::Sleep(World* world, const StepContext& context) {
    // No timers while sleeping is off (World::SetAllowSleeping restarts them).
    if (!world->m_allowSleep) return;
    WorldScratch& s = *world->m_scratch;
    constexpr float linTolSqr = linearSleepTolerance * linearSleepTolerance;
    constexpr float angTolSqr = angularSleepTolerance * angularSleepTolerance;
    const float dt = context.dt;
    const int32_t count = static_cast<int32_t>(s.bodies.size());
    s.islandSleepTime.assign(s.bodies.size(), 3.4e38f);
    // Each body's timer, and each island's least.
    for (int32_t i = 0; i < count; ++i) {
        Body* b = s.bodies[static_cast<std::size_t>(i)];
        float& islandTime = s.islandSleepTime[static_cast<std::size_t>(FindIsland(s.islandParent, i))];
        if ((b->m_flags & Body::e_autoSleepFlag) == 0 || b->m_angularVelocity * b->m_angularVelocity > angTolSqr ||
            Dot(b->m_linearVelocity, b->m_linearVelocity) > linTolSqr) {
            b->m_sleepTime = 0.0f;
            islandTime = 0.0f;
        } else {
            b->m_sleepTime += dt;
            islandTime = Min(islandTime, b->m_sleepTime);
        }
    }
    // An island sleeps as a whole.
    for (int32_t i = 0; i < count; ++i) {
        if (s.islandSleepTime[static_cast<std::size_t>(FindIsland(s.islandParent, i))] >= timeToSleep)
            s.bodies[static_cast<std::size_t>(i)]->SetAwake(false);
    }
}

void WorldSolver::SynchronizeBodies(World* world, int32_t begin, int32_t end) {
    WorldScratch& s = *world->m_scratch;
    const BroadPhase& broadPhase = world->m_contactManager.m_broadPhase;
    for (int32_t n = begin; n < end; ++n) {
        const std::size_t i = static_cast<std::size_t>(n);
        if (n + 4 < end) __builtin_prefetch(s.bodies[i + 4]->m_fixtureList);
        Body* b = s.bodies[i];
        // The island flags are cleared for the next step here (the contacts' were cleared by StoreImpulses).
        b->m_flags &= ~Body::e_islandFlag;
        b->m_islandIndex = -1;
        const Vec2 displacement = ProxyDisplacement(s, i);
        bool leaves = false;
        for (Fixture* f = b->m_fixtureList; f != nullptr; f = f->m_next)
            leaves = f->UpdateProxyBoxes(broadPhase, b->m_xf, displacement) || leaves;
        s.moveMarks[i] = leaves ? 1 : 0;
    }
}

void WorldSolver::UpdateBroadPhase(World* world, const TaskSystem* tasks, void* run) {
    WorldScratch& s = *world->m_scratch;
    // Every awake body's proxy boxes on the workers; then, here and in solver order, the few that left their fat
    // AABBs move in the tree (the same tree operations in the same order as moving every body here would make).
    const int32_t count = static_cast<int32_t>(s.bodies.size());
    const int32_t workers = tasks != nullptr ? tasks->workerCount : 1;
    s.moveMarks.resize(s.bodies.size());
    s.stages.Clear();
    s.stages.Add(SolverStageKind::synchronizeBodies, 0, count, 64, workers);
    RunStages(s.stages, &ExecuteStage, &StageComplete, run, tasks);
    // The boxes are those the workers computed.
    for (std::size_t i = 0; i < s.bodies.size(); ++i) {
        if (s.moveMarks[i] == 0) continue;
        const Vec2 displacement = ProxyDisplacement(s, i);
        for (Fixture* f = s.bodies[i]->m_fixtureList; f != nullptr; f = f->m_next)
            f->MoveProxies(&world->m_contactManager.m_broadPhase, displacement);
    }
    for (Joint* j : s.joints)
        j->m_islandFlag = false;
    world->m_contactManager.FindNewContacts();
}

void WorldSolver::Step(World* world, float dt, int32_t subStepCount, Profile* profile) {
    Timer timer;
    StepContext context;
    context.dt = dt;
    context.inv_dt = 1.0f / dt;
    context.subStepCount = subStepCount;
    context.h = dt / static_cast<float>(subStepCount);
    context.inv_h = 1.0f / context.h;
    context.dtRatio = world->m_inv_dt0 * dt;
    context.enableWarmStarting = world->m_warmStarting;
    // Contacts no stiffer than a quarter of the substep rate: stiffer springs are not resolved by the substeps.
    const float contactHertz = Min(world->m_contactHertz, 0.25f * static_cast<float>(subStepCount) * context.inv_dt);
    context.contactSoftness = MakeSoft(contactHertz, world->m_contactDampingRatio, context.h);
    context.staticSoftness = MakeSoft(2.0f * contactHertz, world->m_contactDampingRatio, context.h);
    context.jointSoftness = MakeSoft(world->m_jointHertz, world->m_jointDampingRatio, context.h);
    context.maxContactPushSpeed = world->m_contactPushSpeed;
    context.maxLinearSpeed = maxTranslation * context.inv_dt;

    WorldScratch& s = *world->m_scratch;
    const TaskSystem* tasks = world->m_taskSystem.workerCount > 1 ? &world->m_taskSystem : nullptr;
    const int32_t workers = tasks != nullptr ? tasks->workerCount : 1;
    BuildIslands(world);
    profile->islands = timer.Lap();

    const int32_t bodyCount = static_cast<int32_t>(s.bodies.size());
    s.states.resize(s.bodies.size());
    s.sims.resize(s.bodies.size());
    s.contactSides.resize(s.bodies.size());
    s.continuousMarks.resize(s.bodies.size());
    context.states = s.states.data();
    context.sims = s.sims.data();
    context.bodyCount = bodyCount;
    StageRun run{world, &context, profile, &timer};

    // The bodies' states, in parallel; then, on this thread, the joints' preparation and the colours.
    StageList& stages = s.stages;
    stages.Clear();
    stages.Add(SolverStageKind::prepareBodies, 0, bodyCount, 64, workers);
    RunStages(stages, &ExecuteStage, &StageComplete, &run, tasks);
    PrepareConstraints(world, &context);
    profile->prepare += timer.Lap();

    // The rest of the soft step as one run of stages, every worker going through them in this order: the
    // contacts' constraints into their lanes, then the substeps.
    const int32_t contactCount = static_cast<int32_t>(s.contacts.size());
    const bool jointsOrOverflow = !s.joints.empty() || !s.graph.Overflow().empty();
    const auto addColours = [&](int32_t kind) {
        for (int32_t c = 0; c < ConstraintGraph::colorCount; ++c)
            if (s.colours[c].count > 0) stages.Add(kind, c, s.colours[c].count, 4, workers);
    };
    stages.Clear();
    stages.Add(SolverStageKind::prepareContacts, 0, s.wideCount + static_cast<int32_t>(s.overflowConstraints.size()), 8,
               workers);
    for (int32_t i = 0; i < subStepCount; ++i) {
        stages.Add(SolverStageKind::integrateVelocities, 0, bodyCount, 64, workers);
        if (jointsOrOverflow) stages.Add(SolverStageKind::warmStartJoints, 0, 1, 1, workers);
        addColours(SolverStageKind::warmStartColour);
        if (jointsOrOverflow) stages.Add(SolverStageKind::solveJoints, 0, 1, 1, workers);
        addColours(SolverStageKind::solveColour);
        stages.Add(SolverStageKind::integratePositions, 0, bodyCount, 64, workers);
        if (jointsOrOverflow) stages.Add(SolverStageKind::relaxJoints, 0, 1, 1, workers);
        addColours(SolverStageKind::relaxColour);
    }
    if (!s.overflowConstraints.empty()) stages.Add(SolverStageKind::restitutionOverflow, 0, 1, 1, workers);
    addColours(SolverStageKind::restitutionColour);
    stages.Add(SolverStageKind::storeImpulses, 0, contactCount, 64, workers);
    stages.Add(SolverStageKind::finalizeBodies, 0, bodyCount, 64, workers);
    RunStages(stages, &ExecuteStage, &StageComplete, &run, tasks);

    CollectFastBodies(world, context);
    ReportPostSolve(world, context);
    Sleep(world, context);
    profile->finalize += timer.Lap();

    SolveContinuous(world, &context);
    profile->continuous = timer.Lap();

    UpdateBroadPhase(world, tasks, &run);
    profile->broadphase += timer.Lap();
}

} // namespace tumble
