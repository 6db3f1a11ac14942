// Shapes/Compound: bodies made of several fixtures: a table (a top and two legs), a hammer (a handle and a heavy
// head, its centre of mass near the head), an L and a dumbbell (two circles and a bar). Turn on "Centres of mass"
// to see where each body's mass centre is.
#include "sample_registry.h"

namespace tumble::testbed {
namespace {

class Compound : public Sample {
  public:
    explicit Compound(const SampleContext& context) : Sample(context) {
        CreateStaticEdge(Vec2(-40.0f, 0.0f), Vec2(40.0f, 0.0f));
        for (int i = 0; i < 3; ++i) {
            const float x = -12.0f + 12.0f * static_cast<float>(i);
            Table(Vec2(x, 3.0f));
            Hammer(Vec2(x, 8.0f), 0.4f * static_cast<float>(i));
            Ell(Vec2(x - 2.0f, 12.0f));
            Dumbbell(Vec2(x + 2.0f, 15.0f));
        }
        m_text = {"bodies of several fixtures; their mass is the sum, their centre the weighted mean"};
    }

  private:
    Body* NewBody(const Vec2& position, float angle = 0.0f) {
        BodyDef bd;
        bd.type = dynamicBody;
        bd.position = position;
        bd.angle = angle;
        return m_world->CreateBody(&bd);
    }
    static void AddBox(Body* body, float hx, float hy, const Vec2& centre, float density) {
        PolygonShape box;
        box.SetAsBox(hx, hy, centre, 0.0f);
        body->CreateFixture(&box, density);
    }
    static void AddCircle(Body* body, float radius, const Vec2& centre, float density) {
        CircleShape circle;
        circle.m_radius = radius;
        circle.m_p = centre;
        body->CreateFixture(&circle, density);
    }
    void Table(const Vec2& p) {
        Body* body = NewBody(p);
        AddBox(body, 2.0f, 0.2f, Vec2(0.0f, 1.3f), 1.0f);
        AddBox(body, 0.15f, 0.6f, Vec2(-1.7f, 0.5f), 1.0f);
        AddBox(body, 0.15f, 0.6f, Vec2(1.7f, 0.5f), 1.0f);
    }
    void Hammer(const Vec2& p, float angle) {
        Body* body = NewBody(p, angle);
        AddBox(body, 1.5f, 0.12f, Vec2(0.0f, 0.0f), 0.5f);
        AddBox(body, 0.25f, 0.6f, Vec2(1.5f, 0.0f), 5.0f);
    }
    void Ell(const Vec2& p) {
        Body* body = NewBody(p, 0.2f);
        AddBox(body, 1.0f, 0.25f, Vec2(0.0f, 0.0f), 1.0f);
        AddBox(body, 0.25f, 0.75f, Vec2(-0.75f, 1.0f), 1.0f);
    }
    void Dumbbell(const Vec2& p) {
        Body* body = NewBody(p, 0.5f);
        AddCircle(body, 0.5f, Vec2(-1.2f, 0.0f), 2.0f);
        AddCircle(body, 0.5f, Vec2(1.2f, 0.0f), 2.0f);
        AddBox(body, 1.2f, 0.1f, Vec2(0.0f, 0.0f), 1.0f);
    }
};

} // namespace
TUMBLE_SAMPLE("Shapes", "Compound", Compound)
} // namespace tumble::testbed
