// The Cannon Game (the book's Chapter 7; games.md section 4): the Object World. Every game object -- book,
// cannonball, and the cannon's mount, barrel and wheels -- is created in parallel in the Physics World, its
// body's userData pointing back at it. The cannon is four bodies in collision group -42 held by two wheel
// joints and a revolute joint (Section 7.4).
#pragma once

#include "book_world.h"

#include <list>
#include <memory>

namespace tumble::games {

/// A game object of the Cannon Game.
struct CannonObject {
    enum class Kind { Book, Ball, Mount, Barrel, Wheel };
    Kind kind = Kind::Book;
    Body* body = nullptr; ///< its Physics World body (userData points back here)
    int look = 0;         ///< which coloured sprite a book is drawn with
    int born = 0;         ///< tick of creation (cannonballs vanish after ball_lifetime)
    Vec2 lastVelocity;    ///< m/s at the previous tick, for the Chapter 7 collision sounds
};

/// How the cannon is built and fired (the options of Chapter 7's exercises change these).
struct CannonSetup {
    float x = 300.0f;           ///< px, the cannon's centre line
    float y0 = 62.0f;           ///< px, the surface it stands on
    float facing = 1.0f;        ///< +1 fires to the right, -1 to the left
    bool polygonBarrel = false; ///< Exercise 7.1: a tapered barrel
    bool limits = true;         ///< the barrel's revolute limits [-pi/4, 0] (off for rocket jumping)
    float muzzle = 85.0f;       ///< px from the barrel's centre where a ball appears
    float recoil = 0.5f;        ///< recoil impulse on the barrel as a share of the shot's
};

class CannonObjectWorld {
  public:
    /// Impulse on a fired cannonball, Physics World units (N s).
    static constexpr float shotImpulse = 200.0f;

    /// The world of the Getting Started edges plus the ledge at 62 px from x = 0 to width/2.
    CannonObjectWorld(float width, float height);
    ~CannonObjectWorld();
    CannonObjectWorld(const CannonObjectWorld&) = delete;
    CannonObjectWorld& operator=(const CannonObjectWorld&) = delete;

    /// The tower: `layers` layers at base x (px), even layers two books at x and x + 60, odd ones one at x + 30.
    void BuildTower(float x, int layers, int firstLook = 0);
    /// Assembles the cannon (games.md section 4).
    void BuildCannon(const CannonSetup& setup);

    /// Both wheel motors enabled at `speed` rad/s (+2 drives left), or off when `enabled` is false.
    void Drive(float speed, bool enabled = true);
    /// Turns the barrel in place by `delta` rad (counter-clockwise), kept within its limits when it has them.
    void TurnBarrel(float delta);
    /// The barrel's angle above the horizontal towards its facing, relative to the mount, rad.
    float BarrelAngle() const;
    /// Where a ball would appear, px.
    Vec2 MuzzlePoint() const;
    /// Fires a ball from the muzzle with the shot's impulse and the recoil on the barrel; returns it.
    CannonObject* Fire(int tick);
    /// Destroys the three joints, flings the parts apart and puts them in group 0 (Section 7.5).
    void Explode();
    bool Exploded() const { return exploded_; }

    /// Destroys an object and its body.
    void Destroy(CannonObject* object);
    void Step(float dt, int velocityIterations, int positionIterations);

    std::list<CannonObject>& Objects() { return objects_; }
    const std::list<CannonObject>& Objects() const { return objects_; }
    CannonObject* Part(CannonObject::Kind kind, int index = 0);
    const CannonObject* Part(CannonObject::Kind kind, int index = 0) const;
    int Count(CannonObject::Kind kind) const;
    World& Physics() { return *world_; }
    const World& Physics() const { return *world_; }
    Body* Ground() const { return ground_; }
    const CannonSetup& Setup() const { return setup_; }

  private:
    CannonObject& Add(CannonObject::Kind kind, int look = 0);

    std::unique_ptr<World> world_;
    Body* ground_ = nullptr;
    std::list<CannonObject> objects_; // a list: bodies keep pointers to their objects
    CannonSetup setup_;
    WheelJoint* wheelJoints_[2] = {nullptr, nullptr};
    RevoluteJoint* barrelJoint_ = nullptr;
    bool exploded_ = false;
};

} // namespace tumble::games
