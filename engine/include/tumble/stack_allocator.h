// The per-step arena (the Common module, Section 6.2): the solver's temporary arrays for one island or one
// time-of-impact event are taken from one buffer in last-in-first-out order, so that a step allocates
// nothing from the heap.
#pragma once

#include <cstdint>

#include "tumble/growable_stack.h"

namespace tumble {

/// A stack (LIFO) allocator over one buffer owned by the allocator. Allocations are 16-byte aligned and
/// must be freed in the reverse order of allocation. When the buffer is full, Allocate falls back to the
/// heap, still in LIFO order; GetMaxAllocation shows how big the buffer should have been.
/// Not thread-safe: each world owns its own.
class StackAllocator {
  public:
    /// The buffer size used when none is given (bytes).
    static constexpr int32_t defaultCapacity = 100 * 1024;
    /// The guaranteed alignment of every returned pointer (bytes).
    static constexpr int32_t alignment = 16;

    /// Reserves a buffer of capacity bytes (rounded up to a multiple of 16; negative is reported and
    /// treated as 0, which sends every allocation to the heap).
    explicit StackAllocator(int32_t capacity = defaultCapacity);
    /// Every allocation must have been freed: one still live is reported (and its heap memory released).
    ~StackAllocator();
    StackAllocator(const StackAllocator&) = delete;
    StackAllocator& operator=(const StackAllocator&) = delete;

    /// Returns size bytes, 16-byte aligned, on top of the stack. size == 0 is allowed (an empty array; it takes
    /// one 16-byte slot) and still needs its Free. size < 0 is reported and gives nullptr (nothing to free).
    void* Allocate(int32_t size);

    /// Frees p, which must be the most recent allocation not yet freed; anything else is reported and
    /// ignored. p == nullptr does nothing.
    void Free(void* p);

    /// The largest total that was live at once (bytes, rounded up to 16 per allocation, heap fallbacks
    /// included): the capacity that would have avoided the heap.
    int32_t GetMaxAllocation() const { return maxAllocation_; }
    /// The total live now (bytes, rounded up to 16 per allocation, heap fallbacks included).
    int32_t GetAllocation() const { return allocation_; }
    /// The buffer size (bytes).
    int32_t GetCapacity() const { return capacity_; }
    /// The number of allocations not yet freed.
    int32_t GetEntryCount() const { return entries_.GetCount(); }

  private:
    struct Entry {
        char* data;
        int32_t size;  // rounded up to the alignment
        bool usedHeap; // the buffer was full
    };

    char* buffer_ = nullptr;
    int32_t capacity_ = 0;
    int32_t index_ = 0; // bytes of the buffer in use
    int32_t allocation_ = 0;
    int32_t maxAllocation_ = 0;
    GrowableStack<Entry, 32> entries_;
};

} // namespace tumble
