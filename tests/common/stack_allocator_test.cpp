#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "error_capture.h"
#include "tumble/stack_allocator.h"

namespace {

using tumble::StackAllocator;

bool IsAligned16(const void* p) {
    return reinterpret_cast<std::uintptr_t>(p) % 16u == 0u;
}

TEST(StackAllocator, AllocationsAreAlignedContiguousAndCounted) {
    StackAllocator stack;
    EXPECT_EQ(stack.GetCapacity(), 100 * 1024);
    auto* a = static_cast<char*>(stack.Allocate(10));
    auto* b = static_cast<char*>(stack.Allocate(17));
    auto* c = static_cast<char*>(stack.Allocate(32));
    EXPECT_TRUE(IsAligned16(a) && IsAligned16(b) && IsAligned16(c));
    EXPECT_EQ(b - a, 16); // 10 rounded up to 16
    EXPECT_EQ(c - b, 32); // 17 rounded up to 32
    EXPECT_EQ(stack.GetAllocation(), 16 + 32 + 32);
    EXPECT_EQ(stack.GetEntryCount(), 3);
    stack.Free(c);
    EXPECT_EQ(stack.GetAllocation(), 48);
    stack.Free(b);
    stack.Free(a);
    EXPECT_EQ(stack.GetAllocation(), 0);
    EXPECT_EQ(stack.GetMaxAllocation(), 80);
    // The space is reused from the bottom.
    void* again = stack.Allocate(1);
    EXPECT_EQ(again, a);
    stack.Free(again);
}

TEST(StackAllocator, ZeroBytesGetsADistinctSlot) {
    StackAllocator stack;
    void* a = stack.Allocate(0);
    void* b = stack.Allocate(0);
    ASSERT_NE(a, nullptr);
    EXPECT_NE(a, b);
    EXPECT_EQ(stack.GetAllocation(), 32);
    stack.Free(b);
    stack.Free(a);
    EXPECT_EQ(stack.GetEntryCount(), 0);
}

TEST(StackAllocator, FullBufferFallsBackToTheHeapStillLifo) {
    StackAllocator stack(64);
    EXPECT_EQ(stack.GetCapacity(), 64);
    auto* a = static_cast<char*>(stack.Allocate(48));
    auto* b = static_cast<char*>(stack.Allocate(32)); // does not fit the 16 left: heap
    auto* c = static_cast<char*>(stack.Allocate(16)); // fits the buffer again
    ASSERT_NE(b, nullptr);
    EXPECT_TRUE(IsAligned16(b));
    EXPECT_EQ(c - a, 48);
    std::memset(a, 1, 48);
    std::memset(b, 2, 32);
    std::memset(c, 3, 16);
    EXPECT_EQ(a[47], 1);
    EXPECT_EQ(b[31], 2);
    EXPECT_EQ(stack.GetAllocation(), 96);
    EXPECT_EQ(stack.GetMaxAllocation(), 96); // more than the 64-byte buffer: the owner should grow it
    stack.Free(c);
    stack.Free(b);
    stack.Free(a);
    EXPECT_EQ(stack.GetAllocation(), 0);
}

TEST(StackAllocator, ZeroCapacityServesEverythingFromTheHeap) {
    StackAllocator stack(0);
    void* a = stack.Allocate(100);
    void* b = stack.Allocate(0);
    ASSERT_NE(a, nullptr);
    ASSERT_NE(b, nullptr);
    EXPECT_TRUE(IsAligned16(a) && IsAligned16(b));
    stack.Free(b);
    stack.Free(a);
}

TEST(StackAllocator, OutOfOrderFreeIsReportedAndIgnored) {
    tumble::testing::ErrorCapture capture;
    StackAllocator stack;
    void* a = stack.Allocate(64);
    void* b = stack.Allocate(64);
    stack.Free(a); // not the top
    EXPECT_EQ(capture.Count(), 1u);
    EXPECT_TRUE(capture.Saw("StackAllocator::Free"));
    EXPECT_TRUE(capture.Saw("LIFO"));
    EXPECT_EQ(stack.GetEntryCount(), 2);
    EXPECT_EQ(stack.GetAllocation(), 128);
    stack.Free(b);
    stack.Free(a);
    EXPECT_EQ(stack.GetEntryCount(), 0);
    stack.Free(a); // nothing allocated
    EXPECT_EQ(capture.Count(), 2u);
    stack.Free(nullptr);
    EXPECT_EQ(capture.Count(), 2u);
}

TEST(StackAllocator, NegativeSizesAreReported) {
    tumble::testing::ErrorCapture capture;
    StackAllocator stack;
    EXPECT_EQ(stack.Allocate(-1), nullptr);
    EXPECT_EQ(capture.Count(), 1u);
    EXPECT_EQ(stack.GetEntryCount(), 0);
    StackAllocator negative(-10);
    EXPECT_EQ(capture.Count(), 2u);
    EXPECT_EQ(negative.GetCapacity(), 0);
}

TEST(StackAllocator, DestroyingWithLiveAllocationsIsReportedAndDoesNotLeak) {
    tumble::testing::ErrorCapture capture;
    {
        StackAllocator stack(32);
        stack.Allocate(16);
        stack.Allocate(1000); // heap fallback, released by the destructor (ASan would see a leak)
    }
    EXPECT_EQ(capture.Count(), 1u);
    EXPECT_TRUE(capture.Saw("2 allocation(s)"));
}

TEST(StackAllocator, ManyNestedAllocationsBeyondTheInPlaceEntryStack) {
    StackAllocator stack(4096);
    std::vector<unsigned char*> ptrs;
    std::vector<int32_t> sizes;
    std::mt19937 rng(7);
    for (int32_t i = 0; i < 200; ++i) {
        const auto size = static_cast<int32_t>(rng() % 300u);
        auto* p = static_cast<unsigned char*>(stack.Allocate(size));
        ASSERT_NE(p, nullptr);
        ASSERT_TRUE(IsAligned16(p));
        std::memset(p, i & 0xff, static_cast<std::size_t>(size));
        ptrs.push_back(p);
        sizes.push_back(size);
    }
    EXPECT_EQ(stack.GetEntryCount(), 200);
    for (int32_t i = 199; i >= 0; --i) {
        const auto k = static_cast<std::size_t>(i);
        for (int32_t j = 0; j < sizes[k]; ++j)
            ASSERT_EQ(ptrs[k][j], static_cast<unsigned char>(i & 0xff));
        stack.Free(ptrs[k]);
    }
    EXPECT_EQ(stack.GetAllocation(), 0);
    EXPECT_GT(stack.GetMaxAllocation(), 4096);
}

} // namespace
