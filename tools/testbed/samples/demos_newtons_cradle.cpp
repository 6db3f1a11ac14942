// Demos/Newton's cradle: five balls of restitution 1 hung side by side on rigid distance joints (frequency 0),
// just touching; the first is pulled out and let go. Momentum passes down the row and the last ball swings out.
#include "sample_registry.h"

#include <cmath>

namespace tumble::testbed {
namespace {

class NewtonsCradle : public Sample {
  public:
    explicit NewtonsCradle(const SampleContext& context) : Sample(context) {
        CreateStaticEdge(Vec2(-40.0f, 0.0f), Vec2(40.0f, 0.0f));
        const float radius = 0.5f, length = 6.0f, top = 12.0f;
        for (int i = 0; i < 5; ++i) {
            const float x = 2.0f * radius * static_cast<float>(i - 2);
            const Vec2 pivot(x, top);
            Vec2 p(x, top - length);
            if (i == 0) // pulled out 60 degrees
                p = pivot + length * Vec2(-std::sin(pi / 3.0f), -std::cos(pi / 3.0f));
            Body* ball = CreateCircle(p, radius, 1.0f, 0.0f, 1.0f);
            // Kept awake: a row that has fallen asleep wakes when the first ball arrives (its contact counts as
            // touching in the step it closes), but it passes less of the momentum on in that step (the last ball
            // reaches x = 4.5 m at tick 150, against 6.1 m for a row kept awake).
            ball->SetSleepingAllowed(false);
            DistanceJointDef dd;
            dd.Initialize(m_groundBody, ball, pivot, p);
            m_world->CreateJoint(&dd);
            m_balls[i] = ball;
        }
        // Slow impacts bounce too: a cradle is all slow impacts. After the balls exist: the world's threshold is
        // given to the fixtures it has (a fixture's own comes from its FixtureDef).
        m_world->SetRestitutionThreshold(0.01f);
        m_camera.centre.Set(0.0f, 9.0f);
        m_camera.zoom = 36.0f;
        m_text = {"five balls of restitution 1 on rigid distance joints"};
    }

    void Summary(kit::Json& summary) const override {
        summary.Set("first_x", m_balls[0]->GetPosition().x);
        summary.Set("last_x", m_balls[4]->GetPosition().x);
    }

  private:
    Body* m_balls[5] = {};
};

} // namespace
TUMBLE_SAMPLE("Demos", "Newton's cradle", NewtonsCradle)
} // namespace tumble::testbed
