// The painter registry (art.h). The kit's own painters are in art_*.cpp and register on first use.
#include <tumble/kit/art.h>

#include "art_painters.h"

#include <map>

namespace tumble::kit {

namespace {

std::map<std::string, Painter, std::less<>>& Registry() {
    static std::map<std::string, Painter, std::less<>> registry = [] {
        std::map<std::string, Painter, std::less<>> r;
        RegisterPoolPainters(r);
        RegisterToyPainters(r);
        RegisterMiscPainters(r);
        RegisterCannonPainters(r);
        return r;
    }();
    return registry;
}

} // namespace

void RegisterPainter(std::string_view name, Painter painter) {
    Registry()[std::string(name)] = std::move(painter);
}

bool Paint(std::string_view painter, const ArtRequest& request, Canvas& out) {
    auto& registry = Registry();
    auto it = registry.find(painter);
    if (it == registry.end()) return false;
    out = it->second(request);
    return true;
}

bool HasPainter(std::string_view painter) {
    return Registry().find(painter) != Registry().end();
}

std::vector<std::string> PainterNames() {
    std::vector<std::string> names;
    for (const auto& entry : Registry())
        names.push_back(entry.first);
    return names;
}

} // namespace tumble::kit
