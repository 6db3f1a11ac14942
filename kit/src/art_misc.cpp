// General painters: the launcher's panel, a star, a plain disc.
#include "art_painters.h"

#include <algorithm>
#include <cmath>

namespace tumble::kit {

namespace {

int Or(int value, int fallback) {
    return value > 0 ? value : fallback;
}

Canvas Panel(const ArtRequest& request) {
    const int w = Or(request.width, 1024), h = Or(request.height, 768);
    Canvas c(w, h);
    const Color base = request.hasColor ? request.color : Color{28, 34, 52, 255};
    const float fw = static_cast<float>(w), fh = static_cast<float>(h);
    c.ShadeRect(0, 0, w, h, [&](float x, float y) {
        const float dx = x / fw - 0.5f, dy = y / fh - 0.35f;
        const float glow = 1.25f - 0.9f * (dx * dx + dy * dy);
        const bool grid = std::fmod(x, 32.0f) < 1.0f || std::fmod(y, 32.0f) < 1.0f;
        return Shade(base, glow * (grid ? 1.18f : 1.0f));
    });
    return c;
}

Canvas Star(const ArtRequest& request) {
    const int size = Or(request.width, 32);
    Canvas c(size, size);
    const float s = static_cast<float>(size), r = 0.5f * s - 1.0f;
    const Color col = request.hasColor ? request.color : Color{255, 255, 255, 255};
    std::vector<float> points;
    for (int i = 0; i < 10; ++i) {
        const float a = -1.5707963f + 3.14159265f * static_cast<float>(i) / 5.0f;
        const float rr = i % 2 ? 0.42f * r : r;
        points.push_back(0.5f * s + rr * std::cos(a));
        points.push_back(0.5f * s + rr * std::sin(a));
    }
    c.FillCircle(0.5f * s, 0.5f * s, 0.5f * r, Fade(col, 0.35f));
    c.FillPolygon(points, col);
    return c;
}

Canvas Disc(const ArtRequest& request) {
    const int size = Or(request.width, 32);
    Canvas c(size, size);
    const float s = static_cast<float>(size);
    c.FillCircle(0.5f * s, 0.5f * s, 0.5f * s - 0.5f, request.hasColor ? request.color : Color{255, 255, 255, 255});
    return c;
}

} // namespace

void RegisterMiscPainters(PainterMap& painters) {
    painters["panel"] = Panel;
    painters["star"] = Star;
    painters["disc"] = Disc;
}

} // namespace tumble::kit
