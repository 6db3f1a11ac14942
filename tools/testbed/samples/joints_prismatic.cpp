// Joints/Prismatic: a block on a slider along a tilted axis, with a motor (speed, maximum force) and translation
// limits from the panel. The block may move only along the axis and may not turn relative to the ground.
#include "sample_registry.h"

#include <imgui.h>

namespace tumble::testbed {
namespace {

class Prismatic : public Sample {
  public:
    explicit Prismatic(const SampleContext& context) : Sample(context) {
        Body* ground = CreateStaticEdge(Vec2(-40.0f, 0.0f), Vec2(40.0f, 0.0f));
        Body* block = CreateBox(Vec2(0.0f, 8.0f), 1.5f, 0.5f, 2.0f, 0.6f, 0.4f);
        PrismaticJointDef pd;
        Vec2 axis(2.0f, 1.0f);
        axis.Normalize();
        pd.Initialize(ground, block, Vec2(0.0f, 8.0f), axis);
        pd.enableMotor = m_motor;
        pd.motorSpeed = m_speed;
        pd.maxMotorForce = m_force;
        pd.enableLimit = m_limit;
        pd.lowerTranslation = m_lower;
        pd.upperTranslation = m_upper;
        m_joint = static_cast<PrismaticJoint*>(m_world->CreateJoint(&pd));
        // Something for the block to push when it slides.
        for (int i = 0; i < 4; ++i)
            CreateBox(Vec2(6.0f, 0.5f + static_cast<float>(i)), 0.5f, 0.5f, 0.5f);
        m_camera.centre.Set(0.0f, 8.0f);
        m_camera.zoom = 28.0f;
        m_text = {"a slider on a tilted axis with a motor and limits"};
    }

    void Step(const StepSettings& settings) override {
        // Box2D testbed's back and forth: the motor turns round at each limit when "Reverse" is on.
        if (m_reverse && m_limit) {
            const float t = m_joint->GetJointTranslation();
            if (t >= m_upper - 0.05f && m_speed > 0.0f) m_speed = -m_speed;
            if (t <= m_lower + 0.05f && m_speed < 0.0f) m_speed = -m_speed;
            m_joint->SetMotorSpeed(m_speed);
        }
        Sample::Step(settings);
    }

    void UpdateInterface() override {
        if (ImGui::Checkbox("Motor", &m_motor)) m_joint->EnableMotor(m_motor);
        if (ImGui::SliderFloat("Speed m/s", &m_speed, -10.0f, 10.0f, "%.1f")) m_joint->SetMotorSpeed(m_speed);
        if (ImGui::SliderFloat("Max force", &m_force, 0.0f, 5000.0f, "%.0f N")) m_joint->SetMaxMotorForce(m_force);
        if (ImGui::Checkbox("Limit", &m_limit)) m_joint->EnableLimit(m_limit);
        bool limits = ImGui::SliderFloat("Lower m", &m_lower, -10.0f, 0.0f, "%.1f");
        limits |= ImGui::SliderFloat("Upper m", &m_upper, 0.0f, 10.0f, "%.1f");
        if (limits) m_joint->SetLimits(m_lower, m_upper);
        ImGui::Checkbox("Reverse at limits", &m_reverse);
        ImGui::Text("translation %.2f m", static_cast<double>(m_joint->GetJointTranslation()));
    }

    void Summary(kit::Json& summary) const override { summary.Set("translation", m_joint->GetJointTranslation()); }

  private:
    PrismaticJoint* m_joint = nullptr;
    bool m_motor = true, m_limit = true, m_reverse = true;
    float m_speed = 3.0f, m_force = 2000.0f, m_lower = -6.0f, m_upper = 5.0f;
};

} // namespace
TUMBLE_SAMPLE("Joints", "Prismatic", Prismatic)
} // namespace tumble::testbed
