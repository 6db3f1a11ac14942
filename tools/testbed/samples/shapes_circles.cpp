// Shapes/Circles: circles of many sizes (0.2 to 1.5 m) poured onto the ground and into a V; they roll, stack in
// the V and come to rest. The circle is the cheapest shape: one point and a radius.
#include "sample_registry.h"

namespace tumble::testbed {
namespace {

class Circles : public Sample {
  public:
    explicit Circles(const SampleContext& context) : Sample(context) {
        CreateStaticEdge(Vec2(-40.0f, 0.0f), Vec2(40.0f, 0.0f));
        CreateStaticEdge(Vec2(-12.0f, 12.0f), Vec2(0.0f, 4.0f));
        CreateStaticEdge(Vec2(0.0f, 4.0f), Vec2(12.0f, 12.0f));
        for (int i = 0; i < 60; ++i) {
            const float radius = 0.2f + 1.3f * static_cast<float>((i * 7) % 13) / 12.0f;
            const float x = -10.0f + static_cast<float>(i % 10) * 2.2f;
            const float y = 16.0f + static_cast<float>(i / 10) * 3.2f;
            CreateCircle(Vec2(x, y), radius, 1.0f, 0.4f, 0.1f);
        }
        m_text = {"60 circles of radius 0.2 to 1.5 m: drag one with the mouse"};
    }
};

} // namespace
TUMBLE_SAMPLE("Shapes", "Circles", Circles)
} // namespace tumble::testbed
