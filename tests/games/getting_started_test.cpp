// Getting Started toy scenarios (games.md section 3): held Space streams objects steadily, the pile settles
// inside the walls and sleeps, the 720-object cap, Backspace, the presets of Table 5.1 and every option.
#include "game_harness.h"
#include "gs_game.h"

using tumble::games::GettingStartedInfo;
using tumble::games::GettingStartedObjects;
using tumble::games::ToyObject;
using tumble::games::ToyObjectWorld;
using tumble::kit::Key;
using tumble::testing::Harness;
using tumble::testing::RunProgram;
using tumble::testing::RunResult;

namespace {

struct Toy {
    Harness harness;
    std::unique_ptr<tumble::kit::Game> game;
    explicit Toy(const std::vector<std::pair<std::string, std::string>>& sets = {})
        : harness(GettingStartedInfo(), sets), game(GettingStartedInfo().create(*harness.context)) {}
    GettingStartedObjects& Get() { return static_cast<GettingStartedObjects&>(*game); }
    void Ticks(int n, std::initializer_list<Key> keys = {}) {
        for (int i = 0; i < n; ++i)
            harness.Tick(*game, keys);
    }
};

} // namespace

TEST(GettingStarted, HeldSpaceFillsSteadilyAndNothingEscapes) {
    Toy toy;
    for (int t = 0; t < 400; ++t) {
        toy.Ticks(1, {Key::Space});
        ASSERT_EQ(toy.Get().Objects().Count(), t + 1) << "one object per held tick";
    }
    EXPECT_EQ(toy.Get().Objects().Count(ToyObject::Kind::Book), 200) << "books and balls alternate";
    EXPECT_EQ(toy.Get().Objects().Count(ToyObject::Kind::Ball), 200);
    toy.Ticks(600);
    EXPECT_EQ(toy.Get().Objects().Escaped(), 0);
    EXPECT_LT(toy.Get().Objects().MaxPenetration(), 0.5f) << "m, under the weight of a 400-object pile";
}

TEST(GettingStarted, APileSettlesInsideTheWallsAndSleeps) {
    // 60 s: a 120-object pile is one island, and it sleeps only once every body in it has rested for half a
    // second; it settled in under 30 s with aabbMultiplier 4 and in 30-40 s with 2, so the budget leaves room for
    // chaos.
    const RunResult r = RunProgram(GettingStartedInfo(), {"--headless", "--ticks", "3600", "--keys", "0-119:space"});
    ASSERT_EQ(r.code, 0);
    EXPECT_EQ(r.Field("state"), "settled");
    EXPECT_EQ(r.Field("settled"), "true");
    EXPECT_EQ(r.Number("objects"), 120);
    EXPECT_EQ(r.Number("escaped"), 0);
    // Soft contacts hold overlap at linearSlop plus about g / omega^2 (0.3 mm at 30 Hz) per object of load above:
    // a 120-object pile measures 1.6 cm, a sixth of a pixel.
    EXPECT_LT(r.Number("max_penetration"), 5.0 * tumble::linearSlop) << "m: soft contacts under the pile's weight";
}

TEST(GettingStarted, AtTheCapSpaceDoesNothingAndBackspaceEmptiesTheWorld) {
    Toy toy(std::vector<std::pair<std::string, std::string>>{
        {"gravity", "0"}}); // nothing falls, so 720 drops take no solver time to speak of
    toy.Ticks(ToyObjectWorld::capacity, {Key::Space});
    ASSERT_EQ(toy.Get().Objects().Count(), ToyObjectWorld::capacity);
    toy.Ticks(5, {Key::Space});
    EXPECT_EQ(toy.Get().Objects().Count(), ToyObjectWorld::capacity) << "the list is full";
    toy.Ticks(1, {Key::Backspace});
    EXPECT_EQ(toy.Get().Objects().Count(), 0);
    EXPECT_EQ(toy.Get().Objects().Physics().GetBodyCount(), 1) << "only the edges are left";
    EXPECT_EQ(toy.Get().State(), "empty");
    toy.Ticks(1, {Key::Space});
    EXPECT_EQ(toy.Get().Objects().Count(), 1) << "and it starts again";
}

TEST(GettingStarted, PresetsOfTable51) {
    tumble::games::Material ball, book;
    tumble::games::TablePreset(1, ball, book);
    EXPECT_GT(ball.density, 0.5f);
    EXPECT_GT(ball.restitution, 0.5f);
    EXPECT_GT(book.density, 0.5f);
    EXPECT_GT(book.restitution, 0.5f);
    tumble::games::TablePreset(16, ball, book);
    EXPECT_LT(ball.density, 0.5f);
    EXPECT_LT(ball.restitution, 0.5f);
    EXPECT_LT(book.density, 0.5f);
    EXPECT_LT(book.restitution, 0.5f);
    tumble::games::TablePreset(2, ball, book); // binary 0001: only the book's restitution is low
    EXPECT_GT(ball.restitution, 0.5f);
    EXPECT_LT(book.restitution, 0.5f);
    // Keys: 1 is preset 1, y is preset 16, and existing objects change with it.
    Toy toy;
    toy.Ticks(4, {Key::Space});
    toy.Ticks(1, {Key::Y});
    EXPECT_EQ(toy.Get().Preset(), 16);
    const tumble::Body* body = toy.Get().Objects().Objects().front().body;
    EXPECT_NEAR(body->GetFixtureList()->GetDensity(), toy.Get().BookMaterial().density, 1e-6f);
    toy.Ticks(1, {Key::Num0});
    EXPECT_EQ(toy.Get().Preset(), 10);
    toy.Ticks(1, {Key::Q});
    EXPECT_EQ(toy.Get().Preset(), 11);
}

TEST(GettingStarted, EveryOptionRunsSixHundredTicks) {
    const std::vector<std::vector<std::string>> sets = {
        {"big_small_books=1"}, {"preset=7"}, {"velocity_iterations=10", "position_iterations=4"}, {"gravity=3"}};
    for (const auto& set : sets) {
        std::vector<std::string> args = {"--headless", "--ticks", "600", "--keys", "0-200:space,300:4"};
        for (const std::string& s : set)
            args.insert(args.end(), {"--set", s});
        const RunResult r = RunProgram(GettingStartedInfo(), args);
        EXPECT_EQ(r.code, 0) << set.front();
        EXPECT_EQ(r.Number("objects"), 201) << set.front();
        EXPECT_EQ(r.Number("escaped"), 0) << set.front();
    }
    EXPECT_EQ(RunProgram(GettingStartedInfo(), {"--headless", "--set", "preset=17"}).code, 2);
}
