// The broad-phase category and tree of a body's proxies: one category bit per body type, so that a query can visit
// only the subtrees that hold, say, kinematic bodies; and static bodies' shapes in a tree of their own.
#pragma once
#include <cstdint>

#include "tumble/body.h"
#include "tumble/broad_phase.h"

namespace tumble {

inline uint8_t ProxyCategory(BodyType type) {
    return static_cast<uint8_t>(1u << static_cast<uint32_t>(type));
}

/// The broad-phase tree of a body's proxies: static bodies' shapes have a tree of their own.
inline ProxyTree ProxyTreeOf(BodyType type) {
    return type == staticBody ? ProxyTree::fixed : ProxyTree::moving;
}

} // namespace tumble
