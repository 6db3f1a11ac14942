// The pulley joint (the book's Section 6.6): two bodies hang from ropes over two fixed pulleys, with
// lengthA + ratio * lengthB constant (ratio != 1 is a block and tackle).
#pragma once

#include "tumble/joint.h"

namespace tumble {

/// Definition of a pulley joint.
struct PulleyJointDef : public JointDef {
    PulleyJointDef() {
        type = e_pulleyJoint;
        groundAnchorA.Set(-1.0f, 1.0f);
        groundAnchorB.Set(1.0f, 1.0f);
        localAnchorA.Set(-1.0f, 0.0f);
        localAnchorB.Set(1.0f, 0.0f);
        collideConnected = true;
    }

    /// Sets bodies, ground anchors, local anchors, the two rope lengths and the ratio (the book's order):
    /// ground anchors and anchors are world points (m).
    void Initialize(Body* bodyA, Body* bodyB, const Vec2& groundAnchorA, const Vec2& groundAnchorB, const Vec2& anchorA,
                    const Vec2& anchorB, float ratio);

    /// The fixed pulley of rope A in world coordinates (m). Must be finite.
    Vec2 groundAnchorA;
    /// The fixed pulley of rope B in world coordinates (m). Must be finite.
    Vec2 groundAnchorB;
    /// Where rope A holds body A, in its coordinates (m). Must be finite.
    Vec2 localAnchorA;
    /// Where rope B holds body B, in its coordinates (m). Must be finite.
    Vec2 localAnchorB;
    /// The reference length of rope A (m). Must be finite and >= 0.
    float lengthA = 0.0f;
    /// The reference length of rope B (m). Must be finite and >= 0.
    float lengthB = 0.0f;
    /// lengthA + ratio * lengthB is held constant. Must be finite and > 0.
    float ratio = 1.0f;
};

/// Two ropes over fixed pulleys. @warning Keep the anchors away from their pulleys: the rope direction is undefined
/// at zero length (the joint then ignores that rope).
class PulleyJoint : public Joint {
  public:
    Vec2 GetAnchorA() const override;
    Vec2 GetAnchorB() const override;
    /// The rope force (N) on body B, along rope B.
    Vec2 GetReactionForce(float inv_dt) const override;
    /// Always 0.
    float GetReactionTorque(float inv_dt) const override;

    Vec2 GetGroundAnchorA() const { return m_groundAnchorA; }
    Vec2 GetGroundAnchorB() const { return m_groundAnchorB; }
    /// The reference lengths (m) from the definition.
    float GetLengthA() const { return m_lengthA; }
    float GetLengthB() const { return m_lengthB; }
    float GetRatio() const { return m_ratio; }
    /// The current rope lengths (m).
    float GetCurrentLengthA() const;
    float GetCurrentLengthB() const;
    void ShiftOrigin(const Vec2& newOrigin) override;
    void Draw(tumble::Draw* draw) const override;

  private:
    friend struct JointSolver;
    explicit PulleyJoint(const PulleyJointDef* def);
    static bool IsValidDef(const PulleyJointDef* def);

    Vec2 m_groundAnchorA, m_groundAnchorB;
    Vec2 m_localAnchorA, m_localAnchorB;
    float m_lengthA, m_lengthB;
    float m_ratio;
    float m_constant;
    float m_impulse = 0.0f; // rope tension impulse, accumulated in the last substep (N s)
};

} // namespace tumble
