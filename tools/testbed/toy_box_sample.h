// The Getting Started toy's world (spec/games.md section 3) as the book_drop recipe of the scenes module builds it:
// the screen box of 102.4 x 76.8 m (the ground edge and two walls), and the recipe's books and balls dropped into
// it one at a time from just above the screen, alternating kinds. The book's samples and Chapter 5's exercises
// share it.
#pragma once

#include "recipe_sample.h"

namespace tumble::testbed {

/// A body's material for the Table 5.1 presets.
struct ToyMaterial {
    float density = 1.0f;
    float restitution = 0.3f;
};

class ToyBoxSample : public RecipeSample {
  public:
    explicit ToyBoxSample(const SampleContext& context);

    /// Space drops one object, Backspace empties the box (as in the toy).
    void Keyboard(kit::Key key) override;
    void Summary(kit::Json& summary) const override;

  protected:
    /// Drops the next object of the recipe (books and balls alternate) just above the screen at the recipe's x,
    /// scaled by `scale`, with the given materials when set. Does nothing once the toy's 720 are in.
    Body* DropNext(float scale = 1.0f, const ToyMaterial* ball = nullptr, const ToyMaterial* book = nullptr);
    /// True when the next object dropped is a book.
    bool NextIsBook() const;
    /// Destroys every dropped object.
    void Clear();
    int Dropped() const { return static_cast<int>(m_objects.size()); }
    const std::vector<Body*>& Objects() const { return m_objects; }
    /// Bodies whose centre has left the box (none should).
    int Escaped() const;

  private:
    std::vector<Body*> m_objects;
    int m_next = 0; // index into DynamicIndices()
};

} // namespace tumble::testbed
