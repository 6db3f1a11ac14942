// The book's Exercise 6.3: how accurate is the fast inverse square root (Exercise 6.2) on integers of 1 to
// 16 bits? See docs/inv-sqrt.md for the pattern these tests pin down.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "tumble/math.h"

namespace {

// |InvSqrt(n) - 1/sqrt(n)| / (1/sqrt(n)), the reference in double precision.
double RelativeError(std::uint32_t n) {
    const double exact = 1.0 / std::sqrt(static_cast<double>(n));
    return std::fabs(static_cast<double>(tumble::InvSqrt(static_cast<float>(n))) - exact) / exact;
}

// The supremum of the relative error over all positive floats (docs/inv-sqrt.md derives it: the initial
// guess is worst at x = 2^odd * (1 + 2 * 0.432430), where the magic number's mantissa borrows).
constexpr double bound = 0.00175235;

struct BitLengthStats {
    double maxError = 0.0;
    std::uint32_t worst = 0;
};

BitLengthStats Exhaustive(int bits) {
    BitLengthStats s;
    for (std::uint32_t n = 1u << (bits - 1); n < (1u << bits); ++n) {
        const double e = RelativeError(n);
        if (e > s.maxError) {
            s.maxError = e;
            s.worst = n;
        }
    }
    return s;
}

TEST(InvSqrtAccuracy, RandomIntegersOfOneToSixteenBitsStayWithinTheBound) {
    std::mt19937 rng(2024);
    std::printf("bits  max relative error (random)  worst n\n");
    for (int bits = 1; bits <= 16; ++bits) {
        const std::uint32_t low = 1u << (bits - 1);
        std::uniform_int_distribution<std::uint32_t> pick(low, (1u << bits) - 1u);
        BitLengthStats s;
        for (int i = 0; i < 5000; ++i) {
            const std::uint32_t n = pick(rng);
            const double e = RelativeError(n);
            if (e > s.maxError) {
                s.maxError = e;
                s.worst = n;
            }
        }
        std::printf("%4d  %.6f %%  %u\n", bits, 100.0 * s.maxError, s.worst);
        EXPECT_LT(s.maxError, bound) << bits << " bits";
        EXPECT_GT(s.maxError, 0.0008) << bits << " bits"; // the error never vanishes over a whole range
    }
}

TEST(InvSqrtAccuracy, OddBitLengthsAreWorstAtThePowerOfFour) {
    // An odd bit length b means an even exponent b - 1: the worst mantissa there is 1.0, so the worst integer
    // is 2^(b-1) = 4^((b-1)/2) and every odd length has the same maximum, the error at 1.
    const double atOne = RelativeError(1);
    EXPECT_NEAR(atOne, 0.00169283, 1e-8);
    for (int bits = 1; bits <= 15; bits += 2) {
        const BitLengthStats s = Exhaustive(bits);
        EXPECT_EQ(s.worst, 1u << (bits - 1)) << bits;
        EXPECT_EQ(s.maxError, atOne) << bits;
    }
}

TEST(InvSqrtAccuracy, EvenBitLengthsApproachTheBoundNearMantissaOnePointEightSixFive) {
    // An even bit length has an odd exponent; the worst mantissa is 1 + 2 * 0.432430 = 1.864861, and the
    // maximum grows towards the bound as the integers sample the mantissa more finely.
    double previous = 0.0;
    for (int bits = 2; bits <= 16; bits += 2) {
        const BitLengthStats s = Exhaustive(bits);
        EXPECT_GE(s.maxError, previous) << bits; // 4n has exactly n's error, so the maximum cannot drop
        EXPECT_LT(s.maxError, bound) << bits;
        if (bits >= 10) {
            EXPECT_NEAR(static_cast<double>(s.worst) / (1u << (bits - 1)), 1.864861, 0.002) << bits;
        }
        if (bits >= 4) {
            EXPECT_GT(s.maxError, RelativeError(1)) << bits; // worse than any odd length
        }
        previous = s.maxError;
    }
    EXPECT_GT(previous, 0.001752);
}

TEST(InvSqrtAccuracy, ErrorRepeatsEveryFactorOfFour) {
    // Multiplying x by 4 adds 2 to the exponent; the shift in the bit trick turns that into exactly -1 in the
    // guess's exponent, so InvSqrt(4x) is InvSqrt(x) / 2 bit for bit.
    std::mt19937 rng(99);
    std::uniform_int_distribution<std::uint32_t> pick(1u, (1u << 22) - 1u);
    for (int i = 0; i < 20000; ++i) {
        const std::uint32_t n = pick(rng);
        ASSERT_EQ(tumble::InvSqrt(static_cast<float>(4u * n)), 0.5f * tumble::InvSqrt(static_cast<float>(n))) << n;
    }
}

TEST(InvSqrtAccuracy, OneNewtonStepAlwaysUnderestimates) {
    // After the Newton step the relative error is -(3/2) e^2 - (1/2) e^3 for a guess off by e: never
    // positive, so InvSqrt(x) <= 1/sqrt(x) up to float rounding.
    for (std::uint32_t n = 1; n < (1u << 16); ++n) {
        const double exact = 1.0 / std::sqrt(static_cast<double>(n));
        ASSERT_LE(static_cast<double>(tumble::InvSqrt(static_cast<float>(n))), exact * (1.0 + 2e-7)) << n;
    }
}

} // namespace
