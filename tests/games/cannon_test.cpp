// Cannon Game scenarios (games.md section 4): the tower stands and the game is lost on time, rapid fire
// overheats and explodes the cannon, Enter restarts, the barrel keeps to [0, 45] degrees, every option runs,
// and a scripted player wins within 60 s.
#include "cannon_game.h"
#include "game_harness.h"

#include <cstdio>
#include <string>

using tumble::games::CannonGame;
using tumble::games::CannonInfo;
using tumble::kit::Key;
using tumble::testing::Harness;
using tumble::testing::RunProgram;
using tumble::testing::RunResult;

namespace {

RunResult Cannon(std::vector<std::string> args) {
    args.insert(args.begin(), "--headless");
    return RunProgram(CannonInfo(), args);
}

} // namespace

TEST(Cannon, TheTowerStandsBySelfAndTheGameIsLostOnTime) {
    const RunResult r = Cannon({"--ticks", "3610"});
    ASSERT_EQ(r.code, 0);
    EXPECT_EQ(r.Field("state"), "lost");
    EXPECT_EQ(r.Number("shots"), 0);
    EXPECT_EQ(r.Number("books"), 18);
    EXPECT_EQ(r.Number("books_standing"), 13) << "all but the five books of the bottom three layers";
    EXPECT_EQ(r.Field("exploded"), "false");
    EXPECT_NEAR(r.Number("seconds"), 60.0, 0.02);
    EXPECT_NEAR(r.Number("cannon_x"), 300.0, 1.0) << "the cannon sits still";
    EXPECT_EQ(r.Number("sounds", "lose"), 1);
    EXPECT_EQ(r.Number("sounds", "tick"), 60);
}

TEST(Cannon, RapidShotsOverheatAndExplodeTheCannon) {
    Harness h(CannonInfo());
    auto game = CannonInfo().create(*h.context);
    auto& cannon = static_cast<CannonGame&>(*game);
    for (int t = 0; t < 200; ++t)
        h.Tick(*game, t >= 10 && t < 100 && t % 15 == 10 ? std::initializer_list<Key>{Key::Space}
                                                         : std::initializer_list<Key>{});
    EXPECT_EQ(cannon.State(), "lost");
    EXPECT_TRUE(cannon.Objects().Exploded());
    EXPECT_EQ(cannon.Shots(), 5) << "the fifth shot 250 ms after the fourth takes it past 150 degrees";
    EXPECT_GE(cannon.MaxTemperature(), CannonGame::explodeTemperature);
    EXPECT_EQ(cannon.Objects().Physics().GetJointCount(), 0) << "the explosion destroys the three joints";
    // Enter restarts: a new tower, a cold cannon, the clock from zero.
    h.Tick(*game, {Key::Enter});
    EXPECT_EQ(cannon.State(), "playing");
    EXPECT_FALSE(cannon.Objects().Exploded());
    EXPECT_EQ(cannon.Shots(), 0);
    EXPECT_EQ(cannon.Temperature(), 0.0f);
    EXPECT_EQ(cannon.Objects().Physics().GetJointCount(), 3);
    EXPECT_LT(cannon.Seconds(), 0.1f);
}

TEST(Cannon, AtMostOneShotPer250Milliseconds) {
    Harness h(CannonInfo());
    auto game = CannonInfo().create(*h.context);
    auto& cannon = static_cast<CannonGame&>(*game);
    for (int t = 0; t < 30; ++t)
        h.Tick(*game, {Key::Space});
    EXPECT_EQ(cannon.Shots(), 2) << "ticks 0 and 15";
    EXPECT_EQ(h.sound.PlayCount("fire"), 2);
}

TEST(Cannon, TheBarrelKeepsWithinItsLimits) {
    Harness h(CannonInfo());
    auto game = CannonInfo().create(*h.context);
    auto& cannon = static_cast<CannonGame&>(*game);
    const float slop = 0.6f; // degrees: the joint's solve leaves a little
    auto check = [&](int ticks, Key key) {
        for (int t = 0; t < ticks; ++t) {
            h.Tick(*game, {key});
            const float degrees = cannon.Objects().BarrelAngle() * 180.0f / tumble::pi;
            ASSERT_GE(degrees, -slop);
            ASSERT_LE(degrees, 45.0f + slop);
        }
    };
    check(120, Key::Up);
    EXPECT_NEAR(cannon.Objects().BarrelAngle() * 180.0f / tumble::pi, 45.0f, 1.0f);
    check(30, Key::Space);
    check(150, Key::Down);
    EXPECT_NEAR(cannon.Objects().BarrelAngle() * 180.0f / tumble::pi, 0.0f, 1.0f);
}

TEST(Cannon, EveryOptionRunsSixHundredTicks) {
    for (const char* set : {"polygon_barrel=1", "ball_lifetime=2", "crush_explodes=1", "rocket_jump=1", "level=3"}) {
        const RunResult r =
            Cannon({"--ticks", "600", "--set", set, "--keys", "0-30:up,40:space,100:space,200:left,300:space"});
        EXPECT_EQ(r.code, 0) << set;
        EXPECT_NE(r.Field("state"), "") << set;
    }
    const RunResult lifetime = Cannon({"--ticks", "400", "--set", "ball_lifetime=2", "--keys", "10:space"});
    EXPECT_EQ(lifetime.Number("shots"), 1);
    const RunResult level = Cannon({"--ticks", "10", "--set", "level=3"});
    EXPECT_EQ(level.Number("books"), 18 + 9) << "a second tower of six layers";
    EXPECT_EQ(Cannon({"--set", "level=0"}).code, 2);
}

TEST(Cannon, DrivingOffTheLedgeAndFiringExplodesTheCannon) {
    Harness h(CannonInfo());
    auto game = CannonInfo().create(*h.context);
    auto& cannon = static_cast<CannonGame&>(*game);
    // Drive right (the motors stay on without holding the key): at 32 px/s the cannon leaves the ledge
    // (x = 512) after about 7 s, topples nose first onto the ground and ends on its front, barrel down.
    h.Tick(*game, {Key::Right});
    for (int t = 1; t < 660; ++t)
        h.Tick(*game);
    ASSERT_FALSE(cannon.Objects().Exploded());
    const tumble::games::CannonObject* mount = cannon.Objects().Part(tumble::games::CannonObject::Kind::Mount);
    EXPECT_GT(tumble::kit::PW2RW(mount->body->GetPosition().x), 512.0f) << "off the ledge";
    EXPECT_LT(cannon.Objects().MuzzlePoint().y, 0.0f) << "the barrel points into the ground";
    h.Tick(*game, {Key::Space});
    EXPECT_TRUE(cannon.Objects().Exploded());
    EXPECT_EQ(cannon.Shots(), 0) << "no shot is fired";
    EXPECT_EQ(cannon.Objects().Count(tumble::games::CannonObject::Kind::Ball), 0);
    EXPECT_EQ(cannon.Temperature(), 0.0f);
    EXPECT_EQ(cannon.Objects().Physics().GetJointCount(), 0);
    EXPECT_EQ(cannon.State(), "lost");
    EXPECT_EQ(h.sound.PlayCount("lose"), 1);
}

// The scripted player: holds the up arrow (the barrel at its 45-degree limit, where the creep of README's
// "Known" cannot lower it) and fires every `interval` ticks from tick `first`. The shots fly over the tower,
// come back off the right-hand wall and hammer the tower from above and behind. Heat: 50 degrees a shot
// cooling by 1/64 a tick settles at 50 / (1 - (63/64)^n) just after a shot, which stays under 150 degrees
// for n >= 26 ticks; at 76 ticks it peaks at 71 degrees.
std::string UpAndFireEvery(int first, int interval) {
    std::string keys = "0-3599:up";
    for (int t = first; t < 3600; t += interval)
        keys.append(",").append(std::to_string(t)).append(":space"); // (appends: g++ 12's -Wrestrict misfires on +)
    return keys;
}

TEST(Cannon, AScriptedPlayerKnocksTheTowerDownAndWinsWithin60Seconds) {
    const RunResult r = Cannon({"--ticks", "3600", "--keys", UpAndFireEvery(90, 76)});
    ASSERT_EQ(r.code, 0);
    EXPECT_EQ(r.Field("state"), "won");
    EXPECT_LT(r.Number("seconds"), 60.0);
    EXPECT_EQ(r.Field("exploded"), "false");
    EXPECT_EQ(r.Number("books_standing"), 0);
    EXPECT_LT(r.Number("max_temperature"), 100.0);
    EXPECT_EQ(r.Number("sounds", "win"), 1);
    std::printf("won in %g s with %g shots\n", r.Number("seconds"), r.Number("shots"));
}

TEST(Cannon, TheScriptedPlayerWinsFromMostStartingTicks) {
    // Where the last books come to rest is chaotic (one tick earlier or later and a pile against the wall may
    // keep a book 10 px above the quarter line), so the claim is about the script, not one replay: started
    // at any of five ticks it wins at least three times, and never overheats.
    int wins = 0;
    for (int first : {90, 100, 110, 120, 130}) {
        const RunResult r = Cannon({"--ticks", "3600", "--keys", UpAndFireEvery(first, 76)});
        ASSERT_EQ(r.code, 0);
        EXPECT_EQ(r.Field("exploded"), "false") << first;
        const bool won = r.Field("state") == "won";
        wins += won;
        if (won) {
            EXPECT_LT(r.Number("seconds"), 60.0);
        }
        std::printf("first shot at tick %d: %s in %g s, %g shots, %g books standing\n", first, r.Field("state").c_str(),
                    r.Number("seconds"), r.Number("shots"), r.Number("books_standing"));
    }
    EXPECT_GE(wins, 3);
}
