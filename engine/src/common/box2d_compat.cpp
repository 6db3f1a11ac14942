// Box2D's b2Alloc / b2Free (box2d_compat.h): the C heap, with a refused negative size.
#include "tumble/box2d_compat.h"

#include <cstdlib>

#include "tumble/error.h"

namespace tumble {

void* Alloc(int32 size) {
    if (size < 0) {
        TUMBLE_ERROR("Alloc", "size %d must be >= 0; returns nullptr", static_cast<int>(size));
        return nullptr;
    }
    if (size == 0) return nullptr;
    return std::malloc(static_cast<std::size_t>(size));
}

void Free(void* memory) {
    std::free(memory);
}

} // namespace tumble
