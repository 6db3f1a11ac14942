// The book's programs as the launcher lists them: title, chapter, keys, and the scripted demo a machine
// with no display runs instead.
#pragma once

#include <string>
#include <vector>

namespace tumble::games {

struct CatalogueEntry {
    std::string program;              ///< executable name in bin/
    std::string title;                ///< the book's title for it
    std::string chapter;              ///< where in the book
    std::string keys;                 ///< one line of keys
    std::string demoKeys;             ///< the headless demo's --keys
    int demoTicks = 600;              ///< the headless demo's --ticks
    std::vector<int> screenshotTicks; ///< ticks the headless demo saves
};

/// Every program of the book, in the book's order (later ones may not be built yet).
const std::vector<CatalogueEntry>& Catalogue();

} // namespace tumble::games
