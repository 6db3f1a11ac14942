// The distance joint (Section 6.6), rigid or soft, in the soft step.
//
// Derivation. With anchors pA = cA + rA, pB = cB + rB and d = pB - pA = (dpB - dpA) + (rB - rA) + deltaCenter,
// u = d / |d|:
//   C    = |d| - L
//   Cdot = u . (vB + wB x rB - vA - wA x rA)
//   J    = [-u, -(rA x u), u, (rB x u)]
//   K    = J M^-1 J^T = mA + iA (rA x u)^2 + mB + iB (rB x u)^2   (at the step start: axialMass = 1 / K)
// Rigid (frequencyHz = 0): a rigid row (the joint softness with bias, rigid when relaxing). Soft: a spring of
// the user's frequency and damping ratio on the effective mass 1 / K (k = m w^2, c = 2 m zeta w), in both passes.
#include "tumble/distance_joint.h"

#include "joint_access.h"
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
// The impulse is per substep: times the substep count it is the step's; along the rod as it is now.
Vec2 DistanceJoint::GetReactionForce(float inv_dt) const {
    Vec2 u = GetAnchorB() - GetAnchorA();
    if (u.Normalize() <= linearSlop) return Vec2(0.0f, 0.0f);
    return (inv_dt * float(m_sim->subStepCount) * m_impulse) * u;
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

namespace {

// The rod's direction and length now; no direction (and so no impulse) for anchors closer than linearSlop.
Vec2 RodDirection(const Vec2& d, float* length) {
    Vec2 u = d;
    *length = u.Normalize();
    return *length > linearSlop ? u : Vec2(0.0f, 0.0f);
}

} // namespace

void JointSolver::Prepare(DistanceJoint* j, StepContext* context) {
    DistanceSim* s = Sim<DistanceSim>(j);
    const SolverBodyRef a = GetSolverBodyRef(j->m_bodyA);
    const SolverBodyRef b = GetSolverBodyRef(j->m_bodyB);
    PrepareBase(s, a, b, j->m_localAnchorA, j->m_localAnchorB);
    float length = 0.0f;
    const Vec2 u = RodDirection(s->deltaCenter + s->frameB - s->frameA, &length);
    const float crA = Cross(s->frameA, u);
    const float crB = Cross(s->frameB, u);
    s->axialMass = SafeInverse(s->mA + s->mB + s->iA * crA * crA + s->iB * crB * crB);
    s->spring = MakeSoft(j->m_frequencyHz, j->m_dampingRatio, context->h);
    j->m_impulse *= WarmStartScale(s, context);
}

void JointSolver::WarmStart(DistanceJoint* j, StepContext* context) {
    const DistanceSim& s = *Sim<DistanceSim>(j);
    const BodyPair p(context, s);
    const Vec2 rA = p.AnchorA(s);
    const Vec2 rB = p.AnchorB(s);
    float length = 0.0f;
    const Vec2 u = RodDirection(p.Separation(s, rA, rB), &length);
    p.ApplyImpulse(rA, rB, j->m_impulse * u);
}

void JointSolver::Solve(DistanceJoint* j, StepContext* context, bool useBias) {
    const DistanceSim& s = *Sim<DistanceSim>(j);
    const BodyPair p(context, s);
    const Vec2 rA = p.AnchorA(s);
    const Vec2 rB = p.AnchorB(s);
    float length = 0.0f;
    const Vec2 u = RodDirection(p.Separation(s, rA, rB), &length);
    const float C = length - j->m_length;
    const RowScales r = j->m_frequencyHz > 0.0f ? SpringRow(C, s.spring) : RigidRow(C, context->jointSoftness, useBias);
    const float impulse = RowImpulse(s.axialMass, Dot(u, p.RelativeVelocity(rA, rB)), r, j->m_impulse);
    j->m_impulse += impulse;
    p.ApplyImpulse(rA, rB, impulse * u);
}

} // namespace tumble
