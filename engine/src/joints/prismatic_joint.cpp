// The prismatic joint (Section 6.6): a point on a line fixed in A, no relative rotation, limit and motor.
//
// Derivation. d = pB - pA with pA = cA + rA, pB = cB + rB; the axis a and its perpendicular n are fixed in A.
// Perpendicular part (axis part of joint_parts.h along n):
//   C1 = n . d,               Cdot1 = n . (vB - vA) + s2 wB - s1 wA,   s1 = (d + rA) x n, s2 = rB x n
// Angle part:
//   C2 = aB - aA - ref,       Cdot2 = wB - wA
// Axial part (limit and motor, the axis part along a):
//   C3 = a . d - limit,       Cdot3 = a . (vB - vA) + a2 wB - a1 wA,   a1 = (d + rA) x a, a2 = rB x a
// (the d + rA lever arm appears because a and n turn with A: d(n . d)/dt = n . (vB + wB x rB - vA - wA x rA)
// + (wA x n) . d.) With J the three rows, K = J M^-1 J^T is
//   [mA + mB + iA s1^2 + iB s2^2,  iA s1 + iB s2,  iA s1 a1 + iB s2 a2]
//   [          sym,                iA + iB,        iA a1 + iB a2      ]
//   [          sym,                  sym,          mA + mB + iA a1^2 + iB a2^2]
// (K22 := 1 when both bodies have fixed rotation, which keeps K invertible.) The motor is row 3 alone with
// Cdot3 - motorSpeed, its accumulated impulse clamped to +/- h maxMotorForce. A one-sided limit's accumulated
// impulse keeps its sign; rows 1-2 are then re-solved given the clamped row 3 (a 2x2 block solve).
#include "tumble/prismatic_joint.h"

#include "joint_checks.h"
#include "joint_parts.h"
#include "tumble/body.h"
#include "tumble/gear_joint.h"

namespace tumble {

using namespace joints;

namespace {

Mat33 PrismaticMass(const BodyPair& p, float s1, float s2, float a1, float a2) {
    const float m = p.mA + p.mB;
    const float k11 = m + p.iA * s1 * s1 + p.iB * s2 * s2;
    const float k12 = p.iA * s1 + p.iB * s2;
    const float k13 = p.iA * s1 * a1 + p.iB * s2 * a2;
    float k22 = p.iA + p.iB;
    if (k22 == 0.0f) k22 = 1.0f;
    const float k23 = p.iA * a1 + p.iB * a2;
    const float k33 = m + p.iA * a1 * a1 + p.iB * a2 * a2;
    return Mat33(Vec3(k11, k12, k13), Vec3(k12, k22, k23), Vec3(k13, k23, k33));
}

} // namespace

void PrismaticJointDef::Initialize(Body* bA, Body* bB, const Vec2& anchor, const Vec2& axis) {
    bodyA = bA;
    bodyB = bB;
    localAnchorA = bA->GetLocalPoint(anchor);
    localAnchorB = bB->GetLocalPoint(anchor);
    localAxisA = bA->GetLocalVector(axis);
    referenceAngle = bB->GetAngle() - bA->GetAngle();
}

bool PrismaticJoint::IsValidDef(const PrismaticJointDef* def) {
    return CheckFinite(createCall, "prismatic joint localAnchorA", def->localAnchorA) &&
           CheckFinite(createCall, "prismatic joint localAnchorB", def->localAnchorB) &&
           CheckAxis(createCall, "prismatic joint localAxisA", def->localAxisA) &&
           CheckFinite(createCall, "prismatic joint referenceAngle", def->referenceAngle) &&
           CheckRange(createCall, "prismatic joint translation limits", def->lowerTranslation, def->upperTranslation) &&
           CheckFinite(createCall, "prismatic joint motorSpeed", def->motorSpeed) &&
           CheckNonNegative(createCall, "prismatic joint maxMotorForce", def->maxMotorForce);
}

PrismaticJoint::PrismaticJoint(const PrismaticJointDef* def)
    : Joint(def), m_localAnchorA(def->localAnchorA), m_localAnchorB(def->localAnchorB), m_localXAxisA(def->localAxisA),
      m_referenceAngle(def->referenceAngle), m_lowerTranslation(def->lowerTranslation),
      m_upperTranslation(def->upperTranslation), m_maxMotorForce(def->maxMotorForce), m_motorSpeed(def->motorSpeed),
      m_enableLimit(def->enableLimit), m_enableMotor(def->enableMotor) {
    m_localXAxisA.Normalize();
    m_localYAxisA = Cross(1.0f, m_localXAxisA);
}

PrismaticJoint::~PrismaticJoint() {
    GearJoint::DetachAll(m_gears, this);
}

Vec2 PrismaticJoint::GetAnchorA() const {
    return m_bodyA->GetWorldPoint(m_localAnchorA);
}
Vec2 PrismaticJoint::GetAnchorB() const {
    return m_bodyB->GetWorldPoint(m_localAnchorB);
}
Vec2 PrismaticJoint::GetReactionForce(float inv_dt) const {
    const Vec2 axis = m_bodyA->GetWorldVector(m_localXAxisA);
    const Vec2 perp = m_bodyA->GetWorldVector(m_localYAxisA);
    return inv_dt * (m_impulse.x * perp + (m_motorImpulse + m_impulse.z) * axis);
}
float PrismaticJoint::GetReactionTorque(float inv_dt) const {
    return inv_dt * m_impulse.y;
}

float PrismaticJoint::GetJointTranslation() const {
    const Vec2 d = GetAnchorB() - GetAnchorA();
    return Dot(d, m_bodyA->GetWorldVector(m_localXAxisA));
}

float PrismaticJoint::GetJointSpeed() const {
    // d/dt (a . d) = d . (wA x a) + a . (vB + wB x rB - vA - wA x rA), with r from the centres of mass.
    const Vec2 rA = m_bodyA->GetWorldVector(m_localAnchorA - m_bodyA->GetLocalCenter());
    const Vec2 rB = m_bodyB->GetWorldVector(m_localAnchorB - m_bodyB->GetLocalCenter());
    const Vec2 d = (m_bodyB->GetWorldCenter() + rB) - (m_bodyA->GetWorldCenter() + rA);
    const Vec2 axis = m_bodyA->GetWorldVector(m_localXAxisA);
    const Vec2 vA = m_bodyA->GetLinearVelocity();
    const Vec2 vB = m_bodyB->GetLinearVelocity();
    const float wA = m_bodyA->GetAngularVelocity();
    const float wB = m_bodyB->GetAngularVelocity();
    return Dot(d, Cross(wA, axis)) + Dot(axis, vB + Cross(wB, rB) - vA - Cross(wA, rA));
}

void PrismaticJoint::EnableLimit(bool flag) {
    if (flag == m_enableLimit) return;
    m_bodyA->SetAwake(true);
    m_bodyB->SetAwake(true);
    m_enableLimit = flag;
    m_impulse.z = 0.0f;
}
void PrismaticJoint::SetLimits(float lower, float upper) {
    if (!CheckRange("PrismaticJoint::SetLimits", "limits", lower, upper)) return;
    if (lower != m_lowerTranslation || upper != m_upperTranslation) {
        m_bodyA->SetAwake(true);
        m_bodyB->SetAwake(true);
        m_lowerTranslation = lower;
        m_upperTranslation = upper;
        m_impulse.z = 0.0f;
    }
}
void PrismaticJoint::EnableMotor(bool flag) {
    m_bodyA->SetAwake(true);
    m_bodyB->SetAwake(true);
    m_enableMotor = flag;
}
void PrismaticJoint::SetMotorSpeed(float speed) {
    if (!CheckFinite("PrismaticJoint::SetMotorSpeed", "motorSpeed", speed)) return;
    m_bodyA->SetAwake(true);
    m_bodyB->SetAwake(true);
    m_motorSpeed = speed;
}
void PrismaticJoint::SetMaxMotorForce(float force) {
    if (!CheckNonNegative("PrismaticJoint::SetMaxMotorForce", "maxMotorForce", force)) return;
    m_bodyA->SetAwake(true);
    m_bodyB->SetAwake(true);
    m_maxMotorForce = force;
}

void PrismaticJoint::InitVelocityConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    m_localCenterA = m_bodyA->GetLocalCenter();
    m_localCenterB = m_bodyB->GetLocalCenter();
    const Rot qA(p.A->a);
    m_rA = Mul(qA, m_localAnchorA - m_localCenterA);
    m_rB = LeverArm(p.B->a, m_localAnchorB, m_localCenterB);
    const Vec2 d = p.B->c + m_rB - p.A->c - m_rA;

    m_axis = Mul(qA, m_localXAxisA);
    const AxisRow axial = AxisFixedInA(m_axis, d, m_rA, m_rB);
    m_a1 = axial.crossA;
    m_a2 = axial.crossB;
    m_motorMass = SafeInverse(axial.InverseMass(p));

    m_perp = Mul(qA, m_localYAxisA);
    const AxisRow perp = AxisFixedInA(m_perp, d, m_rA, m_rB);
    m_s1 = perp.crossA;
    m_s2 = perp.crossB;
    m_K = PrismaticMass(p, m_s1, m_s2, m_a1, m_a2);

    LimitState state = e_inactiveLimit;
    if (m_enableLimit) {
        state = EvaluateLimit(Dot(m_axis, d), m_lowerTranslation, m_upperTranslation, 2.0f * linearSlop,
                              LimitState(m_limitState), &m_impulse.z);
    } else {
        m_impulse.z = 0.0f;
    }
    m_limitState = state;
    if (!m_enableMotor) m_motorImpulse = 0.0f;
    if (!data.step.warmStarting) {
        m_impulse.SetZero();
        m_motorImpulse = 0.0f;
    }
}

namespace {

// Applies impulse (perpendicular, angular, axial) through the prismatic joint's Jacobian.
void ApplyPrismatic(const BodyPair& p, const Vec2& perp, const Vec2& axis, float s1, float s2, float a1, float a2,
                    const Vec3& impulse, bool positions) {
    const Vec2 P = impulse.x * perp + impulse.z * axis;
    const float LA = impulse.x * s1 + impulse.y + impulse.z * a1;
    const float LB = impulse.x * s2 + impulse.y + impulse.z * a2;
    if (positions) {
        p.A->c -= p.mA * P;
        p.A->a -= p.iA * LA;
        p.B->c += p.mB * P;
        p.B->a += p.iB * LB;
    } else {
        p.A->v -= p.mA * P;
        p.A->w -= p.iA * LA;
        p.B->v += p.mB * P;
        p.B->w += p.iB * LB;
    }
}

} // namespace

void PrismaticJoint::WarmStart(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    m_impulse *= data.step.dtRatio;
    m_motorImpulse *= data.step.dtRatio;
    const Vec3 total(m_impulse.x, m_impulse.y, m_impulse.z + m_motorImpulse);
    ApplyPrismatic(p, m_perp, m_axis, m_s1, m_s2, m_a1, m_a2, total, false);
}

void PrismaticJoint::SolveVelocityConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    const LimitState state = LimitState(m_limitState);
    const AxisRow axial{m_axis, m_a1, m_a2};
    const AxisRow perp{m_perp, m_s1, m_s2};

    if (m_enableMotor && state != e_equalLimits) {
        const float Cdot = axial.Velocity(p);
        const float maxImpulse = data.step.dt * m_maxMotorForce;
        axial.Apply(p, ClampAccumulated(&m_motorImpulse, m_motorMass * (m_motorSpeed - Cdot), -maxImpulse, maxImpulse));
    }

    const Vec2 Cdot1(perp.Velocity(p), p.B->w - p.A->w);
    if (m_enableLimit && state != e_inactiveLimit) {
        const float Cdot2 = axial.Velocity(p);
        const Vec3 f1 = m_impulse;
        m_impulse += m_K.Solve33(-Vec3(Cdot1.x, Cdot1.y, Cdot2));
        if (state == e_atLowerLimit) m_impulse.z = Max(m_impulse.z, 0.0f);
        if (state == e_atUpperLimit) m_impulse.z = Min(m_impulse.z, 0.0f);
        // Rows 1-2 given row 3's clamped change: f(1:2) = K(1:2,1:2)^-1 (-Cdot1 - K(1:2,3) dz) + f1(1:2).
        const Vec2 b = -Cdot1 - (m_impulse.z - f1.z) * Vec2(m_K.ez.x, m_K.ez.y);
        const Vec2 f2 = m_K.Solve22(b) + Vec2(f1.x, f1.y);
        m_impulse.x = f2.x;
        m_impulse.y = f2.y;
        ApplyPrismatic(p, m_perp, m_axis, m_s1, m_s2, m_a1, m_a2, m_impulse - f1, false);
    } else {
        const Vec2 df = m_K.Solve22(-Cdot1);
        m_impulse.x += df.x;
        m_impulse.y += df.y;
        ApplyPrismatic(p, m_perp, m_axis, m_s1, m_s2, m_a1, m_a2, Vec3(df.x, df.y, 0.0f), false);
    }
}

bool PrismaticJoint::SolvePositionConstraints(const SolverData& data) {
    const BodyPair p(data, m_indexA, m_indexB);
    const Rot qA(p.A->a);
    const Vec2 rA = Mul(qA, m_localAnchorA - m_localCenterA);
    const Vec2 rB = LeverArm(p.B->a, m_localAnchorB, m_localCenterB);
    const Vec2 d = p.B->c + rB - p.A->c - rA;
    const Vec2 axis = Mul(qA, m_localXAxisA);
    const Vec2 perp = Mul(qA, m_localYAxisA);
    const AxisRow axial = AxisFixedInA(axis, d, rA, rB);
    const AxisRow side = AxisFixedInA(perp, d, rA, rB);

    const Vec2 C1(Dot(perp, d), p.B->a - p.A->a - m_referenceAngle);
    float linearError = Abs(C1.x);
    const float angularError = Abs(C1.y);

    bool active = false;
    float C2 = 0.0f;
    if (m_enableLimit) {
        const float translation = Dot(axis, d);
        if (Abs(m_upperTranslation - m_lowerTranslation) < 2.0f * linearSlop) {
            C2 = Clamp(translation - m_lowerTranslation, -maxLinearCorrection, maxLinearCorrection);
            linearError = Max(linearError, Abs(translation - m_lowerTranslation));
            active = true;
        } else if (translation <= m_lowerTranslation) {
            C2 = Clamp(translation - m_lowerTranslation + linearSlop, -maxLinearCorrection, 0.0f);
            linearError = Max(linearError, m_lowerTranslation - translation);
            active = true;
        } else if (translation >= m_upperTranslation) {
            C2 = Clamp(translation - m_upperTranslation - linearSlop, 0.0f, maxLinearCorrection);
            linearError = Max(linearError, translation - m_upperTranslation);
            active = true;
        }
    }

    const Mat33 K = PrismaticMass(p, side.crossA, side.crossB, axial.crossA, axial.crossB);
    Vec3 impulse;
    if (active) {
        impulse = K.Solve33(-Vec3(C1.x, C1.y, C2));
    } else {
        const Vec2 i2 = K.Solve22(-C1);
        impulse = Vec3(i2.x, i2.y, 0.0f);
    }
    ApplyPrismatic(p, perp, axis, side.crossA, side.crossB, axial.crossA, axial.crossB, impulse, true);
    return linearError <= linearSlop && angularError <= angularSlop;
}

} // namespace tumble
