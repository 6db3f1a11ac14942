// Application data on bodies, fixtures and joints, spelt both ways a Box2D program spells it: the book's
// (Box2D 2.2) `void*` (`bd.userData = this;`, `static_cast<Ball*>(body->GetUserData())`) and Box2D 2.4's struct
// with a `pointer` member (`bd.userData.pointer = reinterpret_cast<uintptr_t>(this)`,
// `body->GetUserData().pointer`). One value holds both: `pointer` is the address as an integer.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tumble {

/// What an application hangs on a body, fixture or joint. Converts from and to any object pointer.
struct UserData {
    /// The data as an integer (Box2D 2.4's spelling); 0 when unset.
    uintptr_t pointer = 0;

    UserData() = default;
    /// From a pointer (the book's `userData = this`; nullptr and NULL give 0).
    UserData(const void* p) : pointer(reinterpret_cast<uintptr_t>(p)) {} // NOLINT: implicit on purpose

    /// To any object pointer (the book's `static_cast<T*>(GetUserData())`).
    template <typename T>
    operator T*() const { // NOLINT: implicit on purpose
        return reinterpret_cast<T*>(pointer);
    }
    explicit operator bool() const { return pointer != 0; }

    friend bool operator==(const UserData& a, const UserData& b) { return a.pointer == b.pointer; }
    friend bool operator==(const UserData& a, std::nullptr_t) { return a.pointer == 0; }
    template <typename T>
    friend bool operator==(const UserData& a, T* p) {
        return a.pointer == reinterpret_cast<uintptr_t>(p);
    }
};

/// Box2D 2.4's three names for it.
using BodyUserData = UserData;
using FixtureUserData = UserData;
using JointUserData = UserData;

} // namespace tumble
