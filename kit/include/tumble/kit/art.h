// Code-drawn sprites. A painter makes one picture from a size and an optional colour; settings.xml names
// the painter of each sprite (`art=`). The kit's own painters cover the book's games; a game may register
// more before it runs.
//
// Painters: pooltable, ball (shiny, `color`), cueball, eightball, ghostball, ballshadow, arrow, wallpaper (the
// toy's room), shinyball, woodcircle, stick, spring, woodiehead, panel (the launcher's), star, disc, and for
// Part II book (`color` cover), cannonball, wheel, barrel, mount, thermometer, needle, stopwatch, sky.
#pragma once

#include <tumble/kit/canvas.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace tumble::kit {

/// What a painter is asked for. width/height 0 mean the painter's own size.
struct ArtRequest {
    int width = 0;
    int height = 0;
    bool hasColor = false;
    Color color;
};

using Painter = std::function<Canvas(const ArtRequest&)>;

/// Adds (or replaces) a painter.
void RegisterPainter(std::string_view name, Painter painter);

/// Paints with the named painter; false when there is none.
bool Paint(std::string_view painter, const ArtRequest& request, Canvas& out);

/// True when a painter of that name exists.
bool HasPainter(std::string_view painter);

/// Names of the painters known, sorted.
std::vector<std::string> PainterNames();

} // namespace tumble::kit
