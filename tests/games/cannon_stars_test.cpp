// Cannon Game with a contact listener (games.md section 5): landing cannonballs make stars and sounds, a ball
// hitting a book makes white stars, Exercise 8.1 keeps the stars of one contact apart, every option runs.
#include "cannon_stars.h"
#include "game_harness.h"
#include "star_feedback.h"

using tumble::games::CannonGame;
using tumble::games::CannonStarsInfo;
using tumble::games::StarColor;
using tumble::games::StarFeedback;
using tumble::kit::Key;
using tumble::testing::Harness;
using tumble::testing::RunProgram;
using tumble::testing::RunResult;

namespace {

RunResult Stars(std::vector<std::string> args) {
    args.insert(args.begin(), "--headless");
    return RunProgram(CannonStarsInfo(), args);
}

int Count(const StarFeedback& f, StarColor c) {
    return f.StarCounts()[static_cast<std::size_t>(c)];
}

// Fires a horizontal shot at the tower every half second for `ticks` ticks and calls check after each tick.
template <class Check>
void Bombard(Harness& h, CannonGame& game, int ticks, Check&& check) {
    for (int t = 0; t < ticks; ++t) {
        h.Tick(game, t % 30 == 5 && t < 200 ? std::initializer_list<Key>{Key::Space} : std::initializer_list<Key>{});
        check(t);
    }
}

} // namespace

TEST(CannonStars, LandingCannonballsMakeStarsAndSounds) {
    const RunResult quiet = Stars({"--ticks", "120"});
    ASSERT_EQ(quiet.code, 0);
    const RunResult r = Stars({"--ticks", "300", "--keys", "10:space,40:space,70:space"});
    ASSERT_EQ(r.code, 0);
    EXPECT_EQ(r.Number("shots"), 3);
    EXPECT_GT(r.Number("stars", "white"), 0) << r.summary;
    EXPECT_GT(r.Number("sounds", "thump"), 0) << "a cannonball is involved";
    EXPECT_GT(r.Number("sounds", "thump2"), 0) << "it hits books";
    EXPECT_GT(r.Number("stars", "total"), quiet.Number("stars", "total")) << "the shots made the stars";
}

TEST(CannonStars, BallOnBookMakesWhiteStarsWhereTheyTouch) {
    Harness h(CannonStarsInfo());
    auto owned = std::make_unique<StarFeedback>(false);
    StarFeedback& feedback = *owned;
    CannonGame game(*h.context, std::move(owned));
    int whiteSeen = 0;
    Bombard(h, game, 90, [&](int) {
        for (const tumble::games::Star& s : feedback.Stars()) {
            EXPECT_LE(h.timer.Time() - s.born, StarFeedback::starLife) << "a star lives 500 ms";
            if (s.color != StarColor::White) continue;
            ++whiteSeen;
            EXPECT_GT(s.position.x, 600.0f) << "at the tower (base x = 717 px)";
        }
    });
    EXPECT_GT(Count(feedback, StarColor::White), 0);
    EXPECT_GT(whiteSeen, 0);
    EXPECT_GT(h.sound.PlayCount("thump"), 0);
    EXPECT_GT(h.sound.PlayCount("thump2"), 0);
}

TEST(CannonStars, NoStarInStarKeepsTheStarsOfOneContactApart) {
    Harness h(CannonStarsInfo(), {{"no_star_in_star", "1"}});
    auto owned = std::make_unique<StarFeedback>(true);
    StarFeedback& feedback = *owned;
    CannonGame game(*h.context, std::move(owned));
    int overlaps = 0;
    Bombard(h, game, 600, [&](int) {
        const auto& stars = feedback.Stars();
        for (std::size_t i = 0; i < stars.size(); ++i)
            for (std::size_t j = i + 1; j < stars.size(); ++j)
                overlaps += stars[i].fixtureA == stars[j].fixtureA && stars[i].fixtureB == stars[j].fixtureB &&
                            (stars[i].position - stars[j].position).Length() < StarFeedback::starSize;
    });
    EXPECT_EQ(overlaps, 0);
    EXPECT_GT(Count(feedback, StarColor::White), 0);

    // The same bombardment without the option stacks stars on repeated adds of one contact.
    Harness h2(CannonStarsInfo());
    auto owned2 = std::make_unique<StarFeedback>(false);
    StarFeedback& plain = *owned2;
    CannonGame game2(*h2.context, std::move(owned2));
    int plainOverlaps = 0;
    Bombard(h2, game2, 600, [&](int) {
        const auto& stars = plain.Stars();
        for (std::size_t i = 0; i < stars.size(); ++i)
            for (std::size_t j = i + 1; j < stars.size(); ++j)
                plainOverlaps += stars[i].fixtureA == stars[j].fixtureA && stars[i].fixtureB == stars[j].fixtureB &&
                                 (stars[i].position - stars[j].position).Length() < StarFeedback::starSize;
    });
    EXPECT_GT(plainOverlaps, 0);
    EXPECT_GT(feedback.Suppressed(), 0);
    EXPECT_EQ(plain.Suppressed(), 0);
}

TEST(CannonStars, EveryOptionRunsSixHundredTicks) {
    for (const char* set :
         {"no_star_in_star=1", "polygon_barrel=1", "ball_lifetime=2", "crush_explodes=1", "rocket_jump=1", "level=3"}) {
        const RunResult r =
            Stars({"--ticks", "600", "--set", set, "--keys", "0-30:up,40:space,100:space,200:left,300:space"});
        EXPECT_EQ(r.code, 0) << set;
        EXPECT_NE(r.Field("state"), "") << set;
        EXPECT_NE(r.Field("stars"), "") << set;
    }
}
