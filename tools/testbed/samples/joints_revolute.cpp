// Joints/Revolute: a pendulum arm on a hinge with a motor (speed and maximum torque) and angle limits, all set from
// the panel, and a free hinged ball chain beside it. The motor drives the joint speed to its target as long as the
// torque it needs stays under the maximum; the limits stop the arm between the two angles.
#include "sample_registry.h"

#include <imgui.h>

namespace tumble::testbed {
namespace {

class Revolute : public Sample {
  public:
    explicit Revolute(const SampleContext& context) : Sample(context) {
        Body* ground = CreateStaticEdge(Vec2(-40.0f, 0.0f), Vec2(40.0f, 0.0f));
        Body* arm = CreateBox(Vec2(-5.0f, 12.0f), 3.0f, 0.25f, 2.0f);
        RevoluteJointDef rd;
        rd.Initialize(ground, arm, Vec2(-8.0f, 12.0f));
        rd.enableMotor = m_motor;
        rd.motorSpeed = m_speed;
        rd.maxMotorTorque = m_torque;
        rd.enableLimit = m_limit;
        rd.lowerAngle = m_lower;
        rd.upperAngle = m_upper;
        m_joint = static_cast<RevoluteJoint*>(m_world->CreateJoint(&rd));
        // A ball on a hinge at the arm's tip: a double pendulum when the motor is off.
        Body* ball = CreateCircle(Vec2(-2.0f, 9.0f), 0.6f, 1.0f);
        RevoluteJointDef tip;
        tip.Initialize(arm, ball, Vec2(-2.0f, 12.0f));
        m_world->CreateJoint(&tip);
        m_camera.centre.Set(-4.0f, 10.0f);
        m_camera.zoom = 30.0f;
        m_text = {"a motorised hinge with limits; a free hinge at the tip"};
    }

    void UpdateInterface() override {
        if (ImGui::Checkbox("Motor", &m_motor)) m_joint->EnableMotor(m_motor);
        if (ImGui::SliderFloat("Speed rad/s", &m_speed, -10.0f, 10.0f, "%.1f")) m_joint->SetMotorSpeed(m_speed);
        if (ImGui::SliderFloat("Max torque", &m_torque, 0.0f, 2000.0f, "%.0f N m"))
            m_joint->SetMaxMotorTorque(m_torque);
        if (ImGui::Checkbox("Limit", &m_limit)) m_joint->EnableLimit(m_limit);
        bool limits = ImGui::SliderFloat("Lower rad", &m_lower, -3.1f, 0.0f, "%.2f");
        limits |= ImGui::SliderFloat("Upper rad", &m_upper, 0.0f, 3.1f, "%.2f");
        if (limits) m_joint->SetLimits(m_lower, m_upper);
        ImGui::Text("angle %.2f rad, speed %.2f rad/s", static_cast<double>(m_joint->GetJointAngle()),
                    static_cast<double>(m_joint->GetJointSpeed()));
        ImGui::Text("motor torque %.0f N m", static_cast<double>(m_joint->GetMotorTorque(60.0f)));
    }

    void Summary(kit::Json& summary) const override { summary.Set("angle", m_joint->GetJointAngle()); }

  private:
    RevoluteJoint* m_joint = nullptr;
    bool m_motor = true, m_limit = true;
    float m_speed = 1.0f, m_torque = 800.0f, m_lower = -0.8f, m_upper = 1.2f;
};

} // namespace
TUMBLE_SAMPLE("Joints", "Revolute", Revolute)
} // namespace tumble::testbed
