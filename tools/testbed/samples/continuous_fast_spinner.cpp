// Continuous/Fast bodies: a thin rod spinning at 60 rad/s and a box falling from 200 m onto a thin floor; each
// moves more than its own size in a step. Continuous collision finds the time of impact (Section 8.3) so that
// neither passes through the floor.
#include "sample_registry.h"

namespace tumble::testbed {
namespace {

class FastBodies : public Sample {
  public:
    explicit FastBodies(const SampleContext& context) : Sample(context) {
        BodyDef bd;
        Body* floor = m_world->CreateBody(&bd);
        PolygonShape thin;
        thin.SetAsBox(40.0f, 0.05f);
        floor->CreateFixture(&thin, 0.0f);
        m_rod = CreateBox(Vec2(-5.0f, 6.0f), 3.0f, 0.05f, 1.0f);
        m_rod->SetAngularVelocity(60.0f);
        m_rod->SetLinearVelocity(Vec2(0.0f, -30.0f));
        m_box = CreateBox(Vec2(5.0f, 200.0f), 0.5f, 0.5f, 1.0f);
        m_box->SetLinearVelocity(Vec2(0.0f, -60.0f));
        m_camera.centre.Set(0.0f, 6.0f);
        m_camera.zoom = 26.0f;
        m_text = {"a rod spinning at 60 rad/s and a box falling at 60 m/s onto a 0.1 m floor"};
    }

    void Summary(kit::Json& summary) const override {
        summary.Set("rod_y", m_rod->GetPosition().y);
        summary.Set("box_y", m_box->GetPosition().y);
    }

  private:
    Body* m_rod = nullptr;
    Body* m_box = nullptr;
};

} // namespace
TUMBLE_SAMPLE("Continuous", "Fast bodies", FastBodies)
} // namespace tumble::testbed
