// The contact solver (the book's Sections 6.5.4-6.5.5): sequential impulses with warm starting, friction and a
// block solver for two-point manifolds in the velocity phase, non-linear Gauss-Seidel in the position phase.
// It works only on contiguous arrays: SolverBody states and the constraint arrays below, referring to bodies by
// their slot in the SolverBody array. The constraints are plain data, so a later version can colour the
// constraint graph and solve independent constraints in SIMD lanes or on several threads.
#pragma once

#include <cstdint>

#include "tumble/collision.h"
#include "tumble/math.h"
#include "tumble/time_step.h"

namespace tumble {

class Contact;

/// One manifold point of a velocity constraint. 36 bytes. The lever arms are kept only as their cross products with
/// the normal and the tangent: that is all the iterations need (w x r . n = w (r x n), r x (lambda n) = lambda (r x
/// n)).
struct VelocityConstraintPoint {
    float rnA = 0.0f, rnB = 0.0f; // Cross(rA, normal), Cross(rB, normal), r from each centre of mass to the point (m)
    float rtA = 0.0f, rtB = 0.0f; // Cross(rA, tangent), Cross(rB, tangent) (m)
    float normalImpulse = 0.0f;   // accumulated (N s)
    float tangentImpulse = 0.0f;  // accumulated (N s)
    float normalMass = 0.0f;      // 1 / effective mass along the normal (1/kg)
    float tangentMass = 0.0f;     // 1 / effective mass along the tangent (1/kg)
    float velocityBias = 0.0f;    // restitution target (m/s)
};
static_assert(sizeof(VelocityConstraintPoint) == 36, "keep the velocity constraint point compact");

/// The velocity-phase data of one contact. 156 bytes.
struct ContactVelocityConstraint {
    VelocityConstraintPoint points[maxManifoldPoints];
    Vec2 normal;        // world, from A to B
    Mat22 normalMass;   // inverse of K, for the block solver
    Mat22 K;            // the 2x2 effective-mass matrix of a two-point manifold
    int32_t indexA = 0; // slots in the SolverBody array
    int32_t indexB = 0;
    float invMassA = 0.0f, invMassB = 0.0f;
    float invIA = 0.0f, invIB = 0.0f;
    float friction = 0.0f;
    float restitution = 0.0f;
    float tangentSpeed = 0.0f;
    int32_t pointCount = 0;
    int32_t contactIndex = 0; // which Contact* it came from, for storing impulses
};
static_assert(sizeof(ContactVelocityConstraint) == 156, "ContactVelocityConstraint is hot: keep its size pinned");

/// The position-phase data of one contact (manifold geometry in body frames). 88 bytes.
struct ContactPositionConstraint {
    Vec2 localPoints[maxManifoldPoints];
    Vec2 localNormal;
    Vec2 localPoint;
    int32_t indexA = 0;
    int32_t indexB = 0;
    float invMassA = 0.0f, invMassB = 0.0f;
    Vec2 localCenterA, localCenterB;
    float invIA = 0.0f, invIB = 0.0f;
    Manifold::Type type = Manifold::e_circles;
    float radiusA = 0.0f, radiusB = 0.0f;
    int32_t pointCount = 0;
};
static_assert(sizeof(ContactPositionConstraint) == 88, "ContactPositionConstraint is hot: keep its size pinned");

/// Fills the constraints of contacts[0, count) from the contacts' manifolds and the current body states; the
/// indexA/indexB of each velocity constraint must already be set (by the island builder). Warm-start impulses are
/// the manifold's scaled by step.dtRatio, or zero when warm starting is off. Restitution targets use the
/// velocities in bodies, so call it after the velocities are integrated.
void InitializeContactConstraints(const TimeStep& step, Contact* const* contacts, int32_t count,
                                  const SolverBody* bodies, ContactVelocityConstraint* vcs,
                                  ContactPositionConstraint* pcs);
/// Applies the accumulated impulses (warm starting, Section 6.5.4).
void WarmStartContacts(SolverBody* bodies, const ContactVelocityConstraint* vcs, int32_t count);
/// One sequential-impulse iteration over the constraints: friction, then the normal (block solver for two
/// points).
void SolveContactVelocities(SolverBody* bodies, ContactVelocityConstraint* vcs, int32_t count);
/// Copies the accumulated impulses back into the manifolds, for the next step's warm start.
void StoreContactImpulses(const ContactVelocityConstraint* vcs, int32_t count, Contact* const* contacts);
/// One non-linear Gauss-Seidel iteration of the position phase; true when no point overlaps more than
/// 3 linearSlop.
bool SolveContactPositions(SolverBody* bodies, const ContactPositionConstraint* pcs, int32_t count);
/// The time-of-impact variant: only the bodies in slots toiIndexA and toiIndexB move.
bool SolveTOIContactPositions(SolverBody* bodies, const ContactPositionConstraint* pcs, int32_t count,
                              int32_t toiIndexA, int32_t toiIndexB);

} // namespace tumble
