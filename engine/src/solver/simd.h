// Wide floats for the contact solver (spec/solver.md "SIMD"): one lane per contact constraint of a colour.
// Three implementations of the same operations, chosen at compile time:
//   FloatW4Sse  4 lanes of SSE2 (the x86-64 baseline; Emscripten maps it to WebAssembly SIMD128),
//   FloatW8Avx  8 lanes of AVX2 (CMake option TUMBLE_AVX2),
//   FloatWLanes<N> N lanes written as plain float arrays (every other target, and the reference).
// Every operation is one IEEE single-precision operation per lane, with no fused multiply-add, so a scene gives
// the same bits with FloatW4Sse and FloatWLanes<4>, FloatW8Avx and FloatWLanes<8>. The lane width changes nothing
// either: a colour's constraints share no dynamic body, so their packing does not matter (docs/dynamics.md).
#pragma once

#include <cstddef>
#include <cstdint>

#if defined(__SSE2__) || defined(_M_X64)
#define TUMBLE_HAVE_SSE2 1
#include <emmintrin.h>
#endif
#if defined(__AVX2__)
#define TUMBLE_HAVE_AVX2 1
#include <immintrin.h>
#endif

namespace tumble::simd {

/// Portable lanes: the reference the intrinsic versions must match bit for bit, at any width.
template <int N>
struct FloatWLanes {
    static constexpr int width = N;
    float v[static_cast<std::size_t>(N)];

    static FloatWLanes Zero() { return Splat(0.0f); }
    static FloatWLanes Splat(float s) {
        FloatWLanes r;
        for (int i = 0; i < N; ++i)
            r.v[i] = s;
        return r;
    }
    static FloatWLanes Load(const float* p) {
        FloatWLanes r;
        for (int i = 0; i < N; ++i)
            r.v[i] = p[i];
        return r;
    }
    void Store(float* p) const {
        for (int i = 0; i < N; ++i)
            p[i] = v[i];
    }
    template <typename F>
    static FloatWLanes Map(const FloatWLanes& a, const FloatWLanes& b, F f) {
        FloatWLanes r;
        for (int i = 0; i < N; ++i)
            r.v[i] = f(a.v[i], b.v[i]);
        return r;
    }
    friend FloatWLanes operator+(const FloatWLanes& a, const FloatWLanes& b) {
        return Map(a, b, [](float x, float y) { return x + y; });
    }
    friend FloatWLanes operator-(const FloatWLanes& a, const FloatWLanes& b) {
        return Map(a, b, [](float x, float y) { return x - y; });
    }
    friend FloatWLanes operator*(const FloatWLanes& a, const FloatWLanes& b) {
        return Map(a, b, [](float x, float y) { return x * y; });
    }
    friend FloatWLanes Min(const FloatWLanes& a, const FloatWLanes& b) {
        // The SSE semantics (second operand when unordered), so NaN lanes behave the same in both versions.
        return Map(a, b, [](float x, float y) { return x < y ? x : y; });
    }
    friend FloatWLanes Max(const FloatWLanes& a, const FloatWLanes& b) {
        return Map(a, b, [](float x, float y) { return x > y ? x : y; });
    }
    /// Lanes of a where mask > 0 (mask lanes from GreaterThan), else b.
    friend FloatWLanes Select(const FloatWLanes& mask, const FloatWLanes& a, const FloatWLanes& b) {
        FloatWLanes r;
        for (int i = 0; i < N; ++i)
            r.v[i] = mask.v[i] != 0.0f ? a.v[i] : b.v[i];
        return r;
    }
    /// 1 where a > b, else 0 (used only through Select).
    friend FloatWLanes GreaterThan(const FloatWLanes& a, const FloatWLanes& b) {
        return Map(a, b, [](float x, float y) { return x > y ? 1.0f : 0.0f; });
    }
};
using FloatW4Lanes = FloatWLanes<4>;

#if TUMBLE_HAVE_SSE2
struct FloatW4Sse {
    static constexpr int width = 4;
    __m128 v;

    static FloatW4Sse Zero() { return {_mm_setzero_ps()}; }
    static FloatW4Sse Splat(float s) { return {_mm_set1_ps(s)}; }
    static FloatW4Sse Load(const float* p) { return {_mm_loadu_ps(p)}; }
    void Store(float* p) const { _mm_storeu_ps(p, v); }
    friend FloatW4Sse operator+(FloatW4Sse a, FloatW4Sse b) { return {_mm_add_ps(a.v, b.v)}; }
    friend FloatW4Sse operator-(FloatW4Sse a, FloatW4Sse b) { return {_mm_sub_ps(a.v, b.v)}; }
    friend FloatW4Sse operator*(FloatW4Sse a, FloatW4Sse b) { return {_mm_mul_ps(a.v, b.v)}; }
    friend FloatW4Sse Min(FloatW4Sse a, FloatW4Sse b) { return {_mm_min_ps(a.v, b.v)}; }
    friend FloatW4Sse Max(FloatW4Sse a, FloatW4Sse b) { return {_mm_max_ps(a.v, b.v)}; }
    friend FloatW4Sse Select(FloatW4Sse mask, FloatW4Sse a, FloatW4Sse b) {
        return {_mm_or_ps(_mm_and_ps(mask.v, a.v), _mm_andnot_ps(mask.v, b.v))};
    }
    friend FloatW4Sse GreaterThan(FloatW4Sse a, FloatW4Sse b) { return {_mm_cmpgt_ps(a.v, b.v)}; }
};
#endif

#if TUMBLE_HAVE_AVX2
struct FloatW8Avx {
    static constexpr int width = 8;
    __m256 v;

    static FloatW8Avx Zero() { return {_mm256_setzero_ps()}; }
    static FloatW8Avx Splat(float s) { return {_mm256_set1_ps(s)}; }
    static FloatW8Avx Load(const float* p) { return {_mm256_loadu_ps(p)}; }
    void Store(float* p) const { _mm256_storeu_ps(p, v); }
    friend FloatW8Avx operator+(FloatW8Avx a, FloatW8Avx b) { return {_mm256_add_ps(a.v, b.v)}; }
    friend FloatW8Avx operator-(FloatW8Avx a, FloatW8Avx b) { return {_mm256_sub_ps(a.v, b.v)}; }
    friend FloatW8Avx operator*(FloatW8Avx a, FloatW8Avx b) { return {_mm256_mul_ps(a.v, b.v)}; }
    friend FloatW8Avx Min(FloatW8Avx a, FloatW8Avx b) { return {_mm256_min_ps(a.v, b.v)}; }
    friend FloatW8Avx Max(FloatW8Avx a, FloatW8Avx b) { return {_mm256_max_ps(a.v, b.v)}; }
    friend FloatW8Avx Select(FloatW8Avx mask, FloatW8Avx a, FloatW8Avx b) {
        return {_mm256_blendv_ps(b.v, a.v, mask.v)};
    }
    friend FloatW8Avx GreaterThan(FloatW8Avx a, FloatW8Avx b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_GT_OQ)}; }
};
#endif

/// The width the engine is built for.
#if TUMBLE_HAVE_AVX2 && defined(TUMBLE_USE_AVX2)
using FloatW = FloatW8Avx;
#define TUMBLE_SIMD_IS_PORTABLE 0
#elif TUMBLE_HAVE_SSE2
using FloatW = FloatW4Sse;
#define TUMBLE_SIMD_IS_PORTABLE 0
#else
using FloatW = FloatW4Lanes;
#define TUMBLE_SIMD_IS_PORTABLE 1
#endif

/// The portable lanes of FloatW's width (World::SetPortableLanes): the same bits as FloatW.
using FloatWPortable = FloatWLanes<FloatW::width>;

} // namespace tumble::simd
