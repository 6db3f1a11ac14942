// Collision/Filtering: the book's filtering rules (Section 6.5.2) on three kinds of body dropped together. Small
// shapes are in group -1 (never collide with each other), large ones in group +1 (always collide with each other);
// between kinds the category and mask bits decide: triangles ignore boxes, boxes and circles meet.
#include "sample_registry.h"

namespace tumble::testbed {
namespace {

enum : uint16_t { triangleBit = 0x0002, boxBit = 0x0004, circleBit = 0x0008 };

class Filtering : public Sample {
  public:
    explicit Filtering(const SampleContext& context) : Sample(context) {
        CreateStaticEdge(Vec2(-40.0f, 0.0f), Vec2(40.0f, 0.0f));
        for (int i = 0; i < 2; ++i) {
            const float scale = i == 0 ? 1.0f : 2.0f;
            const int16_t group = i == 0 ? -1 : 1;
            const float x = i == 0 ? -6.0f : 6.0f;
            for (int k = 0; k < 3; ++k) {
                const float y = 4.0f + 6.0f * static_cast<float>(k);
                Add(Kind::Triangle, Vec2(x - 2.0f, y), scale, group);
                Add(Kind::Box, Vec2(x, y + 2.0f), scale, group);
                Add(Kind::Circle, Vec2(x + 2.0f, y + 4.0f), scale, group);
            }
        }
        m_text = {"small: group -1 (never meet); large: group +1 (always meet)",
                  "across kinds: triangles ignore boxes; boxes and circles collide"};
    }

  private:
    enum class Kind { Triangle, Box, Circle };
    void Add(Kind kind, const Vec2& position, float scale, int16_t group) {
        BodyDef bd;
        bd.type = dynamicBody;
        bd.position = position;
        Body* body = m_world->CreateBody(&bd);
        PolygonShape polygon;
        CircleShape circle;
        FixtureDef fd;
        fd.density = 1.0f;
        fd.filter.groupIndex = group;
        switch (kind) {
            case Kind::Triangle: {
                const Vec2 points[3] = {Vec2(-scale, 0.0f), Vec2(scale, 0.0f), Vec2(0.0f, 2.0f * scale)};
                polygon.Set(points, 3);
                fd.shape = &polygon;
                fd.filter.categoryBits = triangleBit;
                fd.filter.maskBits = 0xFFFF & ~boxBit;
                break;
            }
            case Kind::Box:
                polygon.SetAsBox(scale, 0.5f * scale);
                fd.shape = &polygon;
                fd.filter.categoryBits = boxBit;
                fd.filter.maskBits = 0xFFFF & ~triangleBit;
                break;
            case Kind::Circle:
                circle.m_radius = scale;
                fd.shape = &circle;
                fd.filter.categoryBits = circleBit;
                break;
        }
        body->CreateFixture(&fd);
    }
};

} // namespace
TUMBLE_SAMPLE("Collision", "Filtering", Filtering)
} // namespace tumble::testbed
