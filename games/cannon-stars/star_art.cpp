// The Chapter 8 star's painter (see star_art.h). Image coordinates: x right, y down.
#include "star_art.h"

#include <tumble/kit/art.h>

#include <cmath>
#include <vector>

namespace tumble::games {

namespace {

// A glow that falls off with distance, four thin rays of light, and a five-pointed star lit towards its centre.
kit::Canvas SparkStar(const kit::ArtRequest& request) {
    const int size = request.width > 0 ? request.width : 32;
    kit::Canvas c(size, size);
    const float s = static_cast<float>(size), mid = 0.5f * s, r = mid - 1.0f;
    const kit::Color col = request.hasColor ? request.color : kit::Color{255, 255, 255, 255};
    c.ShadeCircle(mid, mid, r, [&](float x, float y) {
        const float d = std::hypot(x - mid, y - mid) / r;
        return kit::Fade(col, 0.45f * (1.0f - d) * (1.0f - d));
    });
    c.DrawLine(mid, 1.0f, mid, s - 1.0f, 1.2f, kit::Fade(col, 0.5f));
    c.DrawLine(1.0f, mid, s - 1.0f, mid, 1.2f, kit::Fade(col, 0.5f));
    for (int layer = 0; layer < 2; ++layer) { // the star, then a paler, smaller one inside it
        const float outer = layer == 0 ? 0.8f * r : 0.45f * r;
        std::vector<float> points;
        for (int i = 0; i < 10; ++i) {
            const float a = -0.5f * 3.14159265f + 3.14159265f * static_cast<float>(i) / 5.0f;
            const float rr = i % 2 ? 0.45f * outer : outer;
            points.push_back(mid + rr * std::cos(a));
            points.push_back(mid + rr * std::sin(a));
        }
        c.FillPolygon(points, layer == 0 ? col : kit::Mix(col, kit::Color{255, 255, 255, 255}, 0.6f));
    }
    return c;
}

} // namespace

void RegisterStarArt() {
    if (kit::HasPainter("sparkstar")) return;
    kit::RegisterPainter("sparkstar", SparkStar);
}

} // namespace tumble::games
