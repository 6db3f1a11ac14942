// Demos/Ragdoll: three ragdolls of eleven boxes and circles on limited revolute joints (neck, shoulders, elbows,
// hips, knees), in collision group -1 so that a body's limbs do not catch on each other, dropped onto steps.
#include "sample_registry.h"

namespace tumble::testbed {
namespace {

class Ragdoll : public Sample {
  public:
    explicit Ragdoll(const SampleContext& context) : Sample(context) {
        CreateStaticEdge(Vec2(-40.0f, 0.0f), Vec2(40.0f, 0.0f));
        for (int i = 0; i < 4; ++i) { // stairs
            BodyDef bd;
            bd.position.Set(6.0f + 2.0f * static_cast<float>(i), 0.5f + static_cast<float>(i));
            Body* step = m_world->CreateBody(&bd);
            PolygonShape box;
            box.SetAsBox(1.0f, 0.5f + 0.5f * static_cast<float>(i), Vec2(0.0f, -0.5f * static_cast<float>(i)), 0.0f);
            step->CreateFixture(&box, 0.0f);
        }
        for (int k = 0; k < 3; ++k)
            Build(Vec2(-6.0f + 8.0f * static_cast<float>(k), 10.0f + 4.0f * static_cast<float>(k)),
                  static_cast<int16_t>(-1 - k));
        m_camera.centre.Set(2.0f, 9.0f);
        m_camera.zoom = 24.0f;
        m_text = {"ragdolls: limited hinges at neck, shoulders, elbows, hips and knees"};
    }

  private:
    Body* Part(const Vec2& p, float hx, float hy, int16_t group) {
        Body* body = CreateBox(p, hx, hy, 1.0f, 0.4f);
        Fixture* f = body->GetFixtureList();
        Filter filter = f->GetFilterData();
        filter.groupIndex = group;
        f->SetFilterData(filter);
        return body;
    }
    void Hinge(Body* a, Body* b, const Vec2& at, float lower, float upper) {
        RevoluteJointDef rd;
        rd.Initialize(a, b, at);
        rd.enableLimit = true;
        rd.lowerAngle = lower;
        rd.upperAngle = upper;
        m_world->CreateJoint(&rd);
    }
    void Build(const Vec2& o, int16_t group) {
        BodyDef bd;
        bd.type = dynamicBody;
        bd.position = o + Vec2(0.0f, 1.9f);
        Body* head = m_world->CreateBody(&bd);
        CircleShape skull;
        skull.m_radius = 0.35f;
        FixtureDef fd;
        fd.shape = &skull;
        fd.density = 1.0f;
        fd.filter.groupIndex = group;
        head->CreateFixture(&fd);
        Body* chest = Part(o + Vec2(0.0f, 1.0f), 0.35f, 0.55f, group);
        Body* pelvis = Part(o + Vec2(0.0f, 0.15f), 0.3f, 0.3f, group);
        Hinge(chest, head, o + Vec2(0.0f, 1.55f), -0.5f, 0.5f);
        Hinge(chest, pelvis, o + Vec2(0.0f, 0.45f), -0.3f, 0.6f);
        for (float side : {-1.0f, 1.0f}) {
            Body* upperArm = Part(o + Vec2(side * 0.75f, 1.4f), 0.35f, 0.12f, group);
            Body* lowerArm = Part(o + Vec2(side * 1.4f, 1.4f), 0.3f, 0.1f, group);
            Hinge(chest, upperArm, o + Vec2(side * 0.4f, 1.4f), -1.6f, 1.6f);
            Hinge(upperArm, lowerArm, o + Vec2(side * 1.1f, 1.4f), side < 0 ? -0.1f : -2.4f, side < 0 ? 2.4f : 0.1f);
            Body* thigh = Part(o + Vec2(side * 0.15f, -0.5f), 0.13f, 0.4f, group);
            Body* shin = Part(o + Vec2(side * 0.15f, -1.3f), 0.11f, 0.4f, group);
            Hinge(pelvis, thigh, o + Vec2(side * 0.15f, -0.1f), -1.2f, 1.2f);
            Hinge(thigh, shin, o + Vec2(side * 0.15f, -0.9f), -2.2f, 0.0f);
        }
    }
};

} // namespace
TUMBLE_SAMPLE("Demos", "Ragdoll", Ragdoll)
} // namespace tumble::testbed
