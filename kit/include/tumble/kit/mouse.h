// The mouse as a game sees it (press, release, move, wheel) and the headless mouse script (`--mouse` on every
// program's command line, beside `--keys`). Positions are pixels of the window: origin at the top-left, x right,
// y down, as SDL and Dear ImGui count them (a game turns y into the Render World's y-up with Height() - y).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tumble::kit {

/// The buttons a script can press.
enum class MouseButton { Left, Right, Middle };

/// What happened.
enum class MouseAction { Down, Up, Move, Wheel };

/// One mouse event, delivered at the start of a tick, before the tick's Update (as key presses are).
struct MouseEvent {
    MouseAction action = MouseAction::Move;
    MouseButton button = MouseButton::Left; ///< for Down and Up
    float x = 0.0f;                         ///< window px from the left
    float y = 0.0f;                         ///< window px from the top
    int wheel = 0;                          ///< for Wheel: notches, positive away from the user (zoom in)
};

/// The script name of a button: "left", "right", "middle".
std::string MouseButtonName(MouseButton button);

/// A parsed `--mouse` script. Items, comma-separated, ticks counting from 0:
///   TICK:down:X:Y[:BUTTON]   press BUTTON (left, right or middle; default left) at (X, Y)
///   TICK:up:X:Y[:BUTTON]     release it at (X, Y)
///   TICK:move:X:Y            the cursor jumps to (X, Y)
///   FROM-TO:move:X:Y         the cursor glides in a straight line from where it is at the start of tick FROM
///                            to (X, Y), one move every tick, arriving at tick TO
///   TICK:wheel:N             N wheel notches (a non-zero whole number, positive zooms in) at the cursor
/// X and Y are whole window pixels. Presses and releases also move the cursor to where they happen.
class MouseScript {
  public:
    /// Parses `spec` and adds its items to the script. On failure returns false, sets `error` to one line naming
    /// the bad item and leaves the script unchanged.
    bool Parse(std::string_view spec, std::string& error);

    /// Adds the items of another script (the sum of several --mouse options).
    void Append(const MouseScript& other);

    /// Events delivered at `tick`, in order.
    std::vector<MouseEvent> EventsAt(int tick) const;

    /// Every resolved event with its tick, sorted by tick.
    struct TimedEvent {
        int tick = 0;
        MouseEvent event;
    };
    const std::vector<TimedEvent>& Events() const { return events_; }

    /// The largest X and Y named anywhere in the script (-1 when empty), for checking them against the window.
    int MaxX() const { return maxX_; }
    int MaxY() const { return maxY_; }

  private:
    struct Item {
        int from = 0; ///< first tick
        int to = 0;   ///< last tick (== from except for a glide)
        MouseEvent event;
        std::string text; ///< the item as written, for messages
    };
    /// Turns the items into per-tick events (glides become one move a tick); false with `error` when two
    /// glides overlap in time.
    static bool Resolve(const std::vector<Item>& items, std::vector<TimedEvent>& events, std::string& error);

    std::vector<Item> items_;
    std::vector<TimedEvent> events_;
    int maxX_ = -1;
    int maxY_ = -1;
};

} // namespace tumble::kit
