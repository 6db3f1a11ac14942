// Painters for Part II's programs (games.md sections 3-5): books with coloured covers, the cannon's barrel,
// mount and wheels, cannonballs, the thermometer and stopwatch of the HUD, and an outdoor sky. The games
// that use them come later; the art is here so that they only name it in their settings.
#include "art_painters.h"

#include <algorithm>
#include <cmath>

namespace tumble::kit {

namespace {

int Or(int value, int fallback) {
    return value > 0 ? value : fallback;
}

// A hardback standing upright, seen from the front: coloured cover with a darker spine band at the left,
// gilt title bands, a page edge showing at the right.
Canvas Book(const ArtRequest& request) {
    const int w = Or(request.width, 54), h = Or(request.height, 64);
    const float fw = static_cast<float>(w), fh = static_cast<float>(h);
    Canvas c(w, h);
    const Color cover = request.hasColor ? request.color : Color{176, 40, 44, 255};
    c.FillRoundedRect(0.0f, 0.0f, fw, fh, 3.0f, Shade(cover, 0.55f));
    c.FillRect(fw - 5.0f, 2.0f, fw - 1.0f, fh - 2.0f, Color{236, 228, 204, 255}); // pages
    for (float y = 4.0f; y < fh - 3.0f; y += 3.0f)
        c.FillRect(fw - 5.0f, y, fw - 1.0f, y + 0.6f, Color{200, 190, 166, 255});
    c.ShadeRect(1, 1, w - 5, h - 1, [&](float x, float y) {
        const float grain = 0.95f + 0.08f * ValueNoise(x * 0.5f, y * 0.5f, 61u);
        const float light = 1.1f - 0.25f * (x / fw) - 0.1f * (y / fh);
        return Shade(cover, grain * light);
    });
    c.FillRect(1.0f, 1.0f, 0.18f * fw, fh - 1.0f, Shade(cover, 0.7f)); // spine
    const Color gilt{226, 190, 92, 255};
    for (float y : {0.18f * fh, 0.82f * fh})
        c.FillRect(0.26f * fw, y, fw - 10.0f, y + 2.0f, gilt);
    c.FillRoundedRect(0.32f * fw, 0.38f * fh, fw - 14.0f, 0.58f * fh, 2.0f, Fade(gilt, 0.85f)); // title label
    return c;
}

Canvas Cannonball(const ArtRequest& request) {
    const int size = Or(request.width, 32);
    Canvas c(size, size);
    const float s = static_cast<float>(size);
    PaintShinyBall(c, 0.5f * s, 0.5f * s, 0.5f * s - 0.5f, request.hasColor ? request.color : Color{60, 62, 70, 255});
    return c;
}

// A cart wheel: iron tyre, wooden felloe, six spokes and a hub.
Canvas Wheel(const ArtRequest& request) {
    const int size = Or(request.width, 32);
    Canvas c(size, size);
    const float s = static_cast<float>(size), r = 0.5f * s - 0.5f, cx = 0.5f * s, cy = 0.5f * s;
    const Color wood{170, 112, 60, 255}, iron{70, 72, 78, 255};
    c.FillCircle(cx, cy, r, iron);
    c.FillRing(cx, cy, 0.7f * r, 0.86f * r, wood);
    for (int k = 0; k < 6; ++k) {
        const float a = 3.14159265f * static_cast<float>(k) / 3.0f;
        c.DrawLine(cx, cy, cx + 0.75f * r * std::cos(a), cy + 0.75f * r * std::sin(a), std::max(1.5f, 0.12f * s), wood);
    }
    c.FillCircle(cx, cy, 0.22f * r, Shade(wood, 0.7f));
    c.FillCircle(cx, cy, 0.09f * r, iron);
    c.FillRing(cx, cy, r - 1.2f, r, Color{150, 152, 160, 255});
    return c;
}

// The barrel along x, muzzle to the right: a bronze tube with reinforcing rings and a darker breech.
Canvas Barrel(const ArtRequest& request) {
    const int w = Or(request.width, 134), h = Or(request.height, 44);
    const float fw = static_cast<float>(w), fh = static_cast<float>(h), mid = 0.5f * fh;
    Canvas c(w, h);
    const Color bronze = request.hasColor ? request.color : Color{176, 128, 62, 255};
    c.FillRoundedRect(0.0f, 2.0f, fw, fh - 2.0f, 0.45f * fh, Shade(bronze, 0.5f));
    c.ShadeRect(1, 3, w - 1, h - 3, [&](float x, float y) {
        const float across = (y - mid) / (mid - 3.0f);
        if (std::abs(across) > 1.0f) return Color{0, 0, 0, 0};
        const float taper = 1.0f - 0.18f * (x / fw); // thinner towards the muzzle
        if (std::abs(across) > taper && x > 0.25f * fw) return Color{0, 0, 0, 0};
        const float light = 1.15f - 0.5f * (across + 1.0f) * 0.5f - 0.3f * across * across;
        return Shade(bronze, light);
    });
    for (float x : {0.22f * fw, 0.5f * fw, fw - 8.0f})
        c.FillRect(x, 2.0f, x + 5.0f, fh - 2.0f, Shade(bronze, 0.75f));
    c.FillCircle(4.0f, mid, 0.3f * fh, Shade(bronze, 0.6f)); // the cascabel at the breech
    return c;
}

// The mount: a wooden triangle (apex up) with iron bolts.
Canvas Mount(const ArtRequest& request) {
    const int w = Or(request.width, 128), h = Or(request.height, 64);
    const float fw = static_cast<float>(w), fh = static_cast<float>(h);
    Canvas c(w, h);
    const Color light{150, 100, 54, 255}, dark{100, 62, 30, 255};
    c.FillPolygon({0.0f, fh, fw, fh, 0.5f * fw, 0.0f}, dark);
    Canvas grain(w, h);
    grain.ShadeRect(0, 0, w, h, [&](float x, float y) { return WoodColor(x * 2.0f, y * 2.0f, light, dark, 71u); });
    c.ShadeRect(0, 0, w, h, [&](float x, float y) {
        // Inside the triangle shrunk by 3 px: the wood; the rim stays dark.
        const float half = 0.5f * fw * (y / fh) - 3.0f;
        if (y < 5.0f || y > fh - 3.0f || std::abs(x - 0.5f * fw) > half) return Color{0, 0, 0, 0};
        return grain.Get(static_cast<int>(x), static_cast<int>(y));
    });
    for (float x : {0.3f * fw, 0.7f * fw})
        c.FillCircle(x, fh - 9.0f, 3.0f, Color{60, 60, 66, 255});
    c.FillCircle(0.5f * fw, 0.45f * fh, 4.0f, Color{60, 60, 66, 255});
    return c;
}

// The HUD thermometer lying along x: a glass tube with a red bulb at the left and a scale.
Canvas Thermometer(const ArtRequest& request) {
    const int w = Or(request.width, 280), h = Or(request.height, 40);
    const float fw = static_cast<float>(w), fh = static_cast<float>(h), mid = 0.5f * fh;
    Canvas c(w, h);
    c.FillRoundedRect(14.0f, mid - 8.0f, fw - 2.0f, mid + 8.0f, 8.0f, Color{230, 236, 244, 230});
    c.FillRoundedRect(16.0f, mid - 6.0f, fw - 4.0f, mid + 6.0f, 6.0f, Color{250, 252, 255, 255});
    c.FillCircle(18.0f, mid, 0.45f * fh, Color{230, 236, 244, 230});
    c.FillCircle(18.0f, mid, 0.38f * fh, Color{210, 30, 30, 255});
    c.FillRect(18.0f, mid - 3.0f, 40.0f, mid + 3.0f, Color{210, 30, 30, 255});
    for (int k = 0; k <= 10; ++k) {
        const float x = 40.0f + (fw - 50.0f) * static_cast<float>(k) / 10.0f;
        c.FillRect(x - 0.6f, mid - 6.0f, x + 0.6f, mid - (k % 5 == 0 ? 0.0f : 2.5f), Color{60, 60, 70, 255});
    }
    c.FillCircle(14.0f, mid - 5.0f, 3.0f, Color{255, 255, 255, 150});
    return c;
}

// A needle for a gauge: a thin red pointer from the sprite's centre to the right (or its colour).
Canvas Needle(const ArtRequest& request) {
    const int w = Or(request.width, 60), h = Or(request.height, 8);
    const float fw = static_cast<float>(w), mid = 0.5f * static_cast<float>(h);
    Canvas c(w, h);
    const Color col = request.hasColor ? request.color : Color{200, 24, 24, 255};
    c.FillPolygon(
        {0.5f * fw, mid - 0.4f * static_cast<float>(h), fw - 1.0f, mid, 0.5f * fw, mid + 0.4f * static_cast<float>(h)},
        col);
    c.FillCircle(0.5f * fw, mid, 0.45f * static_cast<float>(h), Shade(col, 0.7f));
    return c;
}

// The stopwatch face: a steel case with a crown, a white dial and 60 ticks (the hand is a "needle").
Canvas Stopwatch(const ArtRequest& request) {
    const int size = Or(request.width, 96);
    Canvas c(size, size + size / 8);
    const float s = static_cast<float>(size), cx = 0.5f * s, cy = 0.5f * s + s / 8.0f, r = 0.5f * s - 1.0f;
    c.FillRoundedRect(cx - 0.08f * s, 0.0f, cx + 0.08f * s, 0.16f * s, 2.0f, Color{150, 154, 162, 255});
    PaintShinyBall(c, cx, cy, r, Color{170, 174, 184, 255});
    c.FillCircle(cx, cy, 0.84f * r, Color{250, 250, 246, 255});
    for (int k = 0; k < 60; ++k) {
        const float a = 6.2831853f * static_cast<float>(k) / 60.0f;
        const float r0 = (k % 5 == 0 ? 0.66f : 0.74f) * r;
        c.DrawLine(cx + r0 * std::sin(a), cy - r0 * std::cos(a), cx + 0.8f * r * std::sin(a),
                   cy - 0.8f * r * std::cos(a), k % 5 == 0 ? 2.0f : 1.0f, Color{40, 40, 50, 255});
    }
    return c;
}

// An outdoor background: sky fading to the horizon, soft clouds, a grassy strip at the bottom.
Canvas Sky(const ArtRequest& request) {
    const int w = Or(request.width, 1024), h = Or(request.height, 768);
    const float fh = static_cast<float>(h);
    Canvas c(w, h);
    const Color top{70, 130, 200, 255}, horizon{190, 220, 240, 255}, grass{76, 140, 60, 255};
    c.ShadeRect(0, 0, w, h, [&](float x, float y) {
        if (y > fh - 12.0f) return Shade(grass, 0.85f + 0.2f * ValueNoise(x * 0.3f, y * 0.3f, 81u));
        Color col = Mix(top, horizon, y / fh);
        const float cloud =
            ValueNoise(x * 0.006f, y * 0.02f, 83u) * 0.7f + ValueNoise(x * 0.02f, y * 0.05f, 84u) * 0.3f;
        const float k = std::clamp((cloud - 0.55f) * 3.0f, 0.0f, 0.8f) * (1.0f - y / fh);
        return Mix(col, Color{255, 255, 255, 255}, k);
    });
    return c;
}

} // namespace

void RegisterCannonPainters(PainterMap& painters) {
    painters["book"] = Book;
    painters["cannonball"] = Cannonball;
    painters["wheel"] = Wheel;
    painters["barrel"] = Barrel;
    painters["mount"] = Mount;
    painters["thermometer"] = Thermometer;
    painters["needle"] = Needle;
    painters["stopwatch"] = Stopwatch;
    painters["sky"] = Sky;
}

} // namespace tumble::kit
