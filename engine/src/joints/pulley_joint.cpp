// The pulley joint (Section 6.6), in the soft step.
//
// Derivation. Ropes from the fixed points gA, gB to the anchors pA = cA + rA, pB = cB + rB (now:
// pA - gA = (cA0 - gA) + dpA + rA, cA0 the centre at the step start), unit directions
// uA = (pA - gA) / |pA - gA|, uB likewise:
//   C    = constant - |pA - gA| - ratio |pB - gB|,  constant = lengthA + ratio lengthB
//   Cdot = -uA . (vA + wA x rA) - ratio uB . (vB + wB x rB)
//   J    = [-uA, -(rA x uA), -ratio uB, -ratio (rB x uB)]
//   K    = mA + iA (rA x uA)^2 + ratio^2 (mB + iB (rB x uB)^2)
// impulse = -Cdot / K gives body A the impulse -impulse uA and body B -ratio impulse uB (a positive impulse is a
// rope tension). A rigid row: the joint softness with bias, rigid when relaxing.
#include "tumble/pulley_joint.h"

#include "joint_access.h"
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
// The impulse is per substep: times the substep count it is the step's; along rope B as it is now.
Vec2 PulleyJoint::GetReactionForce(float inv_dt) const {
    Vec2 uB = GetAnchorB() - m_groundAnchorB;
    if (uB.Normalize() <= minRopeLength) return Vec2(0.0f, 0.0f);
    return (-inv_dt * float(m_sim->subStepCount) * m_ratio * m_impulse) * uB;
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

void JointSolver::Prepare(PulleyJoint* j, StepContext* context) {
    PulleySim* s = Sim<PulleySim>(j);
    const SolverBodyRef a = GetSolverBodyRef(j->m_bodyA);
    const SolverBodyRef b = GetSolverBodyRef(j->m_bodyB);
    PrepareBase(s, a, b, j->m_localAnchorA, j->m_localAnchorB);
    s->groundToA = a.center - j->m_groundAnchorA;
    s->groundToB = b.center - j->m_groundAnchorB;
    j->m_impulse *= WarmStartScale(s, context);
}

namespace {

// The two ropes now: lever arms, directions and lengths.
struct Ropes {
    float lengthA = 0.0f, lengthB = 0.0f; // first: the directions' initialisers set them
    Vec2 rA, rB, uA, uB;

    Ropes(const BodyPair& p, const PulleySim& s)
        : rA(p.AnchorA(s)), rB(p.AnchorB(s)), uA(RopeDirection(s.groundToA + p.A->dp + rA, Vec2(), &lengthA)),
          uB(RopeDirection(s.groundToB + p.B->dp + rB, Vec2(), &lengthB)) {}

    // A positive impulse is tension: it pulls both bodies towards their pulleys.
    void Apply(const BodyPair& p, float ratio, float impulse) const {
        const Vec2 PA = -impulse * uA;
        const Vec2 PB = (-ratio * impulse) * uB;
        p.A->v += p.mA * PA;
        p.A->w += p.iA * Cross(rA, PA);
        p.B->v += p.mB * PB;
        p.B->w += p.iB * Cross(rB, PB);
    }
};

} // namespace

void JointSolver::WarmStart(PulleyJoint* j, StepContext* context) {
    const PulleySim& s = *Sim<PulleySim>(j);
    const BodyPair p(context, s);
    Ropes(p, s).Apply(p, j->m_ratio, j->m_impulse);
}

void JointSolver::Solve(PulleyJoint* j, StepContext* context, bool useBias) {
    const PulleySim& s = *Sim<PulleySim>(j);
    const BodyPair p(context, s);
    const Ropes ropes(p, s);
    const float ratio = j->m_ratio;
    const float ruA = Cross(ropes.rA, ropes.uA);
    const float ruB = Cross(ropes.rB, ropes.uB);
    const float mass = SafeInverse(p.mA + p.iA * ruA * ruA + ratio * ratio * (p.mB + p.iB * ruB * ruB));
    const Vec2 vpA = p.A->v + Cross(p.A->w, ropes.rA);
    const Vec2 vpB = p.B->v + Cross(p.B->w, ropes.rB);
    const float Cdot = -Dot(ropes.uA, vpA) - ratio * Dot(ropes.uB, vpB);
    const float C = j->m_constant - ropes.lengthA - ratio * ropes.lengthB;
    const float impulse = RowImpulse(mass, Cdot, RigidRow(C, context->jointSoftness, useBias), j->m_impulse);
    j->m_impulse += impulse;
    ropes.Apply(p, ratio, impulse);
}

} // namespace tumble
