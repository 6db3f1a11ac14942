// The friction joint (the book's Section 6.6): top-down friction. Resists the relative motion of two bodies at an
// anchor with at most maxForce and their relative rotation with at most maxTorque, as a table top does.
#pragma once

#include "tumble/joint.h"

namespace tumble {

/// Definition of a friction joint.
struct FrictionJointDef : public JointDef {
    FrictionJointDef() { type = e_frictionJoint; }

    /// Sets bodies and local anchors from one world anchor (m), the book's order.
    void Initialize(Body* bodyA, Body* bodyB, const Vec2& anchor);

    /// The anchor in body A's coordinates (m). Must be finite.
    Vec2 localAnchorA;
    /// The anchor in body B's coordinates (m). Must be finite.
    Vec2 localAnchorB;
    /// The largest friction force (N). Must be finite and >= 0.
    float maxForce = 0.0f;
    /// The largest friction torque (N m). Must be finite and >= 0.
    float maxTorque = 0.0f;
};

/// Top-down friction between two bodies.
class FrictionJoint : public Joint {
  public:
    Vec2 GetAnchorA() const override;
    Vec2 GetAnchorB() const override;
    Vec2 GetReactionForce(float inv_dt) const override;
    float GetReactionTorque(float inv_dt) const override;

    const Vec2& GetLocalAnchorA() const { return m_localAnchorA; }
    const Vec2& GetLocalAnchorB() const { return m_localAnchorB; }
    /// The largest friction force (N); rejects negative or non-finite values.
    void SetMaxForce(float force);
    float GetMaxForce() const { return m_maxForce; }
    /// The largest friction torque (N m); rejects negative or non-finite values.
    void SetMaxTorque(float torque);
    float GetMaxTorque() const { return m_maxTorque; }

  private:
    friend struct JointSolver;
    explicit FrictionJoint(const FrictionJointDef* def);
    static bool IsValidDef(const FrictionJointDef* def);

    Vec2 m_localAnchorA, m_localAnchorB;
    float m_maxForce, m_maxTorque;
    // Accumulated in the last substep.
    Vec2 m_linearImpulse;          // (N s)
    float m_angularImpulse = 0.0f; // (N m s)
};

} // namespace tumble
