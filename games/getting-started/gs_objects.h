// Getting Started (the book's Chapter 5; games.md section 3): the Object World. Every game object -- a book or
// a ball -- is created in parallel in the Physics World; its body's userData points back at it, and
// destroying the object destroys its body. The Render World asks this class what to draw.
#pragma once

#include "book_world.h"

#include <list>
#include <memory>

namespace tumble::games {

/// A game object of the toy.
struct ToyObject {
    enum class Kind { Ball, Book };
    Kind kind = Kind::Book;
    Body* body = nullptr; ///< its Physics World body (userData points back here)
    int look = 0;         ///< which coloured sprite it is drawn with
    float scale = 1.0f;   ///< size against the standard book (Exercise 5.4)
};

class ToyObjectWorld {
  public:
    /// The most objects the list holds (the book's limit).
    static constexpr int capacity = 720;

    /// An empty world of the screen's size (px) with the world edges and gravity (m/s^2, downwards > 0).
    ToyObjectWorld(float width, float height, float gravity);
    ~ToyObjectWorld();
    ToyObjectWorld(const ToyObjectWorld&) = delete;
    ToyObjectWorld& operator=(const ToyObjectWorld&) = delete;

    /// Creates an object and its body at `centre` px; nullptr when the list is full.
    ToyObject* Create(ToyObject::Kind kind, Vec2 centre, const Material& material, int look, float scale = 1.0f);
    /// Destroys every object and its body.
    void Clear();
    /// Changes the material of every object of a kind (the presets of Table 5.1), keeping its size.
    void SetMaterial(ToyObject::Kind kind, const Material& material);
    /// One Physics World step of `dt` seconds.
    void Step(float dt, int velocityIterations, int positionIterations);

    const std::list<ToyObject>& Objects() const { return objects_; }
    int Count() const { return static_cast<int>(objects_.size()); }
    int Count(ToyObject::Kind kind) const;
    /// Every body asleep.
    bool Settled() const;
    /// The deepest overlap of any touching contact, m.
    float MaxPenetration() const;
    /// Bodies whose centre is outside the box of the edges (left of x = 0, right of x = width, below y = 0).
    int Escaped() const;
    /// Whether the upright box of `halfExtents` px around `centre` px is clear of every object.
    bool IsClear(Vec2 centre, Vec2 halfExtents) const;
    /// The highest point of the pile (an object's centre plus its half-diagonal), px, over the objects that rest
    /// on the edges directly or through other objects; 0 when there are none. Objects still falling are not
    /// counted, or every drop would raise the next one.
    float PileTop() const;
    const World& Physics() const { return *world_; }

  private:
    float width_, height_;
    std::unique_ptr<World> world_;
    const Body* edges_;            // the ground and the walls
    std::list<ToyObject> objects_; // a list: bodies keep pointers to their objects
};

} // namespace tumble::games
