// The distance joint (Section 6.6), rigid or soft.
//
// Derivation. With anchors pA = cA + rA, pB = cB + rB and d = pB - pA, u = d / |d|:
//   C    = |d| - L
//   Cdot = u . (vB + wB x rB - vA - wA x rA)
//   J    = [-u, -(rA x u), u, (rB x u)]
//   K    = J M^-1 J^T = mA + iA (rA x u)^2 + mB + iB (rB x u)^2
// Rigid (frequencyHz = 0): impulse = -Cdot / K, and the position phase removes C (clamped to
// maxLinearCorrection per iteration). Soft: the soft part of joint_parts.h turns the row into a spring of
// stiffness k = m w^2 and damping c = 2 m zeta w on the effective mass m = 1 / K; the position phase then does
// nothing, since C is the spring's business.
#include "tumble/distance_joint.h"

#include "joint_checks.h"
#include "joint_parts.h"
#include "tumble/body.h"

namespace tumble {

using namespace joints;

void DistanceJointDef::Initialize(Body* bA, Body* bB, const Vec2& anchorA, const Vec2& anchorB) {
    bodyA = bA;
    bodyB = bB;
    localAnchorA = bA->GetLocalPoint(anchorA);
    localAnchorB = bB->GetLocalPoint(anchorB);
    length = Distance(anchorA, anchorB);
}

bool DistanceJoint::IsValidDef(const DistanceJointDef* def) {
    return CheckFinite(createCall, "distance joint localAnchorA", def->localAnchorA) &&
           CheckFinite(createCall, "distance joint localAnchorB", def->localAnchorB) &&
           CheckNonNegative(createCall, "distance joint length", def->length) &&
           CheckNonNegative(createCall, "distance joint frequencyHz", def->frequencyHz) &&
           CheckNonNegative(createCall, "distance joint dampingRatio", def->dampingRatio);
}

DistanceJoint::DistanceJoint(const DistanceJointDef* def)
    : Joint(def), m_localAnchorA(def->localAnchorA), m_localAnchorB(def->localAnchorB), m_length(def->length),
      m_frequencyHz(def->frequencyHz), m_dampingRatio(def->dampingRatio) {}

Vec2 DistanceJoint::GetAnchorA() const {
    return m_bodyA->GetWorldPoint(m_localAnchorA);
}
Vec2 DistanceJoint::GetAnchorB() const {
    return m_bodyB->GetWorldPoint(m_localAnchorB);
}
Vec2 DistanceJoint::GetReactionForce(float inv_dt) const {
    return (inv_dt * m_impulse) * m_u;
}
float DistanceJoint::GetReactionTorque(float inv_dt) const {
    (void)inv_dt;
    return 0.0f;
}

float DistanceJoint::GetCurrentLength() const {
    return Distance(GetAnchorA(), GetAnchorB());
}

void DistanceJoint::SetLength(float length) {
    if (!CheckNonNegative("DistanceJoint::SetLength", "length", length)) return;
    m_length = length;
}
void DistanceJoint::SetFrequency(float hz) {
    if (!CheckNonNegative("DistanceJoint::SetFrequency", "frequencyHz", hz)) return;
    m_frequencyHz = hz;
}
void DistanceJoint::SetDampingRatio(float ratio) {
    if (!CheckNonNegative("DistanceJoint::SetDampingRatio", "dampingRatio", ratio)) return;
    m_dampingRatio = ratio;
}

void DistanceJoint::InitVelocityConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    m_localCenterA = m_bodyA->GetLocalCenter();
    m_localCenterB = m_bodyB->GetLocalCenter();
    m_rA = LeverArm(p.A->a, m_localAnchorA, m_localCenterA);
    m_rB = LeverArm(p.B->a, m_localAnchorB, m_localCenterB);
    m_u = p.B->c + m_rB - p.A->c - m_rA;
    const float length = m_u.Length();
    if (length > linearSlop) {
        m_u *= 1.0f / length;
    } else {
        m_u.SetZero();
    }
    AxisRow row{m_u, Cross(m_rA, m_u), Cross(m_rB, m_u)};
    float invMass = row.InverseMass(p);
    const SoftRow soft =
        SoftSpring(SafeInverse(invMass), m_frequencyHz, m_dampingRatio, length - m_length, data.step.dt);
    m_gamma = soft.gamma;
    m_bias = soft.bias;
    invMass += m_gamma;
    m_mass = SafeInverse(invMass);
    if (!data.step.warmStarting) m_impulse = 0.0f;
}

void DistanceJoint::WarmStart(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    m_impulse *= data.step.dtRatio;
    p.ApplyImpulse(m_rA, m_rB, m_impulse * m_u);
}

void DistanceJoint::SolveVelocityConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    const float Cdot = Dot(m_u, p.RelativeVelocity(m_rA, m_rB));
    const float impulse = -m_mass * (Cdot + m_bias + m_gamma * m_impulse);
    m_impulse += impulse;
    p.ApplyImpulse(m_rA, m_rB, impulse * m_u);
}

bool DistanceJoint::SolvePositionConstraints(const SolverData& data) {
    if (m_frequencyHz > 0.0f) return true; // a spring: its length error is not an error
    const BodyPair p(data, m_indexA, m_indexB);
    const Vec2 rA = LeverArm(p.A->a, m_localAnchorA, m_localCenterA);
    const Vec2 rB = LeverArm(p.B->a, m_localAnchorB, m_localCenterB);
    Vec2 u = p.B->c + rB - p.A->c - rA;
    const float length = u.Normalize();
    const float C = Clamp(length - m_length, -maxLinearCorrection, maxLinearCorrection);
    const AxisRow row{u, Cross(rA, u), Cross(rB, u)};
    const float impulse = -SafeInverse(row.InverseMass(p)) * C;
    p.ApplyCorrection(rA, rB, impulse * u);
    return Abs(C) < linearSlop;
}

} // namespace tumble
