// The Ball and Spring Toy's model (Chapter 4; games.md section 2): a body manager that runs one or several
// soft bodies under Verlet integration, edge collision and Gauss-Seidel relaxation, and reports the sounds
// of each tick as events. It draws and plays nothing: the game reads positions and events.
//
// A tick: every body Move (Verlet + gravity), EdgeCollide, then settings.iterations passes of Relax over
// every body, then (Exercise 4.6, when enabled) particle-particle collision between different bodies.
#pragma once

#include <cstdint>
#include <vector>

#include "tumble/classic/random.h"
#include "tumble/classic/soft_body.h"

namespace tumble::classic {

/// One entry of the toy's body cycle (Backspace).
struct BodyChoice {
    BodyKind kind = BodyKind::Chain2;
    bool stiff = false;
};

/// The cycle Backspace walks: each shape springy then stiff, Chain2 to Wheel6, then Woodie (wooden only,
/// ours). 15 entries.
inline constexpr BodyChoice toyBodyCycle[] = {
    {BodyKind::Chain2, false}, {BodyKind::Chain2, true}, {BodyKind::Chain3, false},   {BodyKind::Chain3, true},
    {BodyKind::Chain4, false}, {BodyKind::Chain4, true}, {BodyKind::Triangle, false}, {BodyKind::Triangle, true},
    {BodyKind::Square, false}, {BodyKind::Square, true}, {BodyKind::Wheel5, false},   {BodyKind::Wheel5, true},
    {BodyKind::Wheel6, false}, {BodyKind::Wheel6, true}, {BodyKind::Ragdoll, true},
};
inline constexpr int toyBodyCycleLength = static_cast<int>(sizeof(toyBodyCycle) / sizeof(toyBodyCycle[0]));

class BallSpringToy {
  public:
    /// A toy with the first body of the cycle (a springy Chain2) at the screen centre. seed fixes the pokes.
    explicit BallSpringToy(const ToySettings& settings = {}, std::uint64_t seed = 1);

    /// Advances one tick. Events() then holds what happened in it.
    void Step();

    // ---- keys ----

    /// Space: an impulse of settings.impulse on the first body in a random direction (from the seeded RNG).
    /// Returns the angle used, radians.
    float Poke();
    /// Enter: restart with the current cycle entry (all bodies removed, one new one at the centre).
    void Restart();
    /// Backspace: restart with the next cycle entry (wrapping).
    void RestartNext();
    /// Restart with a chosen cycle entry (0 .. toyBodyCycleLength - 1; out of range is reported and wrapped).
    void RestartWith(int cycleIndex);

    // ---- body manager (Exercise 4.4) ----

    /// Adds a body of the given type centred on centre; returns its index.
    int AddBody(BodyKind kind, bool stiff, Vec2 centre);
    /// Adds a custom body; returns its index.
    int AddBody(const Body& body);
    /// Removes every body.
    void Clear();

    // ---- reading ----

    int BodyCount() const { return static_cast<int>(bodies_.size()); }
    /// Body i; out of range is reported and body 0 returned (the toy always has one after a restart).
    const Body& GetBody(int i) const;
    Body& GetBody(int i);
    const std::vector<Body>& Bodies() const { return bodies_; }
    /// What happened in the last Step: edge hits faster than settings.soundSpeed and, with collideBodies,
    /// particle-particle hits.
    const std::vector<ToyEvent>& Events() const { return events_; }
    /// The current entry of toyBodyCycle.
    int CycleIndex() const { return cycleIndex_; }
    BodyChoice CurrentChoice() const { return toyBodyCycle[cycleIndex_]; }
    /// Ticks since the last restart.
    int Tick() const { return tick_; }
    const ToySettings& Settings() const { return settings_; }
    /// Change options (e.g. collideBodies, iterations) between ticks; bodies already built keep their springs.
    ToySettings& Settings() { return settings_; }
    Rng& Random() { return rng_; }

  private:
    void CollideBodies();

    ToySettings settings_;
    Rng rng_;
    std::vector<Body> bodies_;
    std::vector<ToyEvent> events_;
    int cycleIndex_ = 0;
    int tick_ = 0;
};

} // namespace tumble::classic
