#include <gtest/gtest.h>

#include <cstdint>

#include "tumble/growable_stack.h"

namespace {

TEST(GrowableStack, PopsInReverseOrderInPlace) {
    tumble::GrowableStack<int32_t, 4> stack;
    EXPECT_TRUE(stack.IsEmpty());
    for (int32_t i = 1; i <= 3; ++i)
        EXPECT_TRUE(stack.Push(i * 10));
    EXPECT_EQ(stack.GetCount(), 3);
    EXPECT_EQ(stack.GetCapacity(), 4);
    EXPECT_EQ(stack.Top(), 30);
    EXPECT_EQ(stack.Pop(), 30);
    EXPECT_EQ(stack.Pop(), 20);
    EXPECT_EQ(stack.Pop(), 10);
    EXPECT_TRUE(stack.IsEmpty());
}

TEST(GrowableStack, GrowsBeyondNAndKeepsEveryElement) {
    tumble::GrowableStack<int32_t, 4> stack;
    for (int32_t i = 0; i < 1000; ++i)
        ASSERT_TRUE(stack.Push(i));
    EXPECT_EQ(stack.GetCount(), 1000);
    EXPECT_EQ(stack.GetCapacity(), 1024); // 4 doubled eight times
    for (int32_t i = 999; i >= 0; --i)
        ASSERT_EQ(stack.Pop(), i);
    EXPECT_TRUE(stack.IsEmpty());
    // Reuse after emptying keeps the grown capacity.
    EXPECT_TRUE(stack.Push(7));
    EXPECT_EQ(stack.GetCapacity(), 1024);
    EXPECT_EQ(stack.Pop(), 7);
}

TEST(GrowableStack, PushingItsOwnTopWhileGrowingIsSafe) {
    struct Pair {
        float a;
        int32_t b;
    };
    tumble::GrowableStack<Pair, 1> stack;
    stack.Push({1.5f, 1});
    for (int32_t i = 0; i < 20; ++i)
        stack.Push(stack.Top()); // grows at 1, 2, 4, 8, 16 on the heap
    EXPECT_EQ(stack.GetCount(), 21);
    while (!stack.IsEmpty()) {
        const Pair p = stack.Pop();
        ASSERT_EQ(p.a, 1.5f);
        ASSERT_EQ(p.b, 1);
    }
}

} // namespace
