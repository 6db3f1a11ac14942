// The Cannon Game with a contact listener (the book's Chapter 8; games.md section 5): the Chapter 7 game with
// its collision feedback replaced by StarFeedback, and Exercise 8.1's option no_star_in_star.
#pragma once

#include <tumble/kit.h>

namespace tumble::games {

/// The program `cannon-stars`: the Cannon Game's options plus no_star_in_star.
kit::GameInfo CannonStarsInfo();

} // namespace tumble::games
