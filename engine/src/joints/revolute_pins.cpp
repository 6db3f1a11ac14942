// The pins' solver loops: RevoluteJoint's point rows (Section 6.5.4's sequential impulses, then the position
// correction of C = pB + rB - pA - rA with the full K), on packed rows.
#include "revolute_pins.h"

#include "joint_parts.h"
#include "tumble/revolute_joint.h"
#include "tumble/settings.h"

namespace tumble {

bool RevolutePins::IsPin(const Joint* joint) {
    if (joint->GetType() != e_revoluteJoint) return false;
    const auto* revolute = static_cast<const RevoluteJoint*>(joint);
    return !revolute->m_enableMotor && !revolute->m_enableLimit;
}

void RevolutePins::Pack(const Joint* joint, RevolutePinRow* row, RevolutePinPositionRow* position) {
    const auto* revolute = static_cast<const RevoluteJoint*>(joint);
    row->indexA = revolute->m_indexA;
    row->indexB = revolute->m_indexB;
    row->rA = revolute->m_rA;
    row->rB = revolute->m_rB;
    row->massInverse = revolute->m_pointMassInverse;
    row->impulse = Vec2(revolute->m_impulse.x, revolute->m_impulse.y);
    position->indexA = row->indexA;
    position->indexB = row->indexB;
    position->localArmA = revolute->m_localAnchorA - revolute->m_localCenterA;
    position->localArmB = revolute->m_localAnchorB - revolute->m_localCenterB;
}

void RevolutePins::SolveVelocities(SolverBody* bodies, RevolutePinRow* rows, int32_t count) {
    for (int32_t i = 0; i < count; ++i) {
        RevolutePinRow& row = rows[i];
        const joints::BodyPair p(bodies, row.indexA, row.indexB);
        const Vec2 impulse = Mul(row.massInverse, -p.RelativeVelocity(row.rA, row.rB));
        row.impulse += impulse;
        p.ApplyImpulse(row.rA, row.rB, impulse);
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
        const joints::BodyPair p(bodies, row.indexA, row.indexB);
        const Vec2 rA = Mul(Rot(p.A->a), row.localArmA);
        const Vec2 rB = Mul(Rot(p.B->a), row.localArmB);
        const Vec2 C = p.B->c + rB - p.A->c - rA;
        if (C.Length() > linearSlop) solved = false;
        p.ApplyCorrection(rA, rB, -joints::PointMass(p, rA, rB).Solve(C));
    }
    return solved;
}

} // namespace tumble
