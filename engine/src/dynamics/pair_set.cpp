// Linear probing with backward-shift deletion (no tombstones, so lookups never slow down with churn).
#include "tumble/pair_set.h"

namespace tumble {

bool PairSet::Contains(uint64_t key) const {
    if (m_count == 0) return false;
    const std::size_t mask = m_slots.size() - 1;
    for (std::size_t i = Slot(key);; i = (i + 1) & mask) {
        const uint64_t slot = m_slots[i];
        if (slot == key) return true;
        if (slot == emptySlot) return false;
    }
}

bool PairSet::Insert(uint64_t key) {
    if (2 * (m_count + 1) > m_slots.size()) Grow();
    const std::size_t mask = m_slots.size() - 1;
    for (std::size_t i = Slot(key);; i = (i + 1) & mask) {
        if (m_slots[i] == key) return false;
        if (m_slots[i] == emptySlot) {
            m_slots[i] = key;
            ++m_count;
            return true;
        }
    }
}

void PairSet::Erase(uint64_t key) {
    if (m_count == 0) return;
    const std::size_t mask = m_slots.size() - 1;
    std::size_t i = Slot(key);
    while (m_slots[i] != key) {
        if (m_slots[i] == emptySlot) return;
        i = (i + 1) & mask;
    }
    // Shift later members of the probe run back into the hole, so every key stays reachable from its home slot.
    std::size_t hole = i;
    for (std::size_t j = (hole + 1) & mask; m_slots[j] != emptySlot; j = (j + 1) & mask) {
        const std::size_t home = Slot(m_slots[j]);
        // Move j into the hole unless its home lies cyclically in (hole, j].
        const bool homeInRange = hole <= j ? (hole < home && home <= j) : (hole < home || home <= j);
        if (homeInRange) continue;
        m_slots[hole] = m_slots[j];
        hole = j;
    }
    m_slots[hole] = emptySlot;
    --m_count;
}

void PairSet::Clear() {
    if (m_count == 0) return;
    m_slots.assign(m_slots.size(), emptySlot);
    m_count = 0;
}

void PairSet::Grow() {
    std::vector<uint64_t> old;
    old.swap(m_slots);
    m_slots.assign(old.empty() ? 64 : 2 * old.size(), emptySlot);
    m_count = 0;
    for (const uint64_t key : old) {
        if (key != emptySlot) Insert(key);
    }
}

} // namespace tumble
