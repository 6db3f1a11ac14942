// The kit's painters, by family (kit-private).
#pragma once

#include <tumble/kit/art.h>

#include <map>
#include <string>

namespace tumble::kit {

using PainterMap = std::map<std::string, Painter, std::less<>>;

void RegisterPoolPainters(PainterMap& painters); // pooltable, ball, cueball, eightball, ghostball, arrow
void RegisterToyPainters(PainterMap& painters);  // wallpaper, shinyball, woodcircle, stick, spring, woodiehead
void RegisterMiscPainters(PainterMap& painters); // panel, star, disc
/// book, cannonball, wheel, barrel, mount, thermometer, needle, stopwatch, sky (Part II)
void RegisterCannonPainters(PainterMap& painters);

/// A shiny ball: base colour, a soft shadowed rim and a specular highlight (light from the top-left).
void PaintShinyBall(Canvas& c, float cx, float cy, float r, Color base);

/// Wood grain colour at a point: rings along `along` with noise.
Color WoodColor(float u, float v, Color light, Color dark, unsigned seed);

} // namespace tumble::kit
