// The rope joint (Section 6.6, Box2D 2.2): a one-sided distance constraint, in the soft step.
//
// Derivation. d = pB - pA = (dpB - dpA) + (rB - rA) + deltaCenter, u = d / |d|:
//   C    = maxLength - |d| >= 0
//   Cdot = -u . (vB + wB x rB - vA - wA x rA),   J = [u, rA x u, -u, -(rB x u)]
//   K    = mA + iA (rA x u)^2 + mB + iB (rB x u)^2   (at the step start: axialMass = 1 / K)
// A one-sided limit row of joint_parts.h: while slack it is speculative (bias C / h lets the bodies close the gap
// within the substep but never overshoot it, so a rope that becomes taut mid-step stops at maxLength without a
// jerk); when stretched, the joint softness pulls it back while solving with bias. The accumulated tension
// stays >= 0 (a rope only pulls); m_impulse keeps Box2D's sign, along u, so <= 0.
#include "tumble/rope_joint.h"

#include "joint_access.h"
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
// The impulse is per substep: times the substep count it is the step's; along the rope as it is now.
Vec2 RopeJoint::GetReactionForce(float inv_dt) const {
    Vec2 u = GetAnchorB() - GetAnchorA();
    if (u.Normalize() <= linearSlop) return Vec2(0.0f, 0.0f);
    return (inv_dt * float(m_sim->subStepCount) * m_impulse) * u;
}
float RopeJoint::GetReactionTorque(float inv_dt) const {
    (void)inv_dt;
    return 0.0f;
}
void RopeJoint::SetMaxLength(float length) {
    if (!CheckNonNegative("RopeJoint::SetMaxLength", "maxLength", length)) return;
    m_maxLength = length;
}

namespace {

// The rope's direction and length now; no direction (and so no impulse) for anchors closer than linearSlop.
Vec2 RopeDirection(const Vec2& d, float* length) {
    Vec2 u = d;
    *length = u.Normalize();
    return *length > linearSlop ? u : Vec2(0.0f, 0.0f);
}

} // namespace

void JointSolver::Prepare(RopeJoint* j, StepContext* context) {
    RopeSim* s = Sim<RopeSim>(j);
    PrepareBase(s, GetSolverBodyRef(j->m_bodyA), GetSolverBodyRef(j->m_bodyB), j->m_localAnchorA, j->m_localAnchorB);
    float length = 0.0f;
    const Vec2 u = RopeDirection(s->deltaCenter + s->frameB - s->frameA, &length);
    j->m_taut = length - j->m_maxLength > -linearSlop;
    const float crA = Cross(s->frameA, u);
    const float crB = Cross(s->frameB, u);
    s->axialMass = SafeInverse(s->mA + s->mB + s->iA * crA * crA + s->iB * crB * crB);
    j->m_impulse *= WarmStartScale(s, context);
}

void JointSolver::WarmStart(RopeJoint* j, StepContext* context) {
    const RopeSim& s = *Sim<RopeSim>(j);
    const BodyPair p(context, s);
    const Vec2 rA = p.AnchorA(s);
    const Vec2 rB = p.AnchorB(s);
    float length = 0.0f;
    const Vec2 u = RopeDirection(p.Separation(s, rA, rB), &length);
    p.ApplyImpulse(rA, rB, j->m_impulse * u);
}

void JointSolver::Solve(RopeJoint* j, StepContext* context, bool useBias) {
    const RopeSim& s = *Sim<RopeSim>(j);
    const BodyPair p(context, s);
    const Vec2 rA = p.AnchorA(s);
    const Vec2 rB = p.AnchorB(s);
    float length = 0.0f;
    const Vec2 u = RopeDirection(p.Separation(s, rA, rB), &length);
    const RowScales r = LimitRow(j->m_maxLength - length, useBias, context->inv_h, maxLinearCorrection);
    float tension = -j->m_impulse;
    const float impulse = RowImpulse(s.axialMass, -Dot(u, p.RelativeVelocity(rA, rB)), r, tension);
    const float applied = ClampPositive(&tension, impulse);
    j->m_impulse = -tension;
    p.ApplyImpulse(rA, rB, -applied * u);
}

} // namespace tumble
