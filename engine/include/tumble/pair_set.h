// A set of unordered pairs of broad-phase proxy ids: the contact manager's "is there already a contact for this
// pair?" in one probe, where walking a body's contact list costs as many cache misses as the body has contacts
// (a ground, a drum wall or a hammer can have thousands).
#pragma once

#include <cstdint>
#include <vector>

namespace tumble {

class PairSet {
  public:
    /// The key of the pair {proxyA, proxyB}, the same in either order. Ids must be non-negative.
    static uint64_t Key(int32_t proxyA, int32_t proxyB) {
        const uint32_t a = static_cast<uint32_t>(proxyA < proxyB ? proxyA : proxyB);
        const uint32_t b = static_cast<uint32_t>(proxyA < proxyB ? proxyB : proxyA);
        return (static_cast<uint64_t>(a) << 32) | b;
    }

    bool Contains(uint64_t key) const;
    /// Adds a key (nothing when present); true when it was not there. Grows the table past half full, so the set
    /// allocates only when it holds more pairs than ever before.
    bool Insert(uint64_t key);
    /// Removes a key (nothing when absent).
    void Erase(uint64_t key);
    int32_t GetCount() const { return static_cast<int32_t>(m_count); }
    /// Removes every key, keeping the table's memory.
    void Clear();
    /// Makes room for count keys without growing on the way (a bulk insert).
    void Reserve(std::size_t count) {
        while (2 * count > m_slots.size())
            Grow();
    }
    /// Asks memory for the slot where key's probe starts (bulk inserts, which otherwise wait on every slot).
    void Prefetch(uint64_t key) const {
        if (!m_slots.empty()) __builtin_prefetch(&m_slots[Slot(key)]);
    }

  private:
    static constexpr uint64_t emptySlot = ~uint64_t{0}; // never a key: ids are below 2^31

    std::size_t Slot(uint64_t key) const {
        // Fibonacci hashing: proxy ids are small and dense, the multiply spreads them over the table.
        const uint64_t h = key * 0x9E3779B97F4A7C15ull;
        return static_cast<std::size_t>(h ^ (h >> 29)) & (m_slots.size() - 1);
    }
    void Grow();

    std::vector<uint64_t> m_slots; // open addressing with linear probing; size a power of two
    std::size_t m_count = 0;
};

} // namespace tumble
