// The Pool End Game's model (Chapter 3; games.md section 1): two balls on a table with rails, pockets and
// friction, the book's three-step BallBounce between them, and the game's states and key actions. Units are
// the book's: pixels (y up), velocities in pixels per 20 ms, time in milliseconds. It draws and plays
// nothing: the game reads ball positions, the aim and the state, and plays the events of each tick.
//
// A tick: move every ball (position += velocity * dt / 20, pockets, rails; friction every 100 ms), then the
// ball-ball response, then the rules (cue ball pocketed -> Lost, else a ball pocketed -> Won, else all at rest
// -> SettingUpShot and re-aim).
#pragma once

#include <vector>

#include "tumble/math.h"

namespace tumble::classic {

/// The table's constants (games.md section 1).
struct PoolSettings {
    float width = 1024.0f;             ///< screen width, pixels
    float height = 531.0f;             ///< screen height, pixels
    float ballRadius = 25.0f;          ///< pixels (diameter 50)
    Vec2 cueStart{295.0f, 265.5f};     ///< cue ball's start, pixels (y = height / 2)
    Vec2 eightStart{750.0f, 265.5f};   ///< eight ball's start, pixels
    float railX = 98.0f;               ///< a centre with x < railX or x > width - railX is on a side rail
    float railY = 90.0f;               ///< a centre with y < railY or y > height - railY is on a long rail
    float railRestitution = 0.75f;     ///< the normal velocity is multiplied by -this at a rail
    float pocketY = 95.0f;             ///< pockets are within this of the top or bottom edge...
    float cornerPocketX = 103.0f;      ///< ...and x < this or x > width - this (corner pockets)...
    float sidePocketHalfWidth = 10.0f; ///< ...or |x - width/2| < this (side pockets), pixels
    float frictionInterval = 100.0f;   ///< friction is applied every this many ms
    float friction = 0.95f;            ///< velocity multiplier each friction interval
    float restSpeedSquared = 1.0f;     ///< at a friction application, |v|^2 below this stops the ball
    float shotSpeed = 40.0f;           ///< a shot sets the cue ball's velocity to this times (cos a, sin a)
    float ballRestitution = 1.0f;      ///< ball-ball restitution (Exercise 3.4; 1 = perfectly elastic)
    float tickMs = 1000.0f / 60.0f;    ///< the timer's advance per tick, ms
    float cueStep = 2.0f;              ///< Up/Down move the cue ball this far along the baseline, pixels (ours)
    float aimStep = 0.01f;             ///< Left/Right rotate the aim by this, radians (ours)
};

/// Ball indices in a pool table.
inline constexpr int cueBall = 0;
inline constexpr int eightBall = 1;

struct PoolBall {
    Vec2 position;         ///< centre, pixels
    Vec2 velocity;         ///< pixels per 20 ms
    float radius = 25.0f;  ///< pixels
    bool atRest = true;    ///< stopped by friction (or never moved)
    bool inPocket = false; ///< pocketed: stopped, not drawn, no longer collides
};

/// Which sound an event asks the game to play.
enum class PoolSound {
    Cue,       ///< the cue struck the cue ball
    BallClick, ///< the balls hit each other
    Thump,     ///< a ball hit a rail
    Pocket,    ///< a ball dropped into a pocket
};

/// Something that happened that the game may want to play.
struct PoolEvent {
    PoolSound sound = PoolSound::Cue;
    int ball = 0;  ///< the ball concerned (for BallClick, the first of the pair)
    Vec2 position; ///< where, pixels
};

/// The physics of the table: balls, rails, pockets, friction and ball-ball collision. Any number of balls.
class PoolTable {
  public:
    explicit PoolTable(const PoolSettings& settings = {});

    /// Adds a ball at rest; returns its index.
    int AddBall(Vec2 position);
    /// Removes every ball and resets the friction timer.
    void Clear();

    /// Advances dtMs milliseconds (one tick is settings.tickMs): moves every ball, pockets, rails and friction,
    /// then ball-ball collisions. Events of this call are appended to events (which is not cleared).
    void Step(float dtMs, std::vector<PoolEvent>& events);

    /// Sets ball i's velocity (pixels per 20 ms) and marks it moving. Non-finite is reported and ignored.
    void SetVelocity(int i, Vec2 velocity);
    /// Places ball i at rest at position. Non-finite is reported and ignored.
    void SetPosition(int i, Vec2 position);

    /// True when no ball is moving (pocketed balls are at rest).
    bool AllAtRest() const;
    int BallCount() const { return static_cast<int>(balls_.size()); }
    /// Ball i; out of range is reported and a static ball at the origin is returned.
    const PoolBall& GetBall(int i) const;
    const std::vector<PoolBall>& Balls() const { return balls_; }
    const PoolSettings& Settings() const { return settings_; }
    PoolSettings& Settings() { return settings_; }

    /// Where the first ball-ball contact of the last Step happened (the backed-up centres of the pair), for
    /// aim prediction. hit is false when the last Step had none.
    struct Contact {
        bool hit = false;
        int a = 0, b = 0;
        Vec2 positionA, positionB; ///< centres at the moment of impact, pixels
        Vec2 velocityB;            ///< b's velocity just after the response
    };
    const Contact& LastContact() const { return contact_; }

  private:
    void MoveBall(PoolBall& ball, int index, float dtMs, bool applyFriction, std::vector<PoolEvent>& events);

    PoolSettings settings_;
    std::vector<PoolBall> balls_;
    float frictionClock_ = 0.0f; // ms since friction was last applied
    Contact contact_;
};

/// The game's states (games.md section 1).
enum class PoolState { Initial, BallsMoving, SettingUpShot, Won, Lost };

/// Where a shot will first touch the eight ball (Exercise 3.5).
struct AimPrediction {
    bool hit = false;    ///< false: the cue ball stops, or is pocketed, before touching the eight ball
    Vec2 cueContact;     ///< the cue ball's centre at the moment of contact (the ghost ball), pixels
    Vec2 eightContact;   ///< the eight ball's centre then, pixels
    Vec2 eightDirection; ///< unit direction the eight ball leaves in
    int railHits = 0;    ///< rail bounces of the cue ball before the contact (0 for a straight shot)
};

/// The Pool End Game's rules on a PoolTable with the cue ball (0) and the eight ball (1).
class PoolGame {
  public:
    /// Balls placed, state Initial, aim at the eight ball.
    explicit PoolGame(const PoolSettings& settings = {});

    /// Advances one tick of settings.tickMs. Events() then holds this tick's events, preceded by those of key
    /// actions taken since the previous Step (the cue sound).
    void Step();

    // ---- keys; each returns true when it did something in the present state ----

    /// Up / Down in Initial: move the cue ball along the baseline by +/- cueStep (kept inside the rails), re-aim.
    bool MoveCueBall(float direction);
    bool CueBallUp() { return MoveCueBall(1.0f); }
    bool CueBallDown() { return MoveCueBall(-1.0f); }
    /// Left / Right in Initial or SettingUpShot: aim += / -= aimStep.
    bool AimLeft();
    bool AimRight();
    /// Space: shoot in Initial / SettingUpShot (velocity shotSpeed (cos a, sin a), state BallsMoving, Cue
    /// event); restart in Won / Lost once every ball has stopped.
    bool Space();
    /// Shoot only (what Space does in Initial / SettingUpShot).
    bool Shoot();
    /// Back to the Initial layout.
    void Restart();

    // ---- reading ----

    PoolState State() const { return state_; }
    /// The aim, radians (0 = +x).
    float Aim() const { return aim_; }
    void SetAim(float radians);
    /// The arrow is shown only while the balls are not moving.
    bool ShowAim() const { return state_ == PoolState::Initial || state_ == PoolState::SettingUpShot; }
    const PoolTable& Table() const { return table_; }
    PoolTable& Table() { return table_; }
    const PoolBall& Cue() const { return table_.GetBall(cueBall); }
    const PoolBall& Eight() const { return table_.GetBall(eightBall); }
    const std::vector<PoolEvent>& Events() const { return events_; }
    /// Ticks since the last restart.
    int Tick() const { return tick_; }

    /// Aim assist (Exercise 3.5): runs a copy of the table with a shot at angle and reports the first contact
    /// of the cue ball with the eight ball, if any, within maxTicks. Only meaningful while balls are at rest.
    AimPrediction PredictShot(float angle, int maxTicks = 1200) const;
    /// PredictShot for the present aim.
    AimPrediction PredictShot() const { return PredictShot(aim_); }

  private:
    void AimAtEightBall();

    PoolTable table_;
    PoolState state_ = PoolState::Initial;
    float aim_ = 0.0f;
    int tick_ = 0;
    std::vector<PoolEvent> events_;
    std::vector<PoolEvent> pending_;
};

} // namespace tumble::classic
