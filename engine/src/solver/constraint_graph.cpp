// See constraint_graph.h.
#include "constraint_graph.h"

#include <algorithm>

namespace tumble {

void ConstraintGraph::Reset(int32_t bodyCount) {
    m_bodyColours.assign(static_cast<std::size_t>(bodyCount), 0u);
    for (std::vector<int32_t>& colour : m_colours)
        colour.clear();
    m_overflow.clear();
}

int32_t ConstraintGraph::Add(int32_t constraintIndex, int32_t a, bool dynamicA, int32_t b, bool dynamicB) {
    static_assert(colorCount <= 32, "a body's colours are the bits of a uint32_t");
    constexpr uint32_t allColours = colorCount == 32 ? ~0u : (1u << colorCount) - 1u;
    constexpr uint32_t dynamicColours = (1u << dynamicColorCount) - 1u;
    const bool hasA = a >= 0 && dynamicA;
    const bool hasB = b >= 0 && dynamicB;
    if (hasA && hasB) {
        uint32_t& coloursA = m_bodyColours[static_cast<std::size_t>(a)];
        uint32_t& coloursB = m_bodyColours[static_cast<std::size_t>(b)];
        const uint32_t free = ~(coloursA | coloursB) & dynamicColours;
        if (free != 0) {
            // The lowest free colour.
            const int32_t c = __builtin_ctz(free);
            coloursA |= 1u << c;
            coloursB |= 1u << c;
            m_colours[c].push_back(constraintIndex);
            return c;
        }
    } else if (hasA || hasB) {
        uint32_t& colours = m_bodyColours[static_cast<std::size_t>(hasA ? a : b)];
        const uint32_t free = ~colours & allColours;
        if (free != 0) {
            // The highest free colour: these fit the gaps the two-body contacts leave.
            const int32_t c = 31 - __builtin_clz(free);
            colours |= 1u << c;
            m_colours[c].push_back(constraintIndex);
            return c;
        }
    }
    m_overflow.push_back(constraintIndex);
    return overflow;
}

} // namespace tumble
