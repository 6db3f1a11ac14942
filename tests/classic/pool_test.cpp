// Chapter 3: the Pool End Game's table and rules with the constants of games.md section 1.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "error_capture.h"
#include "tumble/classic.h"

using namespace tumble;
using namespace tumble::classic;

namespace {
int CountSound(const std::vector<PoolEvent>& events, PoolSound sound) {
    int n = 0;
    for (const PoolEvent& e : events)
        n += e.sound == sound;
    return n;
}
} // namespace

TEST(ClassicPool, InitialLayoutAndAim) {
    PoolGame game;
    EXPECT_EQ(game.State(), PoolState::Initial);
    EXPECT_EQ(game.Cue().position, Vec2(295.0f, 265.5f));
    EXPECT_EQ(game.Eight().position, Vec2(750.0f, 265.5f));
    EXPECT_EQ(game.Cue().radius, 25.0f);
    EXPECT_EQ(game.Aim(), 0.0f);
    EXPECT_TRUE(game.ShowAim());
}

TEST(ClassicPool, StraightShotMovesEightBallAndBothStop) {
    PoolGame game;
    ASSERT_TRUE(game.Space());
    EXPECT_EQ(game.State(), PoolState::BallsMoving);
    game.Step();
    EXPECT_EQ(CountSound(game.Events(), PoolSound::Cue), 1);
    // 40 px per 20 ms for 1000/60 ms: 33.33 px in the first tick.
    EXPECT_NEAR(game.Cue().position.x, 295.0f + 40.0f * (1000.0f / 60.0f) / 20.0f, 1e-3f);
    bool clicked = false;
    while (!clicked && game.Tick() < 100) {
        game.Step();
        clicked = CountSound(game.Events(), PoolSound::BallClick) > 0;
    }
    ASSERT_TRUE(clicked);
    // Head-on and elastic: the cue ball stops dead and the eight ball takes its velocity.
    EXPECT_NEAR(game.Cue().velocity.Length(), 0.0f, 1e-3f);
    EXPECT_GT(game.Eight().velocity.x, 30.0f);
    EXPECT_NEAR(game.Eight().velocity.y, 0.0f, 1e-4f);
    EXPECT_GT(game.Eight().position.x, 750.0f);
    while (game.State() == PoolState::BallsMoving && game.Tick() < 3600)
        game.Step();
    EXPECT_EQ(game.State(), PoolState::SettingUpShot);
    EXPECT_TRUE(game.Table().AllAtRest());
    EXPECT_FALSE(game.Cue().inPocket || game.Eight().inPocket);
    EXPECT_EQ(game.Cue().velocity, Vec2(0.0f, 0.0f));
    EXPECT_EQ(game.Eight().velocity, Vec2(0.0f, 0.0f));
    // Re-aimed from the cue ball at the eight ball.
    const Vec2 d = game.Eight().position - game.Cue().position;
    EXPECT_NEAR(game.Aim(), std::atan2(d.y, d.x), 1e-6f);
}

TEST(ClassicPool, FrictionEverySixTicksAndRest) {
    PoolTable table;
    table.AddBall({500.0f, 265.5f});
    table.SetVelocity(0, {2.0f, 0.0f});
    std::vector<PoolEvent> events;
    for (int t = 0; t < 5; ++t)
        table.Step(1000.0f / 60.0f, events);
    EXPECT_EQ(table.GetBall(0).velocity.x, 2.0f);
    table.Step(1000.0f / 60.0f, events); // 100 ms
    EXPECT_NEAR(table.GetBall(0).velocity.x, 1.9f, 1e-6f);
    // 2 * 0.95^n < 1 first at n = 14, i.e. tick 84.
    int ticks = 6;
    while (!table.AllAtRest())
        table.Step(1000.0f / 60.0f, events), ++ticks;
    EXPECT_EQ(ticks, 84);
    EXPECT_TRUE(events.empty());
}

TEST(ClassicPool, RailsReflectWithRestitution) {
    PoolTable table;
    table.AddBall({120.0f, 265.5f});
    table.SetVelocity(0, {-24.0f, 6.0f}); // 20 px and 5 px per tick
    std::vector<PoolEvent> events;
    table.Step(1000.0f / 60.0f, events); // x 100: inside
    EXPECT_TRUE(events.empty());
    table.Step(1000.0f / 60.0f, events); // x 80 < 98: restored to 100, vx reversed and scaled
    ASSERT_EQ(CountSound(events, PoolSound::Thump), 1);
    const PoolBall& b = table.GetBall(0);
    EXPECT_NEAR(b.position.x, 100.0f, 1e-4f);
    EXPECT_NEAR(b.position.y, 275.5f, 1e-4f);
    EXPECT_NEAR(b.velocity.x, 18.0f, 1e-5f);
    EXPECT_NEAR(b.velocity.y, 6.0f, 1e-5f);
    // The long rail, from below.
    PoolTable t2;
    t2.AddBall({600.0f, 100.0f});
    t2.SetVelocity(0, {0.0f, -20.0f});
    events.clear();
    t2.Step(1000.0f / 60.0f, events);
    EXPECT_EQ(CountSound(events, PoolSound::Thump), 1);
    EXPECT_NEAR(t2.GetBall(0).velocity.y, 15.0f, 1e-5f);
    EXPECT_EQ(t2.GetBall(0).position.y, 100.0f);
}

TEST(ClassicPool, PocketsCornerAndSide) {
    struct Shot {
        Vec2 from, velocity;
    };
    const Shot shots[] = {{{130.0f, 120.0f}, {-12.0f, -12.0f}}, // bottom-left corner
                          {{894.0f, 411.0f}, {12.0f, 12.0f}},   // top-right corner
                          {{512.0f, 120.0f}, {0.0f, -20.0f}},   // bottom side pocket
                          {{515.0f, 400.0f}, {0.0f, 20.0f}}};   // top side pocket
    for (const Shot& s : shots) {
        PoolTable table;
        table.AddBall(s.from);
        table.SetVelocity(0, s.velocity);
        std::vector<PoolEvent> events;
        for (int t = 0; t < 60 && !table.GetBall(0).inPocket; ++t)
            table.Step(1000.0f / 60.0f, events);
        EXPECT_TRUE(table.GetBall(0).inPocket) << s.from.x << ", " << s.from.y;
        EXPECT_EQ(CountSound(events, PoolSound::Pocket), 1);
        EXPECT_TRUE(table.AllAtRest());
        EXPECT_EQ(table.GetBall(0).velocity, Vec2(0.0f, 0.0f));
    }
}

TEST(ClassicPool, SinkingTheEightWinsAndTheCueLoses) {
    // Line up the eight ball with the bottom-right corner pocket (along y = 1016 - x, which crosses into the
    // pocket zone x > 921, y < 95 without touching a rail first) and shoot straight through it.
    PoolGame game;
    game.Table().SetPosition(eightBall, {850.0f, 166.0f});
    game.Table().SetPosition(cueBall, {650.0f, 366.0f});
    game.SetAim(-0.25f * pi);
    ASSERT_TRUE(game.Shoot());
    while (game.State() == PoolState::BallsMoving && game.Tick() < 3600)
        game.Step();
    EXPECT_EQ(game.State(), PoolState::Won);
    EXPECT_TRUE(game.Eight().inPocket);
    // Space restarts only once every ball has stopped.
    while (!game.Table().AllAtRest()) {
        EXPECT_FALSE(game.Space());
        game.Step();
    }
    EXPECT_TRUE(game.Space());
    EXPECT_EQ(game.State(), PoolState::Initial);
    EXPECT_FALSE(game.Eight().inPocket);

    // The cue ball straight into a pocket with the eight ball out of the way: Lost.
    game.Table().SetPosition(cueBall, {300.0f, 292.0f}); // on y = x - 8, through the bottom-left pocket zone
    game.SetAim(-0.75f * pi);
    game.Shoot();
    while (game.State() == PoolState::BallsMoving && game.Tick() < 3600)
        game.Step();
    EXPECT_EQ(game.State(), PoolState::Lost);
    EXPECT_TRUE(game.Cue().inPocket);
}

TEST(ClassicPool, KeysByState) {
    PoolGame game;
    EXPECT_TRUE(game.CueBallUp());
    EXPECT_EQ(game.Cue().position.y, 267.5f);
    EXPECT_NEAR(game.Aim(), std::atan2(-2.0f, 455.0f), 1e-6f); // re-aimed at the eight ball
    for (int i = 0; i < 200; ++i)
        game.CueBallUp();
    EXPECT_EQ(game.Cue().position.y, 531.0f - 90.0f); // kept inside the rails
    const float aim = game.Aim();
    EXPECT_TRUE(game.AimLeft());
    EXPECT_NEAR(game.Aim(), aim + 0.01f, 1e-6f);
    EXPECT_TRUE(game.AimRight());
    EXPECT_TRUE(game.AimRight());
    EXPECT_NEAR(game.Aim(), aim - 0.01f, 1e-6f);
    game.Shoot();
    EXPECT_FALSE(game.ShowAim());
    EXPECT_FALSE(game.AimLeft());
    EXPECT_FALSE(game.CueBallDown());
    EXPECT_FALSE(game.Space()); // no shooting while balls move
    while (game.State() == PoolState::BallsMoving)
        game.Step();
    ASSERT_EQ(game.State(), PoolState::SettingUpShot);
    EXPECT_FALSE(game.CueBallDown()); // the baseline is for the first shot only
    EXPECT_TRUE(game.AimLeft());
}

TEST(ClassicPool, AimAssistMatchesTheShot) {
    for (float aim : {0.0f, 0.05f, -0.04f, 3.0f}) {
        PoolGame game;
        game.SetAim(aim);
        const AimPrediction p = game.PredictShot();
        game.Shoot();
        bool found = false;
        while (!found && game.State() == PoolState::BallsMoving) {
            game.Step();
            const PoolTable::Contact& c = game.Table().LastContact();
            if (!c.hit) continue;
            found = true;
            ASSERT_TRUE(p.hit) << aim;
            EXPECT_NEAR(Distance(c.positionA, p.cueContact), 0.0f, 1e-3f);
            EXPECT_NEAR(Distance(p.cueContact, p.eightContact), 50.0f, 1e-2f);
            Vec2 out = game.Eight().velocity;
            out.Normalize();
            EXPECT_NEAR(Dot(out, p.eightDirection), 1.0f, 1e-4f);
        }
        EXPECT_EQ(found, p.hit) << aim;
    }
    PoolGame straight;
    const AimPrediction s = straight.PredictShot();
    ASSERT_TRUE(s.hit);
    EXPECT_NEAR(s.cueContact.x, 700.0f, 1e-3f);
    EXPECT_NEAR(s.eightDirection.x, 1.0f, 1e-6f);
    EXPECT_EQ(s.railHits, 0);
    // Straight away from the eight ball: it comes back off the left rail.
    const AimPrediction back = straight.PredictShot(pi);
    ASSERT_TRUE(back.hit);
    EXPECT_EQ(back.railHits, 1);
}

TEST(ClassicPool, InelasticBalls) {
    PoolSettings settings;
    settings.ballRestitution = 0.5f;
    PoolGame game(settings);
    game.Shoot();
    while (CountSound(game.Events(), PoolSound::BallClick) == 0)
        game.Step();
    // Head-on with e = 0.5: the cue ball keeps a quarter of the speed and the eight ball gets three quarters.
    EXPECT_NEAR(game.Cue().velocity.x / game.Eight().velocity.x, 1.0f / 3.0f, 1e-4f);
}

TEST(ClassicPool, BadInputSurvives) {
    tumble::testing::ErrorCapture errors;
    PoolGame game;
    game.Table().SetVelocity(cueBall, {NAN, 1.0f});
    game.Table().SetPosition(7, {1.0f, 1.0f});
    game.SetAim(INFINITY);
    EXPECT_EQ(game.Aim(), 0.0f);
    EXPECT_FALSE(game.PredictShot(NAN).hit);
    std::vector<PoolEvent> events;
    game.Table().Step(NAN, events);
    EXPECT_EQ(game.Table().GetBall(3).position, Vec2(0.0f, 0.0f));
    EXPECT_EQ(errors.Count(), 6u);
    game.Step();
    EXPECT_TRUE(game.Cue().position.IsValid() && game.Cue().velocity.IsValid());
    EXPECT_EQ(game.State(), PoolState::Initial);
}
