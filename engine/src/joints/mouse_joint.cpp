// The mouse joint (Section 6.6): a soft point-to-target spring on body B.
//
// Derivation. pB = cB + rB, target t:
//   C    = pB - t,   Cdot = vB + wB x rB,   J = [I, skew(rB)] (body B only)
//   K    = [mB + iB rB.y^2, -iB rB.x rB.y; -iB rB.x rB.y, mB + iB rB.x^2] + gamma I
// with the soft part of joint_parts.h on body B's mass: gamma = 1 / (h (c + h k)), the bias C h k gamma.
// impulse = -K^-1 (Cdot + bias + gamma accumulated), the accumulated impulse capped at h maxForce. Velocity
// only: there is no position phase. The angular velocity is damped a little each step (x 0.98) so that a body
// swung by its corner settles, as Box2D does.
#include "tumble/mouse_joint.h"

#include "joint_checks.h"
#include "joint_parts.h"
#include "tumble/body.h"

namespace tumble {

using namespace joints;

bool MouseJoint::IsValidDef(const MouseJointDef* def) {
    if (!(CheckFinite(createCall, "mouse joint target", def->target) &&
          CheckNonNegative(createCall, "mouse joint maxForce", def->maxForce) &&
          CheckNonNegative(createCall, "mouse joint dampingRatio", def->dampingRatio)))
        return false;
    if (!(IsValid(def->frequencyHz) && def->frequencyHz > 0.0f)) {
        TUMBLE_ERROR(createCall, "mouse joint frequencyHz %g must be finite and > 0; no joint created",
                     double(def->frequencyHz));
        return false;
    }
    return true;
}

MouseJoint::MouseJoint(const MouseJointDef* def)
    : Joint(def), m_localAnchorB(m_bodyB->GetLocalPoint(def->target)), m_targetA(def->target),
      m_frequencyHz(def->frequencyHz), m_dampingRatio(def->dampingRatio), m_maxForce(def->maxForce) {}

Vec2 MouseJoint::GetAnchorA() const {
    return m_targetA;
}
Vec2 MouseJoint::GetAnchorB() const {
    return m_bodyB->GetWorldPoint(m_localAnchorB);
}
Vec2 MouseJoint::GetReactionForce(float inv_dt) const {
    return inv_dt * m_impulse;
}
float MouseJoint::GetReactionTorque(float inv_dt) const {
    (void)inv_dt;
    return 0.0f;
}
void MouseJoint::SetTarget(const Vec2& target) {
    if (!CheckFinite("MouseJoint::SetTarget", "target", target)) return;
    if (target != m_targetA) {
        m_bodyB->SetAwake(true);
        m_targetA = target;
    }
}
void MouseJoint::SetMaxForce(float force) {
    if (!CheckNonNegative("MouseJoint::SetMaxForce", "maxForce", force)) return;
    m_maxForce = force;
}
void MouseJoint::SetFrequency(float hz) {
    if (!(IsValid(hz) && hz > 0.0f)) {
        TUMBLE_ERROR("MouseJoint::SetFrequency", "frequencyHz %g must be finite and > 0; unchanged", double(hz));
        return;
    }
    m_frequencyHz = hz;
}
void MouseJoint::SetDampingRatio(float ratio) {
    if (!CheckNonNegative("MouseJoint::SetDampingRatio", "dampingRatio", ratio)) return;
    m_dampingRatio = ratio;
}
void MouseJoint::ShiftOrigin(const Vec2& newOrigin) {
    m_targetA -= newOrigin;
}

void MouseJoint::InitVelocityConstraints(const SolverData& data) {
    SolverBody& B = data.bodies[m_indexB];
    m_localCenterB = m_bodyB->GetLocalCenter();
    m_rB = LeverArm(B.a, m_localAnchorB, m_localCenterB);
    const float mass = SafeInverse(B.invMass);
    const Vec2 C = B.c + m_rB - m_targetA;
    // The soft part with C = 1 gives the bias factor h k gamma; times C it is the bias velocity.
    const SoftRow soft = SoftSpring(mass, m_frequencyHz, m_dampingRatio, 1.0f, data.step.dt);
    m_gamma = soft.gamma;
    m_C = soft.bias * C;
    const float mB = B.invMass, iB = B.invI;
    Mat22 K(mB + iB * m_rB.y * m_rB.y + m_gamma, -iB * m_rB.x * m_rB.y, -iB * m_rB.x * m_rB.y,
            mB + iB * m_rB.x * m_rB.x + m_gamma);
    m_mass = K.GetInverse();
    B.w *= 0.98f;
    if (!data.step.warmStarting) m_impulse.SetZero();
}

void MouseJoint::WarmStart(const SolverData& data) {
    SolverBody& B = data.bodies[m_indexB];
    m_impulse *= data.step.dtRatio;
    B.v += B.invMass * m_impulse;
    B.w += B.invI * Cross(m_rB, m_impulse);
}

void MouseJoint::SolveVelocityConstraints(const SolverData& data) {
    SolverBody& B = data.bodies[m_indexB];
    const Vec2 Cdot = B.v + Cross(B.w, m_rB);
    const Vec2 raw = Mul(m_mass, -(Cdot + m_C + m_gamma * m_impulse));
    const Vec2 impulse = ClampAccumulated(&m_impulse, raw, data.step.dt * m_maxForce);
    B.v += B.invMass * impulse;
    B.w += B.invI * Cross(m_rB, impulse);
}

bool MouseJoint::SolvePositionConstraints(const SolverData& data) {
    (void)data;
    return true;
}

} // namespace tumble
