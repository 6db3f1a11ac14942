// The tick-driven timer and the world-unit helpers.
#include <tumble/kit/timer.h>
#include <tumble/kit/units.h>

#include <gtest/gtest.h>

using tumble::kit::Timer;

TEST(Timer, ReadsTheTicksAsMilliseconds) {
    Timer t;
    EXPECT_EQ(t.Time(), 0);
    t.Tick();
    EXPECT_EQ(t.Time(), 16); // 16.67 rounded down
    for (int i = 1; i < 60; ++i)
        t.Tick();
    EXPECT_EQ(t.Ticks(), 60);
    EXPECT_EQ(t.Time(), 1000);
    EXPECT_FLOAT_EQ(t.FrameTime(), 1000.0f / 60.0f);
}

TEST(Timer, ElapsedFiresEveryIntervalAndRestarts) {
    // The pool game's friction: every 100 ms, which is every 6 ticks at 1/60 s.
    Timer t;
    int last = 0;
    std::vector<int> fired;
    for (int i = 1; i <= 30; ++i) {
        t.Tick();
        if (t.Elapsed(last, 100)) fired.push_back(t.Ticks());
    }
    EXPECT_EQ(fired, (std::vector<int>{6, 12, 18, 24, 30}));
    EXPECT_EQ(last, 500);
}

TEST(Timer, LevelTimerStartsAndStops) {
    Timer t;
    for (int i = 0; i < 30; ++i)
        t.Tick();
    t.StartLevelTimer();
    EXPECT_TRUE(t.LevelTimerRunning());
    for (int i = 0; i < 60; ++i)
        t.Tick();
    EXPECT_EQ(t.LevelElapsed(), 1000);
    t.StopLevelTimer();
    for (int i = 0; i < 60; ++i)
        t.Tick();
    EXPECT_FALSE(t.LevelTimerRunning());
    EXPECT_EQ(t.LevelElapsed(), 1000) << "a stopped level timer keeps its value";
    t.Reset();
    EXPECT_EQ(t.Time(), 0);
    EXPECT_EQ(t.LevelElapsed(), 0);
}

TEST(Units, RenderWorldIsTenTimesPhysicsWorld) {
    using namespace tumble::kit;
    EXPECT_FLOAT_EQ(RW2PW(25.0f), 2.5f);
    EXPECT_FLOAT_EQ(PW2RW(2.5f), 25.0f);
    const tumble::Vec2 p = RW2PW(tumble::Vec2(1024.0f, 531.0f));
    EXPECT_FLOAT_EQ(p.x, 102.4f);
    EXPECT_FLOAT_EQ(p.y, 53.1f);
    const tumble::Vec2 q = PW2RW(p);
    EXPECT_FLOAT_EQ(q.x, 1024.0f);
    EXPECT_FLOAT_EQ(q.y, 531.0f);
    static_assert(RW2PW(10.0f) == 1.0f, "usable in constant expressions");
}
