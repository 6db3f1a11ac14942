// The gear joint (Section 6.6): couples the coordinates of two revolute or prismatic joints, in the soft step.
//
// Derivation. Joint 1 joins body C (its body A) to body A (its body B); joint 2 joins D to B. Their coordinates:
//   revolute:  q = aA - aC - referenceAngle
//   prismatic: q = axisC . (pA - pC) in C's frame (the slider's translation)
// The gear holds
//   C    = q1 + ratio q2 - constant
//   Cdot = JvAC . (vA - vC) + JwA wA - JwC wC + JvBD . (vB - vD) + JwB wB - JwD wD
// with, for a revolute joint 1: JvAC = 0, JwA = JwC = 1; for a prismatic joint 1 with u = axisC in the world:
// JvAC = u, JwA = rA x u, JwC = rC x u (rC from C's centre to its anchor, rA from A's centre to its anchor);
// joint 2 likewise, every term times ratio. One row over four bodies:
//   K = mA |JvAC|^2 + mC |JvAC|^2 + iA JwA^2 + iC JwC^2 + (the same for B, D).
// Prepare computes J, K and the error C0 at the step start; a substep's error is C0 plus J applied to the bodies'
// motion since then (dp, and the angle of dq): exact for revolute sides, first order for prismatic ones. A rigid
// row (joint softness with bias, rigid when relaxing). All four bodies come from GetSolverBodyRef, so C and D
// (usually static ground) are solved like A and B when they move.
#include "tumble/gear_joint.h"

#include <initializer_list>

#include "joint_access.h"
#include "joint_checks.h"
#include "joint_parts.h"
#include "tumble/body.h"
#include "tumble/prismatic_joint.h"
#include "tumble/revolute_joint.h"

namespace tumble {

using namespace joints;

void GearJointDef::Initialize(Joint* j1, Joint* j2, float r) {
    joint1 = j1;
    joint2 = j2;
    ratio = r;
    bodyA = j1 != nullptr ? j1->GetBodyB() : nullptr;
    bodyB = j2 != nullptr ? j2->GetBodyB() : nullptr;
}

bool GearJoint::IsValidDef(const GearJointDef* def) {
    for (const Joint* j : {def->joint1, def->joint2}) {
        if (j == nullptr) {
            TUMBLE_ERROR(createCall, "gear joint: joint1 and joint2 must be set; no joint created");
            return false;
        }
        if (j->GetType() != e_revoluteJoint && j->GetType() != e_prismaticJoint) {
            TUMBLE_ERROR(createCall,
                         "gear joint: joint1 and joint2 must be revolute or prismatic joints (got type %d); no "
                         "joint created",
                         int(j->GetType()));
            return false;
        }
    }
    if (def->joint1 == def->joint2) {
        TUMBLE_ERROR(createCall, "gear joint: joint1 and joint2 are the same joint; no joint created");
        return false;
    }
    if (def->joint1->GetBodyB() == def->joint2->GetBodyB()) {
        TUMBLE_ERROR(createCall, "gear joint: joint1 and joint2 move the same body B, a gear between a body and "
                                 "itself; no joint created");
        return false;
    }
    if (def->bodyA != def->joint1->GetBodyB() || def->bodyB != def->joint2->GetBodyB()) {
        TUMBLE_ERROR(createCall, "gear joint: bodyA must be joint1's body B and bodyB joint2's body B (use "
                                 "GearJointDef::Initialize); no joint created");
        return false;
    }
    if (!IsValid(def->ratio) || def->ratio == 0.0f) {
        TUMBLE_ERROR(createCall, "gear joint ratio %g must be finite and non-zero; no joint created",
                     double(def->ratio));
        return false;
    }
    return true;
}

GearJoint::GearJoint(const GearJointDef* def)
    : Joint(def), m_joint1(def->joint1), m_joint2(def->joint2), m_typeA(def->joint1->GetType()),
      m_typeB(def->joint2->GetType()), m_bodyC(def->joint1->GetBodyA()), m_bodyD(def->joint2->GetBodyA()),
      m_ratio(def->ratio) {
    const float coordinateA =
        AttachSide(m_joint1, m_bodyA->GetTransform(), m_bodyC->GetTransform(), m_bodyA->GetAngle(), m_bodyC->GetAngle(),
                   &m_localAnchorC, &m_localAnchorA, &m_referenceAngleA, &m_localAxisC, &m_nextGear1);
    const float coordinateB =
        AttachSide(m_joint2, m_bodyB->GetTransform(), m_bodyD->GetTransform(), m_bodyB->GetAngle(), m_bodyD->GetAngle(),
                   &m_localAnchorD, &m_localAnchorB, &m_referenceAngleB, &m_localAxisD, &m_nextGear2);
    m_constant = coordinateA + m_ratio * coordinateB;
}

float GearJoint::AttachSide(Joint* joint, const Transform& xfBody, const Transform& xfGround, float angleBody,
                            float angleGround, Vec2* localAnchorGround, Vec2* localAnchorBody, float* referenceAngle,
                            Vec2* localAxis, GearJoint** nextGear) {
    GearJoint** list = JointSolver::GearListOf(joint);
    *nextGear = *list;
    *list = this;
    if (joint->GetType() == e_revoluteJoint) {
        const auto* revolute = static_cast<const RevoluteJoint*>(joint);
        *localAnchorGround = revolute->GetLocalAnchorA();
        *localAnchorBody = revolute->GetLocalAnchorB();
        *referenceAngle = revolute->GetReferenceAngle();
        return angleBody - angleGround - *referenceAngle;
    }
    const auto* prismatic = static_cast<const PrismaticJoint*>(joint);
    *localAnchorGround = prismatic->GetLocalAnchorA();
    *localAnchorBody = prismatic->GetLocalAnchorB();
    *referenceAngle = prismatic->GetReferenceAngle();
    *localAxis = prismatic->GetLocalAxisA();
    const Vec2 pBody = MulT(xfGround.q, Mul(xfBody.q, *localAnchorBody) + (xfBody.p - xfGround.p));
    return Dot(pBody - *localAnchorGround, *localAxis);
}

GearJoint::~GearJoint() {
    // Unlink from the gear lists of the coupled joints that are still alive.
    for (Joint* joint : {m_joint1, m_joint2}) {
        if (joint == nullptr) continue;
        GearJoint** link = JointSolver::GearListOf(joint);
        while (*link != nullptr) {
            GearJoint* gear = *link;
            GearJoint** next = joint == gear->m_joint1 ? &gear->m_nextGear1 : &gear->m_nextGear2;
            if (gear == this) {
                *link = *next;
                break;
            }
            link = next;
        }
    }
}

GearJoint** JointSolver::GearListOf(Joint* joint) {
    if (joint->GetType() == e_revoluteJoint) return &static_cast<RevoluteJoint*>(joint)->m_gears;
    if (joint->GetType() == e_prismaticJoint) return &static_cast<PrismaticJoint*>(joint)->m_gears;
    return nullptr;
}

void JointSolver::DetachGears(GearJoint* head, const Joint* dying) {
    GearJoint* gear = head;
    while (gear != nullptr) {
        GearJoint* next = gear->NextGearOf(dying);
        if (gear->m_joint1 == dying) {
            gear->m_joint1 = nullptr;
            gear->m_nextGear1 = nullptr;
        } else {
            gear->m_joint2 = nullptr;
            gear->m_nextGear2 = nullptr;
        }
        gear->m_impulse = 0.0f;
        gear = next;
    }
}

GearJoint* GearJoint::FirstGearOf(Joint* joint) {
    if (joint == nullptr) return nullptr;
    GearJoint** list = JointSolver::GearListOf(joint);
    return list != nullptr ? *list : nullptr;
}

void GearJoint::SetRatio(float ratio) {
    if (!IsValid(ratio) || ratio == 0.0f) {
        TUMBLE_ERROR("GearJoint::SetRatio", "ratio %g must be finite and non-zero; unchanged", double(ratio));
        return;
    }
    m_ratio = ratio;
}

Vec2 GearJoint::GetAnchorA() const {
    return m_bodyA->GetWorldPoint(m_localAnchorA);
}
Vec2 GearJoint::GetAnchorB() const {
    return m_bodyB->GetWorldPoint(m_localAnchorB);
}
// The impulse is per substep: times the substep count it is the step's.
Vec2 GearJoint::GetReactionForce(float inv_dt) const {
    const GearSim* s = JointSolver::Sim<GearSim>(this);
    return (inv_dt * float(s->subStepCount) * m_impulse) * s->JvAC;
}
float GearJoint::GetReactionTorque(float inv_dt) const {
    const GearSim* s = JointSolver::Sim<GearSim>(this);
    return inv_dt * float(s->subStepCount) * m_impulse * s->JwA;
}

namespace {

// One side of the gear (A with C, or B with D) at the step start: its Jacobian terms, share of K and coordinate.
struct GearSide {
    Vec2 Jv;
    float JwNear = 0.0f; // on the geared body (A or B)
    float JwFar = 0.0f;  // on the coupled joint's body A (C or D)
    float invMass = 0.0f;
    float coordinate = 0.0f;
};

// A body's inverse masses as the gear uses them: 0 without a state (never written back).
float InvMass(const SolverBodyRef& r) {
    return r.index >= 0 ? r.invMass : 0.0f;
}
float InvI(const SolverBodyRef& r) {
    return r.index >= 0 ? r.invI : 0.0f;
}

GearSide MakeSide(bool revolute, float scale, const SolverBodyRef& near, const SolverBodyRef& far,
                  const Vec2& anchorNear, const Vec2& anchorFar, const Vec2& localAxisFar, float referenceAngle) {
    GearSide s;
    if (revolute) {
        s.JwNear = scale;
        s.JwFar = scale;
        s.invMass = scale * scale * (InvI(near) + InvI(far));
        s.coordinate = near.angle - far.angle - referenceAngle;
        return s;
    }
    const Vec2 u = Mul(far.q, localAxisFar);
    const Vec2 rFar = Mul(far.q, anchorFar - far.localCenter);
    const Vec2 rNear = Mul(near.q, anchorNear - near.localCenter);
    s.Jv = scale * u;
    s.JwFar = scale * Cross(rFar, u);
    s.JwNear = scale * Cross(rNear, u);
    s.invMass = scale * scale * (InvMass(far) + InvMass(near)) + InvI(far) * s.JwFar * s.JwFar +
                InvI(near) * s.JwNear * s.JwNear;
    const Vec2 pFar = anchorFar - far.localCenter;
    const Vec2 pNear = MulT(far.q, rNear + (near.center - far.center));
    s.coordinate = Dot(pNear - pFar, localAxisFar);
    return s;
}

// The four states of one solver call; local identity copies for bodies without one.
class GearBodies {
    BodyState m_local[4] = {identityBodyState, identityBodyState, identityBodyState, identityBodyState};

  public:
    BodyState* A;
    BodyState* B;
    BodyState* C;
    BodyState* D;

    GearBodies(StepContext* context, const GearSim& s)
        : A(StateOf(context, s.indexA, &m_local[0])), B(StateOf(context, s.indexB, &m_local[1])),
          C(StateOf(context, s.indexC, &m_local[2])), D(StateOf(context, s.indexD, &m_local[3])) {}
    GearBodies(const GearBodies&) = delete;
    GearBodies& operator=(const GearBodies&) = delete;

    void Apply(const GearSim& s, float impulse) const {
        A->v += (s.mA * impulse) * s.JvAC;
        A->w += s.iA * impulse * s.JwA;
        B->v += (s.mB * impulse) * s.JvBD;
        B->w += s.iB * impulse * s.JwB;
        C->v -= (s.mC * impulse) * s.JvAC;
        C->w -= s.iC * impulse * s.JwC;
        D->v -= (s.mD * impulse) * s.JvBD;
        D->w -= s.iD * impulse * s.JwD;
    }
};

} // namespace

void JointSolver::Prepare(GearJoint* j, StepContext* context) {
    GearSim* s = Sim<GearSim>(j);
    const float scale = WarmStartScale(s, context);
    if (j->IsOrphaned()) {
        j->m_impulse = 0.0f;
        s->indexA = s->indexB = s->indexC = s->indexD = -1;
        return;
    }
    const SolverBodyRef a = GetSolverBodyRef(j->m_bodyA);
    const SolverBodyRef b = GetSolverBodyRef(j->m_bodyB);
    const SolverBodyRef c = GetSolverBodyRef(j->m_bodyC);
    const SolverBodyRef d = GetSolverBodyRef(j->m_bodyD);
    s->indexA = a.index;
    s->indexB = b.index;
    s->indexC = c.index;
    s->indexD = d.index;
    s->mA = InvMass(a);
    s->mB = InvMass(b);
    s->mC = InvMass(c);
    s->mD = InvMass(d);
    s->iA = InvI(a);
    s->iB = InvI(b);
    s->iC = InvI(c);
    s->iD = InvI(d);
    const GearSide s1 = MakeSide(j->m_typeA == e_revoluteJoint, 1.0f, a, c, j->m_localAnchorA, j->m_localAnchorC,
                                 j->m_localAxisC, j->m_referenceAngleA);
    const GearSide s2 = MakeSide(j->m_typeB == e_revoluteJoint, j->m_ratio, b, d, j->m_localAnchorB, j->m_localAnchorD,
                                 j->m_localAxisD, j->m_referenceAngleB);
    s->JvAC = s1.Jv;
    s->JwA = s1.JwNear;
    s->JwC = s1.JwFar;
    s->JvBD = s2.Jv;
    s->JwB = s2.JwNear;
    s->JwD = s2.JwFar;
    s->mass = SafeInverse(s1.invMass + s2.invMass);
    s->C0 = s1.coordinate + j->m_ratio * s2.coordinate - j->m_constant;
    j->m_impulse *= scale;
}

void JointSolver::WarmStart(GearJoint* j, StepContext* context) {
    if (j->IsOrphaned()) return;
    const GearSim& s = *Sim<GearSim>(j);
    const GearBodies g(context, s);
    g.Apply(s, j->m_impulse);
}

void JointSolver::Solve(GearJoint* j, StepContext* context, bool useBias) {
    if (j->IsOrphaned()) return;
    const GearSim& s = *Sim<GearSim>(j);
    const GearBodies g(context, s);
    const float Cdot = Dot(s.JvAC, g.A->v - g.C->v) + Dot(s.JvBD, g.B->v - g.D->v) + (s.JwA * g.A->w - s.JwC * g.C->w) +
                       (s.JwB * g.B->w - s.JwD * g.D->w);
    float C = 0.0f;
    if (useBias) {
        C = s.C0 + Dot(s.JvAC, g.A->dp - g.C->dp) + Dot(s.JvBD, g.B->dp - g.D->dp) +
            (s.JwA * g.A->dq.GetAngle() - s.JwC * g.C->dq.GetAngle()) +
            (s.JwB * g.B->dq.GetAngle() - s.JwD * g.D->dq.GetAngle());
    }
    const float impulse = RowImpulse(s.mass, Cdot, RigidRow(C, context->jointSoftness, useBias), j->m_impulse);
    j->m_impulse += impulse;
    g.Apply(s, impulse);
}

} // namespace tumble
