// The Cannon Game (the book's Chapter 7; games.md section 4): the rules. Knock the tower of books down within
// 60 seconds without overheating the cannon. Keys drive and aim the cannon and fire; each shot heats the
// barrel, which cools by 1/64 each tick and explodes at 150 degrees. How collisions are heard (and seen) is a
// strategy, CollisionFeedback: the Chapter 7 version polls velocities, Chapter 8's (cannon-stars) listens to
// the engine's contacts.
#pragma once

#include "cannon_objects.h"

#include <tumble/kit.h>

#include <memory>
#include <string>

namespace tumble::games {

/// How the game turns collisions into sounds (and, in Chapter 8, stars).
class CollisionFeedback {
  public:
    virtual ~CollisionFeedback() = default;
    /// A new Physics World was built (start and restart).
    virtual void Attach(CannonObjectWorld& objects) { (void)objects; }
    /// After each Physics World step: play sounds, make particles. `timeMs` is the kit's timer.
    virtual void AfterStep(CannonObjectWorld& objects, kit::SoundManager& sound, int timeMs) = 0;
    /// Draws what it made (stars), over the objects.
    virtual void Draw(kit::RenderWorld& render, int timeMs) const {
        (void)render;
        (void)timeMs;
    }
    /// Adds its fields to the summary.
    virtual void Summary(kit::Json& summary) const { (void)summary; }
};

/// The Chapter 7 feedback: a sound when an object's velocity changes sharply between ticks.
class VelocityFeedback : public CollisionFeedback {
  public:
    void AfterStep(CannonObjectWorld& objects, kit::SoundManager& sound, int timeMs) override;
};

/// The sound of an object kind hitting something: thump (balls, wheels), thump2 (books, mount), clang (barrel).
const char* ImpactSound(CannonObject::Kind kind);

class CannonGame : public kit::Game {
  public:
    enum class Phase { Playing, Won, Lost };

    /// Reads the options polygon_barrel, ball_lifetime, crush_explodes, rocket_jump and level.
    CannonGame(kit::Context& context, std::unique_ptr<CollisionFeedback> feedback);

    // ---- init / update: the Object World ----
    void KeyPressed(kit::Key key) override;
    void Update() override;

    // ---- draw: the Render World (cannon_render.cpp) ----
    void Draw(kit::RenderWorld& render) override;

    // ---- the summary ----
    std::string State() const override;
    void Summary(kit::Json& summary) const override;

    Phase GetPhase() const { return state_; }
    const CannonObjectWorld& Objects() const { return *objects_; }
    float Temperature() const { return temperature_; }
    float MaxTemperature() const { return maxTemperature_; }
    int Shots() const { return shots_; }
    /// Seconds on the level clock (it stops at game over).
    float Seconds() const;
    /// Books whose centre is above a quarter of the screen height.
    int BooksStanding() const;

    /// Temperature at which the cannon explodes, degrees.
    static constexpr float explodeTemperature = 150.0f;

  private:
    void Start();
    void Fire();
    void Explode();
    void GameOver(bool won);

    kit::Context& context_;
    std::unique_ptr<CollisionFeedback> feedback_;
    std::unique_ptr<CannonObjectWorld> objects_;
    Phase state_ = Phase::Playing;
    float temperature_ = 0.0f;
    float maxTemperature_ = 0.0f;
    int shots_ = 0;
    int lastShot_ = -1000000; // ms
    int lastTick_ = 0;        // ms, the once-a-second tick sound
    int tick_ = 0;            // ticks since the start of this game
    int timeLimit_ = 60;      // s
    int shotLimit_ = 0;       // 0 = none (levels)
    int layers_ = 12;
    int extraLayers_ = 0; // a second tower (levels)
    bool polygonBarrel_ = false;
    float ballLifetime_ = 0.0f; // s, 0 = for ever
    bool crushExplodes_ = false;
    bool rocketJump_ = false;
};

/// The program `cannon`: name, settings, options and how to make the game (with `feedback` making its
/// collision feedback; the Chapter 7 VelocityFeedback when empty).
kit::GameInfo CannonInfo();
/// The same options and game for another program (cannon-stars) with its own feedback.
kit::GameInfo CannonInfoWith(const std::string& program, const std::string& settingsFile,
                             std::function<std::unique_ptr<CollisionFeedback>(kit::Context&)> feedback);

} // namespace tumble::games
