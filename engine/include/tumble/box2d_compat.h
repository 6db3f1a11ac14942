// The names a Box2D 2.x program uses that are not engine concepts of their own: the scalar typedefs of the book's
// Table 6.2 and Box2D 2.4, the numeric limits, the version, the unused-parameter macro and the allocation hooks.
// With them, code written for Box2D 2.2 (the book) or 2.4 ports by the rule of docs/porting.md:
//   * `b2Name` -> `tumble::Name`, `b2_name` -> `tumble::name` (so `b2_epsilon` -> `tumble::epsilon`);
//   * `B2_NAME` macros -> `TUMBLE_NAME` (macros have no namespace);
//   * names Box2D leaves unprefixed (`int32`, `float32`, the joint types `e_revoluteJoint` ...) are in namespace
//     tumble too, and also in `tumble::unprefixed`, so that `using namespace tumble::unprefixed;` lets code keep
//     writing them bare without bringing in the rest of the engine's names.
// One header rather than one per name: these exist only so that old code compiles, and a reader looking for
// "why is there a float32" finds every such name here. tumble.h includes it.
#pragma once

#include <cfloat>
#include <cstdint>

#include "tumble/joint.h"
#include "tumble/math.h"
#include "tumble/settings.h"

namespace tumble {

// ---- Table 6.2's scalar types (Box2D 2.2 and 2.4's b2_types / b2_settings) ----
using int8 = std::int8_t;
using int16 = std::int16_t;
using int32 = std::int32_t;
using uint8 = std::uint8_t;
using uint16 = std::uint16_t;
using uint32 = std::uint32_t;
using int64 = std::int64_t;
using uint64 = std::uint64_t;
/// Box2D 2.2's float32 / float64; 2.4 writes float and double, which need no mapping.
using float32 = float;
using float64 = double;

// ---- Limits (b2_maxFloat, b2_epsilon; b2_huge and b2_lengthUnitsPerMeter are in settings.h) ----
/// The largest finite float.
inline constexpr float maxFloat = FLT_MAX;
/// The difference between 1 and the next float.
inline constexpr float epsilon = FLT_EPSILON;

/// The zero vector (b2Vec2_zero).
inline constexpr Vec2 Vec2_zero{0.0f, 0.0f};

/// The Box2D API level Tumble follows (b2_version): 2.4.1 names beside the book's 2.2 forms.
struct Version {
    int32 major;    ///< significant changes
    int32 minor;    ///< incremental changes
    int32 revision; ///< bug fixes
};
inline constexpr Version version{2, 4, 1};

/// Box2D's memory hooks (b2Alloc / b2Free): the C heap. A negative size is reported and gives nullptr; a size of
/// 0 gives nullptr too. The engine itself never calls these.
void* Alloc(int32 size);
/// Frees memory from Alloc; nullptr is ignored.
void Free(void* memory);

/// The names Box2D leaves without a prefix, for `using namespace tumble::unprefixed;`.
namespace unprefixed {
using tumble::e_distanceJoint;
using tumble::e_frictionJoint;
using tumble::e_gearJoint;
using tumble::e_motorJoint;
using tumble::e_mouseJoint;
using tumble::e_prismaticJoint;
using tumble::e_pulleyJoint;
using tumble::e_revoluteJoint;
using tumble::e_ropeJoint;
using tumble::e_unknownJoint;
using tumble::e_weldJoint;
using tumble::e_wheelJoint;
using tumble::float32;
using tumble::float64;
using tumble::int16;
using tumble::int32;
using tumble::int64;
using tumble::int8;
using tumble::uint16;
using tumble::uint32;
using tumble::uint64;
using tumble::uint8;
} // namespace unprefixed

} // namespace tumble

/// B2_NOT_USED: marks a parameter as deliberately unused.
#define TUMBLE_NOT_USED(x) ((void)(x))
