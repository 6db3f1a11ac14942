// The launcher's list of programs (games.md).
#include "catalogue.h"

namespace tumble::games {

const std::vector<CatalogueEntry>& Catalogue() {
    static const std::vector<CatalogueEntry> entries = {
        {"pool",
         "Eight-Ball Pool End Game",
         "Part I, Chapter 3",
         "\u2191\u2193 place the cue ball, \u2190\u2192 aim, Space shoot / play again",
         // Aim 0.08 rad below the eight ball: it runs off the cushions into the bottom side pocket.
         "10-17:right,30:space",
         420,
         {25, 45, 419}},
        {"ballspring",
         "Ball and Spring Toy",
         "Part I, Chapter 4",
         "Space poke, Enter restart, Backspace next body",
         // Straight to Woodie, drop him, poke him twice.
         "0-13:backspace,150:space,300:space",
         480,
         {60, 170, 479}},
        {"getting-started",
         "Getting Started",
         "Part II, Chapter 5",
         "Space drop a ball or a book, Backspace clear",
         "0-120:space",
         300,
         {299}},
        {"cannon",
         "The Cannon Game",
         "Part II, Chapter 7",
         "\u2191\u2193 barrel, \u2190\u2192 drive, Space fire",
         "30:space,90:space",
         300,
         {299}},
        {"cannon-stars",
         "Cannon Game with a contact listener",
         "Part II, Chapter 8",
         "as the Cannon Game; stars where things hit",
         "30:space,90:space",
         300,
         {299}},
        {"testbed",
         "The engine's testbed",
         "Part II, the engine",
         "mouse drag, right-drag pan, wheel zoom, P pause, O step, R restart",
         // The default sample, the car, driving right.
         "20:d",
         240,
         {239}},
        {"manifold-experiment",
         "The manifold experiment",
         "Appendix C",
         "a command-line tool: prints a table",
         "",
         300,
         {}},
    };
    return entries;
}

} // namespace tumble::games
