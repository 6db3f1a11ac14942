// The prismatic joint (the book's Section 6.6): a slider that lets body B move relative to body A only along an
// axis fixed in A, with no relative rotation, with an optional translation limit and motor.
#pragma once

#include "tumble/joint.h"

namespace tumble {

class GearJoint;

/// Definition of a prismatic joint.
struct PrismaticJointDef : public JointDef {
    PrismaticJointDef() { type = e_prismaticJoint; }

    /// Sets bodies, local anchors, the local axis and the reference angle from a world anchor (m) and a world
    /// axis (any non-zero length), the book's argument order.
    void Initialize(Body* bodyA, Body* bodyB, const Vec2& anchor, const Vec2& axis);

    /// The anchor in body A's coordinates (m). Must be finite.
    Vec2 localAnchorA;
    /// The anchor in body B's coordinates (m). Must be finite.
    Vec2 localAnchorB;
    /// The slide direction in body A's coordinates; normalised by the joint. Must be finite and non-zero.
    Vec2 localAxisA{1.0f, 0.0f};
    /// angleB - angleA held by the joint (rad). Must be finite.
    float referenceAngle = 0.0f;
    /// Whether the translation is kept in [lowerTranslation, upperTranslation].
    bool enableLimit = false;
    /// The lower translation (m); must be <= upperTranslation.
    float lowerTranslation = 0.0f;
    /// The upper translation (m).
    float upperTranslation = 0.0f;
    /// Whether the motor drives the joint speed towards motorSpeed.
    bool enableMotor = false;
    /// The largest force the motor applies (N). Must be finite and >= 0.
    float maxMotorForce = 0.0f;
    /// The motor's target speed (m/s). Must be finite.
    float motorSpeed = 0.0f;
};

/// A slider. The joint translation is the anchors' separation along the axis (m).
class PrismaticJoint : public Joint {
  public:
    Vec2 GetAnchorA() const override;
    Vec2 GetAnchorB() const override;
    /// The force (N) on body B: across the axis from the constraint, along it from the limit and motor.
    Vec2 GetReactionForce(float inv_dt) const override;
    /// The torque (N m) on body B that keeps the angle.
    float GetReactionTorque(float inv_dt) const override;

    const Vec2& GetLocalAnchorA() const { return m_localAnchorA; }
    const Vec2& GetLocalAnchorB() const { return m_localAnchorB; }
    /// The unit slide direction in body A's coordinates.
    const Vec2& GetLocalAxisA() const { return m_localXAxisA; }
    float GetReferenceAngle() const { return m_referenceAngle; }
    /// The current translation along the axis (m).
    float GetJointTranslation() const;
    /// The current translation speed along the axis (m/s).
    float GetJointSpeed() const;

    bool IsLimitEnabled() const { return m_enableLimit; }
    void EnableLimit(bool flag);
    float GetLowerLimit() const { return m_lowerTranslation; }
    float GetUpperLimit() const { return m_upperTranslation; }
    /// Sets the limits (m); rejects lower > upper or non-finite values.
    void SetLimits(float lower, float upper);

    bool IsMotorEnabled() const { return m_enableMotor; }
    /// The motor setters wake the bodies only when the value changes (Box2D 2.4).
    void EnableMotor(bool flag);
    /// The motor's target speed (m/s).
    void SetMotorSpeed(float speed);
    float GetMotorSpeed() const { return m_motorSpeed; }
    /// The largest motor force (N); rejects negative or non-finite values.
    void SetMaxMotorForce(float force);
    float GetMaxMotorForce() const { return m_maxMotorForce; }
    /// The motor force applied in the last step (N).
    float GetMotorForce(float inv_dt) const;

  private:
    friend struct JointSolver;
    explicit PrismaticJoint(const PrismaticJointDef* def);
    ~PrismaticJoint() override;
    static bool IsValidDef(const PrismaticJointDef* def);

    Vec2 m_localAnchorA;
    Vec2 m_localAnchorB;
    Vec2 m_localXAxisA;
    Vec2 m_localYAxisA;
    float m_referenceAngle;
    // Accumulated impulses of the last substep (the solver's warm start; reactions scale them to the step).
    Vec2 m_impulse;              // perpendicular (x, N s) and angle (y, N m s) rows
    float m_lowerImpulse = 0.0f; // lower limit, >= 0 (N s)
    float m_upperImpulse = 0.0f; // upper limit, >= 0 (N s)
    float m_motorImpulse = 0.0f; // (N s)
    float m_lowerTranslation, m_upperTranslation;
    float m_maxMotorForce;
    float m_motorSpeed;
    bool m_enableLimit;
    bool m_enableMotor;
    GearJoint* m_gears = nullptr;
};

} // namespace tumble
