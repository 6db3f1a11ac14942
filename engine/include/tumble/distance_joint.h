// The distance joint (the book's Section 6.6): keeps two anchor points at a fixed distance, like a massless rod,
// or, with frequencyHz > 0, like a damped spring of that rest length.
#pragma once

#include "tumble/joint.h"

namespace tumble {

/// Definition of a distance joint. Anchors are in body coordinates, so that the bodies need not be in place;
/// Initialize takes world points from bodies that are.
struct DistanceJointDef : public JointDef {
    DistanceJointDef() { type = e_distanceJoint; }

    /// Sets bodies, local anchors and the length from two world anchor points (m) (the book's argument order).
    void Initialize(Body* bodyA, Body* bodyB, const Vec2& anchorA, const Vec2& anchorB);

    /// The anchor on body A in its body coordinates (m). Must be finite.
    Vec2 localAnchorA;
    /// The anchor on body B in its body coordinates (m). Must be finite.
    Vec2 localAnchorB;
    /// The rest length (m). Must be finite and >= 0.
    float length = 1.0f;
    /// The spring's natural frequency (Hz); 0 makes the joint rigid. Must be finite and >= 0.
    float frequencyHz = 0.0f;
    /// The spring's damping ratio (1 = critical). Must be finite and >= 0.
    float dampingRatio = 0.0f;
};

/// Keeps |pB - pA| = length, rigidly or as a spring. @warning Do not use a zero or tiny length: the direction
/// between the anchors is then undefined and the joint does nothing.
class DistanceJoint : public Joint {
  public:
    Vec2 GetAnchorA() const override;
    Vec2 GetAnchorB() const override;
    /// The force (N) on body B along the rod, inv_dt = 1 / step (1/s).
    Vec2 GetReactionForce(float inv_dt) const override;
    /// Always 0: a distance joint applies no torque.
    float GetReactionTorque(float inv_dt) const override;

    const Vec2& GetLocalAnchorA() const { return m_localAnchorA; }
    const Vec2& GetLocalAnchorB() const { return m_localAnchorB; }
    /// The rest length (m). SetLength rejects negative or non-finite values.
    void SetLength(float length);
    float GetLength() const { return m_length; }
    /// The current distance between the anchors (m).
    float GetCurrentLength() const;
    /// Spring frequency (Hz), 0 = rigid. Rejects negative or non-finite values.
    void SetFrequency(float hz);
    float GetFrequency() const { return m_frequencyHz; }
    /// Spring damping ratio. Rejects negative or non-finite values.
    void SetDampingRatio(float ratio);
    float GetDampingRatio() const { return m_dampingRatio; }

  private:
    friend struct JointSolver;
    explicit DistanceJoint(const DistanceJointDef* def);
    static bool IsValidDef(const DistanceJointDef* def);

    Vec2 m_localAnchorA;
    Vec2 m_localAnchorB;
    float m_length;
    float m_frequencyHz;
    float m_dampingRatio;
    float m_impulse = 0.0f; // along the rod, accumulated in the last substep (N s)
};

} // namespace tumble
