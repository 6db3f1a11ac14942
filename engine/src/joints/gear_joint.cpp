// The gear joint (Section 6.6): couples the coordinates of two revolute or prismatic joints.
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
//   K = mA |JvAC|^2 + mC |JvAC|^2 + iA JwA^2 + iC JwC^2 + (the same for B, D),
// impulse = -Cdot / K, applied to all four bodies, and the position phase removes C the same way.
// Bodies C and D are usually static (the ground); when dynamic they are reached through the coupled joints'
// solver slots (the island builder puts each coupled joint in the gear's island, since A and C are joined by it).
#include "tumble/gear_joint.h"

#include <initializer_list>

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
    if (joint->GetType() == e_revoluteJoint) {
        auto* revolute = static_cast<RevoluteJoint*>(joint);
        *localAnchorGround = revolute->m_localAnchorA;
        *localAnchorBody = revolute->m_localAnchorB;
        *referenceAngle = revolute->m_referenceAngle;
        *nextGear = revolute->m_gears;
        revolute->m_gears = this;
        return angleBody - angleGround - *referenceAngle;
    }
    auto* prismatic = static_cast<PrismaticJoint*>(joint);
    *localAnchorGround = prismatic->m_localAnchorA;
    *localAnchorBody = prismatic->m_localAnchorB;
    *referenceAngle = prismatic->m_referenceAngle;
    *localAxis = prismatic->m_localXAxisA;
    *nextGear = prismatic->m_gears;
    prismatic->m_gears = this;
    const Vec2 pBody = MulT(xfGround.q, Mul(xfBody.q, *localAnchorBody) + (xfBody.p - xfGround.p));
    return Dot(pBody - *localAnchorGround, *localAxis);
}

GearJoint::~GearJoint() {
    // Unlink from the gear lists of the coupled joints that are still alive.
    for (Joint* joint : {m_joint1, m_joint2}) {
        if (joint == nullptr) continue;
        GearJoint** link = joint->GetType() == e_revoluteJoint ? &static_cast<RevoluteJoint*>(joint)->m_gears
                                                               : &static_cast<PrismaticJoint*>(joint)->m_gears;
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

void GearJoint::DetachAll(GearJoint* head, const Joint* dying) {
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
    if (joint->GetType() == e_revoluteJoint) return static_cast<RevoluteJoint*>(joint)->m_gears;
    if (joint->GetType() == e_prismaticJoint) return static_cast<PrismaticJoint*>(joint)->m_gears;
    return nullptr;
}

int32_t GearJoint::OuterSlot(const Joint* joint, const Body* body) {
    if (body->GetType() == staticBody) return -1;
    // The coupled joint's flag and slots are set by this step's island builder when it is solved this step.
    if (joint->GetType() == e_revoluteJoint) {
        const auto* r = static_cast<const RevoluteJoint*>(joint);
        return r->m_islandFlag ? r->m_indexA : -1;
    }
    const auto* p = static_cast<const PrismaticJoint*>(joint);
    return p->m_islandFlag ? p->m_indexA : -1;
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
Vec2 GearJoint::GetReactionForce(float inv_dt) const {
    return (inv_dt * m_impulse) * m_JvAC;
}
float GearJoint::GetReactionTorque(float inv_dt) const {
    return inv_dt * m_impulse * m_JwA;
}

namespace {

// One side of the gear (A with C, or B with D): its Jacobian terms and its share of K.
struct GearSide {
    Vec2 Jv;
    float JwNear = 0.0f; // on the geared body (A or B)
    float JwFar = 0.0f;  // on the coupled joint's body A (C or D)
    float invMass = 0.0f;
    float coordinate = 0.0f;
};

GearSide MakeSide(bool revolute, float scale, const SolverBody& near, const SolverBody& far, const Vec2& anchorNear,
                  const Vec2& anchorFar, const Vec2& lcNear, const Vec2& lcFar, const Vec2& localAxisFar,
                  float referenceAngle) {
    GearSide s;
    if (revolute) {
        s.JwNear = scale;
        s.JwFar = scale;
        s.invMass = scale * scale * (near.invI + far.invI);
        s.coordinate = near.a - far.a - referenceAngle;
        return s;
    }
    const Rot qFar(far.a);
    const Vec2 u = Mul(qFar, localAxisFar);
    const Vec2 rFar = Mul(qFar, anchorFar - lcFar);
    const Vec2 rNear = LeverArm(near.a, anchorNear, lcNear);
    s.Jv = scale * u;
    s.JwFar = scale * Cross(rFar, u);
    s.JwNear = scale * Cross(rNear, u);
    s.invMass =
        scale * scale * (far.invMass + near.invMass) + far.invI * s.JwFar * s.JwFar + near.invI * s.JwNear * s.JwNear;
    const Vec2 pFar = anchorFar - lcFar;
    const Vec2 pNear = MulT(qFar, rNear + (near.c - far.c));
    s.coordinate = Dot(pNear - pFar, localAxisFar);
    return s;
}

} // namespace

void GearJoint::InitVelocityConstraints(const SolverData& data) {
    if (IsOrphaned()) {
        m_impulse = 0.0f;
        return;
    }
    m_lcA = m_bodyA->GetLocalCenter();
    m_lcB = m_bodyB->GetLocalCenter();
    m_lcC = m_bodyC->GetLocalCenter();
    m_lcD = m_bodyD->GetLocalCenter();
    m_indexC = OuterSlot(m_joint1, m_bodyC);
    m_indexD = OuterSlot(m_joint2, m_bodyD);
    for (int k = 0; k < 2; ++k) {
        const Body* body = k == 0 ? m_bodyC : m_bodyD;
        SolverBody& fixed = k == 0 ? m_fixedC : m_fixedD;
        fixed.c = body->GetWorldCenter();
        fixed.a = body->GetAngle();
        fixed.v = body->GetLinearVelocity();
        fixed.w = body->GetAngularVelocity();
        fixed.invMass = 0.0f;
        fixed.invI = 0.0f;
    }
    const SolverBody& A = data.bodies[m_indexA];
    const SolverBody& B = data.bodies[m_indexB];
    const SolverBody& C = *Outer(data, 0);
    const SolverBody& D = *Outer(data, 1);
    const GearSide s1 = MakeSide(m_typeA == e_revoluteJoint, 1.0f, A, C, m_localAnchorA, m_localAnchorC, m_lcA, m_lcC,
                                 m_localAxisC, m_referenceAngleA);
    const GearSide s2 = MakeSide(m_typeB == e_revoluteJoint, m_ratio, B, D, m_localAnchorB, m_localAnchorD, m_lcB,
                                 m_lcD, m_localAxisD, m_referenceAngleB);
    m_JvAC = s1.Jv;
    m_JwA = s1.JwNear;
    m_JwC = s1.JwFar;
    m_JvBD = s2.Jv;
    m_JwB = s2.JwNear;
    m_JwD = s2.JwFar;
    m_mass = SafeInverse(s1.invMass + s2.invMass);
    if (!data.step.warmStarting) m_impulse = 0.0f;
}

namespace {

void ApplyGear(SolverBody* A, SolverBody* B, SolverBody* C, SolverBody* D, const Vec2& JvAC, const Vec2& JvBD,
               float JwA, float JwB, float JwC, float JwD, float impulse) {
    A->v += (A->invMass * impulse) * JvAC;
    A->w += A->invI * impulse * JwA;
    B->v += (B->invMass * impulse) * JvBD;
    B->w += B->invI * impulse * JwB;
    C->v -= (C->invMass * impulse) * JvAC;
    C->w -= C->invI * impulse * JwC;
    D->v -= (D->invMass * impulse) * JvBD;
    D->w -= D->invI * impulse * JwD;
}

} // namespace

void GearJoint::WarmStart(const SolverData& data) {
    if (IsOrphaned()) return;
    m_impulse *= data.step.dtRatio;
    ApplyGear(&data.bodies[m_indexA], &data.bodies[m_indexB], Outer(data, 0), Outer(data, 1), m_JvAC, m_JvBD, m_JwA,
              m_JwB, m_JwC, m_JwD, m_impulse);
}

void GearJoint::SolveVelocityConstraints(const SolverData& data) {
    if (IsOrphaned()) return;
    SolverBody* A = &data.bodies[m_indexA];
    SolverBody* B = &data.bodies[m_indexB];
    SolverBody* C = Outer(data, 0);
    SolverBody* D = Outer(data, 1);
    const float Cdot = Dot(m_JvAC, A->v - C->v) + Dot(m_JvBD, B->v - D->v) + (m_JwA * A->w - m_JwC * C->w) +
                       (m_JwB * B->w - m_JwD * D->w);
    const float impulse = -m_mass * Cdot;
    m_impulse += impulse;
    ApplyGear(A, B, C, D, m_JvAC, m_JvBD, m_JwA, m_JwB, m_JwC, m_JwD, impulse);
}

bool GearJoint::SolvePositionConstraints(const SolverData& data) {
    if (IsOrphaned()) return true;
    SolverBody* A = &data.bodies[m_indexA];
    SolverBody* B = &data.bodies[m_indexB];
    SolverBody* C = Outer(data, 0);
    SolverBody* D = Outer(data, 1);
    const GearSide s1 = MakeSide(m_typeA == e_revoluteJoint, 1.0f, *A, *C, m_localAnchorA, m_localAnchorC, m_lcA, m_lcC,
                                 m_localAxisC, m_referenceAngleA);
    const GearSide s2 = MakeSide(m_typeB == e_revoluteJoint, m_ratio, *B, *D, m_localAnchorB, m_localAnchorD, m_lcB,
                                 m_lcD, m_localAxisD, m_referenceAngleB);
    const float C0 = s1.coordinate + m_ratio * s2.coordinate - m_constant;
    const float mass = SafeInverse(s1.invMass + s2.invMass);
    const float impulse = -mass * C0;
    A->c += (A->invMass * impulse) * s1.Jv;
    A->a += A->invI * impulse * s1.JwNear;
    B->c += (B->invMass * impulse) * s2.Jv;
    B->a += B->invI * impulse * s2.JwNear;
    C->c -= (C->invMass * impulse) * s1.Jv;
    C->a -= C->invI * impulse * s1.JwFar;
    D->c -= (D->invMass * impulse) * s2.Jv;
    D->a -= D->invI * impulse * s2.JwFar;
    // The coordinates mix radians and metres; linearSlop is the book's tolerance for both.
    return Abs(C0) < linearSlop;
}

} // namespace tumble
