#include "tumble/block_allocator.h"

#include <array>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>

#include "tumble/error.h"

namespace tumble {

namespace {

// The size classes: multiples of 16 so that every block inside a 16-aligned chunk stays 16-aligned. Steps
// grow with the size so that the rounding waste stays under ~25 %.
constexpr std::array<int32_t, BlockAllocator::blockSizeCount> blockSizes = {16,  32,  64,  96,  128, 160, 192,
                                                                            224, 256, 320, 384, 448, 512, 640};
static_assert(blockSizes.back() == BlockAllocator::maxBlockSize);

// Request size (bytes) -> size class, computed once at compile time (constant data, not mutable state).
constexpr std::array<std::uint8_t, BlockAllocator::maxBlockSize + 1> MakeSizeClassTable() {
    std::array<std::uint8_t, BlockAllocator::maxBlockSize + 1> table{};
    std::size_t j = 0;
    for (std::size_t i = 1; i < table.size(); ++i) {
        if (static_cast<int32_t>(i) > blockSizes[j]) ++j;
        table[i] = static_cast<std::uint8_t>(j);
    }
    return table;
}
constexpr std::array<std::uint8_t, BlockAllocator::maxBlockSize + 1> sizeClass = MakeSizeClassTable();

static_assert(BlockAllocator::chunkAlignment % BlockAllocator::alignment == 0);
constexpr std::align_val_t align{static_cast<std::size_t>(BlockAllocator::chunkAlignment)};

void* AlignedNew(std::size_t bytes) {
    return ::operator new(bytes, align, std::nothrow);
}
void AlignedDelete(void* p) {
    ::operator delete(p, align);
}

// Debug builds poison freed and fresh memory so that use-after-free and uninitialised reads show up.
#ifndef NDEBUG
constexpr int freedPattern = 0xfd;
constexpr int freshPattern = 0xcd;
#endif

} // namespace

BlockAllocator::BlockAllocator() = default;

BlockAllocator::~BlockAllocator() {
    Clear();
    std::free(chunks_);
}

int32_t BlockAllocator::GetBlockSize(int32_t size) {
    if (size <= 0 || size > maxBlockSize) return 0;
    return blockSizes[sizeClass[static_cast<std::size_t>(size)]];
}

void* BlockAllocator::Allocate(int32_t size) {
    if (size <= 0) {
        TUMBLE_ERROR("BlockAllocator::Allocate", "size %d must be positive", size);
        return nullptr;
    }
    if (size > maxBlockSize) {
        void* p = AlignedNew(static_cast<std::size_t>(size));
        if (p == nullptr) TUMBLE_ERROR("BlockAllocator::Allocate", "out of memory for %d bytes", size);
        return p;
    }

    const std::size_t index = sizeClass[static_cast<std::size_t>(size)];
    if (Block* block = freeLists_[index]) {
        freeLists_[index] = block->next;
        return block;
    }

    // The free list is empty: carve a new chunk (the cold path; a warmed-up world never gets here).
    if (chunkCount_ == chunkCapacity_) {
        const int32_t newCapacity = chunkCapacity_ == 0 ? 128 : 2 * chunkCapacity_;
        void* grown = std::realloc(chunks_, sizeof(Chunk) * static_cast<std::size_t>(newCapacity));
        if (grown == nullptr) {
            TUMBLE_ERROR("BlockAllocator::Allocate", "out of memory growing the chunk table to %d", newCapacity);
            return nullptr;
        }
        chunks_ = static_cast<Chunk*>(grown);
        chunkCapacity_ = newCapacity;
    }
    char* memory = static_cast<char*>(AlignedNew(static_cast<std::size_t>(chunkSize)));
    if (memory == nullptr) {
        TUMBLE_ERROR("BlockAllocator::Allocate", "out of memory for a %d-byte chunk", chunkSize);
        return nullptr;
    }
#ifndef NDEBUG
    std::memset(memory, freshPattern, static_cast<std::size_t>(chunkSize));
#endif
    const int32_t blockSize = blockSizes[index];
    const int32_t blockCount = chunkSize / blockSize;
    // Thread the chunk's blocks into a list; the first is returned, the rest become the free list.
    for (int32_t i = 0; i < blockCount - 1; ++i) {
        Block* block = reinterpret_cast<Block*>(memory + blockSize * i);
        block->next = reinterpret_cast<Block*>(memory + blockSize * (i + 1));
    }
    reinterpret_cast<Block*>(memory + blockSize * (blockCount - 1))->next = nullptr;

    Chunk& chunk = chunks_[chunkCount_++];
    chunk.blockSize = blockSize;
    chunk.blocks = reinterpret_cast<Block*>(memory);
    freeLists_[index] = chunk.blocks->next;
    return chunk.blocks;
}

void BlockAllocator::Free(void* p, int32_t size) {
    if (p == nullptr) return;
    if (size <= 0) {
        TUMBLE_ERROR("BlockAllocator::Free", "size %d must be positive (the size given to Allocate)", size);
        return;
    }
    if (size > maxBlockSize) {
        AlignedDelete(p);
        return;
    }
    const std::size_t index = sizeClass[static_cast<std::size_t>(size)];
#ifndef NDEBUG
    // Check that p is a block of this size class: freeing with the wrong size would corrupt another list.
    const int32_t blockSize = blockSizes[index];
    bool found = false;
    const char* bytes = static_cast<const char*>(p);
    for (int32_t i = 0; i < chunkCount_ && !found; ++i) {
        const char* begin = reinterpret_cast<const char*>(chunks_[i].blocks);
        if (bytes < begin || bytes >= begin + chunkSize) continue;
        found = chunks_[i].blockSize == blockSize && (bytes - begin) % blockSize == 0 &&
                bytes + blockSize <= begin + chunkSize;
        if (!found) break;
    }
    if (!found) {
        TUMBLE_ERROR("BlockAllocator::Free", "%p is not a %d-byte block of this allocator (size %d)", p, blockSize,
                     size);
        return;
    }
    std::memset(p, freedPattern, static_cast<std::size_t>(blockSize));
#endif
    Block* block = static_cast<Block*>(p);
    block->next = freeLists_[index];
    freeLists_[index] = block;
}

void BlockAllocator::Clear() {
    for (int32_t i = 0; i < chunkCount_; ++i)
        AlignedDelete(chunks_[i].blocks);
    chunkCount_ = 0;
    for (Block*& list : freeLists_)
        list = nullptr;
}

} // namespace tumble
