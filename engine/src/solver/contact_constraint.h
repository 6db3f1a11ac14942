// Contact constraints of the soft step (spec/solver.md). A contact point's normal row
//   C = s (separation, negative when overlapping),  Cdot = dot(vB + wB x rB - vA - wA x rA, n) >= 0,
// is solved as a soft constraint: while the point is apart (s > 0) the bias s / h lets the bodies close the gap
// in one substep but never pulls (speculative); once it overlaps, the soft bias pushes it out at most at
// maxContactPushSpeed, and the relax pass (no bias, rigid) removes the velocity that pushing added. The current
// separation comes from the base separation at the start of the step and the bodies' motion since (dp, dq), so
// the narrow phase runs once per step however many substeps there are. Friction is the same row along the
// tangent, clamped to friction * the normal impulse; restitution is applied once after the substeps.
//
// These are the scalar constraints: every contact is prepared into one, which goes straight into its colour's SIMD
// lane (contact_solver_wide.h) or, for the overflow, into an array solved by the functions below.
#pragma once

#include <cstdint>

#include "body_state.h"
#include "softness.h"
#include "step_context.h"
#include "tumble/settings.h"

namespace tumble {

class Contact;
struct Manifold;
struct WorldManifold;

struct ContactConstraintPoint {
    Vec2 anchorA, anchorB;            ///< the point relative to each centre of mass, at the start of the step (m)
    float baseSeparation = 0.0f;      ///< separation minus dot(anchorB - anchorA, normal) (m)
    float relativeVelocity = 0.0f;    ///< normal approach speed before the step, for restitution (m/s)
    float normalImpulse = 0.0f;       ///< accumulated over the current substep (N s)
    float tangentImpulse = 0.0f;      ///< (N s)
    float totalNormalImpulse = 0.0f;  ///< applied over the whole step, for PostSolve (N s)
    float totalTangentImpulse = 0.0f; ///< (N s)
    float normalMass = 0.0f;          ///< 1 / effective mass along the normal (kg)
    float tangentMass = 0.0f;         ///< (kg)
};

struct ContactConstraint {
    ContactConstraintPoint points[maxManifoldPoints];
    Vec2 normal; ///< world, from A to B
    float invMassA = 0.0f, invIA = 0.0f, invMassB = 0.0f, invIB = 0.0f;
    float friction = 0.0f;
    float restitution = 0.0f;
    float restitutionThreshold = 0.0f; ///< approach speed below which the point does not bounce (m/s)
    float tangentSpeed = 0.0f;
    Softness softness;
    int32_t indexA = -1; ///< solver index, -1 for a body without state (static)
    int32_t indexB = -1;
    int32_t pointCount = 0;
};

/// One side of a contact: its body as the step starts, as the contact solver sees it. 32 bytes, aligned: the
/// preparation reads an awake body's (PrepareBodies writes one per solver index) in one cache line.
struct alignas(32) ContactSide {
    Vec2 center;
    Vec2 v;
    float w = 0.0f;
    float invMass = 0.0f, invI = 0.0f;
    bool inAwakeSet = false; ///< has a solver index this step; otherwise it is immovable here (static, asleep)
};
static_assert(sizeof(ContactSide) == 32, "one awake body's side: half a cache line");

/// The allowed overlap (m): contacts push only past it, so that a resting contact keeps its manifold points.
inline constexpr float contactSlop = linearSlop;

/// Fills a constraint from a contact's solver manifold (touching and speculative points) and its world form (the
/// narrow phase's, at the transforms the step starts from), with its bodies as the step starts. indexA / indexB
/// are the solver indices (-1: static or asleep).
void PrepareContactConstraint(const Contact* contact, const Manifold& manifold, const WorldManifold& worldManifold,
                              const StepContext& context, const ContactSide& a, int32_t indexA, const ContactSide& b,
                              int32_t indexB, ContactConstraint* constraint);

/// What the solve leaves of a constraint's points: the last substep's impulses (to warm start the next step) and
/// the totals over the step (for PostSolve).
struct ContactImpulses {
    float normal[maxManifoldPoints] = {};
    float tangent[maxManifoldPoints] = {};
    float totalNormal[maxManifoldPoints] = {};
    float totalTangent[maxManifoldPoints] = {};
};

inline ContactImpulses ImpulsesOf(const ContactConstraint& constraint) {
    ContactImpulses impulses;
    for (int32_t j = 0; j < maxManifoldPoints; ++j) {
        impulses.normal[j] = constraint.points[j].normalImpulse;
        impulses.tangent[j] = constraint.points[j].tangentImpulse;
        impulses.totalNormal[j] = constraint.points[j].totalNormalImpulse;
        impulses.totalTangent[j] = constraint.points[j].totalTangentImpulse;
    }
    return impulses;
}

// The scalar solver, for the overflow (contacts that fit no colour), constraints [0, count) in order. The relax
// pass (useBias false) ends a substep: it adds each point's accumulated impulse to its step total.
void WarmStartContacts(StepContext* context, ContactConstraint* constraints, int32_t count);
void SolveContacts(StepContext* context, ContactConstraint* constraints, int32_t count, bool useBias);
void ApplyContactRestitution(StepContext* context, ContactConstraint* constraints, int32_t count);

} // namespace tumble
