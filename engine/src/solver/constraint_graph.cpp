// See constraint_graph.h.
#include "constraint_graph.h"

#include <algorithm>

namespace tumble {

void ConstraintGraph::Reset(int32_t bodyCount) {
    m_words = (bodyCount + 63) / 64;
    m_bits.assign(static_cast<std::size_t>(colorCount * m_words), 0u);
    for (std::vector<int32_t>& colour : m_colours)
        colour.clear();
    m_overflow.clear();
}

int32_t ConstraintGraph::Add(int32_t constraintIndex, int32_t a, bool dynamicA, int32_t b, bool dynamicB) {
    const bool hasA = a >= 0 && dynamicA;
    const bool hasB = b >= 0 && dynamicB;
    if (hasA && hasB) {
        for (int32_t c = 0; c < dynamicColorCount; ++c) {
            if (IsSet(c, a) || IsSet(c, b)) continue;
            Set(c, a);
            Set(c, b);
            m_colours[c].push_back(constraintIndex);
            return c;
        }
    } else if (hasA || hasB) {
        const int32_t index = hasA ? a : b;
        for (int32_t c = colorCount - 1; c >= 0; --c) {
            if (IsSet(c, index)) continue;
            Set(c, index);
            m_colours[c].push_back(constraintIndex);
            return c;
        }
    }
    m_overflow.push_back(constraintIndex);
    return overflow;
}

} // namespace tumble
