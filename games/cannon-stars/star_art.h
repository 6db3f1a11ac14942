// The sprite of the Chapter 8 stars: a five-pointed star with a soft glow, in the sprite's colour.
#pragma once

namespace tumble::games {

/// Registers the painter "sparkstar" (once; later calls do nothing).
void RegisterStarArt();

} // namespace tumble::games
