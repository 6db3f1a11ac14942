// The weld joint (Section 6.6), rigid or with a soft angle.
//
// Derivation. Point part and angle part together, as the revolute joint's:
//   C1 = pB - pA,              Cdot1 = vB + wB x rB - vA - wA x rA
//   C2 = aB - aA - reference,  Cdot2 = wB - wA
//   K  = the 3x3 PointAngleMass of joint_parts.h
// Rigid: impulse = -K^-1 Cdot (the symmetric 3x3 inverse, computed once per step; when both bodies have fixed
// rotation the angle row is empty and the 2x2 block is used). Soft (frequencyHz > 0): the angle row becomes a
// spring with the soft part on the effective mass 1 / (iA + iB), solved before the point rows, which use the
// inverse of K's 2x2 block; only the point error is corrected in the position phase.
#include "tumble/weld_joint.h"

#include "joint_checks.h"
#include "joint_parts.h"
#include "tumble/body.h"

namespace tumble {

using namespace joints;

void WeldJointDef::Initialize(Body* bA, Body* bB, const Vec2& anchor) {
    bodyA = bA;
    bodyB = bB;
    localAnchorA = bA->GetLocalPoint(anchor);
    localAnchorB = bB->GetLocalPoint(anchor);
    referenceAngle = bB->GetAngle() - bA->GetAngle();
}

bool WeldJoint::IsValidDef(const WeldJointDef* def) {
    return CheckFinite(createCall, "weld joint localAnchorA", def->localAnchorA) &&
           CheckFinite(createCall, "weld joint localAnchorB", def->localAnchorB) &&
           CheckFinite(createCall, "weld joint referenceAngle", def->referenceAngle) &&
           CheckNonNegative(createCall, "weld joint frequencyHz", def->frequencyHz) &&
           CheckNonNegative(createCall, "weld joint dampingRatio", def->dampingRatio);
}

WeldJoint::WeldJoint(const WeldJointDef* def)
    : Joint(def), m_localAnchorA(def->localAnchorA), m_localAnchorB(def->localAnchorB),
      m_referenceAngle(def->referenceAngle), m_frequencyHz(def->frequencyHz), m_dampingRatio(def->dampingRatio) {}

Vec2 WeldJoint::GetAnchorA() const {
    return m_bodyA->GetWorldPoint(m_localAnchorA);
}
Vec2 WeldJoint::GetAnchorB() const {
    return m_bodyB->GetWorldPoint(m_localAnchorB);
}
Vec2 WeldJoint::GetReactionForce(float inv_dt) const {
    return inv_dt * Vec2(m_impulse.x, m_impulse.y);
}
float WeldJoint::GetReactionTorque(float inv_dt) const {
    return inv_dt * m_impulse.z;
}
void WeldJoint::SetFrequency(float hz) {
    if (!CheckNonNegative("WeldJoint::SetFrequency", "frequencyHz", hz)) return;
    m_frequencyHz = hz;
}
void WeldJoint::SetDampingRatio(float ratio) {
    if (!CheckNonNegative("WeldJoint::SetDampingRatio", "dampingRatio", ratio)) return;
    m_dampingRatio = ratio;
}

void WeldJoint::InitVelocityConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    m_localCenterA = m_bodyA->GetLocalCenter();
    m_localCenterB = m_bodyB->GetLocalCenter();
    m_rA = LeverArm(p.A->a, m_localAnchorA, m_localCenterA);
    m_rB = LeverArm(p.B->a, m_localAnchorB, m_localCenterB);
    const Mat33 K = PointAngleMass(p, m_rA, m_rB);
    m_gamma = 0.0f;
    m_bias = 0.0f;
    if (m_frequencyHz > 0.0f) {
        K.GetInverse22(&m_mass);
        float invM = p.iA + p.iB;
        const float C = p.B->a - p.A->a - m_referenceAngle;
        const SoftRow soft = SoftSpring(SafeInverse(invM), m_frequencyHz, m_dampingRatio, C, data.step.dt);
        m_gamma = soft.gamma;
        m_bias = soft.bias;
        invM += m_gamma;
        m_mass.ez.z = SafeInverse(invM);
    } else if (K.ez.z == 0.0f) {
        K.GetInverse22(&m_mass);
    } else {
        K.GetSymInverse33(&m_mass);
    }
    if (!data.step.warmStarting) m_impulse.SetZero();
}

void WeldJoint::WarmStart(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    m_impulse *= data.step.dtRatio;
    p.ApplyImpulse(m_rA, m_rB, Vec2(m_impulse.x, m_impulse.y), m_impulse.z);
}

void WeldJoint::SolveVelocityConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    if (m_frequencyHz > 0.0f) {
        const float Cdot2 = p.B->w - p.A->w;
        const float impulse2 = -m_mass.ez.z * (Cdot2 + m_bias + m_gamma * m_impulse.z);
        m_impulse.z += impulse2;
        p.ApplyAngular(impulse2);

        const Vec2 impulse1 = -Mul22(m_mass, p.RelativeVelocity(m_rA, m_rB));
        m_impulse.x += impulse1.x;
        m_impulse.y += impulse1.y;
        p.ApplyImpulse(m_rA, m_rB, impulse1);
    } else {
        const Vec2 Cdot1 = p.RelativeVelocity(m_rA, m_rB);
        const float Cdot2 = p.B->w - p.A->w;
        const Vec3 impulse = -Mul(m_mass, Vec3(Cdot1.x, Cdot1.y, Cdot2));
        m_impulse += impulse;
        p.ApplyImpulse(m_rA, m_rB, Vec2(impulse.x, impulse.y), impulse.z);
    }
}

bool WeldJoint::SolvePositionConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    const Vec2 rA = LeverArm(p.A->a, m_localAnchorA, m_localCenterA);
    const Vec2 rB = LeverArm(p.B->a, m_localAnchorB, m_localCenterB);
    const Mat33 K = PointAngleMass(p, rA, rB);
    const Vec2 C1 = p.B->c + rB - p.A->c - rA;
    const float positionError = C1.Length();
    float angularError = 0.0f;
    if (m_frequencyHz > 0.0f) {
        p.ApplyCorrection(rA, rB, -K.Solve22(C1));
    } else {
        const float C2 = p.B->a - p.A->a - m_referenceAngle;
        angularError = Abs(C2);
        Vec3 impulse;
        if (K.ez.z > 0.0f) {
            impulse = -K.Solve33(Vec3(C1.x, C1.y, C2));
        } else {
            const Vec2 i2 = -K.Solve22(C1);
            impulse = Vec3(i2.x, i2.y, 0.0f);
        }
        p.ApplyCorrection(rA, rB, Vec2(impulse.x, impulse.y), impulse.z);
    }
    return positionError <= linearSlop && angularError <= angularSlop;
}

} // namespace tumble
