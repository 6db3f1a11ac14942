// The friction joint (Section 6.6): top-down friction at an anchor.
//
// Derivation. Point part, Cdot = vB + wB x rB - vA - wA x rA (2 rows), K the point mass of joint_parts.h;
// angle part, Cdot = wB - wA, K = iA + iB. There is no position error: both are velocity-only rows, whose
// accumulated impulses are clamped to |P| <= h maxForce (a disc, as Coulomb friction in the plane) and
// |L| <= h maxTorque. A body with a friction joint to the ground therefore decelerates at maxForce / mass.
#include "tumble/friction_joint.h"

#include "joint_checks.h"
#include "joint_parts.h"
#include "tumble/body.h"

namespace tumble {

using namespace joints;

void FrictionJointDef::Initialize(Body* bA, Body* bB, const Vec2& anchor) {
    bodyA = bA;
    bodyB = bB;
    localAnchorA = bA->GetLocalPoint(anchor);
    localAnchorB = bB->GetLocalPoint(anchor);
}

bool FrictionJoint::IsValidDef(const FrictionJointDef* def) {
    return CheckFinite(createCall, "friction joint localAnchorA", def->localAnchorA) &&
           CheckFinite(createCall, "friction joint localAnchorB", def->localAnchorB) &&
           CheckNonNegative(createCall, "friction joint maxForce", def->maxForce) &&
           CheckNonNegative(createCall, "friction joint maxTorque", def->maxTorque);
}

FrictionJoint::FrictionJoint(const FrictionJointDef* def)
    : Joint(def), m_localAnchorA(def->localAnchorA), m_localAnchorB(def->localAnchorB), m_maxForce(def->maxForce),
      m_maxTorque(def->maxTorque) {}

Vec2 FrictionJoint::GetAnchorA() const {
    return m_bodyA->GetWorldPoint(m_localAnchorA);
}
Vec2 FrictionJoint::GetAnchorB() const {
    return m_bodyB->GetWorldPoint(m_localAnchorB);
}
Vec2 FrictionJoint::GetReactionForce(float inv_dt) const {
    return inv_dt * m_linearImpulse;
}
float FrictionJoint::GetReactionTorque(float inv_dt) const {
    return inv_dt * m_angularImpulse;
}
void FrictionJoint::SetMaxForce(float force) {
    if (!CheckNonNegative("FrictionJoint::SetMaxForce", "maxForce", force)) return;
    m_maxForce = force;
}
void FrictionJoint::SetMaxTorque(float torque) {
    if (!CheckNonNegative("FrictionJoint::SetMaxTorque", "maxTorque", torque)) return;
    m_maxTorque = torque;
}

void FrictionJoint::InitVelocityConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    m_localCenterA = m_bodyA->GetLocalCenter();
    m_localCenterB = m_bodyB->GetLocalCenter();
    m_rA = LeverArm(p.A->a, m_localAnchorA, m_localCenterA);
    m_rB = LeverArm(p.B->a, m_localAnchorB, m_localCenterB);
    m_linearMass = PointMass(p, m_rA, m_rB).GetInverse();
    m_angularMass = SafeInverse(p.iA + p.iB);
    if (!data.step.warmStarting) {
        m_linearImpulse.SetZero();
        m_angularImpulse = 0.0f;
    }
}

void FrictionJoint::WarmStart(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    m_linearImpulse *= data.step.dtRatio;
    m_angularImpulse *= data.step.dtRatio;
    p.ApplyImpulse(m_rA, m_rB, m_linearImpulse, m_angularImpulse);
}

void FrictionJoint::SolveVelocityConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    const float h = data.step.dt;
    {
        const float Cdot = p.B->w - p.A->w;
        const float maxImpulse = h * m_maxTorque;
        p.ApplyAngular(ClampAccumulated(&m_angularImpulse, -m_angularMass * Cdot, -maxImpulse, maxImpulse));
    }
    {
        const Vec2 Cdot = p.RelativeVelocity(m_rA, m_rB);
        const Vec2 impulse = ClampAccumulated(&m_linearImpulse, -Mul(m_linearMass, Cdot), h * m_maxForce);
        p.ApplyImpulse(m_rA, m_rB, impulse);
    }
}

bool FrictionJoint::SolvePositionConstraints(const SolverData& data) {
    (void)data;
    return true;
}

} // namespace tumble
