// The friction joint (Section 6.6): top-down friction at an anchor, in the soft step.
//
// Derivation. Point part, Cdot = vB + wB x rB - vA - wA x rA (2 rows), K the point mass of joint_parts.h;
// angle part, Cdot = wB - wA, K = iA + iB. There is no position error: both are velocity-only rows, solved the
// same way in both passes, whose accumulated impulses are clamped to |P| <= h maxForce (a disc, as Coulomb
// friction in the plane) and |L| <= h maxTorque per substep. A body with a friction joint to the ground therefore
// decelerates at maxForce / mass.
#include "tumble/friction_joint.h"

#include "joint_access.h"
#include "joint_checks.h"
#include "joint_parts.h"
#include "tumble/body.h"

namespace tumble {

using namespace joints;

void FrictionJointDef::Initialize(Body* bA, Body* bB, const Vec2& anchor) {
    bodyA = bA;
    bodyB = bB;
    localAnchorA = bA->GetLocalPoint(anchor);
    localAnchorB = bB->GetLocalPoint(anchor);
}

bool FrictionJoint::IsValidDef(const FrictionJointDef* def) {
    return CheckFinite(createCall, "friction joint localAnchorA", def->localAnchorA) &&
           CheckFinite(createCall, "friction joint localAnchorB", def->localAnchorB) &&
           CheckNonNegative(createCall, "friction joint maxForce", def->maxForce) &&
           CheckNonNegative(createCall, "friction joint maxTorque", def->maxTorque);
}

FrictionJoint::FrictionJoint(const FrictionJointDef* def)
    : Joint(def), m_localAnchorA(def->localAnchorA), m_localAnchorB(def->localAnchorB), m_maxForce(def->maxForce),
      m_maxTorque(def->maxTorque) {}

Vec2 FrictionJoint::GetAnchorA() const {
    return m_bodyA->GetWorldPoint(m_localAnchorA);
}
Vec2 FrictionJoint::GetAnchorB() const {
    return m_bodyB->GetWorldPoint(m_localAnchorB);
}
// The impulses are per substep: times the substep count they are the step's.
Vec2 FrictionJoint::GetReactionForce(float inv_dt) const {
    return (inv_dt * float(m_sim->subStepCount)) * m_linearImpulse;
}
float FrictionJoint::GetReactionTorque(float inv_dt) const {
    return inv_dt * float(m_sim->subStepCount) * m_angularImpulse;
}
void FrictionJoint::SetMaxForce(float force) {
    if (!CheckNonNegative("FrictionJoint::SetMaxForce", "maxForce", force)) return;
    m_maxForce = force;
}
void FrictionJoint::SetMaxTorque(float torque) {
    if (!CheckNonNegative("FrictionJoint::SetMaxTorque", "maxTorque", torque)) return;
    m_maxTorque = torque;
}

void JointSolver::Prepare(FrictionJoint* j, StepContext* context) {
    FrictionSim* s = Sim<FrictionSim>(j);
    PrepareBase(s, GetSolverBodyRef(j->m_bodyA), GetSolverBodyRef(j->m_bodyB), j->m_localAnchorA, j->m_localAnchorB);
    s->angularMass = SafeInverse(s->iA + s->iB);
    const float scale = WarmStartScale(s, context);
    j->m_linearImpulse *= scale;
    j->m_angularImpulse *= scale;
}

void JointSolver::WarmStart(FrictionJoint* j, StepContext* context) {
    const FrictionSim& s = *Sim<FrictionSim>(j);
    const BodyPair p(context, s);
    p.ApplyImpulse(p.AnchorA(s), p.AnchorB(s), j->m_linearImpulse, j->m_angularImpulse);
}

void JointSolver::Solve(FrictionJoint* j, StepContext* context, bool useBias) {
    (void)useBias; // no position error: the same in both passes
    const FrictionSim& s = *Sim<FrictionSim>(j);
    const BodyPair p(context, s);
    const float h = context->h;
    {
        const float Cdot = p.B->w - p.A->w;
        const float maxImpulse = h * j->m_maxTorque;
        p.ApplyAngular(ClampAccumulated(&j->m_angularImpulse, -s.angularMass * Cdot, -maxImpulse, maxImpulse));
    }
    {
        const Vec2 rA = p.AnchorA(s);
        const Vec2 rB = p.AnchorB(s);
        const Vec2 Cdot = p.RelativeVelocity(rA, rB);
        const Vec2 raw = -PointMass(p, rA, rB).Solve(Cdot);
        p.ApplyImpulse(rA, rB, ClampAccumulated(&j->m_linearImpulse, raw, h * j->m_maxForce));
    }
}

} // namespace tumble
