// The revolute joint (Section 6.6): point-to-point with an angle limit and a motor.
//
// Derivation. Point part, pA = cA + rA, pB = cB + rB:
//   C1    = pB - pA                                    (2 rows)
//   Cdot1 = vB + wB x rB - vA - wA x rA
//   J1    = [-I, -skew(rA), I, skew(rB)]
// Angle part (limit), the joint angle q = aB - aA - referenceAngle:
//   C2 = q - lower (or q - upper),  Cdot2 = wB - wA,  J2 = [0, -1, 0, 1]
// Together K = J M^-1 J^T is the 3x3 matrix of joint_parts.h's PointAngleMass:
//   [mA + mB + iA rA.y^2 + iB rB.y^2,  -iA rA.x rA.y - iB rB.x rB.y,   -iA rA.y - iB rB.y]
//   [          sym,                     mA + mB + iA rA.x^2 + iB rB.x^2,  iA rA.x + iB rB.x]
//   [          sym,                             sym,                       iA + iB        ]
// The motor is the angle row alone with Cdot = wB - wA - motorSpeed, K = iA + iB, its accumulated impulse
// clamped to +/- h maxMotorTorque. A one-sided limit may only push (its accumulated impulse keeps one sign);
// when the 3x3 solve would pull, the point rows are re-solved with the limit impulse released (the 2x2 block).
// The position phase corrects the angle limit first, then the point (2x2), non-linear Gauss-Seidel.
#include "tumble/revolute_joint.h"

#include "joint_checks.h"
#include "joint_parts.h"
#include "tumble/body.h"
#include "tumble/gear_joint.h"

namespace tumble {

using namespace joints;

void RevoluteJointDef::Initialize(Body* bA, Body* bB, const Vec2& anchor) {
    bodyA = bA;
    bodyB = bB;
    localAnchorA = bA->GetLocalPoint(anchor);
    localAnchorB = bB->GetLocalPoint(anchor);
    referenceAngle = bB->GetAngle() - bA->GetAngle();
}

bool RevoluteJoint::IsValidDef(const RevoluteJointDef* def) {
    return CheckFinite(createCall, "revolute joint localAnchorA", def->localAnchorA) &&
           CheckFinite(createCall, "revolute joint localAnchorB", def->localAnchorB) &&
           CheckFinite(createCall, "revolute joint referenceAngle", def->referenceAngle) &&
           CheckRange(createCall, "revolute joint limits", def->lowerAngle, def->upperAngle) &&
           CheckFinite(createCall, "revolute joint motorSpeed", def->motorSpeed) &&
           CheckNonNegative(createCall, "revolute joint maxMotorTorque", def->maxMotorTorque);
}

RevoluteJoint::RevoluteJoint(const RevoluteJointDef* def)
    : Joint(def), m_localAnchorA(def->localAnchorA), m_localAnchorB(def->localAnchorB),
      m_referenceAngle(def->referenceAngle), m_enableLimit(def->enableLimit), m_enableMotor(def->enableMotor),
      m_lowerAngle(def->lowerAngle), m_upperAngle(def->upperAngle), m_motorSpeed(def->motorSpeed),
      m_maxMotorTorque(def->maxMotorTorque) {}

RevoluteJoint::~RevoluteJoint() {
    GearJoint::DetachAll(m_gears, this);
}

Vec2 RevoluteJoint::GetAnchorA() const {
    return m_bodyA->GetWorldPoint(m_localAnchorA);
}
Vec2 RevoluteJoint::GetAnchorB() const {
    return m_bodyB->GetWorldPoint(m_localAnchorB);
}
Vec2 RevoluteJoint::GetReactionForce(float inv_dt) const {
    return inv_dt * Vec2(m_impulse.x, m_impulse.y);
}
float RevoluteJoint::GetReactionTorque(float inv_dt) const {
    return inv_dt * (m_impulse.z + m_motorImpulse);
}

float RevoluteJoint::GetJointAngle() const {
    return m_bodyB->GetAngle() - m_bodyA->GetAngle() - m_referenceAngle;
}
float RevoluteJoint::GetJointSpeed() const {
    return m_bodyB->GetAngularVelocity() - m_bodyA->GetAngularVelocity();
}

void RevoluteJoint::EnableLimit(bool flag) {
    if (flag == m_enableLimit) return;
    m_bodyA->SetAwake(true);
    m_bodyB->SetAwake(true);
    m_enableLimit = flag;
    m_impulse.z = 0.0f;
}
void RevoluteJoint::SetLimits(float lower, float upper) {
    if (!CheckRange("RevoluteJoint::SetLimits", "limits", lower, upper)) return;
    if (lower != m_lowerAngle || upper != m_upperAngle) {
        m_bodyA->SetAwake(true);
        m_bodyB->SetAwake(true);
        m_impulse.z = 0.0f;
        m_lowerAngle = lower;
        m_upperAngle = upper;
    }
}
void RevoluteJoint::EnableMotor(bool flag) {
    m_bodyA->SetAwake(true);
    m_bodyB->SetAwake(true);
    m_enableMotor = flag;
}
void RevoluteJoint::SetMotorSpeed(float speed) {
    if (!CheckFinite("RevoluteJoint::SetMotorSpeed", "motorSpeed", speed)) return;
    m_bodyA->SetAwake(true);
    m_bodyB->SetAwake(true);
    m_motorSpeed = speed;
}
void RevoluteJoint::SetMaxMotorTorque(float torque) {
    if (!CheckNonNegative("RevoluteJoint::SetMaxMotorTorque", "maxMotorTorque", torque)) return;
    m_bodyA->SetAwake(true);
    m_bodyB->SetAwake(true);
    m_maxMotorTorque = torque;
}

void RevoluteJoint::InitVelocityConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    m_localCenterA = m_bodyA->GetLocalCenter();
    m_localCenterB = m_bodyB->GetLocalCenter();
    m_rA = LeverArm(p.A->a, m_localAnchorA, m_localCenterA);
    m_rB = LeverArm(p.B->a, m_localAnchorB, m_localCenterB);
    m_mass = PointAngleMass(p, m_rA, m_rB);
    m_pointMassInverse = Mat22(Vec2(m_mass.ex.x, m_mass.ex.y), Vec2(m_mass.ey.x, m_mass.ey.y)).GetInverse();
    m_motorMass = SafeInverse(p.iA + p.iB);
    const bool fixedRotation = p.iA + p.iB == 0.0f;

    if (!m_enableMotor || fixedRotation) m_motorImpulse = 0.0f;
    LimitState state = e_inactiveLimit;
    if (m_enableLimit && !fixedRotation) {
        const float angle = p.B->a - p.A->a - m_referenceAngle;
        state = EvaluateLimit(angle, m_lowerAngle, m_upperAngle, 2.0f * angularSlop, LimitState(m_limitState),
                              &m_impulse.z);
    } else {
        m_impulse.z = 0.0f;
    }
    m_limitState = state;
    if (!data.step.warmStarting) {
        m_impulse.SetZero();
        m_motorImpulse = 0.0f;
    }
}

void RevoluteJoint::WarmStart(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    m_impulse *= data.step.dtRatio;
    m_motorImpulse *= data.step.dtRatio;
    p.ApplyImpulse(m_rA, m_rB, Vec2(m_impulse.x, m_impulse.y), m_motorImpulse + m_impulse.z);
}

void RevoluteJoint::SolveVelocityConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    const float h = data.step.dt;
    const LimitState state = LimitState(m_limitState);

    if (m_enableMotor && state != e_equalLimits) {
        const float Cdot = p.B->w - p.A->w - m_motorSpeed;
        const float maxImpulse = h * m_maxMotorTorque;
        p.ApplyAngular(ClampAccumulated(&m_motorImpulse, -m_motorMass * Cdot, -maxImpulse, maxImpulse));
    }

    const Vec2 Cdot1 = p.RelativeVelocity(m_rA, m_rB);
    if (state != e_inactiveLimit) {
        const float Cdot2 = p.B->w - p.A->w;
        Vec3 impulse = -m_mass.Solve33(Vec3(Cdot1.x, Cdot1.y, Cdot2));
        const float newLimit = m_impulse.z + impulse.z;
        if ((state == e_atLowerLimit && newLimit < 0.0f) || (state == e_atUpperLimit && newLimit > 0.0f)) {
            // The stop would pull: release its impulse and solve the point rows with that release included.
            const Vec2 rhs = -Cdot1 + m_impulse.z * Vec2(m_mass.ez.x, m_mass.ez.y);
            const Vec2 reduced = m_mass.Solve22(rhs);
            impulse = Vec3(reduced.x, reduced.y, -m_impulse.z);
        }
        m_impulse += impulse;
        p.ApplyImpulse(m_rA, m_rB, Vec2(impulse.x, impulse.y), impulse.z);
    } else {
        const Vec2 impulse = Mul(m_pointMassInverse, -Cdot1);
        m_impulse.x += impulse.x;
        m_impulse.y += impulse.y;
        p.ApplyImpulse(m_rA, m_rB, impulse);
    }
}

bool RevoluteJoint::SolvePositionConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    float angularError = 0.0f;

    if (m_enableLimit && p.iA + p.iB > 0.0f) {
        const float angle = p.B->a - p.A->a - m_referenceAngle;
        float C = 0.0f;
        if (Abs(m_upperAngle - m_lowerAngle) < 2.0f * angularSlop) {
            C = Clamp(angle - m_lowerAngle, -maxAngularCorrection, maxAngularCorrection);
            angularError = Abs(C);
        } else if (angle <= m_lowerAngle) {
            C = angle - m_lowerAngle;
            angularError = -C;
            C = Clamp(C + angularSlop, -maxAngularCorrection, 0.0f);
        } else if (angle >= m_upperAngle) {
            C = angle - m_upperAngle;
            angularError = C;
            C = Clamp(C - angularSlop, 0.0f, maxAngularCorrection);
        }
        const float limitImpulse = -m_motorMass * C;
        p.A->a -= p.iA * limitImpulse;
        p.B->a += p.iB * limitImpulse;
    }

    const Vec2 rA = LeverArm(p.A->a, m_localAnchorA, m_localCenterA);
    const Vec2 rB = LeverArm(p.B->a, m_localAnchorB, m_localCenterB);
    const Vec2 C = p.B->c + rB - p.A->c - rA;
    const float positionError = C.Length();
    const Vec2 impulse = -PointMass(p, rA, rB).Solve(C);
    p.ApplyCorrection(rA, rB, impulse);
    return positionError <= linearSlop && angularError <= angularSlop;
}

} // namespace tumble
