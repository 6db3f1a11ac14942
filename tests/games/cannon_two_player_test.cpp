// The Cannon Game's two_player option (Exercise 7.5): two cannons across a wall of books, each with its own
// keys, heat and collision group; a hit is a ball touching the other cannon (once per ball); ten hits win, an
// explosion loses, and after 180 s the one with more hits wins (a tie is a draw).
#include "cannon_game.h"
#include "game_harness.h"

#include <cstdio>
#include <string>

using tumble::games::CannonGame;
using tumble::games::CannonInfo;
using tumble::games::CannonObject;
using tumble::kit::Key;
using tumble::testing::Harness;
using tumble::testing::RunProgram;
using tumble::testing::RunResult;

namespace {

constexpr int left = CannonGame::left, right = CannonGame::right;

RunResult TwoPlayers(std::vector<std::string> args) {
    args.insert(args.begin(), {"--headless", "--set", "two_player=1"});
    return RunProgram(CannonInfo(), args);
}

float Degrees(const CannonGame& game, int player) {
    return game.Objects().BarrelAngle(player) * 180.0f / tumble::pi;
}

// The left player raises the barrel by `presses` x 0.01 rad, then fires every `interval` ticks from tick 100,
// tapping W after every second shot against the barrel's creep (README); the right player does nothing.
std::string LeftPlayerScript(int presses, int interval, int ticks) {
    // Appends rather than +: g++ 12 at -O3 misreports -Wrestrict on chains of string +.
    std::string keys = "0-";
    keys.append(std::to_string(presses - 1)).append(":w");
    int shots = 0;
    for (int t = 100; t < ticks; t += interval) {
        keys.append(",").append(std::to_string(t)).append(":f");
        if (++shots % 2 == 0) keys.append(",").append(std::to_string(t + 5)).append(":w");
    }
    return keys;
}

} // namespace

TEST(CannonTwoPlayer, RunsSixHundredTicksWithTwoCannonsAndAWall) {
    const RunResult r = TwoPlayers({"--ticks", "600"});
    ASSERT_EQ(r.code, 0);
    EXPECT_EQ(r.Field("state"), "playing");
    EXPECT_EQ(r.Field("winner"), "none");
    EXPECT_EQ(r.Number("books"), 2 * CannonGame::wallLayers) << "the wall, no tower";
    EXPECT_EQ(r.Number("hits_left"), 0);
    EXPECT_EQ(r.Number("hits_right"), 0);
    EXPECT_EQ(r.Number("shots"), 0);
    EXPECT_EQ(r.Field("exploded"), "false");
    EXPECT_NEAR(r.Number("cannon_x_left"), 150.0, 2.0) << "both cannons stand still on their platforms";
    EXPECT_NEAR(r.Number("cannon_x_right"), 1024.0 - 150.0, 2.0);
    EXPECT_NEAR(r.Number("cannon_x"), r.Number("cannon_x_right"), 1e-3) << "the arrow-key player's";
    EXPECT_NEAR(r.Number("barrel_angle_left"), 0.0, 0.6);
    EXPECT_NEAR(r.Number("barrel_angle_right"), 0.0, 0.6);
}

TEST(CannonTwoPlayer, EachCannonHasItsOwnGroupAndFacing) {
    Harness h(CannonInfo(), {{"two_player", "1"}});
    auto game = CannonInfo().create(*h.context);
    auto& cannon = static_cast<CannonGame&>(*game);
    ASSERT_EQ(cannon.Objects().CannonCount(), 2);
    EXPECT_EQ(cannon.Objects().Setup(left).facing, 1.0f) << "the left cannon fires to the right";
    EXPECT_EQ(cannon.Objects().Setup(right).facing, -1.0f) << "its mirror image";
    EXPECT_EQ(cannon.Objects().Physics().GetJointCount(), 6);
    int parts[2] = {0, 0};
    for (const CannonObject& o : cannon.Objects().Objects()) {
        if (o.kind == CannonObject::Kind::Book) continue;
        ASSERT_TRUE(o.owner == left || o.owner == right);
        ++parts[o.owner];
        const int16_t group = o.body->GetFixtureList()->GetFilterData().groupIndex;
        EXPECT_EQ(group, o.owner == left ? -42 : -43) << "negative and different: a cannon's parts never collide "
                                                         "with each other, but do with the other cannon's";
    }
    EXPECT_EQ(parts[left], 4);
    EXPECT_EQ(parts[right], 4);
}

TEST(CannonTwoPlayer, TheLettersWorkTheLeftCannonAndTheArrowsTheRight) {
    Harness h(CannonInfo(), {{"two_player", "1"}});
    auto game = CannonInfo().create(*h.context);
    auto& cannon = static_cast<CannonGame&>(*game);
    for (int t = 0; t < 20; ++t)
        h.Tick(*game, {Key::W});
    EXPECT_NEAR(Degrees(cannon, left), 20 * 0.573, 0.6) << "W raises the left barrel";
    EXPECT_NEAR(Degrees(cannon, right), 0.0, 0.6);
    for (int t = 0; t < 10; ++t)
        h.Tick(*game, {Key::Up});
    EXPECT_NEAR(Degrees(cannon, right), 10 * 0.573, 0.6) << "the up arrow raises the right barrel (turning clockwise)";
    for (int t = 0; t < 5; ++t)
        h.Tick(*game, {Key::S});
    EXPECT_NEAR(Degrees(cannon, left), 15 * 0.573, 0.6) << "S lowers it";

    h.Tick(*game, {Key::F});
    EXPECT_EQ(cannon.Player(left).shots, 1) << "F fires the left cannon";
    EXPECT_EQ(cannon.Player(right).shots, 0);
    EXPECT_EQ(h.sound.PlayCount("fire"), 1);
    EXPECT_GT(cannon.Temperature(left), 45.0f);
    EXPECT_EQ(cannon.Temperature(right), 0.0f) << "each cannon has its own heat";
    const CannonObject* ball = cannon.Objects().Part(CannonObject::Kind::Ball);
    ASSERT_NE(ball, nullptr);
    EXPECT_EQ(ball->owner, left);
    EXPECT_GT(ball->body->GetLinearVelocity().x, 40.0f) << "m/s, to the right";
    h.Tick(*game, {Key::Space});
    EXPECT_EQ(cannon.Player(right).shots, 1) << "Space fires the right cannon";
    EXPECT_LT(cannon.Objects().Part(CannonObject::Kind::Ball, 1)->body->GetLinearVelocity().x, -40.0f);

    // Driving: D right, A left, Q stops the left cannon; the arrows drive the right one.
    const float x0 = cannon.Objects().CannonPosition(left).x, r0 = cannon.Objects().CannonPosition(right).x;
    h.Tick(*game, {Key::D, Key::Left});
    for (int t = 0; t < 120; ++t)
        h.Tick(*game);
    const float x1 = cannon.Objects().CannonPosition(left).x, r1 = cannon.Objects().CannonPosition(right).x;
    EXPECT_GT(x1 - x0, 20.0f) << "px in 2 s, starting up to 2 rad/s on 16 px wheels (32 px/s)";
    EXPECT_LT(r1 - r0, -20.0f);
    // Stopping is the one-player game's Backspace: motors at speed 0 and off, so the cannon rolls on freely.
    h.Tick(*game, {Key::Q});
    EXPECT_FALSE(cannon.Objects().GetCannon(left).wheelJoints[0]->IsMotorEnabled()) << "Q stops the left cannon";
    EXPECT_TRUE(cannon.Objects().GetCannon(right).wheelJoints[0]->IsMotorEnabled());
    h.Tick(*game, {Key::Backspace});
    EXPECT_FALSE(cannon.Objects().GetCannon(right).wheelJoints[1]->IsMotorEnabled()) << "Backspace the right one";
    h.Tick(*game, {Key::A});
    EXPECT_EQ(cannon.Objects().GetCannon(left).wheelJoints[1]->GetMotorSpeed(), 2.0f) << "A drives left";
    for (int t = 0; t < 180; ++t)
        h.Tick(*game);
    EXPECT_LT(cannon.Objects().GetCannon(left).mount->body->GetLinearVelocity().x, -1.0f) << "m/s, turned round";
    EXPECT_FALSE(cannon.Objects().GetCannon(right).wheelJoints[0]->IsMotorEnabled());
}

TEST(CannonTwoPlayer, AScriptedLeftPlayerScoresTenHitsAndWins) {
    // Over the wall at about 41 degrees: the balls land on the right platform or come back off the right-hand
    // wall into the cannon. Each ball counts once.
    const RunResult r = TwoPlayers({"--ticks", "3600", "--keys", LeftPlayerScript(72, 40, 3600)});
    ASSERT_EQ(r.code, 0);
    EXPECT_EQ(r.Field("state"), "won");
    EXPECT_EQ(r.Field("winner"), "left");
    EXPECT_EQ(r.Number("hits_left"), CannonGame::hitsToWin);
    EXPECT_EQ(r.Number("hits_right"), 0);
    EXPECT_EQ(r.Number("shots_right"), 0);
    EXPECT_LE(r.Number("hits_left"), r.Number("shots_left")) << "one hit per ball at most";
    EXPECT_EQ(r.Field("exploded"), "false");
    EXPECT_LT(r.Number("seconds"), 60.0);
    EXPECT_EQ(r.Number("sounds", "win"), 1);
    EXPECT_GE(r.Number("sounds", "clang"), 10) << "a clang for each hit";
    std::printf("left player: %g hits from %g shots in %g s\n", r.Number("hits_left"), r.Number("shots_left"),
                r.Number("seconds"));
}

TEST(CannonTwoPlayer, HitsAreCountedTickByTickAndEnterRestarts) {
    Harness h(CannonInfo(), {{"two_player", "1"}});
    auto game = CannonInfo().create(*h.context);
    auto& cannon = static_cast<CannonGame&>(*game);
    tumble::kit::KeyScript script;
    std::string error;
    ASSERT_TRUE(script.Parse(LeftPlayerScript(72, 40, 3600), error)) << error;
    int lastHits = 0, tick = 0;
    for (; tick < 3600 && cannon.GetPhase() == CannonGame::Phase::Playing; ++tick) {
        h.sound.BeginFrame();
        for (Key k : script.PressesAt(tick))
            game->KeyPressed(k);
        game->Update();
        h.timer.Tick();
        const int hits = cannon.Player(left).hits;
        ASSERT_GE(hits, lastHits) << "hits never go back";
        ASSERT_LE(hits, cannon.Player(left).shots);
        lastHits = hits;
    }
    EXPECT_EQ(cannon.State(), "won");
    EXPECT_EQ(cannon.Winner(), left);
    EXPECT_EQ(cannon.Player(left).hits, CannonGame::hitsToWin) << "the game ends at the tenth hit";
    int scored = 0;
    for (const CannonObject& o : cannon.Objects().Objects())
        scored += o.kind == CannonObject::Kind::Ball && o.scored;
    EXPECT_EQ(scored, CannonGame::hitsToWin) << "the balls that scored are marked";
    const float seconds = cannon.Seconds();
    for (int t = 0; t < 60; ++t)
        h.Tick(*game, {Key::F});
    EXPECT_EQ(cannon.Player(left).hits, CannonGame::hitsToWin) << "no more hits or shots after the end";
    EXPECT_EQ(cannon.Seconds(), seconds) << "the clock stopped";
    h.Tick(*game, {Key::Enter});
    EXPECT_EQ(cannon.State(), "playing");
    EXPECT_EQ(cannon.Player(left).hits, 0);
    EXPECT_EQ(cannon.Player(left).shots, 0);
    EXPECT_EQ(cannon.Winner(), -1);
    EXPECT_EQ(cannon.Objects().CannonCount(), 2);
}

TEST(CannonTwoPlayer, AnExplodedCannonLosesTheGame) {
    // Five shots 250 ms apart overheat the left cannon, as in the one-player game.
    const RunResult r = TwoPlayers({"--ticks", "200", "--keys", "10:f,25:f,40:f,55:f,70:f"});
    ASSERT_EQ(r.code, 0);
    EXPECT_EQ(r.Field("exploded_left"), "true");
    EXPECT_EQ(r.Field("exploded_right"), "false");
    EXPECT_EQ(r.Field("exploded"), "true");
    EXPECT_EQ(r.Field("state"), "won");
    EXPECT_EQ(r.Field("winner"), "right");
    EXPECT_GE(r.Number("max_temperature_left"), CannonGame::explodeTemperature);
    EXPECT_EQ(r.Number("max_temperature_right"), 0.0);
}

TEST(CannonTwoPlayer, NoHitsInThreeMinutesIsADraw) {
    const RunResult r = TwoPlayers({"--ticks", std::to_string(60 * CannonGame::twoPlayerSeconds + 10)});
    ASSERT_EQ(r.code, 0);
    EXPECT_EQ(r.Field("state"), "draw");
    EXPECT_EQ(r.Field("winner"), "none");
    EXPECT_NEAR(r.Number("seconds"), CannonGame::twoPlayerSeconds, 0.02);
    EXPECT_EQ(r.Number("sounds", "lose"), 1);
    EXPECT_EQ(r.Number("sounds", "win"), 0);
}

TEST(CannonTwoPlayer, TheScreenshotShowsBothPlatforms) {
    const std::string file = tumble::testing::TempFile("two_player.png");
    const RunResult r = TwoPlayers({"--ticks", "2", "--screenshot", "0:" + file});
    ASSERT_EQ(r.code, 0);
    tumble::kit::Canvas c;
    ASSERT_TRUE(tumble::kit::ReadPng(file, c));
    ASSERT_EQ(c.Width(), 1024);
    // The plank of each platform, 50 px down from the top of the ledge; the pit between them is sky.
    for (int x : {60, 700, 960}) {
        const tumble::kit::Color p = c.Get(x, 768 - 56);
        EXPECT_GT(p.r, p.b + 40) << "wood at x = " << x;
    }
    const tumble::kit::Color pit = c.Get(430, 768 - 56);
    EXPECT_GT(pit.b, pit.r + 40) << "sky between the platforms";
}

TEST(CannonTwoPlayer, RunsWithTheOtherExercises) {
    for (const char* set : {"polygon_barrel=1", "ball_lifetime=2", "crush_explodes=1", "rocket_jump=1"}) {
        const RunResult r =
            TwoPlayers({"--ticks", "600", "--set", set, "--keys", "0-30:w,0-30:up,40:f,50:space,200:d"});
        EXPECT_EQ(r.code, 0) << set;
        EXPECT_EQ(r.Number("shots"), 2) << set;
    }
}

TEST(CannonTwoPlayer, BadValuesAreClearErrors) {
    EXPECT_EQ(TwoPlayers({"--ticks", "1", "--set", "two_player=2"}).code, 2) << "want 0 or 1";
    EXPECT_EQ(RunProgram(CannonInfo(), {"--headless", "--ticks", "1", "--set", "two_player=maybe"}).code, 2);
    EXPECT_EQ(RunProgram(CannonInfo(), {"--headless", "--ticks", "1", "--set", "two_player="}).code, 2);
    EXPECT_EQ(TwoPlayers({"--ticks", "1", "--set", "level=3"}).code, 2) << "the levels are for one player";
    const RunResult off = RunProgram(CannonInfo(), {"--headless", "--ticks", "1", "--set", "two_player=0"});
    EXPECT_EQ(off.code, 0);
    EXPECT_EQ(off.Number("books"), 18) << "off: the one-player tower";
    EXPECT_EQ(off.Field("winner"), "") << "and no two-player keys";
}
