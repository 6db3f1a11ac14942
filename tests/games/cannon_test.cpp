// Cannon Game scenarios (games.md section 4): the tower stands and the game is lost on time, rapid fire
// overheats and explodes the cannon, Enter restarts, the barrel keeps to [0, 45] degrees, every option runs,
// and a scripted player wins within 60 s.
#include "cannon_game.h"
#include "game_harness.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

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

namespace {

// The scripted player, playing as a person watching the screen would, with the keys only: it lobs at the
// barrel's 45-degree limit (holding the up arrow) once every 2 s until the top of the tower has come down, then
// aims the barrel with up/down at the highest book still above the quarter line that a direct shot can reach and
// fires once a second; it fires only when the thermometer reads under 95 degrees, so one more shot never reaches
// the 150 that explode the cannon. It does not drive: the recoil lets the cannon creep left, which only lifts the
// lobs higher up the tower (driving to the left wall first won 2-9 of 13 starts, holding the cannon at x = 120,
// 200 or 260 won 4-9 of 20). It starts playing at tick `start`; the tower has settled by tick 300, so later starts
// replay the game of tick 300.
//
// Why this and not a fixed key list: where the last books come to rest is chaotic, and a list that once won
// (hold up, fire every 76 ticks from tick 90, as in the README) lost from 10 of 13 start ticks after the engine's
// own sine and cosine changed the last bits of every rotation. Lobs alone, every 92-108 ticks, won 6-17 of 20
// starts: they knock the top off but fly over the middle of the tower (layers 3-6), which is left standing; in a
// game where the cannon stayed near x = 300, 22 lobs hit it at layer 7 in 35 s without toppling it. Measured, with the
// engine's portable sine and cosine, started at ticks 0, 10, ..., 290: this player won 28 of 30 games, in 27-57 s (mean
// 36 s) with 15-29 shots, the thermometer never above 82 degrees; the two losses ended with one book 14 px above
// the line, and four of the tower's middle and the pile beside it. Lobbing every 125 ticks instead won 28 of 30,
// every 115 ticks 24, every 90 ticks 21. The game draws no random numbers, so --seed changes nothing.
class AimingPlayer {
  public:
    static constexpr int lobInterval = 120; // ticks between lobs: 2 s
    static constexpr int aimInterval = 60;  // ticks between aimed shots
    static constexpr float coolEnough = 95.0f;

    /// `screenHeight` px: the books to bring down are those whose centre is above a quarter of it.
    AimingPlayer(int start, float screenHeight) : start_(start), quarter_(0.25f * screenHeight) {}

    /// The keys to press this tick.
    std::vector<Key> Keys(int tick, const CannonGame& game) {
        std::vector<Key> keys;
        if (tick < start_) return keys;
        using tumble::games::CannonObject;
        using tumble::kit::PW2RW;
        const tumble::games::CannonObjectWorld& objects = game.Objects();
        const tumble::Body* barrel = objects.Part(CannonObject::Kind::Barrel)->body;
        const float mountAngle = objects.Part(CannonObject::Kind::Mount)->body->GetAngle();
        const float relative = barrel->GetAngle() - mountAngle; // 0 (flat) to pi/4 (the limit)
        const float want = DirectAim(objects, PW2RW(barrel->GetPosition()), mountAngle, quarter_);
        const bool aiming = want > -100.0f;
        const float target = aiming ? want : mountAngle + tumble::pi / 4.0f; // else lob
        const float error = target - barrel->GetAngle();
        const float limit = tumble::pi / 4.0f;
        if (error > 0.006f && relative < limit - 0.002f) keys.push_back(Key::Up);
        if (error < -0.006f && relative > 0.002f) keys.push_back(Key::Down);
        const bool aimed = std::abs(error) <= 0.012f || (error > 0.0f && relative >= limit - 0.01f) ||
                           (error < 0.0f && relative <= 0.01f);
        const int interval = aiming ? aimInterval : lobInterval;
        if (aimed && tick - lastShot_ >= interval && game.Temperature() < coolEnough) {
            keys.push_back(Key::Space);
            lastShot_ = tick;
        }
        return keys;
    }

  private:
    /// The barrel's world angle (rad) for a direct hit on the left face of the highest book above the quarter line,
    /// or -1000 when no angle within the barrel's limits reaches it (the standing tower's top: lob instead).
    static float DirectAim(const tumble::games::CannonObjectWorld& objects, tumble::Vec2 barrelCentre, float mountAngle,
                           float quarter) {
        using tumble::games::CannonObject;
        using tumble::kit::PW2RW;
        bool any = false;
        tumble::Vec2 book;
        for (const CannonObject& o : objects.Objects()) {
            if (o.kind != CannonObject::Kind::Book) continue;
            const tumble::Vec2 at = PW2RW(o.body->GetPosition());
            if (at.y < quarter || (any && at.y <= book.y)) continue;
            book = at;
            any = true;
        }
        if (!any) return -1000.0f;
        const float aimX = book.x - tumble::games::bookHalfWidth - tumble::games::ballRadius;
        float best = 1e9f, bestAngle = -1000.0f;
        for (float r = 0.0f; r <= tumble::pi / 4.0f; r += 0.002f) {
            const float miss = std::abs(HeightAt(barrelCentre, mountAngle + r, aimX, objects) - book.y);
            if (miss >= best) continue;
            best = miss;
            bestAngle = mountAngle + r;
        }
        return best < 12.0f ? bestAngle : -1000.0f;
    }

    /// Height (px) of a ball fired at world angle `angle` when its centre reaches x (px): a parabola from the
    /// muzzle at the shot's speed (200 N s on a 4 kg ball: 49.7 m/s), drag and spin ignored.
    static float HeightAt(tumble::Vec2 barrelCentre, float angle, float x,
                          const tumble::games::CannonObjectWorld& objects) {
        const float radius = tumble::kit::RW2PW(tumble::games::ballRadius);
        const float mass = 0.5f * tumble::pi * radius * radius; // the ball's density 0.5 (games.md)
        const float speed = tumble::kit::PW2RW(tumble::games::CannonObjectWorld::shotImpulse / mass);
        const float gravity = tumble::kit::PW2RW(10.0f);
        const float muzzle = objects.Setup(0).muzzle;
        const float x0 = barrelCentre.x + muzzle * std::cos(angle), y0 = barrelCentre.y + muzzle * std::sin(angle);
        const float vx = speed * std::cos(angle), vy = speed * std::sin(angle);
        if (x <= x0) return -1e9f;
        const float t = (x - x0) / vx;
        return y0 + vy * t - 0.5f * gravity * t * t;
    }

    int start_;
    float quarter_;
    int lastShot_ = -1000000;
};

struct PlayedGame {
    std::string state;
    float seconds = 0.0f;
    int shots = 0;
    int booksStanding = 0;
    bool exploded = false;
    float maxTemperature = 0.0f;
    int winSounds = 0;
    std::string keys; ///< what the player pressed, as a --keys script
};

// Plays the 60 s game (and 10 ticks more) with the aiming player started at `start`.
PlayedGame PlayAiming(int start) {
    Harness h(CannonInfo());
    auto owned = CannonInfo().create(*h.context);
    auto& game = static_cast<CannonGame&>(*owned);
    AimingPlayer player(start, static_cast<float>(h.settings.height));
    PlayedGame played;
    for (int t = 0; t < 3610 && game.State() == "playing"; ++t) {
        h.sound.BeginFrame();
        for (Key key : player.Keys(t, game)) {
            game.KeyPressed(key);
            played.keys.append(played.keys.empty() ? "" : ",")
                .append(std::to_string(t))
                .append(":")
                .append(tumble::kit::KeyName(key)); // (appends: g++ 12's -Wrestrict misfires on +)
        }
        game.Update();
        h.timer.Tick();
    }
    played.state = game.State();
    played.seconds = game.Seconds();
    played.shots = game.Shots();
    played.booksStanding = game.BooksStanding();
    played.exploded = game.Objects().Exploded();
    played.maxTemperature = game.MaxTemperature();
    played.winSounds = h.sound.PlayCount("win");
    return played;
}

} // namespace

TEST(Cannon, AScriptedPlayerKnocksTheTowerDownAndWinsWithin60Seconds) {
    // Started at tick 80 the aiming player wins in 29 s with 16 shots (measured), near the middle of its range.
    const PlayedGame game = PlayAiming(80);
    EXPECT_EQ(game.state, "won");
    EXPECT_LT(game.seconds, 50.0f);
    EXPECT_EQ(game.booksStanding, 0);
    EXPECT_FALSE(game.exploded);
    EXPECT_LT(game.maxTemperature, 100.0f);
    EXPECT_EQ(game.winSounds, 1);
    std::printf("won in %g s with %d shots\n", game.seconds, game.shots);

    // The same keys, replayed by the program from its command line, play the same game.
    const RunResult replay = Cannon({"--ticks", "3600", "--keys", game.keys});
    ASSERT_EQ(replay.code, 0);
    EXPECT_EQ(replay.Field("state"), "won");
    EXPECT_NEAR(replay.Number("seconds"), game.seconds, 0.01);
    EXPECT_EQ(replay.Number("shots"), game.shots);
    EXPECT_EQ(replay.Field("exploded"), "false");
    EXPECT_EQ(replay.Number("sounds", "win"), 1);
}

TEST(Cannon, TheScriptedPlayerWinsFromMostStartingTicks) {
    // The claim is about the player, not one replay: started at any of 15 ticks it wins at least 12 times (80%),
    // on average well within the 60 s, and never overheats. Measured: 12 of 15, in 26-52 s, mean 33 s, 14-29
    // shots; the losses end with one book standing.
    int wins = 0;
    float winSeconds = 0.0f;
    for (int start = 0; start < 300; start += 20) {
        const PlayedGame game = PlayAiming(start);
        EXPECT_FALSE(game.exploded) << start;
        EXPECT_LT(game.maxTemperature, 100.0f) << start;
        if (game.state == "won") {
            ++wins;
            winSeconds += game.seconds;
        }
        std::printf("started at tick %d: %s in %g s, %d shots, %d books standing\n", start, game.state.c_str(),
                    game.seconds, game.shots, game.booksStanding);
    }
    EXPECT_GE(wins, 12);
    EXPECT_LT(winSeconds / static_cast<float>(std::max(wins, 1)), 45.0f) << "s: the mean time to win";
}

TEST(Cannon, TheExplosionFlingsThePartsApart) {
    // Figure 7.6: the book's impulses and offsets are Physics World units, so the wheels fly off, and the mount
    // and the barrel leave spinning; the parts only collide with each other once apart.
    tumble::games::CannonObjectWorld world(1024.0f, 768.0f);
    world.AddLedge(0.0f, 512.0f, 62.0f);
    world.BuildCannon(tumble::games::CannonSetup{});
    for (int t = 0; t < 60; ++t)
        world.Step(1.0f / 60.0f, 8, 3);
    using Kind = tumble::games::CannonObject::Kind;
    const tumble::Body* mount = world.Part(Kind::Mount)->body;
    const tumble::Body* barrel = world.Part(Kind::Barrel)->body;
    const tumble::Body* wheels[2] = {world.Part(Kind::Wheel, 0)->body, world.Part(Kind::Wheel, 1)->body};
    const float wheelY = wheels[0]->GetPosition().y, mountAngle = mount->GetAngle(), barrelAngle = barrel->GetAngle();
    world.Explode();
    for (int t = 0; t < 30; ++t)
        world.Step(1.0f / 60.0f, 8, 3);
    for (const tumble::Body* wheel : wheels) {
        EXPECT_GT(tumble::kit::PW2RW(wheel->GetPosition().y - wheelY), 100.0f) << "px: the wheels fly up";
        EXPECT_GT(tumble::kit::PW2RW((wheel->GetPosition() - mount->GetWorldCenter()).Length()), 100.0f)
            << "px: away from the mount (40 px from its centre of mass when assembled)";
    }
    EXPECT_LT(wheels[0]->GetPosition().x, wheels[1]->GetPosition().x - tumble::kit::RW2PW(100.0f)) << "apart";
    EXPECT_GT(std::abs(mount->GetAngle() - mountAngle), 0.5f) << "rad: the mount spins";
    EXPECT_GT(std::abs(barrel->GetAngle() - barrelAngle), 0.5f) << "rad: the barrel spins";
    EXPECT_EQ(world.Part(Kind::Wheel, 0)->body->GetFixtureList()->GetFilterData().groupIndex, 0)
        << "and they collide with each other by now";
}

namespace {

// Share of pixels that differ by more than 24 levels in the box [x0, x1) x [y0, y1) (screen, y down).
double DifferentIn(const tumble::kit::Canvas& a, const tumble::kit::Canvas& b, int x0, int y0, int x1, int y1) {
    int different = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const tumble::kit::Color p = a.Get(x, y), q = b.Get(x, y);
            different += std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)}) > 24;
        }
    return static_cast<double>(different) / ((x1 - x0) * (y1 - y0));
}

tumble::kit::Canvas Shot(const std::vector<std::string>& args, int tick, const std::string& name) {
    const std::string file = tumble::testing::TempFile(name);
    std::vector<std::string> all = args;
    all.insert(all.end(), {"--screenshot", std::to_string(tick) + ":" + file});
    EXPECT_EQ(Cannon(all).code, 0);
    tumble::kit::Canvas c;
    EXPECT_TRUE(tumble::kit::ReadPng(file, c)) << file;
    return c;
}

} // namespace

TEST(Cannon, NothingIsPrintedOverTheTowerAndTheThermometerIsWhole) {
    // The tower (x 690-804) rises to the top of the screen. Two games whose HUD text differs (level 1 and 2) draw
    // the same tower top, and the end message ("Kaboom! You Lose", over the open sky) leaves the tower as it was.
    const tumble::kit::Canvas one = Shot({"--ticks", "10"}, 5, "level1.png");
    const tumble::kit::Canvas two = Shot({"--ticks", "10", "--set", "level=2"}, 5, "level2.png");
    EXPECT_LT(DifferentIn(one, two, 685, 0, 810, 200), 0.002) << "the HUD is not over the tower's top";
    const std::string rapid = "10:space,25:space,40:space,55:space,70:space";
    const tumble::kit::Canvas after = Shot({"--ticks", "150", "--keys", rapid}, 149, "after.png");
    // The message's salmon letters (the tower sways a few pixels under the balls, so count colours, not changes).
    const auto salmon = [&after](int x0, int y0, int x1, int y1) {
        int n = 0;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) {
                const tumble::kit::Color c = after.Get(x, y);
                n += std::abs(c.r - 255) < 20 && std::abs(c.g - 150) < 20 && std::abs(c.b - 130) < 20;
            }
        return n;
    };
    EXPECT_GT(salmon(60, 200, 680, 320), 500) << "the message is printed, left of the tower";
    EXPECT_EQ(salmon(685, 0, 810, 768), 0) << "and not over it";
    // The thermometer's bulb (its left end) stands clear of the screen's edge.
    for (int y = 20; y < 60; ++y)
        EXPECT_EQ(DifferentIn(one, two, 0, y, 4, y + 1), 0.0);
    const tumble::kit::Color bulb = one.Get(16 + 12, 40);
    EXPECT_GT(bulb.r, 150);
    EXPECT_LT(bulb.g, 90) << "the red bulb, whole";
    const tumble::kit::Color edge = one.Get(2, 40);
    EXPECT_FALSE(edge.r > 150 && edge.g < 90) << "nothing red at the edge";
}

TEST(Cannon, Exercise76LevelsPowerUpsAndOutOfShots) {
    // Level 2: 26 shots, 55 s, a second tower, two power-ups on the path of a lob at 45 degrees. Three lobs
    // collect both (+5 shots, and the barrel cooled).
    const RunResult lob =
        Cannon({"--ticks", "400", "--set", "level=2", "--keys", "0-399:up,90:space,166:space,242:space"});
    ASSERT_EQ(lob.code, 0);
    EXPECT_EQ(lob.Number("level"), 2);
    EXPECT_EQ(lob.Number("powerups_taken"), 2);
    EXPECT_EQ(lob.Number("shots_left"), 26 + 5 - 3);
    EXPECT_EQ(lob.Number("sounds", "win"), 2) << "a chime per power-up";
    const RunResult plain = Cannon({"--ticks", "400", "--keys", "0-399:up,90:space,166:space,242:space"});
    EXPECT_EQ(plain.Number("powerups_taken"), 0) << "level 1 has none";
    EXPECT_EQ(plain.Number("shots_left"), -1) << "and no shot limit";

    // Level 5: 14 shots. Fired flat every 40 ticks (cool enough), the last one and five seconds later the game is
    // lost, and said to be lost for want of shots, not time.
    std::string keys;
    for (int i = 0; i < 16; ++i)
        keys.append(i == 0 ? "" : ",").append(std::to_string(30 + 40 * i)).append(":space");
    const std::string shot = tumble::testing::TempFile("outofshots.png");
    const RunResult out =
        Cannon({"--ticks", "1300", "--set", "level=5", "--keys", keys, "--screenshot", "1299:" + shot});
    ASSERT_EQ(out.code, 0);
    EXPECT_EQ(out.Number("shots"), 14) << "the 15th and 16th presses fire nothing";
    EXPECT_EQ(out.Number("shots_left"), 0);
    EXPECT_EQ(out.Field("state"), "lost");
    EXPECT_EQ(out.Field("loss"), "out_of_shots");
    EXPECT_LT(out.Number("seconds"), 35.0) << "well before level 5's 40 s";
    const RunResult slow = Cannon({"--ticks", "2500", "--set", "level=5"});
    EXPECT_EQ(slow.Field("loss"), "out_of_time");
}
