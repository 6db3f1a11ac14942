// PCG32 (O'Neill 2014): a 64-bit linear congruential state and a permuted 32-bit output.
#include "tumble/classic/random.h"

namespace tumble::classic {

namespace {
constexpr std::uint64_t multiplier = 6364136223846793005ULL;
constexpr std::uint64_t increment = 1442695040888963407ULL;
} // namespace

Rng::Rng(std::uint64_t seed) : state_(0) {
    Next();
    state_ += seed;
    Next();
}

std::uint32_t Rng::Next() {
    const std::uint64_t old = state_;
    state_ = old * multiplier + increment;
    const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
    const auto rotation = static_cast<std::uint32_t>(old >> 59u);
    return (xorshifted >> rotation) | (xorshifted << ((32u - rotation) & 31u));
}

float Rng::Uniform(float low, float high) {
    // 24 random bits give every float in [0, 1) with equal spacing.
    const float unit = static_cast<float>(Next() >> 8u) * (1.0f / 16777216.0f);
    return low + (high - low) * unit;
}

} // namespace tumble::classic
