// The gear joint (the book's Section 6.6): couples two revolute or prismatic joints so that
// coordinate1 + ratio * coordinate2 stays constant (angles in rad, translations in m), like meshed gears or a
// rack and pinion. A negative ratio turns both the same way.
#pragma once

#include "tumble/joint.h"

namespace tumble {

/// Definition of a gear joint. joint1 and joint2 must exist, be revolute or prismatic, and each have a fixed
/// body A (typically the ground) and the geared body B. The gear's bodies are joint1's body B and joint2's body B
/// (as Box2D derives them): Initialize sets them, or set bodyA / bodyB to those bodies yourself.
struct GearJointDef : public JointDef {
    GearJointDef() { type = e_gearJoint; }

    /// Sets joint1, joint2, ratio and the bodies derived from the joints (ours: Box2D has no Initialize here).
    void Initialize(Joint* joint1, Joint* joint2, float ratio);

    /// The first revolute or prismatic joint.
    Joint* joint1 = nullptr;
    /// The second revolute or prismatic joint.
    Joint* joint2 = nullptr;
    /// coordinate1 + ratio * coordinate2 = constant (rad/rad, m/rad, rad/m or m/m). Must be finite, non-zero.
    float ratio = 1.0f;
};

/// Couples two joints' coordinates. @warning Each of the two joints' body A should be static or at least not
/// the other joint's geared body. When joint1 or joint2 is destroyed (directly or with its body) the world destroys
/// the gear with it and tells the destruction listener. IsOrphaned() remains for gears built outside a world.
class GearJoint : public Joint {
  public:
    Vec2 GetAnchorA() const override;
    Vec2 GetAnchorB() const override;
    Vec2 GetReactionForce(float inv_dt) const override;
    float GetReactionTorque(float inv_dt) const override;

    /// The coupled joints; nullptr once that joint has been destroyed.
    Joint* GetJoint1() { return m_joint1; }
    Joint* GetJoint2() { return m_joint2; }
    /// True once joint1 or joint2 has been destroyed: the gear then does nothing.
    bool IsOrphaned() const { return m_joint1 == nullptr || m_joint2 == nullptr; }
    /// The ratio; rejects non-finite or zero values.
    void SetRatio(float ratio);
    float GetRatio() const { return m_ratio; }

    /// The first live gear joint that uses joint (a revolute or prismatic joint), or nullptr: the hook for
    /// destroying a joint's gears with it (World::DestroyJoint, see docs/joints.md).
    static GearJoint* FirstGearOf(Joint* joint);

  private:
    friend struct JointSolver;
    explicit GearJoint(const GearJointDef* def);
    ~GearJoint() override;
    static bool IsValidDef(const GearJointDef* def);
    /// One side of the gear: the coupled joint's anchors, reference angle and axis (prismatic) copied into the
    /// given members, this gear linked into the joint's gear list, and the joint's coordinate now returned (the
    /// angle or the translation of `body` relative to `ground`).
    float AttachSide(Joint* joint, const Transform& xfBody, const Transform& xfGround, float angleBody,
                     float angleGround, Vec2* localAnchorGround, Vec2* localAnchorBody, float* referenceAngle,
                     Vec2* localAxis, GearJoint** nextGear);
    /// The next gear in joint's list after this one.
    GearJoint* NextGearOf(const Joint* joint) const { return joint == m_joint1 ? m_nextGear1 : m_nextGear2; }

    Joint* m_joint1;
    Joint* m_joint2;
    GearJoint* m_nextGear1 = nullptr; // in joint1's gear list
    GearJoint* m_nextGear2 = nullptr; // in joint2's gear list
    JointType m_typeA, m_typeB;
    Body* m_bodyC; // joint1's body A
    Body* m_bodyD; // joint2's body A

    // Copied from joint1 (C, A) and joint2 (D, B).
    Vec2 m_localAnchorA, m_localAnchorB, m_localAnchorC, m_localAnchorD;
    Vec2 m_localAxisC, m_localAxisD;
    float m_referenceAngleA, m_referenceAngleB;
    float m_constant;
    float m_ratio;
    float m_impulse = 0.0f; // accumulated in the last substep
};

} // namespace tumble
