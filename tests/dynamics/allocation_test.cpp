// No heap allocation in Step once the world has warmed up (STYLE.md point 6): counted by replacing the global
// operator new of this test program.
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "scenes.h"

namespace {
std::atomic<long> allocations{0};
} // namespace

void* operator new(std::size_t size) {
    allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
    allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete[](void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    std::free(p);
}

namespace tumble {
namespace {

TEST(Allocation, WarmStepAllocatesNothing) {
    World world(Vec2(0.0f, -10.0f));
    world.SetAllowSleeping(false);
    scenes::Ground(&world);
    scenes::Pyramid(&world, 8);
    // Bouncing balls keep making and breaking contacts; one is a bullet, for the time-of-impact path.
    for (int32_t i = 0; i < 10; ++i) {
        Body* ball = scenes::Ball(&world, Vec2(-15.0f + 1.5f * static_cast<float>(i), 4.0f), 0.3f, 1.0f, 0.9f);
        ball->SetBullet(i == 0);
    }
    struct Listener : ContactListener {
        int events = 0;
        void BeginContact(Contact*) override { ++events; }
        void EndContact(Contact*) override { ++events; }
    } listener;
    world.SetContactListener(&listener);
    scenes::Run(&world, 240);

    const long before = allocations.load();
    const int eventsBefore = listener.events;
    scenes::Run(&world, 120);
    EXPECT_EQ(allocations.load() - before, 0);
    EXPECT_GT(listener.events, eventsBefore); // contacts did come and go meanwhile
}

} // namespace
} // namespace tumble
