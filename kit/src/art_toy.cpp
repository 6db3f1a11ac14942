// Painters for the Ball and Spring Toy (games.md section 2): shiny balls and coiled springs for the
// springy bodies, wooden circles and sticks for the stiff ones, Woodie's head, and the room they play in.
#include "art_painters.h"

#include <algorithm>
#include <cmath>

namespace tumble::kit {

namespace {

int Or(int value, int fallback) {
    return value > 0 ? value : fallback;
}

const Color woodLight{222, 172, 112, 255};
const Color woodDark{170, 112, 60, 255};

Canvas Wallpaper(const ArtRequest& request) {
    const int w = Or(request.width, 1024), h = Or(request.height, 768);
    const float fh = static_cast<float>(h);
    Canvas c(w, h);
    const Color wall = request.hasColor ? request.color : Color{74, 96, 128, 255};
    const float floorTop = fh - 40.0f;
    c.ShadeRect(0, 0, w, h, [&](float x, float y) {
        if (y >= floorTop) { // floorboards running away from the viewer
            const float plank = std::floor(x / 96.0f + (y - floorTop) * 0.0f);
            Color col = WoodColor(x * 0.6f, (y - floorTop) * 4.0f + plank * 37.0f, Color{150, 102, 60, 255},
                                  Color{104, 66, 36, 255}, 21u);
            if (std::fmod(x, 96.0f) < 1.5f) col = Shade(col, 0.6f);
            return Shade(col, 0.8f + 0.2f * (y - floorTop) / 40.0f);
        }
        // Striped wallpaper with a faint diamond motif, darker towards the top of the room.
        const float stripe = std::fmod(x, 64.0f) < 32.0f ? 1.0f : 0.93f;
        const float dx = std::abs(std::fmod(x, 64.0f) - 32.0f), dy = std::abs(std::fmod(y, 64.0f) - 32.0f);
        const float motif = dx + dy < 6.0f ? 1.08f : 1.0f;
        const float light = 0.72f + 0.32f * (y / floorTop);
        return Shade(wall, stripe * motif * light);
    });
    // Skirting board.
    c.FillRect(0.0f, floorTop - 14.0f, static_cast<float>(w), floorTop, Color{232, 226, 210, 255});
    c.FillRect(0.0f, floorTop - 14.0f, static_cast<float>(w), floorTop - 12.0f, Color{255, 255, 250, 255});
    c.FillRect(0.0f, floorTop - 2.0f, static_cast<float>(w), floorTop, Color{150, 140, 120, 255});
    return c;
}

Canvas ShinyBall(const ArtRequest& request) {
    const int size = Or(request.width, 64);
    Canvas c(size, size);
    const float s = static_cast<float>(size);
    PaintShinyBall(c, 0.5f * s, 0.5f * s, 0.5f * s - 0.5f, request.hasColor ? request.color : Color{210, 40, 50, 255});
    return c;
}

// End grain of a log: rings around a centre off the middle (so the turn of the circle shows), bark rim and a
// dowel hole where the sticks join.
Canvas WoodCircle(const ArtRequest& request) {
    const int size = Or(request.width, 64);
    Canvas c(size, size);
    const float s = static_cast<float>(size), r = 0.5f * s - 0.5f, cx = 0.5f * s, cy = 0.5f * s;
    c.FillCircle(cx, cy, r, Color{92, 56, 28, 255});
    const float gx = cx + 0.18f * s, gy = cy - 0.1f * s;
    c.ShadeCircle(cx, cy, r - 3.0f, [&](float x, float y) {
        const float d = std::hypot(x - gx, y - gy) + 3.0f * ValueNoise(x * 0.15f, y * 0.15f, 31u);
        const float ring = 0.5f + 0.5f * std::sin(d * 0.9f);
        const float light = 1.05f - 0.25f * std::hypot(x - cx + 0.2f * s, y - cy + 0.2f * s) / s;
        return Shade(Mix(woodLight, woodDark, 0.65f * ring * ring), light);
    });
    c.DrawLine(gx, gy, cx - 0.38f * s, cy + 0.2f * s, 1.2f, Color{110, 68, 34, 160}); // a drying crack
    c.FillCircle(cx, cy, 0.09f * s, Color{70, 40, 20, 255});
    c.FillRing(cx, cy, r - 3.5f, r - 2.0f, Color{255, 235, 200, 90});
    return c;
}

// A stick along x: a rounded wooden rod with grain along its length.
Canvas Stick(const ArtRequest& request) {
    const int w = Or(request.width, 128), h = Or(request.height, 18);
    Canvas c(w, h);
    const float fw = static_cast<float>(w), fh = static_cast<float>(h), half = 0.5f * fh;
    c.FillRoundedRect(0.0f, 0.0f, fw, fh, half, Color{90, 54, 26, 255});
    c.ShadeRect(1, 1, w - 1, h - 1, [&](float x, float y) {
        const float across = (y - half) / (half - 1.0f); // -1 top .. 1 bottom: a round rod lit from above
        if (std::abs(across) > 1.0f) return Color{0, 0, 0, 0};
        const float light = 1.1f - 0.45f * (across + 1.0f) * 0.5f - 0.25f * across * across;
        const float distanceToEnd = std::min(x, fw - x);
        const float endCover = std::clamp(
            distanceToEnd - (half - std::sqrt(std::max(0.0f, 1.0f - across * across)) * (half - 1.0f)), 0.0f, 1.0f);
        Color col = Shade(WoodColor(x * 0.8f, y * 6.0f, woodLight, woodDark, 13u), light);
        col.a = static_cast<std::uint8_t>(255.0f * endCover);
        return col;
    });
    return c;
}

// A coiled spring along x: a helix of steel wire, back half of each turn darker than the front, with eyes
// at both ends.
Canvas Spring(const ArtRequest& request) {
    const int w = Or(request.width, 128), h = Or(request.height, 30);
    Canvas c(w, h);
    const float fw = static_cast<float>(w), fh = static_cast<float>(h), mid = 0.5f * fh;
    const float amp = 0.5f * fh - 3.0f, end = 10.0f;
    const int turns = 9;
    const Color steel = request.hasColor ? request.color : Color{196, 202, 212, 255};
    const float pitch = (fw - 2.0f * end) / static_cast<float>(turns);
    auto at = [&](float t) { // t in turns from the left end
        return std::pair<float, float>{end + t * pitch, mid - amp * std::cos(6.2831853f * t)};
    };
    const int steps = 24;
    for (int pass = 0; pass < 2; ++pass) // back wire first, then the front over it
        for (int i = 0; i < turns * steps; ++i) {
            const float t0 = static_cast<float>(i) / steps, t1 = static_cast<float>(i + 1) / steps;
            const bool front = std::sin(6.2831853f * (t0 + t1) * 0.5f) > 0.0f;
            if (front != (pass == 1)) continue;
            const auto [x0, y0] = at(t0);
            const auto [x1, y1] = at(t1);
            if (front) {
                c.DrawLine(x0, y0, x1, y1, 3.6f, Shade(steel, 0.55f));
                c.DrawLine(x0, y0 - 0.6f, x1, y1 - 0.6f, 2.2f, steel);
                c.DrawLine(x0, y0 - 1.0f, x1, y1 - 1.0f, 0.8f, Color{255, 255, 255, 200});
            } else {
                c.DrawLine(x0, y0, x1, y1, 2.6f, Shade(steel, 0.42f));
            }
        }
    for (float x : {end * 0.5f, fw - end * 0.5f}) { // the eyes the spring hangs from
        c.FillRing(x, mid, 2.5f, 5.0f, Shade(steel, 0.6f));
        c.FillRing(x, mid - 0.5f, 3.0f, 4.2f, steel);
    }
    c.DrawLine(end * 0.5f + 4.0f, mid, end, at(0.0f).second, 2.4f, steel);
    c.DrawLine(fw - end * 0.5f - 4.0f, mid, fw - end, at(static_cast<float>(turns)).second, 2.4f, steel);
    return c;
}

// Woodie's head: a turned wooden head with a simple carved face, seen from the front.
Canvas WoodieHead(const ArtRequest& request) {
    const int size = Or(request.width, 80);
    Canvas c(size, size);
    const float s = static_cast<float>(size), cx = 0.5f * s, cy = 0.5f * s;
    const float rx = 0.4f * s, ry = 0.47f * s;
    // The oval head: a disc squashed into an ellipse by shading row by row.
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float px = (static_cast<float>(x) + 0.5f - cx) / rx, py = (static_cast<float>(y) + 0.5f - cy) / ry;
            const float d = std::sqrt(px * px + py * py);
            const float cover = std::clamp((1.0f - d) * rx + 0.5f, 0.0f, 1.0f);
            if (cover <= 0.0f) continue;
            const float nz = std::sqrt(std::max(0.0f, 1.0f - d * d));
            const float light = std::clamp(0.45f + 0.65f * (-0.4f * px - 0.45f * py + 0.8f * nz), 0.3f, 1.15f);
            const Color wood = WoodColor(static_cast<float>(x) * 2.0f, static_cast<float>(y) * 0.8f + px * 20.0f,
                                         woodLight, woodDark, 17u);
            c.Blend(x, y, Shade(wood, light), cover);
        }
    const Color carve{70, 40, 20, 255};
    c.FillCircle(cx - 0.14f * s, cy - 0.06f * s, 0.055f * s, carve); // eyes
    c.FillCircle(cx + 0.14f * s, cy - 0.06f * s, 0.055f * s, carve);
    c.FillCircle(cx - 0.125f * s, cy - 0.075f * s, 0.018f * s, Color{255, 240, 220, 220});
    c.FillCircle(cx + 0.155f * s, cy - 0.075f * s, 0.018f * s, Color{255, 240, 220, 220});
    c.DrawLine(cx - 0.22f * s, cy - 0.17f * s, cx - 0.08f * s, cy - 0.19f * s, 0.03f * s, carve); // brows
    c.DrawLine(cx + 0.08f * s, cy - 0.19f * s, cx + 0.22f * s, cy - 0.17f * s, 0.03f * s, carve);
    for (int i = 0; i < 12; ++i) { // the smile, an arc of short strokes
        const float a0 = 0.55f + 2.05f * static_cast<float>(i) / 12.0f,
                    a1 = 0.55f + 2.05f * static_cast<float>(i + 1) / 12.0f;
        c.DrawLine(cx + 0.17f * s * std::cos(a0), cy + 0.08f * s + 0.12f * s * std::sin(a0),
                   cx + 0.17f * s * std::cos(a1), cy + 0.08f * s + 0.12f * s * std::sin(a1), 0.035f * s, carve);
    }
    c.FillCircle(cx - 0.24f * s, cy + 0.1f * s, 0.06f * s, Color{230, 110, 90, 70}); // rosy cheeks
    c.FillCircle(cx + 0.24f * s, cy + 0.1f * s, 0.06f * s, Color{230, 110, 90, 70});
    return c;
}

} // namespace

void RegisterToyPainters(PainterMap& painters) {
    painters["wallpaper"] = Wallpaper;
    painters["shinyball"] = ShinyBall;
    painters["woodcircle"] = WoodCircle;
    painters["stick"] = Stick;
    painters["spring"] = Spring;
    painters["woodiehead"] = WoodieHead;
}

} // namespace tumble::kit
