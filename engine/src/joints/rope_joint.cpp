// The rope joint (Section 6.6, Box2D 2.2): a one-sided distance constraint.
//
// Derivation. d = pB - pA, u = d / |d|:
//   C    = |d| - maxLength <= 0
//   Cdot = u . (vB + wB x rB - vA - wA x rA),   J = [-u, -(rA x u), u, rB x u]
//   K    = mA + iA (rA x u)^2 + mB + iB (rB x u)^2
// The accumulated impulse is clamped to <= 0 (a rope only pulls). While slack (C < 0) the row is predictive:
// Cdot + C / h lets the bodies close the gap this step but never overshoot it, so a rope that becomes taut
// mid-step stops at maxLength without a jerk. The position phase only shortens (C clamped to [0, maxCorrection]).
#include "tumble/rope_joint.h"

#include "joint_checks.h"
#include "joint_parts.h"
#include "tumble/body.h"

namespace tumble {

using namespace joints;

bool RopeJoint::IsValidDef(const RopeJointDef* def) {
    return CheckFinite(createCall, "rope joint localAnchorA", def->localAnchorA) &&
           CheckFinite(createCall, "rope joint localAnchorB", def->localAnchorB) &&
           CheckNonNegative(createCall, "rope joint maxLength", def->maxLength);
}

RopeJoint::RopeJoint(const RopeJointDef* def)
    : Joint(def), m_localAnchorA(def->localAnchorA), m_localAnchorB(def->localAnchorB), m_maxLength(def->maxLength) {}

Vec2 RopeJoint::GetAnchorA() const {
    return m_bodyA->GetWorldPoint(m_localAnchorA);
}
Vec2 RopeJoint::GetAnchorB() const {
    return m_bodyB->GetWorldPoint(m_localAnchorB);
}
Vec2 RopeJoint::GetReactionForce(float inv_dt) const {
    return (inv_dt * m_impulse) * m_u;
}
float RopeJoint::GetReactionTorque(float inv_dt) const {
    (void)inv_dt;
    return 0.0f;
}
void RopeJoint::SetMaxLength(float length) {
    if (!CheckNonNegative("RopeJoint::SetMaxLength", "maxLength", length)) return;
    m_maxLength = length;
}

void RopeJoint::InitVelocityConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    m_localCenterA = m_bodyA->GetLocalCenter();
    m_localCenterB = m_bodyB->GetLocalCenter();
    m_rA = LeverArm(p.A->a, m_localAnchorA, m_localCenterA);
    m_rB = LeverArm(p.B->a, m_localAnchorB, m_localCenterB);
    m_u = p.B->c + m_rB - p.A->c - m_rA;
    m_length = m_u.Length();
    m_taut = m_length - m_maxLength > -linearSlop; // at the stop (the solver holds it a hair inside)
    if (m_length > linearSlop) {
        m_u *= 1.0f / m_length;
    } else {
        m_u.SetZero();
        m_mass = 0.0f;
        m_impulse = 0.0f;
        return;
    }
    const AxisRow row{m_u, Cross(m_rA, m_u), Cross(m_rB, m_u)};
    m_mass = SafeInverse(row.InverseMass(p));
    if (!data.step.warmStarting) m_impulse = 0.0f;
}

void RopeJoint::WarmStart(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    m_impulse *= data.step.dtRatio;
    p.ApplyImpulse(m_rA, m_rB, m_impulse * m_u);
}

void RopeJoint::SolveVelocityConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    const float C = m_length - m_maxLength;
    float Cdot = Dot(m_u, p.RelativeVelocity(m_rA, m_rB));
    if (C < 0.0f) Cdot += data.step.inv_dt * C; // slack: predictive
    const float impulse = ClampAccumulated(&m_impulse, -m_mass * Cdot, -3.4e38f, 0.0f);
    p.ApplyImpulse(m_rA, m_rB, impulse * m_u);
}

bool RopeJoint::SolvePositionConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    const Vec2 rA = LeverArm(p.A->a, m_localAnchorA, m_localCenterA);
    const Vec2 rB = LeverArm(p.B->a, m_localAnchorB, m_localCenterB);
    Vec2 u = p.B->c + rB - p.A->c - rA;
    const float length = u.Normalize();
    const float C = Clamp(length - m_maxLength, 0.0f, maxLinearCorrection);
    const AxisRow row{u, Cross(rA, u), Cross(rB, u)};
    const float impulse = -SafeInverse(row.InverseMass(p)) * C;
    p.ApplyCorrection(rA, rB, impulse * u);
    return length - m_maxLength < linearSlop;
}

} // namespace tumble
