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
    /// Turns the motor on or off; the motor setters wake the bodies only when the value changes (Box2D 2.4).
    void EnableMotor(bool flag);
    /// The motor's target speed (rad/s). Rejects non-finite values.
    void SetMotorSpeed(float speed);
    float GetMotorSpeed() const { return m_motorSpeed; }
    /// The largest motor torque (N m); rejects negative or non-finite values.
    void SetMaxMotorTorque(float torque);
    float GetMaxMotorTorque() const { return m_maxMotorTorque; }
    /// The motor torque applied in the last step (N m).
    float GetMotorTorque(float inv_dt) const;

  private:
    friend struct JointSolver;
    explicit RevoluteJoint(const RevoluteJointDef* def);
    ~RevoluteJoint() override;
    static bool IsValidDef(const RevoluteJointDef* def);

    Vec2 m_localAnchorA;
    Vec2 m_localAnchorB;
    float m_referenceAngle;
    // Accumulated impulses of the last substep (the solver's warm start; reactions scale them to the step).
    Vec2 m_linearImpulse;        // point rows (N s)
    float m_lowerImpulse = 0.0f; // lower limit, >= 0 (N m s)
    float m_upperImpulse = 0.0f; // upper limit, >= 0 (N m s)
    float m_motorImpulse = 0.0f; // (N m s)
    bool m_enableLimit;
    bool m_enableMotor;
    float m_lowerAngle, m_upperAngle;
    float m_motorSpeed;
    float m_maxMotorTorque;
    /// The gear joints that use this joint (GearJoint keeps the list; they are told when this joint dies).
    GearJoint* m_gears = nullptr;
};

} // namespace tumble
