// The motor joint (the book's Section 6.6): drives body B's pose relative to body A towards a target offset
// (position and angle) with limited force and torque, e.g. a moving platform or a character's root.
#pragma once

#include "tumble/joint.h"

namespace tumble {

/// Definition of a motor joint.
struct MotorJointDef : public JointDef {
    MotorJointDef() { type = e_motorJoint; }

    /// Sets the bodies and takes the current relative pose as the target.
    void Initialize(Body* bodyA, Body* bodyB);

    /// The target position of body B's origin in body A's coordinates (m). Must be finite.
    Vec2 linearOffset;
    /// The target angleB - angleA (rad). Must be finite.
    float angularOffset = 0.0f;
    /// The largest force (N). Must be finite and >= 0.
    float maxForce = 1.0f;
    /// The largest torque (N m). Must be finite and >= 0.
    float maxTorque = 1.0f;
    /// The fraction of the pose error removed per step, in [0, 1].
    float correctionFactor = 0.3f;
};

/// Drives body B's relative pose to the offsets.
class MotorJoint : public Joint {
  public:
    /// Body A's origin (m).
    Vec2 GetAnchorA() const override;
    /// Body B's origin (m).
    Vec2 GetAnchorB() const override;
    Vec2 GetReactionForce(float inv_dt) const override;
    float GetReactionTorque(float inv_dt) const override;

    /// The target position (m, in A's coordinates), waking the bodies; rejects non-finite values.
    void SetLinearOffset(const Vec2& linearOffset);
    const Vec2& GetLinearOffset() const { return m_linearOffset; }
    /// The target angle (rad), waking the bodies; rejects non-finite values.
    void SetAngularOffset(float angularOffset);
    float GetAngularOffset() const { return m_angularOffset; }
    void SetMaxForce(float force);
    float GetMaxForce() const { return m_maxForce; }
    void SetMaxTorque(float torque);
    float GetMaxTorque() const { return m_maxTorque; }
    /// Rejects values outside [0, 1].
    void SetCorrectionFactor(float factor);
    float GetCorrectionFactor() const { return m_correctionFactor; }

  private:
    friend struct JointSolver;
    explicit MotorJoint(const MotorJointDef* def);
    static bool IsValidDef(const MotorJointDef* def);

    Vec2 m_linearOffset;
    float m_angularOffset;
    // Accumulated in the last substep.
    Vec2 m_linearImpulse;          // (N s)
    float m_angularImpulse = 0.0f; // (N m s)
    float m_maxForce, m_maxTorque;
    float m_correctionFactor;
};

} // namespace tumble
