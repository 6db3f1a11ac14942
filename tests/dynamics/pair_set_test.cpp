// The contact manager's pair set against std::set under random inserts and erases (backward-shift deletion must
// keep every remaining key reachable).
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <set>

#include "tumble/pair_set.h"

namespace {

using tumble::PairSet;

TEST(PairSet, KeyIsTheSameInEitherOrderAndDistinctPerPair) {
    EXPECT_EQ(PairSet::Key(3, 7), PairSet::Key(7, 3));
    EXPECT_NE(PairSet::Key(3, 7), PairSet::Key(3, 8));
    EXPECT_NE(PairSet::Key(0, 1), PairSet::Key(1, 2));
}

TEST(PairSet, EmptySetContainsNothingAndErasingIsHarmless) {
    PairSet set;
    EXPECT_FALSE(set.Contains(PairSet::Key(1, 2)));
    set.Erase(PairSet::Key(1, 2));
    EXPECT_EQ(set.GetCount(), 0);
}

TEST(PairSet, InsertingTwiceKeepsOneCopy) {
    PairSet set;
    set.Insert(PairSet::Key(4, 5));
    set.Insert(PairSet::Key(5, 4));
    EXPECT_EQ(set.GetCount(), 1);
    set.Erase(PairSet::Key(4, 5));
    EXPECT_FALSE(set.Contains(PairSet::Key(4, 5)));
    EXPECT_EQ(set.GetCount(), 0);
}

TEST(PairSet, MatchesStdSetUnderRandomChurn) {
    std::mt19937 rng(12345);
    // Few distinct ids, so probe runs collide and wrap around the table often.
    std::uniform_int_distribution<int32_t> id(0, 200);
    PairSet set;
    std::set<uint64_t> reference;
    for (int32_t i = 0; i < 200000; ++i) {
        const int32_t a = id(rng);
        int32_t b = id(rng);
        if (a == b) b = (b + 1) % 201;
        const uint64_t key = PairSet::Key(a, b);
        if (rng() % 3 == 0) {
            set.Erase(key);
            reference.erase(key);
        } else {
            set.Insert(key);
            reference.insert(key);
        }
        ASSERT_EQ(set.GetCount(), static_cast<int32_t>(reference.size()));
        if (i % 1000 == 0) {
            for (int32_t x = 0; x <= 200; x += 7) {
                for (int32_t y = x + 1; y <= 200; y += 5) {
                    const uint64_t k = PairSet::Key(x, y);
                    ASSERT_EQ(set.Contains(k), reference.count(k) == 1) << x << "," << y;
                }
            }
        }
    }
    for (const uint64_t key : reference)
        EXPECT_TRUE(set.Contains(key));
}

TEST(PairSet, LargeIdsAreKeptApart) {
    PairSet set;
    set.Insert(PairSet::Key(0x7ffffffe, 0x7fffffff));
    EXPECT_TRUE(set.Contains(PairSet::Key(0x7fffffff, 0x7ffffffe)));
    EXPECT_FALSE(set.Contains(PairSet::Key(0x7ffffffe, 0x7ffffffd)));
}

} // namespace
