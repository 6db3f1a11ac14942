// Chapter 8's collision feedback (games.md section 5): the engine's contact listener instead of polled
// velocities. PreSolve compares the old manifold with the new (GetPointStates, Table 8.2); every newly added
// point whose approach speed exceeds 0.5 m/s is an impact: a sound by what is involved and a star, coloured by
// what touches, that lives 500 ms and fades.
#pragma once

#include "cannon_game.h"

#include <array>
#include <vector>

namespace tumble::games {

/// Star colours by what touches (Section 8.3).
enum class StarColor { White, Yellow, Magenta, Red };

/// A star particle of the sound-and-light show.
struct Star {
    StarColor color = StarColor::Red;
    Vec2 position;                     ///< px, the contact point
    int born = 0;                      ///< ms on the kit's timer
    const Fixture* fixtureA = nullptr; ///< the contact that made it (Exercise 8.1)
    const Fixture* fixtureB = nullptr;
};

class StarFeedback : public CollisionFeedback, public ContactListener {
  public:
    /// How long a star lives, ms.
    static constexpr int starLife = 500;
    /// Approach speeds above this are impacts, m/s.
    static constexpr float impactSpeed = 0.5f;
    /// The star sprite's size, px: two stars closer than this overlap (Exercise 8.1's "near").
    static constexpr float starSize = 32.0f;

    /// `noStarInStar`: Exercise 8.1, no new star near a live star of the same contact.
    explicit StarFeedback(bool noStarInStar) : noStarInStar_(noStarInStar) {}

    // ---- CollisionFeedback ----
    void Attach(CannonObjectWorld& objects) override;
    void AfterStep(CannonObjectWorld& objects, kit::SoundManager& sound, int timeMs) override;
    void Draw(kit::RenderWorld& render, int timeMs) const override;
    void Summary(kit::Json& summary) const override;

    // ---- ContactListener (inside World::Step: only records the impacts) ----
    void PreSolve(Contact* contact, const Manifold* oldManifold) override;

    /// The live stars, oldest first.
    const std::vector<Star>& Stars() const { return stars_; }
    /// Stars made since the start, by colour (indexed by StarColor).
    const std::array<int, 4>& StarCounts() const { return counts_; }
    /// Stars suppressed by Exercise 8.1.
    int Suppressed() const { return suppressed_; }

  private:
    struct Impact {
        StarColor color;
        Vec2 position; // px
        bool ball, book, barrel;
        const Fixture* fixtureA;
        const Fixture* fixtureB;
    };

    bool noStarInStar_;
    std::vector<Impact> impacts_; // found in this step's PreSolve calls
    std::vector<Star> stars_;
    std::array<int, 4> counts_{};
    int suppressed_ = 0;
};

/// The colour's name in the summary: white, yellow, magenta, red.
const char* StarColorName(StarColor color);

} // namespace tumble::games
