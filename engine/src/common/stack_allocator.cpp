#include "tumble/stack_allocator.h"

#include <cstddef>
#include <new>

#include "tumble/error.h"

namespace tumble {

namespace {

constexpr std::align_val_t align{static_cast<std::size_t>(StackAllocator::alignment)};

// Rounds up to the alignment so that the next allocation stays aligned; caps near INT32_MAX instead of
// overflowing (such a request cannot fit in the buffer anyway).
int32_t RoundUp(int32_t size) {
    constexpr int32_t mask = StackAllocator::alignment - 1;
    if (size > INT32_MAX - mask) return INT32_MAX & ~mask;
    return (size + mask) & ~mask;
}

} // namespace

StackAllocator::StackAllocator(int32_t capacity) {
    if (capacity < 0) {
        TUMBLE_ERROR("StackAllocator::StackAllocator", "capacity %d must not be negative", capacity);
        capacity = 0;
    }
    capacity = RoundUp(capacity);
    if (capacity > 0) {
        buffer_ = static_cast<char*>(::operator new(static_cast<std::size_t>(capacity), align, std::nothrow));
        if (buffer_ == nullptr) {
            TUMBLE_ERROR("StackAllocator::StackAllocator", "out of memory for a %d-byte buffer", capacity);
            capacity = 0;
        }
    }
    capacity_ = capacity;
}

StackAllocator::~StackAllocator() {
    if (!entries_.IsEmpty()) {
        TUMBLE_ERROR("StackAllocator::~StackAllocator", "%d allocation(s) of %d bytes still live", entries_.GetCount(),
                     allocation_);
        while (!entries_.IsEmpty()) {
            const Entry entry = entries_.Pop();
            if (entry.usedHeap) ::operator delete(entry.data, align);
        }
    }
    if (buffer_ != nullptr) ::operator delete(buffer_, align);
}

void* StackAllocator::Allocate(int32_t size) {
    if (size < 0) {
        TUMBLE_ERROR("StackAllocator::Allocate", "size %d must not be negative", size);
        return nullptr;
    }
    Entry entry;
    // A zero-byte request still takes one aligned slot, so that every live allocation has its own address
    // and the LIFO check in Free cannot confuse two of them.
    entry.size = RoundUp(size > 0 ? size : 1);
    if (entry.size <= capacity_ - index_) {
        entry.data = buffer_ + index_;
        entry.usedHeap = false;
    } else {
        // The buffer is full: fall back to the heap (still LIFO) so the step goes on; GetMaxAllocation
        // tells the owner to grow the buffer.
        entry.data = static_cast<char*>(::operator new(static_cast<std::size_t>(entry.size), align, std::nothrow));
        entry.usedHeap = true;
        if (entry.data == nullptr) {
            TUMBLE_ERROR("StackAllocator::Allocate", "out of memory for %d bytes", size);
            return nullptr;
        }
    }
    if (!entries_.Push(entry)) {
        if (entry.usedHeap) ::operator delete(entry.data, align);
        TUMBLE_ERROR("StackAllocator::Allocate", "out of memory for the entry stack");
        return nullptr;
    }
    if (!entry.usedHeap) index_ += entry.size;
    allocation_ = entry.size > INT32_MAX - allocation_ ? INT32_MAX : allocation_ + entry.size;
    if (allocation_ > maxAllocation_) maxAllocation_ = allocation_;
    return entry.data;
}

void StackAllocator::Free(void* p) {
    if (p == nullptr) return;
    if (entries_.IsEmpty()) {
        TUMBLE_ERROR("StackAllocator::Free", "%p freed but nothing is allocated", p);
        return;
    }
    const Entry& top = entries_.Top();
    if (p != top.data) {
        TUMBLE_ERROR("StackAllocator::Free", "%p is not the most recent allocation %p (free in LIFO order)", p,
                     static_cast<void*>(top.data));
        return;
    }
    const Entry entry = entries_.Pop();
    if (entry.usedHeap) {
        ::operator delete(entry.data, align);
    } else {
        index_ -= entry.size;
    }
    allocation_ -= entry.size;
}

} // namespace tumble
