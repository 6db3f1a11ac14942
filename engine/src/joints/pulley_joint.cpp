// The pulley joint (Section 6.6).
//
// Derivation. Ropes from the fixed points gA, gB to the anchors pA = cA + rA, pB = cB + rB, unit directions
// uA = (pA - gA) / |pA - gA|, uB likewise:
//   C    = constant - |pA - gA| - ratio |pB - gB|,  constant = lengthA + ratio lengthB
//   Cdot = -uA . (vA + wA x rA) - ratio uB . (vB + wB x rB)
//   J    = [-uA, -(rA x uA), -ratio uB, -ratio (rB x uB)]
//   K    = mA + iA (rA x uA)^2 + ratio^2 (mB + iB (rB x uB)^2)
// impulse = -Cdot / K gives body A the impulse -impulse uA and body B -ratio impulse uB (a positive impulse is a
// rope tension). The position phase removes C the same way.
#include "tumble/pulley_joint.h"

#include "joint_checks.h"
#include "joint_parts.h"
#include "tumble/body.h"
#include "tumble/draw.h"

namespace tumble {

using namespace joints;

namespace {

// A rope shorter than this has no usable direction; ten slops as Box2D.
constexpr float minRopeLength = 10.0f * linearSlop;

} // namespace

void PulleyJointDef::Initialize(Body* bA, Body* bB, const Vec2& gA, const Vec2& gB, const Vec2& anchorA,
                                const Vec2& anchorB, float r) {
    bodyA = bA;
    bodyB = bB;
    groundAnchorA = gA;
    groundAnchorB = gB;
    localAnchorA = bA->GetLocalPoint(anchorA);
    localAnchorB = bB->GetLocalPoint(anchorB);
    lengthA = Distance(anchorA, gA);
    lengthB = Distance(anchorB, gB);
    ratio = r;
}

bool PulleyJoint::IsValidDef(const PulleyJointDef* def) {
    if (!(CheckFinite(createCall, "pulley joint groundAnchorA", def->groundAnchorA) &&
          CheckFinite(createCall, "pulley joint groundAnchorB", def->groundAnchorB) &&
          CheckFinite(createCall, "pulley joint localAnchorA", def->localAnchorA) &&
          CheckFinite(createCall, "pulley joint localAnchorB", def->localAnchorB) &&
          CheckNonNegative(createCall, "pulley joint lengthA", def->lengthA) &&
          CheckNonNegative(createCall, "pulley joint lengthB", def->lengthB)))
        return false;
    if (!(IsValid(def->ratio) && def->ratio > 1.1920929e-7f)) {
        TUMBLE_ERROR(createCall, "pulley joint ratio %g must be finite and > 0; no joint created", double(def->ratio));
        return false;
    }
    return true;
}

PulleyJoint::PulleyJoint(const PulleyJointDef* def)
    : Joint(def), m_groundAnchorA(def->groundAnchorA), m_groundAnchorB(def->groundAnchorB),
      m_localAnchorA(def->localAnchorA), m_localAnchorB(def->localAnchorB), m_lengthA(def->lengthA),
      m_lengthB(def->lengthB), m_ratio(def->ratio), m_constant(def->lengthA + def->ratio * def->lengthB) {}

Vec2 PulleyJoint::GetAnchorA() const {
    return m_bodyA->GetWorldPoint(m_localAnchorA);
}
Vec2 PulleyJoint::GetAnchorB() const {
    return m_bodyB->GetWorldPoint(m_localAnchorB);
}
Vec2 PulleyJoint::GetReactionForce(float inv_dt) const {
    return (-inv_dt * m_ratio * m_impulse) * m_uB;
}
float PulleyJoint::GetReactionTorque(float inv_dt) const {
    (void)inv_dt;
    return 0.0f;
}
float PulleyJoint::GetCurrentLengthA() const {
    return Distance(GetAnchorA(), m_groundAnchorA);
}
float PulleyJoint::GetCurrentLengthB() const {
    return Distance(GetAnchorB(), m_groundAnchorB);
}
void PulleyJoint::ShiftOrigin(const Vec2& newOrigin) {
    m_groundAnchorA -= newOrigin;
    m_groundAnchorB -= newOrigin;
}
void PulleyJoint::Draw(tumble::Draw* draw) const {
    const Color color(0.5f, 0.8f, 0.8f);
    draw->DrawSegment(m_groundAnchorA, GetAnchorA(), color);
    draw->DrawSegment(m_groundAnchorB, GetAnchorB(), color);
    draw->DrawSegment(m_groundAnchorA, m_groundAnchorB, color);
}

namespace {

// The rope's unit direction from its pulley (zero when too short) and its length.
Vec2 RopeDirection(const Vec2& anchor, const Vec2& ground, float* length) {
    Vec2 u = anchor - ground;
    *length = u.Length();
    if (*length > minRopeLength) return (1.0f / *length) * u;
    return Vec2(0.0f, 0.0f);
}

} // namespace

void PulleyJoint::InitVelocityConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    m_localCenterA = m_bodyA->GetLocalCenter();
    m_localCenterB = m_bodyB->GetLocalCenter();
    m_rA = LeverArm(p.A->a, m_localAnchorA, m_localCenterA);
    m_rB = LeverArm(p.B->a, m_localAnchorB, m_localCenterB);
    float lengthA = 0.0f, lengthB = 0.0f;
    m_uA = RopeDirection(p.A->c + m_rA, m_groundAnchorA, &lengthA);
    m_uB = RopeDirection(p.B->c + m_rB, m_groundAnchorB, &lengthB);
    const float ruA = Cross(m_rA, m_uA);
    const float ruB = Cross(m_rB, m_uB);
    m_mass = SafeInverse(p.mA + p.iA * ruA * ruA + m_ratio * m_ratio * (p.mB + p.iB * ruB * ruB));
    if (!data.step.warmStarting) m_impulse = 0.0f;
}

void PulleyJoint::WarmStart(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    m_impulse *= data.step.dtRatio;
    const Vec2 PA = -m_impulse * m_uA;
    const Vec2 PB = (-m_ratio * m_impulse) * m_uB;
    p.A->v += p.mA * PA;
    p.A->w += p.iA * Cross(m_rA, PA);
    p.B->v += p.mB * PB;
    p.B->w += p.iB * Cross(m_rB, PB);
}

void PulleyJoint::SolveVelocityConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    const Vec2 vpA = p.A->v + Cross(p.A->w, m_rA);
    const Vec2 vpB = p.B->v + Cross(p.B->w, m_rB);
    const float Cdot = -Dot(m_uA, vpA) - m_ratio * Dot(m_uB, vpB);
    const float impulse = -m_mass * Cdot;
    m_impulse += impulse;
    const Vec2 PA = -impulse * m_uA;
    const Vec2 PB = (-m_ratio * impulse) * m_uB;
    p.A->v += p.mA * PA;
    p.A->w += p.iA * Cross(m_rA, PA);
    p.B->v += p.mB * PB;
    p.B->w += p.iB * Cross(m_rB, PB);
}

bool PulleyJoint::SolvePositionConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    const Vec2 rA = LeverArm(p.A->a, m_localAnchorA, m_localCenterA);
    const Vec2 rB = LeverArm(p.B->a, m_localAnchorB, m_localCenterB);
    float lengthA = 0.0f, lengthB = 0.0f;
    const Vec2 uA = RopeDirection(p.A->c + rA, m_groundAnchorA, &lengthA);
    const Vec2 uB = RopeDirection(p.B->c + rB, m_groundAnchorB, &lengthB);
    const float ruA = Cross(rA, uA);
    const float ruB = Cross(rB, uB);
    const float mass = SafeInverse(p.mA + p.iA * ruA * ruA + m_ratio * m_ratio * (p.mB + p.iB * ruB * ruB));
    const float C = m_constant - lengthA - m_ratio * lengthB;
    const float impulse = -mass * C;
    const Vec2 PA = -impulse * uA;
    const Vec2 PB = (-m_ratio * impulse) * uB;
    p.A->c += p.mA * PA;
    p.A->a += p.iA * Cross(rA, PA);
    p.B->c += p.mB * PB;
    p.B->a += p.iB * Cross(rB, PB);
    return Abs(C) < linearSlop;
}

} // namespace tumble
