// The motor joint (Section 6.6; Box2D 2.3's motor joint): drives B's pose relative to A to an offset.
//
// Derivation. With rA = -localCenterA and rB = -localCenterB turned to the world (the bodies' origins):
//   linear error  e = cB + rB - cA - rA - R(aA) linearOffset
//   angular error f = aB - aA - angularOffset
//   Cdot_lin = vB + wB x rB - vA - wA x rA + (beta / h) e    (point part, K the point mass)
//   Cdot_ang = wB - wA + (beta / h) f                          (angle part, K = iA + iB)
// with beta the correction factor: each step removes beta of the error through velocity, not position (there is
// no position phase), with the accumulated impulses capped at h maxForce and h maxTorque.
#include "tumble/motor_joint.h"

#include "joint_checks.h"
#include "joint_parts.h"
#include "tumble/body.h"

namespace tumble {

using namespace joints;

void MotorJointDef::Initialize(Body* bA, Body* bB) {
    bodyA = bA;
    bodyB = bB;
    linearOffset = bA->GetLocalPoint(bB->GetPosition());
    angularOffset = bB->GetAngle() - bA->GetAngle();
}

bool MotorJoint::IsValidDef(const MotorJointDef* def) {
    if (!(CheckFinite(createCall, "motor joint linearOffset", def->linearOffset) &&
          CheckFinite(createCall, "motor joint angularOffset", def->angularOffset) &&
          CheckNonNegative(createCall, "motor joint maxForce", def->maxForce) &&
          CheckNonNegative(createCall, "motor joint maxTorque", def->maxTorque)))
        return false;
    if (!(IsValid(def->correctionFactor) && def->correctionFactor >= 0.0f && def->correctionFactor <= 1.0f)) {
        TUMBLE_ERROR(createCall, "motor joint correctionFactor %g must be in [0, 1]; no joint created",
                     double(def->correctionFactor));
        return false;
    }
    return true;
}

MotorJoint::MotorJoint(const MotorJointDef* def)
    : Joint(def), m_linearOffset(def->linearOffset), m_angularOffset(def->angularOffset), m_maxForce(def->maxForce),
      m_maxTorque(def->maxTorque), m_correctionFactor(def->correctionFactor) {}

Vec2 MotorJoint::GetAnchorA() const {
    return m_bodyA->GetPosition();
}
Vec2 MotorJoint::GetAnchorB() const {
    return m_bodyB->GetPosition();
}
Vec2 MotorJoint::GetReactionForce(float inv_dt) const {
    return inv_dt * m_linearImpulse;
}
float MotorJoint::GetReactionTorque(float inv_dt) const {
    return inv_dt * m_angularImpulse;
}
void MotorJoint::SetLinearOffset(const Vec2& linearOffset) {
    if (!CheckFinite("MotorJoint::SetLinearOffset", "linearOffset", linearOffset)) return;
    if (linearOffset != m_linearOffset) {
        m_bodyA->SetAwake(true);
        m_bodyB->SetAwake(true);
        m_linearOffset = linearOffset;
    }
}
void MotorJoint::SetAngularOffset(float angularOffset) {
    if (!CheckFinite("MotorJoint::SetAngularOffset", "angularOffset", angularOffset)) return;
    if (angularOffset != m_angularOffset) {
        m_bodyA->SetAwake(true);
        m_bodyB->SetAwake(true);
        m_angularOffset = angularOffset;
    }
}
void MotorJoint::SetMaxForce(float force) {
    if (!CheckNonNegative("MotorJoint::SetMaxForce", "maxForce", force)) return;
    m_maxForce = force;
}
void MotorJoint::SetMaxTorque(float torque) {
    if (!CheckNonNegative("MotorJoint::SetMaxTorque", "maxTorque", torque)) return;
    m_maxTorque = torque;
}
void MotorJoint::SetCorrectionFactor(float factor) {
    if (!(IsValid(factor) && factor >= 0.0f && factor <= 1.0f)) {
        TUMBLE_ERROR("MotorJoint::SetCorrectionFactor", "factor %g must be in [0, 1]; unchanged", double(factor));
        return;
    }
    m_correctionFactor = factor;
}

void MotorJoint::InitVelocityConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    m_localCenterA = m_bodyA->GetLocalCenter();
    m_localCenterB = m_bodyB->GetLocalCenter();
    const Rot qA(p.A->a);
    m_rA = Mul(qA, -m_localCenterA);
    m_rB = LeverArm(p.B->a, Vec2(0.0f, 0.0f), m_localCenterB);
    m_linearMass = PointMass(p, m_rA, m_rB).GetInverse();
    m_angularMass = SafeInverse(p.iA + p.iB);
    m_linearError = p.B->c + m_rB - p.A->c - m_rA - Mul(qA, m_linearOffset);
    m_angularError = p.B->a - p.A->a - m_angularOffset;
    if (!data.step.warmStarting) {
        m_linearImpulse.SetZero();
        m_angularImpulse = 0.0f;
    }
}

void MotorJoint::WarmStart(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    m_linearImpulse *= data.step.dtRatio;
    m_angularImpulse *= data.step.dtRatio;
    p.ApplyImpulse(m_rA, m_rB, m_linearImpulse, m_angularImpulse);
}

void MotorJoint::SolveVelocityConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    const float h = data.step.dt;
    const float beta = data.step.inv_dt * m_correctionFactor;
    {
        const float Cdot = p.B->w - p.A->w + beta * m_angularError;
        const float maxImpulse = h * m_maxTorque;
        p.ApplyAngular(ClampAccumulated(&m_angularImpulse, -m_angularMass * Cdot, -maxImpulse, maxImpulse));
    }
    {
        const Vec2 Cdot = p.RelativeVelocity(m_rA, m_rB) + beta * m_linearError;
        const Vec2 impulse = ClampAccumulated(&m_linearImpulse, -Mul(m_linearMass, Cdot), h * m_maxForce);
        p.ApplyImpulse(m_rA, m_rB, impulse);
    }
}

bool MotorJoint::SolvePositionConstraints(const SolverData& data) {
    (void)data;
    return true;
}

} // namespace tumble
