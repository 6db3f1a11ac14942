// A stack that lives in place (no heap) up to N elements and moves to the heap only beyond that.
// Tree queries, the time-of-impact loop and the stack allocator's bookkeeping use it so that they normally
// allocate nothing.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <type_traits>

#include "tumble/error.h"

namespace tumble {

template <typename T, int32_t N>
class GrowableStack {
    static_assert(std::is_trivially_copyable_v<T>, "GrowableStack copies its elements with memcpy");
    static_assert(N > 0, "GrowableStack needs room for at least one element in place");

  public:
    GrowableStack() = default;
    ~GrowableStack() {
        if (stack_ != array_) std::free(stack_);
    }
    GrowableStack(const GrowableStack&) = delete;
    GrowableStack& operator=(const GrowableStack&) = delete;

    /// Pushes element; doubles the capacity (on the heap) when full. If the heap is exhausted the element
    /// is dropped and Push returns false, leaving the stack as it was.
    bool Push(const T& element) {
        if (count_ == capacity_) {
            // element may live in the storage about to be freed (e.g. Push(Top())): copy it first.
            const T copy = element;
            const int32_t newCapacity = capacity_ * 2;
            T* grown = static_cast<T*>(std::malloc(sizeof(T) * static_cast<std::size_t>(newCapacity)));
            if (grown == nullptr) return false;
            std::memcpy(static_cast<void*>(grown), stack_, sizeof(T) * static_cast<std::size_t>(count_));
            if (stack_ != array_) std::free(stack_);
            stack_ = grown;
            capacity_ = newCapacity;
            stack_[count_++] = copy;
            return true;
        }
        stack_[count_++] = element;
        return true;
    }

    /// Removes and returns the top element. The stack must not be empty (checked in debug builds).
    T Pop() {
        TUMBLE_ASSERT(count_ > 0);
        return stack_[--count_];
    }

    /// The top element, left in place. The stack must not be empty (checked in debug builds).
    const T& Top() const {
        TUMBLE_ASSERT(count_ > 0);
        return stack_[count_ - 1];
    }

    int32_t GetCount() const { return count_; }
    bool IsEmpty() const { return count_ == 0; }
    /// Elements that fit before the next heap growth.
    int32_t GetCapacity() const { return capacity_; }

  private:
    T array_[static_cast<std::size_t>(N)];
    T* stack_ = array_;
    int32_t count_ = 0;
    int32_t capacity_ = N;
};

} // namespace tumble
