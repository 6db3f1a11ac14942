// The constraint graph's colours (spec/solver.md "Data"): each colour holds contacts no two of which share a
// dynamic body, so a colour's contacts can be solved in SIMD lanes (and, later, on several threads) with no
// write conflicts. Static and kinematic bodies take no colour: contacts only read them. Contacts between two
// dynamic bodies fill the low colours first, contacts with one dynamic body the high ones (they need only one
// free bit, so they fit the gaps the others leave); what fits no colour goes to the overflow, solved scalar.
//
// The colours are assigned each step from the awake contacts, newest first, which keeps them deterministic;
// the assignment costs a load and a bit scan per body of a contact.
#pragma once

#include <cstdint>
#include <vector>

namespace tumble {

class ConstraintGraph {
  public:
    static constexpr int32_t colorCount = 24;
    /// Contacts between two dynamic bodies use colours [0, dynamicColorCount).
    static constexpr int32_t dynamicColorCount = colorCount - 4;
    static constexpr int32_t overflow = -1;

    /// Forgets the previous step's colours; bodyCount is the number of solver indices.
    void Reset(int32_t bodyCount);
    /// The colour of a constraint between solver indices a and b (-1 or a non-dynamic body: takes no bit), or
    /// overflow. Appends the constraint index to the colour's list.
    int32_t Add(int32_t constraintIndex, int32_t a, bool dynamicA, int32_t b, bool dynamicB);

    const std::vector<int32_t>& Colour(int32_t colour) const { return m_colours[colour]; }
    const std::vector<int32_t>& Overflow() const { return m_overflow; }

  private:
    // Per solver index, the colours that already hold the body (bit c for colour c): a contact's free colours are
    // one OR and one bit scan away.
    std::vector<uint32_t> m_bodyColours;
    std::vector<int32_t> m_colours[colorCount];
    std::vector<int32_t> m_overflow;
};

} // namespace tumble
