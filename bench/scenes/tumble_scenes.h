// The benchmark scenes (scene.h) built in a tumble::World: used by bench-compare, the smoke tests and a
// testbed (STYLE.md point 7).
#pragma once

#include <memory>
#include <vector>

#include "runner.h"
#include "scene.h"
#include "tumble/body.h"
#include "tumble/joint.h"
#include "tumble/world.h"

namespace tumble::bench {

/// Creates body `index` of `scene` in `world` with its fixtures; returns it.
Body* BuildBody(World* world, const Scene& scene, int32_t index);

/// Creates joint `index` of `scene` between `bodies` (indexed as the scene's bodies); returns it.
Joint* BuildJoint(World* world, const Scene& scene, int32_t index, const std::vector<Body*>& bodies);

/// Builds the whole scene (the bodies of spawn step 0 and the joints); later bodies are left null.
std::vector<Body*> BuildScene(World* world, const Scene& scene);

/// The scene in Tumble, for the side-by-side benchmark.
class TumbleRunner final : public SceneRunner {
  public:
    TumbleRunner(const Scene& scene, const StepSettings& settings);
    std::string Engine() const override { return "Tumble"; }
    World& GetWorld() { return *m_world; }

    Point Position(int32_t index) const override;
    float Angle(int32_t index) const override;

  protected:
    void CreateBody(int32_t index) override;
    void CreateJoint(int32_t index) override;
    void StepWorld() override;
    bool IsAwake(int32_t index) const override;
    float LargestPenetration() const override;
    float LargestJointSeparation() const override;

  private:
    std::unique_ptr<World> m_world;
    std::vector<Body*> m_bodies;
};

} // namespace tumble::bench
