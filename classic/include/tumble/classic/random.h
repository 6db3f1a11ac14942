// A small deterministic random number generator for the classic games: the caller seeds it, so a run with
// the same seed and the same keys is the same run. (PCG32 by M. O'Neill: 64-bit LCG state, xorshift-rotate
// output.)
#pragma once

#include <cstdint>

namespace tumble::classic {

class Rng {
  public:
    /// A generator whose sequence is fixed by seed.
    explicit Rng(std::uint64_t seed = 0x853c49e6748fea9bULL);

    /// The next 32 random bits.
    std::uint32_t Next();

    /// A float uniformly distributed in [low, high).
    float Uniform(float low, float high);

  private:
    std::uint64_t state_;
};

} // namespace tumble::classic
