// World::SaveState and RestoreState on the large pyramid (5,050 boxes on a ground box, bench scene large_pyramid)
// after 300 steps: CPU time of one save and of one restore into the same world (a rollback), and the blob's size
// per body. Issue 12's targets: under 1 ms each, under 100 bytes a body. Results: docs/benchmarks.md "Snapshots".
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "tumble/scenes/recipe_builder.h"

namespace {

std::unique_ptr<tumble::World> SteppedPyramid() {
    auto world = std::make_unique<tumble::World>(tumble::Vec2(0.0f, -10.0f));
    tumble::bench::BuildScene(world.get(),
                              tumble::bench::MakeScene("large_pyramid", false, tumble::bench::Rules::bench));
    for (int i = 0; i < 300; ++i)
        world->Step(1.0f / 60.0f, 4);
    return world;
}

void Counters(benchmark::State& state, const tumble::World& world, std::size_t bytes) {
    state.counters["bytes"] = static_cast<double>(bytes);
    state.counters["bytes_per_body"] = static_cast<double>(bytes) / static_cast<double>(world.GetBodyCount());
    state.counters["contacts"] = static_cast<double>(world.GetContactCount());
}

// Into one vector saved into again and again, as a rollback loop saves: no allocation once it has grown.
void BM_SaveLargePyramid(benchmark::State& state) {
    const auto world = SteppedPyramid();
    std::vector<uint8_t> blob;
    for (auto _ : state) {
        world->SaveState(&blob);
        benchmark::DoNotOptimize(blob.data());
    }
    Counters(state, *world, blob.size());
}
BENCHMARK(BM_SaveLargePyramid)->Unit(benchmark::kMillisecond);

// Into a new vector each time (SaveState()).
void BM_SaveLargePyramidNewBlob(benchmark::State& state) {
    const auto world = SteppedPyramid();
    std::vector<uint8_t> blob;
    for (auto _ : state) {
        blob = world->SaveState();
        benchmark::DoNotOptimize(blob.data());
    }
    Counters(state, *world, blob.size());
}
BENCHMARK(BM_SaveLargePyramidNewBlob)->Unit(benchmark::kMillisecond);

void BM_RestoreLargePyramid(benchmark::State& state) {
    const auto world = SteppedPyramid();
    const std::vector<uint8_t> blob = world->SaveState();
    for (auto _ : state) {
        const bool ok = world->RestoreState(blob);
        benchmark::DoNotOptimize(ok);
    }
    Counters(state, *world, blob.size());
}
BENCHMARK(BM_RestoreLargePyramid)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
