// Shapes/Chain: an open chain shape through 81 points of rolling terrain; each child is an edge that knows its
// neighbours, so wheels and boxes cross the joins smoothly. A chain has no mass: it belongs on a static body.
#include "sample_registry.h"

#include <cmath>
#include <vector>

namespace tumble::testbed {
namespace {

class Chain : public Sample {
  public:
    explicit Chain(const SampleContext& context) : Sample(context) {
        std::vector<Vec2> points;
        for (int i = 0; i <= 80; ++i) {
            const float x = -40.0f + static_cast<float>(i);
            points.emplace_back(x, 2.0f * std::sin(0.25f * x) + 0.8f * std::sin(0.9f * x));
        }
        ChainShape chain;
        chain.CreateChain(points.data(), static_cast<int32_t>(points.size()));
        BodyDef bd;
        Body* ground = m_world->CreateBody(&bd);
        FixtureDef fd;
        fd.shape = &chain;
        fd.friction = 0.6f;
        ground->CreateFixture(&fd);
        for (int i = 0; i < 12; ++i) {
            const Vec2 p(-15.0f + 2.5f * static_cast<float>(i), 10.0f + static_cast<float>(i % 3));
            if (i % 2 == 0)
                CreateCircle(p, 0.6f, 1.0f, 0.6f);
            else
                CreateBox(p, 0.5f, 0.5f);
        }
        m_camera.centre.Set(0.0f, 5.0f);
        m_text = {"an open chain of 80 edges: terrain for wheels and boxes"};
    }
};

} // namespace
TUMBLE_SAMPLE("Shapes", "Chain", Chain)
} // namespace tumble::testbed
