// The revolute joint (the book's Section 6.6): a hinge that pins a point of body B to a point of body A, leaving
// the relative rotation free, with an optional angle limit and motor (the Cannon Game's barrel, Chapter 7).
#pragma once

#include "tumble/joint.h"

namespace tumble {

class GearJoint;

/// Definition of a revolute joint.
struct RevoluteJointDef : public JointDef {
    RevoluteJointDef() { type = e_revoluteJoint; }

    /// Sets bodies, local anchors and the reference angle from one world anchor point (m), the book's order.
    void Initialize(Body* bodyA, Body* bodyB, const Vec2& anchor);

    /// The hinge point in body A's coordinates (m). Must be finite.
    Vec2 localAnchorA;
    /// The hinge point in body B's coordinates (m). Must be finite.
    Vec2 localAnchorB;
    /// angleB - angleA when the joint angle is 0 (rad). Must be finite.
    float referenceAngle = 0.0f;
    /// Whether the joint angle is kept in [lowerAngle, upperAngle].
    bool enableLimit = false;
    /// The lower joint angle (rad); must be <= upperAngle.
    float lowerAngle = 0.0f;
    /// The upper joint angle (rad).
    float upperAngle = 0.0f;
    /// Whether the motor drives the joint speed towards motorSpeed.
    bool enableMotor = false;
    /// The motor's target speed (rad/s). Must be finite.
    float motorSpeed = 0.0f;
    /// The largest torque the motor applies (N m). Must be finite and >= 0.
    float maxMotorTorque = 0.0f;
};

/// A hinge. The joint angle is angleB - angleA - referenceAngle, positive counter-clockwise.
class RevoluteJoint : public Joint {
  public:
    Vec2 GetAnchorA() const override;
    Vec2 GetAnchorB() const override;
    /// The force (N) the joint applies on body B at the hinge.
    Vec2 GetReactionForce(float inv_dt) const override;
    /// The torque (N m) on body B from the limit and the motor.
    float GetReactionTorque(float inv_dt) const override;

    const Vec2& GetLocalAnchorA() const { return m_localAnchorA; }
    const Vec2& GetLocalAnchorB() const { return m_localAnchorB; }
    float GetReferenceAngle() const { return m_referenceAngle; }
    /// The current joint angle (rad).
    float GetJointAngle() const;
    /// The current joint speed wB - wA (rad/s).
    float GetJointSpeed() const;

    bool IsLimitEnabled() const { return m_enableLimit; }
    /// Turns the limit on or off, waking the bodies.
    void EnableLimit(bool flag);
    float GetLowerLimit() const { return m_lowerAngle; }
    float GetUpperLimit() const { return m_upperAngle; }
    /// Sets the limits (rad); rejects lower > upper or non-finite values.
    void SetLimits(float lower, float upper);

    bool IsMotorEnabled() const { return m_enableMotor; }
    /// Turns the motor on or off, waking the bodies.
    void EnableMotor(bool flag);
    /// The motor's target speed (rad/s), waking the bodies.
    void SetMotorSpeed(float speed);
    float GetMotorSpeed() const { return m_motorSpeed; }
    /// The largest motor torque (N m); rejects negative or non-finite values.
    void SetMaxMotorTorque(float torque);
    float GetMaxMotorTorque() const { return m_maxMotorTorque; }
    /// The motor torque applied in the last step (N m).
    float GetMotorTorque(float inv_dt) const { return inv_dt * m_motorImpulse; }

  private:
    friend struct JointMaker;
    friend class GearJoint;
    friend struct RevolutePins;
    explicit RevoluteJoint(const RevoluteJointDef* def);
    ~RevoluteJoint() override;
    static bool IsValidDef(const RevoluteJointDef* def);

    void InitVelocityConstraints(const SolverData& data) override;
    void WarmStart(const SolverData& data) override;
    void SolveVelocityConstraints(const SolverData& data) override;
    bool SolvePositionConstraints(const SolverData& data) override;

    Vec2 m_localAnchorA;
    Vec2 m_localAnchorB;
    float m_referenceAngle;
    Vec3 m_impulse;              // point (x, y) and limit (z), accumulated (N s, N m s)
    float m_motorImpulse = 0.0f; // (N m s)
    bool m_enableLimit;
    bool m_enableMotor;
    float m_lowerAngle, m_upperAngle;
    float m_motorSpeed;
    float m_maxMotorTorque;
    int32_t m_limitState = 0; // joints::LimitState
    /// The gear joints that use this joint (GearJoint keeps the list; they are told when this joint dies).
    GearJoint* m_gears = nullptr;

    // Solver temporaries of the current step.
    Vec2 m_localCenterA, m_localCenterB;
    Vec2 m_rA, m_rB;
    Mat33 m_mass;             // K of the point and angle rows (inverted by Solve33/Solve22 when a limit is active)
    Mat22 m_pointMassInverse; // inverse of K's point block: the usual case, no limit, solved without a division
    float m_motorMass = 0.0f; // 1 / (iA + iB)
};

} // namespace tumble
