// Seeded randomness (`--seed`): a small PCG generator written out here, so the same seed gives the same
// numbers with every compiler and standard library.
#pragma once

#include <cstdint>

namespace tumble::kit {

class Random {
  public:
    explicit Random(std::uint32_t seed = 1) { Seed(seed); }

    /// Restarts the sequence.
    void Seed(std::uint32_t seed) {
        state_ = 0;
        Next();
        state_ += 0x853c49e6748fea9bULL + seed;
        Next();
    }

    /// 32 random bits (PCG-XSH-RR).
    std::uint32_t Next() {
        const std::uint64_t old = state_;
        state_ = old * 6364136223846793005ULL + 1442695040888963407ULL;
        const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
        const auto rot = static_cast<std::uint32_t>(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
    }

    /// Uniform in [0, 1).
    float Unit() { return static_cast<float>(Next() >> 8) * (1.0f / 16777216.0f); }

    /// Uniform in [lo, hi).
    float Uniform(float lo, float hi) { return lo + (hi - lo) * Unit(); }

    /// Uniform integer in [lo, hi] (hi >= lo).
    int Int(int lo, int hi) {
        const auto span = static_cast<std::uint32_t>(hi - lo) + 1u;
        return lo + static_cast<int>(Next() % span);
    }

  private:
    std::uint64_t state_ = 0;
};

} // namespace tumble::kit
