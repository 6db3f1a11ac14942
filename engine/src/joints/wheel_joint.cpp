// The wheel joint (Section 6.6, Box2D 2.2): point on a line with a suspension spring and a spin motor.
//
// Derivation. d = pB - pA; the axis ax (suspension direction) and its perpendicular ay are fixed in A.
// Line part (axis part along ay, rigid):
//   C = ay . d,   Cdot = ay . (vB - vA) + sBy wB - sAy wA,   sAy = (d + rA) x ay, sBy = rB x ay
//   K = mA + mB + iA sAy^2 + iB sBy^2
// Spring part (axis part along ax, soft):
//   C = ax . d,   Cdot = ax . (vB - vA) + sBx wB - sAx wA,   K + gamma with the soft part's gamma and bias
// frequencyHz = 0 makes this row rigid (gamma = bias = 0, and the position phase corrects it too), so that
// frequency 0 means rigid for every soft joint; Box2D 2.2 instead drops the row and leaves the axle free.
// Motor part (angle part): Cdot = wB - wA - motorSpeed, K = iA + iB, accumulated impulse within
// +/- h maxMotorTorque. The position phase corrects only the line part.
#include "tumble/wheel_joint.h"

#include "joint_checks.h"
#include "joint_parts.h"
#include "tumble/body.h"

namespace tumble {

using namespace joints;

void WheelJointDef::Initialize(Body* bA, Body* bB, const Vec2& anchor, const Vec2& axis) {
    bodyA = bA;
    bodyB = bB;
    localAnchorA = bA->GetLocalPoint(anchor);
    localAnchorB = bB->GetLocalPoint(anchor);
    localAxisA = bA->GetLocalVector(axis);
}

bool WheelJoint::IsValidDef(const WheelJointDef* def) {
    return CheckFinite(createCall, "wheel joint localAnchorA", def->localAnchorA) &&
           CheckFinite(createCall, "wheel joint localAnchorB", def->localAnchorB) &&
           CheckAxis(createCall, "wheel joint localAxisA", def->localAxisA) &&
           CheckFinite(createCall, "wheel joint motorSpeed", def->motorSpeed) &&
           CheckNonNegative(createCall, "wheel joint maxMotorTorque", def->maxMotorTorque) &&
           CheckNonNegative(createCall, "wheel joint frequencyHz", def->frequencyHz) &&
           CheckNonNegative(createCall, "wheel joint dampingRatio", def->dampingRatio);
}

WheelJoint::WheelJoint(const WheelJointDef* def)
    : Joint(def), m_localAnchorA(def->localAnchorA), m_localAnchorB(def->localAnchorB), m_localXAxisA(def->localAxisA),
      m_maxMotorTorque(def->maxMotorTorque), m_motorSpeed(def->motorSpeed), m_frequencyHz(def->frequencyHz),
      m_dampingRatio(def->dampingRatio), m_enableMotor(def->enableMotor) {
    m_localXAxisA.Normalize();
    m_localYAxisA = Cross(1.0f, m_localXAxisA);
}

Vec2 WheelJoint::GetAnchorA() const {
    return m_bodyA->GetWorldPoint(m_localAnchorA);
}
Vec2 WheelJoint::GetAnchorB() const {
    return m_bodyB->GetWorldPoint(m_localAnchorB);
}
Vec2 WheelJoint::GetReactionForce(float inv_dt) const {
    return inv_dt * (m_impulse * m_ay + m_springImpulse * m_ax);
}
float WheelJoint::GetReactionTorque(float inv_dt) const {
    return inv_dt * m_motorImpulse;
}
float WheelJoint::GetJointTranslation() const {
    return Dot(GetAnchorB() - GetAnchorA(), m_bodyA->GetWorldVector(m_localXAxisA));
}
float WheelJoint::GetJointSpeed() const {
    return m_bodyB->GetAngularVelocity() - m_bodyA->GetAngularVelocity();
}

void WheelJoint::EnableMotor(bool flag) {
    m_bodyA->SetAwake(true);
    m_bodyB->SetAwake(true);
    m_enableMotor = flag;
}
void WheelJoint::SetMotorSpeed(float speed) {
    if (!CheckFinite("WheelJoint::SetMotorSpeed", "motorSpeed", speed)) return;
    m_bodyA->SetAwake(true);
    m_bodyB->SetAwake(true);
    m_motorSpeed = speed;
}
void WheelJoint::SetMaxMotorTorque(float torque) {
    if (!CheckNonNegative("WheelJoint::SetMaxMotorTorque", "maxMotorTorque", torque)) return;
    m_bodyA->SetAwake(true);
    m_bodyB->SetAwake(true);
    m_maxMotorTorque = torque;
}
void WheelJoint::SetSpringFrequencyHz(float hz) {
    if (!CheckNonNegative("WheelJoint::SetSpringFrequencyHz", "frequencyHz", hz)) return;
    m_frequencyHz = hz;
}
void WheelJoint::SetSpringDampingRatio(float ratio) {
    if (!CheckNonNegative("WheelJoint::SetSpringDampingRatio", "dampingRatio", ratio)) return;
    m_dampingRatio = ratio;
}

void WheelJoint::InitVelocityConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    m_localCenterA = m_bodyA->GetLocalCenter();
    m_localCenterB = m_bodyB->GetLocalCenter();
    const Rot qA(p.A->a);
    const Vec2 rA = Mul(qA, m_localAnchorA - m_localCenterA);
    const Vec2 rB = LeverArm(p.B->a, m_localAnchorB, m_localCenterB);
    const Vec2 d = p.B->c + rB - p.A->c - rA;

    m_ay = Mul(qA, m_localYAxisA);
    const AxisRow line = AxisFixedInA(m_ay, d, rA, rB);
    m_sAy = line.crossA;
    m_sBy = line.crossB;
    m_mass = SafeInverse(line.InverseMass(p));

    m_ax = Mul(qA, m_localXAxisA);
    const AxisRow spring = AxisFixedInA(m_ax, d, rA, rB);
    m_sAx = spring.crossA;
    m_sBx = spring.crossB;
    // frequencyHz = 0 is a rigid suspension (the axle held at the anchor, as a revolute joint): gamma = bias = 0.
    const float invMass = spring.InverseMass(p);
    const SoftRow soft = SoftSpring(SafeInverse(invMass), m_frequencyHz, m_dampingRatio, Dot(d, m_ax), data.step.dt);
    m_gamma = soft.gamma;
    m_bias = soft.bias;
    m_springMass = SafeInverse(invMass + m_gamma);

    if (m_enableMotor) {
        m_motorMass = SafeInverse(p.iA + p.iB);
    } else {
        m_motorMass = 0.0f;
        m_motorImpulse = 0.0f;
    }
    if (!data.step.warmStarting) {
        m_impulse = 0.0f;
        m_springImpulse = 0.0f;
        m_motorImpulse = 0.0f;
    }
}

void WheelJoint::WarmStart(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    m_impulse *= data.step.dtRatio;
    m_springImpulse *= data.step.dtRatio;
    m_motorImpulse *= data.step.dtRatio;
    AxisRow{m_ay, m_sAy, m_sBy}.Apply(p, m_impulse);
    AxisRow{m_ax, m_sAx, m_sBx}.Apply(p, m_springImpulse);
    p.ApplyAngular(m_motorImpulse);
}

void WheelJoint::SolveVelocityConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    {
        const AxisRow spring{m_ax, m_sAx, m_sBx};
        const float Cdot = spring.Velocity(p);
        const float impulse = -m_springMass * (Cdot + m_bias + m_gamma * m_springImpulse);
        m_springImpulse += impulse;
        spring.Apply(p, impulse);
    }
    if (m_enableMotor) {
        const float Cdot = p.B->w - p.A->w - m_motorSpeed;
        const float maxImpulse = data.step.dt * m_maxMotorTorque;
        p.ApplyAngular(ClampAccumulated(&m_motorImpulse, -m_motorMass * Cdot, -maxImpulse, maxImpulse));
    }
    {
        const AxisRow line{m_ay, m_sAy, m_sBy};
        const float impulse = -m_mass * line.Velocity(p);
        m_impulse += impulse;
        line.Apply(p, impulse);
    }
}

bool WheelJoint::SolvePositionConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    const Rot qA(p.A->a);
    const Vec2 rA = Mul(qA, m_localAnchorA - m_localCenterA);
    const Vec2 rB = LeverArm(p.B->a, m_localAnchorB, m_localCenterB);
    const Vec2 d = p.B->c + rB - p.A->c - rA;
    const AxisRow line = AxisFixedInA(Mul(qA, m_localYAxisA), d, rA, rB);
    const float C = Dot(d, line.n);
    line.Correct(p, -SafeInverse(line.InverseMass(p)) * C);
    float error = Abs(C);
    if (m_frequencyHz <= 0.0f) {
        // Rigid suspension: the translation along the axis is an error too (one Gauss-Seidel pass after the line).
        const Vec2 rA2 = Mul(Rot(p.A->a), m_localAnchorA - m_localCenterA);
        const Vec2 rB2 = LeverArm(p.B->a, m_localAnchorB, m_localCenterB);
        const Vec2 d2 = p.B->c + rB2 - p.A->c - rA2;
        const AxisRow axial = AxisFixedInA(Mul(Rot(p.A->a), m_localXAxisA), d2, rA2, rB2);
        const float Cx = Clamp(Dot(d2, axial.n), -maxLinearCorrection, maxLinearCorrection);
        axial.Correct(p, -SafeInverse(axial.InverseMass(p)) * Cx);
        error = Max(error, Abs(Cx));
    }
    return error <= linearSlop;
}

} // namespace tumble
