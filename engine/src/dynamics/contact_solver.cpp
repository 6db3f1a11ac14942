// The contact solver: see contact_solver.h. The derivations are the book's Section 6.5.4 (velocity constraint
// Cdot = dot(vB + wB x rB - vA - wA x rA, n) >= 0 with impulse lambda = -m_eff * Cdot, clamped so the accumulated
// impulse stays >= 0; friction the same along the tangent, clamped to +-mu * normal impulse) and 6.5.5 (position
// constraint C = separation + linearSlop, corrected by a Baumgarte fraction of C per iteration).
#include "contact_solver.h"

#include "tumble/body.h"
#include "tumble/contact.h"
#include "tumble/error.h"
#include "tumble/fixture.h"
#include "tumble/settings.h"

namespace tumble {

namespace {

/// Above this condition number the 2x2 block is ill-conditioned (two nearly coincident points) and the second
/// point is dropped.
constexpr float maxConditionNumber = 1000.0f;

/// The separation and contact point of manifold point `index` at the current positions (Section 6.5.5).
struct PositionManifold {
    Vec2 normal;
    Vec2 point;
    float separation;

    PositionManifold(const ContactPositionConstraint& pc, const Transform& xfA, const Transform& xfB, int32_t index) {
        switch (pc.type) {
            case Manifold::e_circles: {
                const Vec2 pointA = Mul(xfA, pc.localPoint);
                const Vec2 pointB = Mul(xfB, pc.localPoints[0]);
                normal = pointB - pointA;
                if (normal.Normalize() == 0.0f) normal.Set(1.0f, 0.0f);
                point = 0.5f * (pointA + pointB);
                separation = Dot(pointB - pointA, normal) - pc.radiusA - pc.radiusB;
                break;
            }
            case Manifold::e_faceA: {
                normal = Mul(xfA.q, pc.localNormal);
                const Vec2 planePoint = Mul(xfA, pc.localPoint);
                const Vec2 clipPoint = Mul(xfB, pc.localPoints[index]);
                separation = Dot(clipPoint - planePoint, normal) - pc.radiusA - pc.radiusB;
                point = clipPoint;
                break;
            }
            case Manifold::e_faceB:
            default: {
                normal = Mul(xfB.q, pc.localNormal);
                const Vec2 planePoint = Mul(xfB, pc.localPoint);
                const Vec2 clipPoint = Mul(xfA, pc.localPoints[index]);
                separation = Dot(clipPoint - planePoint, normal) - pc.radiusA - pc.radiusB;
                point = clipPoint;
                normal = -normal; // keep it from A to B
                break;
            }
        }
    }
};

inline Transform BodyTransform(const SolverBody& b, const Vec2& localCenter) {
    Transform xf;
    xf.q.Set(b.a);
    xf.p = b.c - Mul(xf.q, localCenter);
    return xf;
}

template <bool toi>
bool SolvePositions(SolverBody* bodies, const ContactPositionConstraint* pcs, int32_t count, int32_t toiIndexA,
                    int32_t toiIndexB) {
    float minSeparation = 0.0f;
    const float factor = toi ? toiBaumgarte : baumgarte;
    for (int32_t i = 0; i < count; ++i) {
        const ContactPositionConstraint& pc = pcs[i];
        SolverBody& bodyA = bodies[pc.indexA];
        SolverBody& bodyB = bodies[pc.indexB];
        float mA = pc.invMassA, iA = pc.invIA, mB = pc.invMassB, iB = pc.invIB;
        if constexpr (toi) {
            // Only the two bodies of the time-of-impact event move; the others are as good as static.
            if (pc.indexA != toiIndexA && pc.indexA != toiIndexB) mA = iA = 0.0f;
            if (pc.indexB != toiIndexA && pc.indexB != toiIndexB) mB = iB = 0.0f;
        }
        Vec2 cA = bodyA.c, cB = bodyB.c;
        float aA = bodyA.a, aB = bodyB.a;
        for (int32_t j = 0; j < pc.pointCount; ++j) {
            Transform xfA, xfB;
            xfA.q.Set(aA);
            xfB.q.Set(aB);
            xfA.p = cA - Mul(xfA.q, pc.localCenterA);
            xfB.p = cB - Mul(xfB.q, pc.localCenterB);
            const PositionManifold psm(pc, xfA, xfB, j);
            const Vec2 rA = psm.point - cA;
            const Vec2 rB = psm.point - cB;
            minSeparation = Min(minSeparation, psm.separation);
            // Remove a fraction of the overlap beyond the slop, at most maxLinearCorrection per iteration.
            const float C = Clamp(factor * (psm.separation + linearSlop), -maxLinearCorrection, 0.0f);
            const float rnA = Cross(rA, psm.normal);
            const float rnB = Cross(rB, psm.normal);
            const float K = mA + mB + iA * rnA * rnA + iB * rnB * rnB;
            const float impulse = K > 0.0f ? -C / K : 0.0f;
            const Vec2 P = impulse * psm.normal;
            cA -= mA * P;
            aA -= iA * Cross(rA, P);
            cB += mB * P;
            aB += iB * Cross(rB, P);
        }
        bodyA.c = cA;
        bodyA.a = aA;
        bodyB.c = cB;
        bodyB.a = aB;
    }
    // Overlap up to 3 slops (1.5 for TOI) is accepted: pushing further would only make stacks jitter.
    return minSeparation >= (toi ? -1.5f : -3.0f) * linearSlop;
}

} // namespace

void InitializeContactConstraints(const TimeStep& step, Contact* const* contacts, int32_t count,
                                  const SolverBody* bodies, ContactVelocityConstraint* vcs,
                                  ContactPositionConstraint* pcs) {
    for (int32_t i = 0; i < count; ++i) {
        const Contact* contact = contacts[i];
        const Manifold* manifold = contact->GetManifold();
        const Fixture* fixtureA = contact->GetFixtureA();
        const Fixture* fixtureB = contact->GetFixtureB();
        const float radiusA = fixtureA->GetShape()->m_radius;
        const float radiusB = fixtureB->GetShape()->m_radius;
        const Vec2 localCenterA = fixtureA->GetBody()->GetLocalCenter();
        const Vec2 localCenterB = fixtureB->GetBody()->GetLocalCenter();
        const int32_t pointCount = manifold->pointCount;
        TUMBLE_ASSERT(pointCount > 0);

        ContactVelocityConstraint& vc = vcs[i];
        const SolverBody& bA = bodies[vc.indexA];
        const SolverBody& bB = bodies[vc.indexB];
        vc.friction = contact->GetFriction();
        vc.restitution = contact->GetRestitution();
        vc.tangentSpeed = contact->GetTangentSpeed();
        vc.invMassA = bA.invMass;
        vc.invMassB = bB.invMass;
        vc.invIA = bA.invI;
        vc.invIB = bB.invI;
        vc.contactIndex = i;
        vc.pointCount = pointCount;
        vc.K.SetZero();
        vc.normalMass.SetZero();

        ContactPositionConstraint& pc = pcs[i];
        pc.indexA = vc.indexA;
        pc.indexB = vc.indexB;
        pc.invMassA = bA.invMass;
        pc.invMassB = bB.invMass;
        pc.invIA = bA.invI;
        pc.invIB = bB.invI;
        pc.localCenterA = localCenterA;
        pc.localCenterB = localCenterB;
        pc.localNormal = manifold->localNormal;
        pc.localPoint = manifold->localPoint;
        pc.pointCount = pointCount;
        pc.radiusA = radiusA;
        pc.radiusB = radiusB;
        pc.type = manifold->type;

        for (int32_t j = 0; j < pointCount; ++j) {
            const ManifoldPoint& mp = manifold->points[j];
            VelocityConstraintPoint& vcp = vc.points[j];
            // Warm starting: last step's impulses, rescaled when the time step changed.
            vcp.normalImpulse = step.warmStarting ? step.dtRatio * mp.normalImpulse : 0.0f;
            vcp.tangentImpulse = step.warmStarting ? step.dtRatio * mp.tangentImpulse : 0.0f;
            pc.localPoints[j] = mp.localPoint;
        }

        // World-space geometry at the current positions.
        const Transform xfA = BodyTransform(bA, localCenterA);
        const Transform xfB = BodyTransform(bB, localCenterB);
        WorldManifold worldManifold;
        worldManifold.Initialize(manifold, xfA, radiusA, xfB, radiusB);
        vc.normal = worldManifold.normal;
        const Vec2 tangent = Cross(vc.normal, 1.0f);
        const float mA = vc.invMassA, mB = vc.invMassB, iA = vc.invIA, iB = vc.invIB;

        for (int32_t j = 0; j < pointCount; ++j) {
            VelocityConstraintPoint& vcp = vc.points[j];
            const Vec2 rA = worldManifold.points[j] - bA.c;
            const Vec2 rB = worldManifold.points[j] - bB.c;
            vcp.rnA = Cross(rA, vc.normal);
            vcp.rnB = Cross(rB, vc.normal);
            vcp.rtA = Cross(rA, tangent);
            vcp.rtB = Cross(rB, tangent);
            const float kNormal = mA + mB + iA * vcp.rnA * vcp.rnA + iB * vcp.rnB * vcp.rnB;
            vcp.normalMass = kNormal > 0.0f ? 1.0f / kNormal : 0.0f;
            const float kTangent = mA + mB + iA * vcp.rtA * vcp.rtA + iB * vcp.rtB * vcp.rtB;
            vcp.tangentMass = kTangent > 0.0f ? 1.0f / kTangent : 0.0f;
            // Restitution: aim for -e times the approach speed, but only above the threshold, so that resting
            // contacts do not jitter.
            vcp.velocityBias = 0.0f;
            const float vRel = Dot(vc.normal, bB.v - bA.v) + bB.w * vcp.rnB - bA.w * vcp.rnA;
            if (vRel < -velocityThreshold) vcp.velocityBias = -vc.restitution * vRel;
        }

        // The block solver needs the 2x2 effective mass of both points together.
        if (pointCount == 2) {
            const VelocityConstraintPoint& p1 = vc.points[0];
            const VelocityConstraintPoint& p2 = vc.points[1];
            const float rn1A = p1.rnA, rn1B = p1.rnB;
            const float rn2A = p2.rnA, rn2B = p2.rnB;
            const float k11 = mA + mB + iA * rn1A * rn1A + iB * rn1B * rn1B;
            const float k22 = mA + mB + iA * rn2A * rn2A + iB * rn2B * rn2B;
            const float k12 = mA + mB + iA * rn1A * rn2A + iB * rn1B * rn2B;
            if (k11 * k11 < maxConditionNumber * (k11 * k22 - k12 * k12)) {
                vc.K.ex.Set(k11, k12);
                vc.K.ey.Set(k12, k22);
                vc.normalMass = vc.K.GetInverse();
            } else {
                // Nearly redundant points: keep one (the solver would be ill-conditioned with both).
                vc.pointCount = 1;
            }
        }
    }
}

void WarmStartContacts(SolverBody* bodies, const ContactVelocityConstraint* vcs, int32_t count) {
    for (int32_t i = 0; i < count; ++i) {
        const ContactVelocityConstraint& vc = vcs[i];
        SolverBody& a = bodies[vc.indexA];
        SolverBody& b = bodies[vc.indexB];
        const Vec2 normal = vc.normal;
        const Vec2 tangent = Cross(normal, 1.0f);
        for (int32_t j = 0; j < vc.pointCount; ++j) {
            const VelocityConstraintPoint& vcp = vc.points[j];
            const Vec2 P = vcp.normalImpulse * normal + vcp.tangentImpulse * tangent;
            a.v -= vc.invMassA * P;
            a.w -= vc.invIA * (vcp.normalImpulse * vcp.rnA + vcp.tangentImpulse * vcp.rtA);
            b.v += vc.invMassB * P;
            b.w += vc.invIB * (vcp.normalImpulse * vcp.rnB + vcp.tangentImpulse * vcp.rtB);
        }
    }
}

void SolveContactVelocities(SolverBody* bodies, ContactVelocityConstraint* vcs, int32_t count) {
    for (int32_t i = 0; i < count; ++i) {
        ContactVelocityConstraint& vc = vcs[i];
        SolverBody& bodyA = bodies[vc.indexA];
        SolverBody& bodyB = bodies[vc.indexB];
        const float mA = vc.invMassA, iA = vc.invIA, mB = vc.invMassB, iB = vc.invIB;
        Vec2 vA = bodyA.v, vB = bodyB.v;
        float wA = bodyA.w, wB = bodyB.w;
        const Vec2 normal = vc.normal;
        const Vec2 tangent = Cross(normal, 1.0f);
        const int32_t pointCount = vc.pointCount;

        // Friction first: non-penetration matters more, so it gets the last word.
        for (int32_t j = 0; j < pointCount; ++j) {
            VelocityConstraintPoint& vcp = vc.points[j];
            // The relative velocity of the contact point along the tangent.
            const float vt = Dot(vB - vA, tangent) + wB * vcp.rtB - wA * vcp.rtA - vc.tangentSpeed;
            float lambda = vcp.tangentMass * (-vt);
            // Coulomb's law: the friction impulse is bounded by mu times the normal impulse.
            const float maxFriction = vc.friction * vcp.normalImpulse;
            const float newImpulse = Clamp(vcp.tangentImpulse + lambda, -maxFriction, maxFriction);
            lambda = newImpulse - vcp.tangentImpulse;
            vcp.tangentImpulse = newImpulse;
            const Vec2 P = lambda * tangent;
            vA -= mA * P;
            wA -= iA * lambda * vcp.rtA;
            vB += mB * P;
            wB += iB * lambda * vcp.rtB;
        }

        if (pointCount == 1) {
            VelocityConstraintPoint& vcp = vc.points[0];
            const float vn = Dot(vB - vA, normal) + wB * vcp.rnB - wA * vcp.rnA;
            float lambda = -vcp.normalMass * (vn - vcp.velocityBias);
            // Clamp the accumulated impulse, not the increment (Section 6.5.4): contacts push, never pull.
            const float newImpulse = Max(vcp.normalImpulse + lambda, 0.0f);
            lambda = newImpulse - vcp.normalImpulse;
            vcp.normalImpulse = newImpulse;
            const Vec2 P = lambda * normal;
            vA -= mA * P;
            wA -= iA * lambda * vcp.rnA;
            vB += mB * P;
            wB += iB * lambda * vcp.rnB;
        } else {
            // The block solver: solve both normal impulses together as the linear complementarity problem
            //   vn = K x + b,  x >= 0,  vn >= 0,  x_i vn_i = 0,
            // with x the total impulses and b the velocities with the old impulses removed. Try the four cases
            // in turn (both active, only 1, only 2, none) and take the first that satisfies the conditions.
            VelocityConstraintPoint& cp1 = vc.points[0];
            VelocityConstraintPoint& cp2 = vc.points[1];
            const Vec2 a(cp1.normalImpulse, cp2.normalImpulse);
            const float dvn = Dot(vB - vA, normal);
            const float vn1 = dvn + wB * cp1.rnB - wA * cp1.rnA;
            const float vn2 = dvn + wB * cp2.rnB - wA * cp2.rnA;
            Vec2 b(vn1 - cp1.velocityBias, vn2 - cp2.velocityBias);
            b -= Mul(vc.K, a);

            Vec2 x;
            bool solved = false;
            // Case 1: both points active, vn = 0.
            x = -Mul(vc.normalMass, b);
            if (x.x >= 0.0f && x.y >= 0.0f) solved = true;
            // Case 2: point 1 active, point 2 separating.
            if (!solved) {
                x.Set(-cp1.normalMass * b.x, 0.0f);
                const float vn2x = vc.K.ex.y * x.x + b.y;
                if (x.x >= 0.0f && vn2x >= 0.0f) solved = true;
            }
            // Case 3: point 2 active, point 1 separating.
            if (!solved) {
                x.Set(0.0f, -cp2.normalMass * b.y);
                const float vn1x = vc.K.ey.x * x.y + b.x;
                if (x.y >= 0.0f && vn1x >= 0.0f) solved = true;
            }
            // Case 4: both separating.
            if (!solved) {
                x.SetZero();
                if (b.x >= 0.0f && b.y >= 0.0f) solved = true;
            }
            // If no case holds (rounding), keep the old impulses: applying nothing is safe.
            if (solved) {
                const Vec2 d = x - a;
                const Vec2 P = (d.x + d.y) * normal;
                vA -= mA * P;
                wA -= iA * (d.x * cp1.rnA + d.y * cp2.rnA);
                vB += mB * P;
                wB += iB * (d.x * cp1.rnB + d.y * cp2.rnB);
                cp1.normalImpulse = x.x;
                cp2.normalImpulse = x.y;
            }
        }

        bodyA.v = vA;
        bodyA.w = wA;
        bodyB.v = vB;
        bodyB.w = wB;
    }
}

void StoreContactImpulses(const ContactVelocityConstraint* vcs, int32_t count, Contact* const* contacts) {
    for (int32_t i = 0; i < count; ++i) {
        const ContactVelocityConstraint& vc = vcs[i];
        Manifold* manifold = contacts[vc.contactIndex]->GetManifold();
        for (int32_t j = 0; j < vc.pointCount; ++j) {
            manifold->points[j].normalImpulse = vc.points[j].normalImpulse;
            manifold->points[j].tangentImpulse = vc.points[j].tangentImpulse;
        }
    }
}

bool SolveContactPositions(SolverBody* bodies, const ContactPositionConstraint* pcs, int32_t count) {
    return SolvePositions<false>(bodies, pcs, count, -1, -1);
}

bool SolveTOIContactPositions(SolverBody* bodies, const ContactPositionConstraint* pcs, int32_t count,
                              int32_t toiIndexA, int32_t toiIndexB) {
    return SolvePositions<true>(bodies, pcs, count, toiIndexA, toiIndexB);
}

} // namespace tumble
