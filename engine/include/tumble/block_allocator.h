// The small-object allocator (the Common module, Section 6.2): shapes, fixtures, contacts and other small,
// often created and destroyed objects come from per-size-class free lists carved out of large chunks, so that
// once a world has warmed up, creating and destroying them never reaches the heap.
#pragma once

#include <cstdint>

namespace tumble {

/// Hands out blocks of a few fixed size classes (16 to 640 bytes) from 16 KB chunks. A request is rounded up
/// to the smallest class that holds it; requests above the largest class go straight to the heap. Every
/// block is aligned to at least 16 bytes. Not thread-safe: each world owns its own allocator.
/// @warning Free must be given the same size that Allocate was given.
class BlockAllocator {
  public:
    /// Bytes in each chunk that blocks are carved from.
    static constexpr int32_t chunkSize = 16 * 1024;
    /// The largest request served from the free lists (bytes); larger ones go to the heap.
    static constexpr int32_t maxBlockSize = 640;
    /// The number of size classes.
    static constexpr int32_t blockSizeCount = 14;
    /// The guaranteed alignment of every returned pointer (bytes).
    static constexpr int32_t alignment = 16;
    /// The alignment of each chunk (a cache line): a block whose size class is a multiple of it starts a line.
    static constexpr int32_t chunkAlignment = 64;

    BlockAllocator();
    /// Returns every chunk to the heap (blocks still in use become invalid).
    ~BlockAllocator();
    BlockAllocator(const BlockAllocator&) = delete;
    BlockAllocator& operator=(const BlockAllocator&) = delete;

    /// Returns at least size bytes, 16-byte aligned. size <= 0 is reported and gives nullptr; nullptr is also
    /// returned (and reported) if the heap is exhausted.
    void* Allocate(int32_t size);

    /// Gives back a block from Allocate(size). p == nullptr does nothing; size <= 0 is reported and ignored.
    /// Debug builds also check that p belongs to a chunk of the right size class.
    void Free(void* p, int32_t size);

    /// Returns every chunk to the heap and empties the free lists: all blocks from the free lists become
    /// invalid at once. Large (heap) allocations are not tracked and must still be freed one by one.
    void Clear();

    /// Chunks currently held (for tests and statistics).
    int32_t GetChunkCount() const { return chunkCount_; }

    /// The size of the class that serves a request of size bytes (1..maxBlockSize), e.g. 24 -> 32.
    static int32_t GetBlockSize(int32_t size);

  private:
    struct Block {
        Block* next;
    };
    struct Chunk {
        int32_t blockSize;
        Block* blocks;
    };

    Chunk* chunks_ = nullptr;
    int32_t chunkCount_ = 0;
    int32_t chunkCapacity_ = 0;
    Block* freeLists_[blockSizeCount] = {};
};

} // namespace tumble
