// Broad-phase micro-benchmarks (bench-dynamic-tree): Tumble's DynamicTree and BroadPhase against Box2D
// 2.4.1's b2DynamicTree and b2BroadPhase on the same seeded scenes, plus the book's brute-force pair loop
// (Algorithm 1) against the tree's pair update (Algorithm 2, Section 6.3.2).
//
// Scene: N boxes of a game-like size mix (half-sizes 0.1-1 m, one in twenty five times larger) spread over
// a square whose area grows with N, so the density (and the pairs per proxy) is the same at every N.
// Motion: every proxy has a velocity of up to 3 m/s per axis, stepped at 60 Hz, bouncing off the walls.
// Both engines get exactly the same boxes, motions and queries.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "tumble/broad_phase.h"
#include "tumble/dynamic_tree.h"

#ifdef TUMBLE_BENCH_HAVE_BOX2D
#include <box2d/box2d.h>
#endif

namespace {

struct Box {
    float x0, y0, x1, y1;
};

class Rng {
  public:
    explicit Rng(uint32_t seed) : state_(seed) {}
    uint32_t Next() {
        state_ ^= state_ << 13;
        state_ ^= state_ >> 17;
        state_ ^= state_ << 5;
        return state_;
    }
    float Uniform(float lo, float hi) { return lo + (hi - lo) * static_cast<float>(Next() >> 8) / 16777216.0f; }

  private:
    uint32_t state_;
};

/// The shared scene: boxes, velocities, and query boxes and rays, all from one seed.
struct Scene {
    float half = 0;
    std::vector<Box> boxes;
    std::vector<float> vx, vy;
    std::vector<Box> queries;
    std::vector<Box> rays; // p1 = (x0, y0), p2 = (x1, y1)

    explicit Scene(int n) {
        Rng rng(0x7u + static_cast<uint32_t>(n));
        // About one box per 4 m^2: a busy game level.
        half = std::sqrt(4.0f * static_cast<float>(n)) * 0.5f;
        for (int i = 0; i < n; ++i) {
            const float cx = rng.Uniform(-half, half), cy = rng.Uniform(-half, half);
            const float big = (rng.Next() % 20u) == 0 ? 5.0f : 1.0f;
            const float hx = big * rng.Uniform(0.1f, 1.0f), hy = big * rng.Uniform(0.1f, 1.0f);
            boxes.push_back({cx - hx, cy - hy, cx + hx, cy + hy});
            vx.push_back(rng.Uniform(-3.0f, 3.0f));
            vy.push_back(rng.Uniform(-3.0f, 3.0f));
        }
        for (int i = 0; i < 1000; ++i) {
            const float cx = rng.Uniform(-half, half), cy = rng.Uniform(-half, half);
            const float h = rng.Uniform(1.0f, 4.0f);
            queries.push_back({cx - h, cy - h, cx + h, cy + h});
        }
        for (int i = 0; i < 100; ++i) {
            const float x = rng.Uniform(-half, half), y = rng.Uniform(-half, half);
            const float a = rng.Uniform(0.0f, 6.2831853f);
            rays.push_back({x, y, x + 20.0f * std::cos(a), y + 20.0f * std::sin(a)});
        }
    }

    /// One 60 Hz step of box i: returns the displacement and updates the box.
    void Step(int i, float* dx, float* dy) {
        const float dt = 1.0f / 60.0f;
        Box& b = boxes[static_cast<std::size_t>(i)];
        float& u = vx[static_cast<std::size_t>(i)];
        float& v = vy[static_cast<std::size_t>(i)];
        if ((b.x0 < -half && u < 0) || (b.x1 > half && u > 0)) u = -u;
        if ((b.y0 < -half && v < 0) || (b.y1 > half && v > 0)) v = -v;
        *dx = u * dt;
        *dy = v * dt;
        b.x0 += *dx;
        b.x1 += *dx;
        b.y0 += *dy;
        b.y1 += *dy;
    }
};

// ---- Adapters: the same calls on both trees ----

struct TumbleTree {
    using Tree = tumble::DynamicTree;
    using BroadPhase = tumble::BroadPhase;
    static tumble::AABB ToAABB(const Box& b) { return {tumble::Vec2(b.x0, b.y0), tumble::Vec2(b.x1, b.y1)}; }
    static tumble::Vec2 ToVec(float x, float y) { return {x, y}; }
    static tumble::RayCastInput ToRay(const Box& r) {
        tumble::RayCastInput in;
        in.p1 = {r.x0, r.y0};
        in.p2 = {r.x1, r.y1};
        in.maxFraction = 1.0f;
        return in;
    }
    using RayInput = tumble::RayCastInput;
    static float Ratio(const Tree& t) { return t.GetAreaRatio(); }
};

#ifdef TUMBLE_BENCH_HAVE_BOX2D
struct Box2DTree {
    using Tree = b2DynamicTree;
    using BroadPhase = b2BroadPhase;
    static b2AABB ToAABB(const Box& b) {
        b2AABB a;
        a.lowerBound.Set(b.x0, b.y0);
        a.upperBound.Set(b.x1, b.y1);
        return a;
    }
    static b2Vec2 ToVec(float x, float y) { return b2Vec2(x, y); }
    static b2RayCastInput ToRay(const Box& r) {
        b2RayCastInput in;
        in.p1.Set(r.x0, r.y0);
        in.p2.Set(r.x1, r.y1);
        in.maxFraction = 1.0f;
        return in;
    }
    using RayInput = b2RayCastInput;
    static float Ratio(const Tree& t) { return t.GetAreaRatio(); }
};
#endif

struct Counter {
    int64_t hits = 0;
    bool QueryCallback(int32_t) {
        ++hits;
        return true;
    }
    template <typename Input>
    float RayCastCallback(const Input& input, int32_t) {
        ++hits;
        return input.maxFraction;
    }
    void AddPair(void*, void*) { ++hits; }
};

/// Steps run before timing the motion benchmarks.
constexpr int warmUpSteps = 30;

const Scene& SharedScene(int n) {
    // One scene per size, built once; benchmarks that move boxes copy it.
    static Scene s1k(1000), s10k(10000), s100k(100000);
    return n == 1000 ? s1k : n == 10000 ? s10k : s100k;
}

template <typename E>
void Fill(typename E::Tree& tree, const Scene& scene, std::vector<int32_t>& ids) {
    ids.clear();
    for (const Box& b : scene.boxes)
        ids.push_back(tree.CreateProxy(E::ToAABB(b), nullptr));
}

// ---- Tree: build, move, query, ray cast ----

template <typename E>
void BM_Build(benchmark::State& state) {
    const Scene& scene = SharedScene(static_cast<int>(state.range(0)));
    std::vector<int32_t> ids;
    ids.reserve(scene.boxes.size());
    float ratio = 0, height = 0;
    for (auto _ : state) {
        typename E::Tree tree;
        Fill<E>(tree, scene, ids);
        benchmark::DoNotOptimize(ids.data());
        state.PauseTiming();
        ratio = E::Ratio(tree);
        height = static_cast<float>(tree.GetHeight());
        state.ResumeTiming();
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
    state.counters["height"] = height;
    state.counters["areaRatio"] = ratio;
}

template <typename E>
void BM_Move(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    Scene scene = SharedScene(n);
    typename E::Tree tree;
    std::vector<int32_t> ids;
    Fill<E>(tree, scene, ids);
    int64_t reinserted = 0;
    auto step = [&] {
        for (int i = 0; i < n; ++i) {
            float dx, dy;
            scene.Step(i, &dx, &dy);
            reinserted += tree.MoveProxy(ids[static_cast<std::size_t>(i)],
                                         E::ToAABB(scene.boxes[static_cast<std::size_t>(i)]), E::ToVec(dx, dy));
        }
    };
    // Warm up past the first steps (every fat box still unstretched) to the steady re-insertion rate.
    for (int k = 0; k < warmUpSteps; ++k)
        step();
    reinserted = 0;
    for (auto _ : state)
        step();
    state.SetItemsProcessed(state.iterations() * n);
    state.counters["reinserted/step"] = static_cast<double>(reinserted) / static_cast<double>(state.iterations());
    state.counters["height"] = tree.GetHeight();
    state.counters["areaRatio"] = E::Ratio(tree);
}

template <typename E>
void BM_Query(benchmark::State& state) {
    const Scene& scene = SharedScene(static_cast<int>(state.range(0)));
    typename E::Tree tree;
    std::vector<int32_t> ids;
    Fill<E>(tree, scene, ids);
    Counter c;
    for (auto _ : state) {
        for (const Box& q : scene.queries)
            tree.Query(&c, E::ToAABB(q));
        // Inside the loop: with the count kept in a register across iterations, g++ 12 -O3 miscounts
        // Box2D's inlined query (the hits, not the time); the memory clobber keeps both honest.
        benchmark::DoNotOptimize(c.hits);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(scene.queries.size()));
    state.counters["hits/query"] =
        static_cast<double>(c.hits) / static_cast<double>(state.iterations() * int64_t(scene.queries.size()));
}

template <typename E>
void BM_RayCast(benchmark::State& state) {
    const Scene& scene = SharedScene(static_cast<int>(state.range(0)));
    typename E::Tree tree;
    std::vector<int32_t> ids;
    Fill<E>(tree, scene, ids);
    Counter c;
    for (auto _ : state) {
        for (const Box& r : scene.rays)
            tree.RayCast(&c, E::ToRay(r));
        benchmark::DoNotOptimize(c.hits);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(scene.rays.size()));
    state.counters["hits/ray"] =
        static_cast<double>(c.hits) / static_cast<double>(state.iterations() * int64_t(scene.rays.size()));
}

// ---- Broad-phase: a step (move everything, then find the new pairs), and all pairs from scratch ----

template <typename E>
void BM_BroadPhaseStep(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    Scene scene = SharedScene(n);
    typename E::BroadPhase bp;
    std::vector<int32_t> ids;
    for (const Box& b : scene.boxes)
        ids.push_back(bp.CreateProxy(E::ToAABB(b), nullptr));
    Counter c;
    auto step = [&] {
        for (int i = 0; i < n; ++i) {
            float dx, dy;
            scene.Step(i, &dx, &dy);
            bp.MoveProxy(ids[static_cast<std::size_t>(i)], E::ToAABB(scene.boxes[static_cast<std::size_t>(i)]),
                         E::ToVec(dx, dy));
        }
        bp.UpdatePairs(&c);
    };
    bp.UpdatePairs(&c);
    for (int k = 0; k < warmUpSteps; ++k)
        step();
    c.hits = 0;
    for (auto _ : state)
        step();
    state.SetItemsProcessed(state.iterations() * n);
    state.counters["newPairs/step"] = static_cast<double>(c.hits) / static_cast<double>(state.iterations());
}

/// Algorithm 2 for every pair: every proxy touched, then one pair update (the same pairs Algorithm 1 finds).
template <typename E>
void BM_AllPairsTree(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    const Scene& scene = SharedScene(n);
    typename E::BroadPhase bp;
    std::vector<int32_t> ids;
    for (const Box& b : scene.boxes)
        ids.push_back(bp.CreateProxy(E::ToAABB(b), nullptr));
    Counter c;
    bp.UpdatePairs(&c);
    for (auto _ : state) {
        c.hits = 0;
        for (int32_t id : ids)
            bp.TouchProxy(id);
        bp.UpdatePairs(&c);
    }
    state.SetItemsProcessed(state.iterations() * n);
    state.counters["pairs"] = static_cast<double>(c.hits);
}

/// Algorithm 1: every pair of fat AABBs tested, n(n-1)/2 tests.
void BM_AllPairsBruteForce(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    const Scene& scene = SharedScene(n);
    std::vector<tumble::AABB> fat;
    for (const Box& b : scene.boxes) {
        const float r = tumble::aabbExtension;
        fat.push_back({tumble::Vec2(b.x0 - r, b.y0 - r), tumble::Vec2(b.x1 + r, b.y1 + r)});
    }
    int64_t pairs = 0;
    for (auto _ : state) {
        pairs = 0;
        for (std::size_t i = 0; i < fat.size(); ++i)
            for (std::size_t j = i + 1; j < fat.size(); ++j)
                pairs += tumble::TestOverlap(fat[i], fat[j]);
        benchmark::DoNotOptimize(pairs);
    }
    state.SetItemsProcessed(state.iterations() * n);
    state.counters["pairs"] = static_cast<double>(pairs);
}

template <typename E>
void BM_RebuildBottomUp(benchmark::State& state) {
    const Scene& scene = SharedScene(static_cast<int>(state.range(0)));
    std::vector<int32_t> ids;
    float ratio = 0, height = 0;
    for (auto _ : state) {
        state.PauseTiming();
        typename E::Tree tree;
        Fill<E>(tree, scene, ids);
        state.ResumeTiming();
        tree.RebuildBottomUp();
        state.PauseTiming();
        ratio = E::Ratio(tree);
        height = static_cast<float>(tree.GetHeight());
        state.ResumeTiming();
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
    state.counters["height"] = height;
    state.counters["areaRatio"] = ratio;
}

#define TREE_SIZES ->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond)

// Registered operation by operation, Tumble then Box2D, so that each pair runs side by side.
#ifdef TUMBLE_BENCH_HAVE_BOX2D
#define BOTH(bm)                                                                                                       \
    BENCHMARK_TEMPLATE(bm, TumbleTree) TREE_SIZES;                                                                     \
    BENCHMARK_TEMPLATE(bm, Box2DTree) TREE_SIZES
#else
#define BOTH(bm) BENCHMARK_TEMPLATE(bm, TumbleTree) TREE_SIZES
#endif

BOTH(BM_Build);
// The motion benchmarks run a fixed number of steps, so both engines see exactly the same motion (the
// re-insertion rate varies from step to step, and the per-step averages must compare like with like).
#define MOTION_ONE(bm, E)                                                                                              \
    BENCHMARK_TEMPLATE(bm, E)->Arg(1000)->Iterations(3000)->Unit(benchmark::kMicrosecond);                             \
    BENCHMARK_TEMPLATE(bm, E)->Arg(10000)->Iterations(300)->Unit(benchmark::kMicrosecond);                             \
    BENCHMARK_TEMPLATE(bm, E)->Arg(100000)->Iterations(30)->Unit(benchmark::kMicrosecond)
#ifdef TUMBLE_BENCH_HAVE_BOX2D
#define MOTION(bm)                                                                                                     \
    MOTION_ONE(bm, TumbleTree);                                                                                        \
    MOTION_ONE(bm, Box2DTree)
#else
#define MOTION(bm) MOTION_ONE(bm, TumbleTree)
#endif

MOTION(BM_Move);
BOTH(BM_Query);
BOTH(BM_RayCast);
MOTION(BM_BroadPhaseStep);
BOTH(BM_AllPairsTree);
BENCHMARK(BM_AllPairsBruteForce)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_RebuildBottomUp, TumbleTree) TREE_SIZES;
#ifdef TUMBLE_BENCH_HAVE_BOX2D
// Box2D 2.4's rebuild tests every pair of clusters at every merge (cubic): only the smallest size.
BENCHMARK_TEMPLATE(BM_RebuildBottomUp, Box2DTree)->Arg(1000)->Unit(benchmark::kMicrosecond);
#endif

} // namespace

BENCHMARK_MAIN();
