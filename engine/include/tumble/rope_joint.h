// The rope joint (the book's Section 6.6, Box2D 2.2): an upper bound on the distance between two anchors. Slack
// below maxLength, taut at it: a rope, not a rod.
#pragma once

#include "tumble/joint.h"

namespace tumble {

/// Definition of a rope joint.
struct RopeJointDef : public JointDef {
    RopeJointDef() {
        type = e_ropeJoint;
        localAnchorA.Set(-1.0f, 0.0f);
        localAnchorB.Set(1.0f, 0.0f);
    }

    /// The anchor in body A's coordinates (m). Must be finite.
    Vec2 localAnchorA;
    /// The anchor in body B's coordinates (m). Must be finite.
    Vec2 localAnchorB;
    /// The largest distance between the anchors (m). Must be finite and >= 0.
    float maxLength = 0.0f;
};

/// Keeps |pB - pA| <= maxLength.
class RopeJoint : public Joint {
  public:
    Vec2 GetAnchorA() const override;
    Vec2 GetAnchorB() const override;
    /// The rope tension (N) on body B, towards A; zero when slack.
    Vec2 GetReactionForce(float inv_dt) const override;
    /// Always 0.
    float GetReactionTorque(float inv_dt) const override;

    const Vec2& GetLocalAnchorA() const { return m_localAnchorA; }
    const Vec2& GetLocalAnchorB() const { return m_localAnchorB; }
    float GetMaxLength() const { return m_maxLength; }
    /// Changes the length (m); rejects negative or non-finite values.
    void SetMaxLength(float length);
    /// True when the rope was taut at the start of the last step.
    bool IsTaut() const { return m_taut; }

  private:
    friend struct JointSolver;
    explicit RopeJoint(const RopeJointDef* def);
    static bool IsValidDef(const RopeJointDef* def);

    Vec2 m_localAnchorA, m_localAnchorB;
    float m_maxLength;
    float m_impulse = 0.0f; // along pB - pA, <= 0 (a rope only pulls), accumulated in the last substep (N s)
    bool m_taut = false;    // at the stop when the last step began
};

} // namespace tumble
