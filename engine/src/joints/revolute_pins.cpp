// The pins' solver loops: RevoluteJoint's point rows (Section 6.5.4's sequential impulses, then the position
// correction of C = pB + rB - pA - rA with the full K), on packed rows.
#include "revolute_pins.h"

#include "tumble/revolute_joint.h"
#include "tumble/settings.h"

namespace tumble {

bool RevolutePins::IsPin(const Joint* joint) {
    if (joint->GetType() != e_revoluteJoint) return false;
    const auto* revolute = static_cast<const RevoluteJoint*>(joint);
    return !revolute->m_enableMotor && !revolute->m_enableLimit;
}

void RevolutePins::Pack(const Joint* joint, const SolverBody* bodies, RevolutePinRow* row,
                        RevolutePinPositionRow* position) {
    const auto* revolute = static_cast<const RevoluteJoint*>(joint);
    const SolverBody& bodyA = bodies[revolute->m_indexA];
    const SolverBody& bodyB = bodies[revolute->m_indexB];
    row->indexA = revolute->m_indexA;
    row->indexB = revolute->m_indexB;
    row->rA = revolute->m_rA;
    row->rB = revolute->m_rB;
    row->massInverse = revolute->m_pointMassInverse;
    row->impulse = Vec2(revolute->m_impulse.x, revolute->m_impulse.y);
    row->mA = bodyA.invMass;
    row->mB = bodyB.invMass;
    row->iA = bodyA.invI;
    row->iB = bodyB.invI;
    position->indexA = row->indexA;
    position->indexB = row->indexB;
    position->localArmA = revolute->m_localAnchorA - revolute->m_localCenterA;
    position->localArmB = revolute->m_localAnchorB - revolute->m_localCenterB;
    position->mA = row->mA;
    position->mB = row->mB;
    position->iA = row->iA;
    position->iB = row->iB;
}

void RevolutePins::SolveVelocities(SolverBody* bodies, RevolutePinRow* rows, int32_t count) {
    for (int32_t i = 0; i < count; ++i) {
        RevolutePinRow& row = rows[i];
        SolverBody& A = bodies[row.indexA];
        SolverBody& B = bodies[row.indexB];
        const Vec2 Cdot = B.v + Cross(B.w, row.rB) - A.v - Cross(A.w, row.rA);
        const Vec2 impulse = Mul(row.massInverse, -Cdot);
        row.impulse += impulse;
        A.v -= row.mA * impulse;
        A.w -= row.iA * Cross(row.rA, impulse);
        B.v += row.mB * impulse;
        B.w += row.iB * Cross(row.rB, impulse);
    }
}

void RevolutePins::Store(const RevolutePinRow* rows, Joint* const* joints, int32_t count) {
    for (int32_t i = 0; i < count; ++i) {
        auto* revolute = static_cast<RevoluteJoint*>(joints[i]);
        revolute->m_impulse.x = rows[i].impulse.x;
        revolute->m_impulse.y = rows[i].impulse.y;
    }
}

bool RevolutePins::SolvePositions(SolverBody* bodies, const RevolutePinPositionRow* rows, int32_t count) {
    bool solved = true;
    for (int32_t i = 0; i < count; ++i) {
        const RevolutePinPositionRow& row = rows[i];
        SolverBody& A = bodies[row.indexA];
        SolverBody& B = bodies[row.indexB];
        const Vec2 rA = Mul(Rot(A.a), row.localArmA);
        const Vec2 rB = Mul(Rot(B.a), row.localArmB);
        const Vec2 C = B.c + rB - A.c - rA;
        if (C.Length() > linearSlop) solved = false;
        const float m = row.mA + row.mB;
        const float k12 = -row.iA * rA.x * rA.y - row.iB * rB.x * rB.y;
        const Mat22 K(m + row.iA * rA.y * rA.y + row.iB * rB.y * rB.y, k12, k12,
                      m + row.iA * rA.x * rA.x + row.iB * rB.x * rB.x);
        const Vec2 impulse = -K.Solve(C);
        A.c -= row.mA * impulse;
        A.a -= row.iA * Cross(rA, impulse);
        B.c += row.mB * impulse;
        B.a += row.iB * Cross(rB, impulse);
    }
    return solved;
}

} // namespace tumble
