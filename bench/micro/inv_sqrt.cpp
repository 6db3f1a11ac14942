// The book's Exercise 6.2: is the fast inverse square root (tumble::InvSqrt, one Newton step from the
// 0x5f3759df guess) faster than 1.0f / std::sqrt(x) on today's hardware? Results: docs/inv-sqrt.md.
//
// Two ways of calling each: over an array (the compiler may vectorise the loop: throughput) and one value
// at a time with every result forced out (no vectorisation: the cost of a single call). "guardless" is the
// bit trick without InvSqrt's checks for x <= 0 and non-finite x, to show what those checks cost.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "tumble/math.h"

namespace {

constexpr int count = 4096;

std::vector<float> MakeInputs() {
    std::mt19937 rng(6);
    std::uniform_real_distribution<float> dist(0.01f, 1.0e6f);
    std::vector<float> values(count);
    for (float& v : values)
        v = dist(rng);
    return values;
}

inline float GuardlessInvSqrt(float x) {
    const float half = 0.5f * x;
    std::uint32_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    bits = 0x5f3759dfu - (bits >> 1);
    float y;
    std::memcpy(&y, &bits, sizeof y);
    return y * (1.5f - half * y * y);
}

struct FastInvSqrt {
    static float Eval(float x) { return tumble::InvSqrt(x); }
};
struct Guardless {
    static float Eval(float x) { return GuardlessInvSqrt(x); }
};
struct DivSqrt {
    static float Eval(float x) { return 1.0f / std::sqrt(x); }
};

// Throughput: a whole array per iteration, results stored.
template <typename F>
void Array(benchmark::State& state) {
    const std::vector<float> in = MakeInputs();
    std::vector<float> out(count);
    for (auto _ : state) {
        for (int i = 0; i < count; ++i)
            out[static_cast<std::size_t>(i)] = F::Eval(in[static_cast<std::size_t>(i)]);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * count);
}

// One call at a time: every result must exist on its own, which prevents vectorising the loop.
template <typename F>
void Scalar(benchmark::State& state) {
    const std::vector<float> in = MakeInputs();
    for (auto _ : state) {
        for (int i = 0; i < count; ++i) {
            float r = F::Eval(in[static_cast<std::size_t>(i)]);
            benchmark::DoNotOptimize(r);
        }
    }
    state.SetItemsProcessed(state.iterations() * count);
}

BENCHMARK_TEMPLATE(Array, FastInvSqrt)->Name("Array/tumble::InvSqrt");
BENCHMARK_TEMPLATE(Array, Guardless)->Name("Array/bit trick without guards");
BENCHMARK_TEMPLATE(Array, DivSqrt)->Name("Array/1.0f/std::sqrt");
BENCHMARK_TEMPLATE(Scalar, FastInvSqrt)->Name("Scalar/tumble::InvSqrt");
BENCHMARK_TEMPLATE(Scalar, Guardless)->Name("Scalar/bit trick without guards");
BENCHMARK_TEMPLATE(Scalar, DivSqrt)->Name("Scalar/1.0f/std::sqrt");

} // namespace

BENCHMARK_MAIN();
