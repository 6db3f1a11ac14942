// Code-drawn sprites of the Cannon Game: the sky with the wooden platform (two for two players), the black
// iron barrel, the mount, spoked wheels, the thermometer with its needles and the stopwatch with its hand.
#pragma once

namespace tumble::games {

/// Registers cannonsky, cannonsky2, barrel, mount, wheel, thermometer, needle, stopwatch and stopwatchhand (once).
void RegisterCannonArt();

} // namespace tumble::games
