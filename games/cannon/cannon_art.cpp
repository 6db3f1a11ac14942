// The Cannon Game's painters (see cannon_art.h). Image coordinates: x right, y down.
#include "cannon_art.h"

#include "book_art.h"

#include <tumble/kit/art.h>

#include <algorithm>
#include <cmath>

namespace tumble::games {

using kit::Canvas;
using kit::Color;

namespace {

int Or(int v, int fallback) {
    return v > 0 ? v : fallback;
}

Color Wood(float x, float y, unsigned seed) {
    const float n = kit::ValueNoise(x / 40.0f, y / 3.0f, seed);
    const float rings = 0.5f + 0.5f * std::sin(y * 0.9f + 6.0f * n);
    return kit::Mix(Color{150, 98, 52, 255}, Color{112, 68, 34, 255}, 0.6f * rings + 0.2f * n);
}

// A wooden platform (a ledge 62 px high) from x = left to right on posts with cross braces.
void Platform(Canvas& c, float left, float right) {
    const int h = c.Height();
    const float fh = static_cast<float>(h), top = fh - 62.0f;
    for (float x = left + 30.0f; x < right; x += 120.0f) { // posts
        c.ShadeRect(static_cast<int>(x), static_cast<int>(top), static_cast<int>(x + 16.0f), h,
                    [&](float px, float py) { return kit::Shade(Wood(py, px * 3.0f, 5u), 0.8f); });
    }
    for (float x = left + 30.0f; x + 120.0f < right; x += 120.0f) { // braces
        c.DrawLine(x + 8.0f, top + 16.0f, x + 128.0f, fh - 4.0f, 7.0f, Color{104, 64, 32, 255});
        c.DrawLine(x + 128.0f, top + 16.0f, x + 8.0f, fh - 4.0f, 7.0f, Color{96, 58, 30, 255});
    }
    c.ShadeRect(static_cast<int>(left), static_cast<int>(top), static_cast<int>(right), static_cast<int>(top + 18.0f),
                [&](float px, float py) {
                    const bool seam = std::fmod(px, 96.0f) < 1.5f || py > top + 16.0f;
                    return kit::Shade(Wood(px, py, 9u), seam ? 0.55f : 1.0f + 0.25f * (top + 4.0f > py));
                });
    c.FillRect(left, top, right, top + 2.0f, Color{196, 146, 92, 255}); // the lit top edge
}

// The sky, and on the left half the wooden platform (the ledge, 62 px high).
Canvas CannonSky(const kit::ArtRequest& request) {
    const int w = Or(request.width, 1024), h = Or(request.height, 768);
    Canvas c(w, h);
    PaintSky(c, 11u);
    Platform(c, 0.0f, 0.5f * static_cast<float>(w));
    return c;
}

// Exercise 7.5: the sky with a platform on either side (each 0.4 of the width), the pit between them.
Canvas CannonSkyTwo(const kit::ArtRequest& request) {
    const int w = Or(request.width, 1024), h = Or(request.height, 768);
    Canvas c(w, h);
    PaintSky(c, 11u);
    const float fw = static_cast<float>(w);
    Platform(c, 0.0f, 0.4f * fw);
    Platform(c, 0.6f * fw, fw);
    return c;
}

// Black iron: the cascabel knob at the breech (left), reinforcing rings, the swell at the muzzle (right).
Canvas Barrel(const kit::ArtRequest& request) {
    const int w = Or(request.width, 134), h = Or(request.height, 44);
    Canvas c(w, h);
    const float fw = static_cast<float>(w), fh = static_cast<float>(h), mid = 0.5f * fh;
    const auto iron = [&](float y) {
        const float t = (y - mid) / mid; // -1 top .. 1 bottom; light from above
        return kit::Shade(Color{52, 54, 60, 255}, 1.5f - 0.9f * std::abs(t + 0.35f));
    };
    c.FillCircle(7.0f, mid, 6.5f, Color{40, 40, 44, 255});
    std::vector<float> body = {12.0f,      mid - 0.5f * fh + 1.0f, fw - 10.0f, mid - 0.34f * fh,
                               fw - 10.0f, mid + 0.34f * fh,       12.0f,      mid + 0.5f * fh - 1.0f};
    c.FillPolygon(body, Color{30, 30, 34, 255});
    c.ShadeRect(13, 2, w - 10, h - 2, [&](float x, float y) {
        const float half = 0.5f * fh - 1.5f - (0.16f * fh) * (x - 12.0f) / (fw - 22.0f);
        Color col = iron(y);
        col.a = std::abs(y - mid) < half ? 255 : 0;
        return col;
    });
    for (float x : {16.0f, 30.0f, 0.62f * fw})
        c.FillRect(x, 1.0f, x + 5.0f, fh - 1.0f, Color{24, 24, 28, 255});
    c.FillRect(fw - 12.0f, mid - 0.42f * fh, fw, mid + 0.42f * fh, Color{26, 26, 30, 255}); // muzzle swell
    c.FillRect(fw - 11.0f, mid - 0.36f * fh, fw - 1.0f, mid - 0.26f * fh, Color{110, 112, 120, 255});
    c.FillRect(fw - 3.0f, mid - 0.2f * fh, fw, mid + 0.2f * fh, Color{8, 8, 10, 255}); // the bore
    return c;
}

// The carriage: a wooden triangle with iron edging and bolts, apex at the top centre.
Canvas Mount(const kit::ArtRequest& request) {
    const int w = Or(request.width, 128), h = Or(request.height, 64);
    Canvas c(w, h);
    const float fw = static_cast<float>(w), fh = static_cast<float>(h);
    c.FillPolygon({0.5f * fw, 0.0f, fw, fh, 0.0f, fh}, Color{40, 30, 24, 255});
    Canvas inner(w, h);
    c.ShadeRect(0, 0, w, h, [&](float x, float y) {
        const float left = 0.5f * fw - (0.5f * fw - 6.0f) * (y - 5.0f) / (fh - 10.0f);
        const bool in = y > 7.0f && y < fh - 5.0f && std::abs(x - 0.5f * fw) < 0.5f * fw - left + 0.0f;
        Color col = Wood(x, y * 2.0f, 21u);
        col.a = in ? 255 : 0;
        return col;
    });
    for (float x : {0.3f * fw, 0.5f * fw, 0.7f * fw})
        c.FillCircle(x, fh - 10.0f, 2.5f, Color{30, 30, 34, 255});
    c.FillCircle(0.5f * fw, 10.0f, 3.0f, Color{30, 30, 34, 255});
    return c;
}

// A spoked wheel: iron tyre, wooden felloe, eight spokes, iron hub.
Canvas Wheel(const kit::ArtRequest& request) {
    const int s = Or(request.width, 32);
    Canvas c(s, s);
    const float r = 0.5f * static_cast<float>(s), o = r;
    c.FillRing(o, o, r - 3.0f, r - 0.3f, Color{28, 28, 32, 255});
    c.FillRing(o, o, r - 5.5f, r - 3.0f, Color{130, 84, 44, 255});
    for (int i = 0; i < 8; ++i) {
        const float a = static_cast<float>(i) * 3.14159265f / 4.0f;
        c.DrawLine(o, o, o + (r - 4.0f) * std::cos(a), o + (r - 4.0f) * std::sin(a), 1.8f, Color{150, 100, 54, 255});
    }
    c.FillCircle(o, o, 0.22f * r, Color{36, 36, 40, 255});
    c.FillCircle(o - 0.5f, o - 0.5f, 0.08f * r, Color{150, 150, 160, 255});
    return c;
}

// A horizontal thermometer: bulb on the left, the scale from x = 25 (0 degrees) to x = 281 (178), the
// danger zone from 150 degrees on in red.
Canvas Thermometer(const kit::ArtRequest& request) {
    const int w = Or(request.width, 280), h = Or(request.height, 44);
    Canvas c(w, h);
    const float mid = 0.5f * static_cast<float>(h);
    c.FillRoundedRect(0.0f, mid - 14.0f, static_cast<float>(w), mid + 14.0f, 14.0f, Color{240, 240, 236, 220});
    c.FillRoundedRect(16.0f, mid - 5.0f, static_cast<float>(w) - 10.0f, mid + 5.0f, 5.0f, Color{206, 206, 210, 255});
    const float danger = 25.0f + 256.0f * 150.0f / 178.0f;
    c.FillRect(danger, mid - 5.0f, static_cast<float>(w) - 12.0f, mid + 5.0f, Color{236, 120, 110, 255});
    c.FillRect(16.0f, mid - 2.5f, 25.0f, mid + 2.5f, Color{214, 40, 36, 255});
    c.FillCircle(13.0f, mid, 11.0f, Color{214, 40, 36, 255});
    c.FillCircle(10.0f, mid - 3.5f, 3.0f, Color{255, 170, 160, 255});
    for (int t = 0; t <= 170; t += 10) {
        const float x = 25.0f + 256.0f * static_cast<float>(t) / 178.0f;
        c.FillRect(x - 0.6f, mid + 6.0f, x + 0.6f, mid + (t % 50 == 0 ? 13.0f : 10.0f), Color{60, 60, 70, 255});
    }
    return c;
}

// A needle pointing down at the scale (red; the maximum's needle is tinted by its colour).
Canvas Needle(const kit::ArtRequest& request) {
    const int w = Or(request.width, 14), h = Or(request.height, 30);
    Canvas c(w, h);
    const Color col = request.hasColor ? request.color : Color{200, 20, 20, 255};
    const float fw = static_cast<float>(w), fh = static_cast<float>(h);
    c.FillPolygon({0.0f, 0.0f, fw, 0.0f, 0.5f * fw, fh}, kit::Shade(col, 0.6f));
    c.FillPolygon({1.5f, 1.0f, fw - 1.5f, 1.0f, 0.5f * fw, fh - 3.0f}, col);
    return c;
}

Canvas Stopwatch(const kit::ArtRequest& request) {
    const int s = Or(request.width, 84);
    Canvas c(s, s + 12);
    const float r = 0.5f * static_cast<float>(s) - 1.0f, cx = 0.5f * static_cast<float>(s), cy = r + 13.0f;
    c.FillRoundedRect(cx - 6.0f, 0.0f, cx + 6.0f, 10.0f, 2.0f, Color{170, 170, 180, 255}); // the crown
    c.FillRect(cx - 3.0f, 8.0f, cx + 3.0f, 14.0f, Color{130, 130, 140, 255});
    c.FillCircle(cx, cy, r, Color{150, 150, 160, 255});
    c.FillCircle(cx, cy, r - 4.0f, Color{250, 250, 244, 255});
    for (int i = 0; i < 60; ++i) {
        const float a = static_cast<float>(i) * 3.14159265f / 30.0f;
        const float r0 = r - (i % 5 == 0 ? 12.0f : 8.0f);
        c.DrawLine(cx + r0 * std::sin(a), cy - r0 * std::cos(a), cx + (r - 6.0f) * std::sin(a),
                   cy - (r - 6.0f) * std::cos(a), i % 5 == 0 ? 2.0f : 1.0f, Color{50, 50, 60, 255});
    }
    return c;
}

// The stopwatch's hand, drawn centred on the dial's centre: the pointer in the upper half.
Canvas StopwatchHand(const kit::ArtRequest& request) {
    const int w = Or(request.width, 8), h = Or(request.height, 72);
    Canvas c(w, h);
    const float cx = 0.5f * static_cast<float>(w), cy = 0.5f * static_cast<float>(h);
    c.DrawLine(cx, cy + 6.0f, cx, 4.0f, 2.0f, Color{200, 30, 30, 255});
    c.FillCircle(cx, cy, 3.5f, Color{200, 30, 30, 255});
    return c;
}

} // namespace

void RegisterCannonArt() {
    if (kit::HasPainter("cannonsky")) return;
    kit::RegisterPainter("cannonsky", CannonSky);
    kit::RegisterPainter("cannonsky2", CannonSkyTwo);
    kit::RegisterPainter("barrel", Barrel);
    kit::RegisterPainter("mount", Mount);
    kit::RegisterPainter("wheel", Wheel);
    kit::RegisterPainter("thermometer", Thermometer);
    kit::RegisterPainter("needle", Needle);
    kit::RegisterPainter("stopwatch", Stopwatch);
    kit::RegisterPainter("stopwatchhand", StopwatchHand);
}

} // namespace tumble::games
