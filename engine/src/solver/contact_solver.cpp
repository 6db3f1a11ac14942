// The scalar contact solver: see contact_constraint.h for the constraint and its soft form.
#include "contact_constraint.h"

#include "../dynamics/world_solver.h"
#include "tumble/body.h"
#include "tumble/contact.h"
#include "tumble/fixture.h"

namespace tumble {

void PrepareContactConstraint(const Contact* contact, const Manifold& manifold, const WorldManifold& wm,
                              const StepContext& context, const ContactSide& a, int32_t indexA, const ContactSide& b,
                              int32_t indexB, ContactConstraint* cc) {

    cc->indexA = indexA;
    cc->indexB = indexB;
    cc->normal = wm.normal;
    cc->friction = contact->GetFriction();
    cc->restitution = contact->GetRestitution();
    cc->restitutionThreshold = contact->GetRestitutionThreshold();
    cc->tangentSpeed = contact->GetTangentSpeed();
    cc->pointCount = manifold.pointCount;
    cc->invMassA = a.invMass;
    cc->invIA = a.invI;
    cc->invMassB = b.invMass;
    cc->invIB = b.invI;
    // Stiffer against static bodies, so that a stack is not pushed into the ground.
    cc->softness = (!a.inAwakeSet || !b.inAwakeSet) ? context.staticSoftness : context.contactSoftness;

    const float warmScale = context.enableWarmStarting ? context.dtRatio : 0.0f;
    const float mA = a.invMass, iA = a.invI, mB = b.invMass, iB = b.invI;
    const Vec2 normal = cc->normal;
    const Vec2 tangent = Cross(normal, 1.0f);

    for (int32_t j = 0; j < maxManifoldPoints; ++j) {
        ContactConstraintPoint& cp = cc->points[j];
        cp = ContactConstraintPoint{};
        if (j >= manifold.pointCount) continue; // zero masses: the point's impulse stays zero in the wide solver
        const ManifoldPoint& mp = manifold.points[j];
        cp.normalImpulse = warmScale * mp.normalImpulse;
        cp.tangentImpulse = warmScale * mp.tangentImpulse;
        const Vec2 rA = wm.points[j] - a.center;
        const Vec2 rB = wm.points[j] - b.center;
        cp.anchorA = rA;
        cp.anchorB = rB;
        cp.baseSeparation = wm.separations[j] - Dot(rB - rA, normal);

        const float rnA = Cross(rA, normal);
        const float rnB = Cross(rB, normal);
        const float kNormal = mA + mB + iA * rnA * rnA + iB * rnB * rnB;
        cp.normalMass = kNormal > 0.0f ? 1.0f / kNormal : 0.0f;
        const float rtA = Cross(rA, tangent);
        const float rtB = Cross(rB, tangent);
        const float kTangent = mA + mB + iA * rtA * rtA + iB * rtB * rtB;
        cp.tangentMass = kTangent > 0.0f ? 1.0f / kTangent : 0.0f;

        const Vec2 vrA = a.v + Cross(a.w, rA);
        const Vec2 vrB = b.v + Cross(b.w, rB);
        cp.relativeVelocity = Dot(normal, vrB - vrA);
    }
}

namespace {

struct LocalBodies {
    BodyState dummyA = identityBodyState;
    BodyState dummyB = identityBodyState;
    BodyState* A;
    BodyState* B;

    LocalBodies(StepContext* context, const ContactConstraint& cc)
        : A(StateOf(context, cc.indexA, &dummyA)), B(StateOf(context, cc.indexB, &dummyB)) {}
};

} // namespace

void WarmStartContacts(StepContext* context, ContactConstraint* constraints, int32_t count) {
    for (int32_t i = 0; i < count; ++i) {
        ContactConstraint& cc = constraints[i];
        LocalBodies bodies(context, cc);
        BodyState& A = *bodies.A;
        BodyState& B = *bodies.B;
        const Vec2 normal = cc.normal;
        const Vec2 tangent = Cross(normal, 1.0f);
        for (int32_t j = 0; j < cc.pointCount; ++j) {
            const ContactConstraintPoint& cp = cc.points[j];
            const Vec2 P = cp.normalImpulse * normal + cp.tangentImpulse * tangent;
            A.w -= cc.invIA * Cross(cp.anchorA, P);
            A.v -= cc.invMassA * P;
            B.w += cc.invIB * Cross(cp.anchorB, P);
            B.v += cc.invMassB * P;
        }
    }
}

void SolveContacts(StepContext* context, ContactConstraint* constraints, int32_t count, bool useBias) {
    const float inv_h = context->inv_h;
    const float maxPush = context->maxContactPushSpeed;
    for (int32_t i = 0; i < count; ++i) {
        ContactConstraint& cc = constraints[i];
        LocalBodies bodies(context, cc);
        BodyState& A = *bodies.A;
        BodyState& B = *bodies.B;
        const float mA = cc.invMassA, iA = cc.invIA, mB = cc.invMassB, iB = cc.invIB;
        Vec2 vA = A.v, vB = B.v;
        float wA = A.w, wB = B.w;
        const Vec2 dp = B.dp - A.dp;
        const Vec2 normal = cc.normal;
        const Vec2 tangent = Cross(normal, 1.0f);

        for (int32_t j = 0; j < cc.pointCount; ++j) {
            ContactConstraintPoint& cp = cc.points[j];
            // The current separation from the bodies' motion since the start of the step.
            const Vec2 prA = Mul(A.dq, cp.anchorA);
            const Vec2 prB = Mul(B.dq, cp.anchorB);
            const float s = cp.baseSeparation + Dot(dp + prB - prA, normal) + contactSlop;
            float bias = 0.0f, massScale = 1.0f, impulseScale = 0.0f;
            if (s > 0.0f) {
                bias = s * inv_h; // speculative: close the gap, never pull
            } else if (useBias) {
                bias = Max(cc.softness.biasRate * s, -maxPush);
                massScale = cc.softness.massScale;
                impulseScale = cc.softness.impulseScale;
            }
            const Vec2 rA = cp.anchorA, rB = cp.anchorB;
            const float vn = Dot(vB + Cross(wB, rB) - vA - Cross(wA, rA), normal);
            // Restitution answers the fastest approach of the step, which may come in a later substep than the
            // first (a ball that lands mid-step).
            if (useBias) cp.relativeVelocity = Min(cp.relativeVelocity, vn);
            float impulse = -cp.normalMass * massScale * (vn + bias) - impulseScale * cp.normalImpulse;
            const float newImpulse = Max(cp.normalImpulse + impulse, 0.0f);
            impulse = newImpulse - cp.normalImpulse;
            cp.normalImpulse = newImpulse;
            const Vec2 P = impulse * normal;
            vA -= mA * P;
            wA -= iA * Cross(rA, P);
            vB += mB * P;
            wB += iB * Cross(rB, P);
        }

        for (int32_t j = 0; j < cc.pointCount; ++j) {
            ContactConstraintPoint& cp = cc.points[j];
            const Vec2 rA = cp.anchorA, rB = cp.anchorB;
            const float vt = Dot(vB + Cross(wB, rB) - vA - Cross(wA, rA), tangent) - cc.tangentSpeed;
            float impulse = -cp.tangentMass * vt;
            const float maxFriction = cc.friction * cp.normalImpulse;
            const float newImpulse = Clamp(cp.tangentImpulse + impulse, -maxFriction, maxFriction);
            impulse = newImpulse - cp.tangentImpulse;
            cp.tangentImpulse = newImpulse;
            const Vec2 P = impulse * tangent;
            vA -= mA * P;
            wA -= iA * Cross(rA, P);
            vB += mB * P;
            wB += iB * Cross(rB, P);
        }

        if (!useBias) {
            for (int32_t j = 0; j < cc.pointCount; ++j) {
                cc.points[j].totalNormalImpulse += cc.points[j].normalImpulse;
                cc.points[j].totalTangentImpulse += cc.points[j].tangentImpulse;
            }
        }
        A.v = vA;
        A.w = wA;
        B.v = vB;
        B.w = wB;
    }
}

void ApplyContactRestitution(StepContext* context, ContactConstraint* constraints, int32_t count) {
    for (int32_t i = 0; i < count; ++i) {
        ContactConstraint& cc = constraints[i];
        if (cc.restitution == 0.0f) continue;
        LocalBodies bodies(context, cc);
        BodyState& A = *bodies.A;
        BodyState& B = *bodies.B;
        const float mA = cc.invMassA, iA = cc.invIA, mB = cc.invMassB, iB = cc.invIB;
        const Vec2 normal = cc.normal;
        for (int32_t j = 0; j < cc.pointCount; ++j) {
            ContactConstraintPoint& cp = cc.points[j];
            // Only points that approached fast enough and were actually pushed bounce.
            if (cp.relativeVelocity > -cc.restitutionThreshold || cp.totalNormalImpulse == 0.0f) continue;
            const Vec2 rA = cp.anchorA, rB = cp.anchorB;
            const float vn = Dot(B.v + Cross(B.w, rB) - A.v - Cross(A.w, rA), normal);
            float impulse = -cp.normalMass * (vn + cc.restitution * cp.relativeVelocity);
            const float newImpulse = Max(cp.normalImpulse + impulse, 0.0f);
            impulse = newImpulse - cp.normalImpulse;
            cp.normalImpulse = newImpulse;
            cp.totalNormalImpulse += impulse;
            const Vec2 P = impulse * normal;
            A.v -= mA * P;
            A.w -= iA * Cross(rA, P);
            B.v += mB * P;
            B.w += iB * Cross(rB, P);
        }
    }
}

} // namespace tumble
