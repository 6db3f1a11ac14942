// Shapes/Box stacks: three columns of ten boxes and a pyramid of base 8. Tall stacks are the classic solver test:
// with warm starting and enough substeps they stand and fall asleep; turn warm starting off or the substeps down
// in the panel and watch them sway.
#include "sample_registry.h"

namespace tumble::testbed {
namespace {

class BoxStacks : public Sample {
  public:
    explicit BoxStacks(const SampleContext& context) : Sample(context) {
        CreateStaticEdge(Vec2(-40.0f, 0.0f), Vec2(40.0f, 0.0f));
        for (int column = 0; column < 3; ++column)
            for (int i = 0; i < 10; ++i)
                CreateBox(Vec2(-16.0f + 3.0f * static_cast<float>(column), 0.5f + 1.0f * static_cast<float>(i)), 0.5f,
                          0.5f);
        const int base = 8;
        for (int row = 0; row < base; ++row)
            for (int i = 0; i < base - row; ++i)
                CreateBox(Vec2(2.0f + 1.05f * static_cast<float>(i) + 0.525f * static_cast<float>(row),
                               0.5f + 1.0f * static_cast<float>(row)),
                          0.5f, 0.5f);
        m_camera.centre.Set(-3.0f, 8.0f);
        m_camera.zoom = 28.0f;
        m_text = {"stacks of 1 m boxes: they should stand still and sleep"};
    }
};

} // namespace
TUMBLE_SAMPLE("Shapes", "Box stacks", BoxStacks)
} // namespace tumble::testbed
