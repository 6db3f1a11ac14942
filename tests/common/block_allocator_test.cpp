#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "error_capture.h"
#include "tumble/block_allocator.h"

namespace {

using tumble::BlockAllocator;

bool IsAligned16(const void* p) {
    return reinterpret_cast<std::uintptr_t>(p) % 16u == 0u;
}

TEST(BlockAllocator, SizesRoundUpToTheSmallestClassThatFits) {
    EXPECT_EQ(BlockAllocator::GetBlockSize(1), 16);
    EXPECT_EQ(BlockAllocator::GetBlockSize(16), 16);
    EXPECT_EQ(BlockAllocator::GetBlockSize(17), 32);
    EXPECT_EQ(BlockAllocator::GetBlockSize(33), 64);
    EXPECT_EQ(BlockAllocator::GetBlockSize(65), 96);
    EXPECT_EQ(BlockAllocator::GetBlockSize(96), 96);
    EXPECT_EQ(BlockAllocator::GetBlockSize(97), 128);
    EXPECT_EQ(BlockAllocator::GetBlockSize(257), 320);
    EXPECT_EQ(BlockAllocator::GetBlockSize(513), 640);
    EXPECT_EQ(BlockAllocator::GetBlockSize(640), 640);
    EXPECT_EQ(BlockAllocator::GetBlockSize(641), 0); // heap
    EXPECT_EQ(BlockAllocator::GetBlockSize(0), 0);
}

TEST(BlockAllocator, EverySizeIsAlignedAndWritable) {
    BlockAllocator allocator;
    std::vector<std::pair<void*, int32_t>> blocks;
    for (int32_t size = 1; size <= 1000; ++size) {
        void* p = allocator.Allocate(size);
        ASSERT_NE(p, nullptr) << size;
        EXPECT_TRUE(IsAligned16(p)) << size;
        std::memset(p, size & 0xff, static_cast<std::size_t>(size));
        blocks.emplace_back(p, size);
    }
    for (const auto& [p, size] : blocks) {
        const auto* bytes = static_cast<const unsigned char*>(p);
        for (int32_t i = 0; i < size; ++i)
            ASSERT_EQ(bytes[i], static_cast<unsigned char>(size & 0xff)) << size;
    }
    for (const auto& [p, size] : blocks)
        allocator.Free(p, size);
}

TEST(BlockAllocator, FreedBlockIsReusedFirstWithoutANewChunk) {
    BlockAllocator allocator;
    void* a = allocator.Allocate(40);
    void* b = allocator.Allocate(40);
    EXPECT_NE(a, b);
    EXPECT_EQ(allocator.GetChunkCount(), 1);
    allocator.Free(a, 40);
    // Same class (33..64 bytes), so the block just freed comes back.
    void* c = allocator.Allocate(64);
    EXPECT_EQ(c, a);
    EXPECT_EQ(allocator.GetChunkCount(), 1);
    allocator.Free(b, 40);
    allocator.Free(c, 64);
}

TEST(BlockAllocator, OneChunkHoldsChunkSizeOverBlockSizeBlocks) {
    BlockAllocator allocator;
    const int32_t perChunk = BlockAllocator::chunkSize / 640; // 25
    std::vector<void*> blocks;
    for (int32_t i = 0; i < perChunk; ++i)
        blocks.push_back(allocator.Allocate(600));
    EXPECT_EQ(allocator.GetChunkCount(), 1);
    blocks.push_back(allocator.Allocate(600));
    EXPECT_EQ(allocator.GetChunkCount(), 2);
    // A different class needs its own chunk.
    void* small = allocator.Allocate(8);
    EXPECT_EQ(allocator.GetChunkCount(), 3);
    allocator.Free(small, 8);
    for (void* p : blocks)
        allocator.Free(p, 600);
    // Warm: allocating the same again reaches no new chunk.
    for (int32_t i = 0; i <= perChunk; ++i)
        blocks[static_cast<std::size_t>(i)] = allocator.Allocate(600);
    EXPECT_EQ(allocator.GetChunkCount(), 3);
    for (void* p : blocks)
        allocator.Free(p, 600);
}

TEST(BlockAllocator, LargeSizesGoToTheHeapAligned) {
    BlockAllocator allocator;
    for (int32_t size : {641, 1000, 4096, 100000, 1 << 22}) {
        void* p = allocator.Allocate(size);
        ASSERT_NE(p, nullptr);
        EXPECT_TRUE(IsAligned16(p));
        std::memset(p, 0x5a, static_cast<std::size_t>(size));
        allocator.Free(p, size);
    }
    EXPECT_EQ(allocator.GetChunkCount(), 0);
}

TEST(BlockAllocator, NonPositiveSizeIsReportedAndGivesNull) {
    tumble::testing::ErrorCapture capture;
    BlockAllocator allocator;
    EXPECT_EQ(allocator.Allocate(0), nullptr);
    EXPECT_EQ(allocator.Allocate(-5), nullptr);
    EXPECT_EQ(capture.Count(), 2u);
    EXPECT_TRUE(capture.Saw("BlockAllocator::Allocate"));
    EXPECT_TRUE(capture.Saw("-5"));
    EXPECT_EQ(allocator.GetChunkCount(), 0);

    void* p = allocator.Allocate(32);
    allocator.Free(p, 0); // reported, ignored: the block is not put on any list
    EXPECT_EQ(capture.Count(), 3u);
    EXPECT_TRUE(capture.Saw("BlockAllocator::Free"));
    allocator.Free(nullptr, 32); // like free(nullptr): nothing
    EXPECT_EQ(capture.Count(), 3u);
    allocator.Free(p, 32);
}

#ifndef NDEBUG
TEST(BlockAllocator, DebugBuildsReportAFreeWithTheWrongSize) {
    tumble::testing::ErrorCapture capture;
    BlockAllocator allocator;
    void* p = allocator.Allocate(20); // a 32-byte block
    allocator.Free(p, 200);           // claims a 224-byte block: reported and ignored
    EXPECT_EQ(capture.Count(), 1u);
    EXPECT_TRUE(capture.Saw("not a 224-byte block"));
    allocator.Free(p, 20);
    EXPECT_EQ(capture.Count(), 1u);
}
#endif

TEST(BlockAllocator, ClearReleasesAllChunksAndStartsOver) {
    BlockAllocator allocator;
    for (int32_t i = 0; i < 100; ++i)
        allocator.Allocate(16 + 5 * i);
    EXPECT_GT(allocator.GetChunkCount(), 1);
    allocator.Clear();
    EXPECT_EQ(allocator.GetChunkCount(), 0);
    void* p = allocator.Allocate(16);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(allocator.GetChunkCount(), 1);
    allocator.Free(p, 16);
}

// Random sizes, random frees, every live block holding its own pattern: any overlap or list corruption
// shows up as a wrong byte.
TEST(BlockAllocator, StressRandomSizesNeverOverlap) {
    BlockAllocator allocator;
    std::mt19937 rng(12345);
    std::uniform_int_distribution<int32_t> sizeDist(1, 800);
    struct Live {
        unsigned char* p;
        int32_t size;
        unsigned char tag;
    };
    std::vector<Live> live;
    const auto check = [](const Live& b) {
        for (int32_t i = 0; i < b.size; ++i)
            if (b.p[i] != b.tag) return false;
        return true;
    };
    for (int32_t step = 0; step < 20000; ++step) {
        if (live.empty() || rng() % 3u != 0u) {
            const int32_t size = sizeDist(rng);
            auto* p = static_cast<unsigned char*>(allocator.Allocate(size));
            ASSERT_NE(p, nullptr);
            ASSERT_TRUE(IsAligned16(p));
            const auto tag = static_cast<unsigned char>(step % 251 + 1);
            std::memset(p, tag, static_cast<std::size_t>(size));
            live.push_back({p, size, tag});
        } else {
            const std::size_t i = rng() % live.size();
            ASSERT_TRUE(check(live[i])) << "block overwritten at step " << step;
            allocator.Free(live[i].p, live[i].size);
            live[i] = live.back();
            live.pop_back();
        }
    }
    for (const Live& b : live) {
        ASSERT_TRUE(check(b));
        allocator.Free(b.p, b.size);
    }
    // Pairwise no-overlap of address ranges, checked directly on a fresh set.
    std::vector<std::pair<std::uintptr_t, std::uintptr_t>> ranges;
    std::vector<Live> fresh;
    for (int32_t i = 0; i < 2000; ++i) {
        const int32_t size = sizeDist(rng);
        auto* p = static_cast<unsigned char*>(allocator.Allocate(size));
        fresh.push_back({p, size, 0});
        ranges.emplace_back(reinterpret_cast<std::uintptr_t>(p),
                            reinterpret_cast<std::uintptr_t>(p) + static_cast<std::uintptr_t>(size));
    }
    std::sort(ranges.begin(), ranges.end());
    for (std::size_t i = 1; i < ranges.size(); ++i)
        EXPECT_LE(ranges[i - 1].second, ranges[i].first);
    for (const Live& b : fresh)
        allocator.Free(b.p, b.size);
}

TEST(BlockAllocator, IndependentAllocatorsShareNothing) {
    BlockAllocator a;
    BlockAllocator b;
    void* pa = a.Allocate(48);
    void* pb = b.Allocate(48);
    EXPECT_NE(pa, pb);
    EXPECT_EQ(a.GetChunkCount(), 1);
    EXPECT_EQ(b.GetChunkCount(), 1);
    a.Free(pa, 48);
    b.Free(pb, 48);
}

} // namespace
