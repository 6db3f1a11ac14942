// Antialiased painting into an RGBA buffer (canvas.h). Coverage comes from each shape's signed distance
// at the pixel centre (a one-pixel ramp), which is smooth enough for sprites of this size.
#include <tumble/kit/canvas.h>

#include <algorithm>
#include <cmath>

namespace tumble::kit {

namespace {

std::uint8_t ToByte(float v) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

float Coverage(float signedDistance) { // distance outside the shape, px; negative inside
    return std::clamp(0.5f - signedDistance, 0.0f, 1.0f);
}

int Hex(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

} // namespace

bool ParseColor(std::string_view text, Color& out) {
    if ((text.size() != 7 && text.size() != 9) || text[0] != '#') return false;
    std::uint8_t v[4] = {0, 0, 0, 255};
    for (std::size_t i = 0; i + 1 < text.size(); i += 2) {
        const int hi = Hex(text[i + 1]);
        const int lo = i + 2 < text.size() ? Hex(text[i + 2]) : -1;
        if (hi < 0 || lo < 0) return false;
        v[i / 2] = static_cast<std::uint8_t>(hi * 16 + lo);
    }
    out = {v[0], v[1], v[2], v[3]};
    return true;
}

Color Mix(Color a, Color b, float t) {
    t = std::clamp(t, 0.0f, 1.0f);
    auto m = [t](std::uint8_t x, std::uint8_t y) {
        return ToByte(static_cast<float>(x) + (static_cast<float>(y) - static_cast<float>(x)) * t);
    };
    return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b), m(a.a, b.a)};
}

Color Shade(Color c, float k) {
    return {ToByte(static_cast<float>(c.r) * k), ToByte(static_cast<float>(c.g) * k),
            ToByte(static_cast<float>(c.b) * k), c.a};
}

Color Fade(Color c, float k) {
    return {c.r, c.g, c.b, ToByte(static_cast<float>(c.a) * k)};
}

Color Canvas::Get(int x, int y) const {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return {0, 0, 0, 0};
    return pixels_[static_cast<std::size_t>(y * width_ + x)];
}

void Canvas::Set(int x, int y, Color c) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
    pixels_[static_cast<std::size_t>(y * width_ + x)] = c;
}

void Canvas::Blend(int x, int y, Color c, float coverage) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
    const float sa = static_cast<float>(c.a) / 255.0f * std::clamp(coverage, 0.0f, 1.0f);
    if (sa <= 0.0f) return;
    Color& d = pixels_[static_cast<std::size_t>(y * width_ + x)];
    const float da = static_cast<float>(d.a) / 255.0f;
    const float oa = sa + da * (1.0f - sa);
    auto channel = [&](std::uint8_t s, std::uint8_t dst) {
        return ToByte((static_cast<float>(s) * sa + static_cast<float>(dst) * da * (1.0f - sa)) / oa);
    };
    d = {channel(c.r, d.r), channel(c.g, d.g), channel(c.b, d.b), ToByte(oa * 255.0f)};
}

void Canvas::Fill(Color c) {
    std::fill(pixels_.begin(), pixels_.end(), c);
}

void Canvas::FillRect(float x0, float y0, float x1, float y1, Color c) {
    for (int y = static_cast<int>(std::floor(y0)); y < static_cast<int>(std::ceil(y1)); ++y)
        for (int x = static_cast<int>(std::floor(x0)); x < static_cast<int>(std::ceil(x1)); ++x) {
            const float fx = static_cast<float>(x), fy = static_cast<float>(y);
            const float cx = std::clamp(std::min(fx + 1.0f, x1) - std::max(fx, x0), 0.0f, 1.0f);
            const float cy = std::clamp(std::min(fy + 1.0f, y1) - std::max(fy, y0), 0.0f, 1.0f);
            Blend(x, y, c, cx * cy);
        }
}

void Canvas::FillRoundedRect(float x0, float y0, float x1, float y1, float r, Color c) {
    const float hx = 0.5f * (x1 - x0), hy = 0.5f * (y1 - y0);
    const float mx = 0.5f * (x0 + x1), my = 0.5f * (y0 + y1);
    r = std::min({r, hx, hy});
    for (int y = static_cast<int>(std::floor(y0)); y < static_cast<int>(std::ceil(y1)); ++y)
        for (int x = static_cast<int>(std::floor(x0)); x < static_cast<int>(std::ceil(x1)); ++x) {
            const float qx = std::abs(static_cast<float>(x) + 0.5f - mx) - (hx - r);
            const float qy = std::abs(static_cast<float>(y) + 0.5f - my) - (hy - r);
            const float outside =
                std::hypot(std::max(qx, 0.0f), std::max(qy, 0.0f)) + std::min(std::max(qx, qy), 0.0f) - r;
            Blend(x, y, c, Coverage(outside));
        }
}

float Canvas::CircleCoverage(float dx, float dy, float r) {
    return Coverage(std::sqrt(dx * dx + dy * dy) - r);
}

void Canvas::FillCircle(float cx, float cy, float r, Color c) {
    ShadeCircle(cx, cy, r, [c](float, float) { return c; });
}

void Canvas::FillRing(float cx, float cy, float r0, float r1, Color c) {
    for (int y = static_cast<int>(cy - r1 - 1); y <= static_cast<int>(cy + r1 + 1); ++y)
        for (int x = static_cast<int>(cx - r1 - 1); x <= static_cast<int>(cx + r1 + 1); ++x) {
            const float d = std::hypot(static_cast<float>(x) + 0.5f - cx, static_cast<float>(y) + 0.5f - cy);
            Blend(x, y, c, std::min(Coverage(d - r1), Coverage(r0 - d)));
        }
}

void Canvas::DrawLine(float x0, float y0, float x1, float y1, float width, Color c) {
    const float h = 0.5f * width;
    const float dx = x1 - x0, dy = y1 - y0;
    const float len2 = std::max(dx * dx + dy * dy, 1e-6f);
    for (int y = static_cast<int>(std::min(y0, y1) - h - 1); y <= static_cast<int>(std::max(y0, y1) + h + 1); ++y)
        for (int x = static_cast<int>(std::min(x0, x1) - h - 1); x <= static_cast<int>(std::max(x0, x1) + h + 1); ++x) {
            const float px = static_cast<float>(x) + 0.5f - x0, py = static_cast<float>(y) + 0.5f - y0;
            const float t = std::clamp((px * dx + py * dy) / len2, 0.0f, 1.0f);
            Blend(x, y, c, Coverage(std::hypot(px - t * dx, py - t * dy) - h));
        }
}

void Canvas::FillPolygon(const std::vector<float>& xy, Color c) {
    const std::size_t n = xy.size() / 2;
    if (n < 3) return;
    float minX = xy[0], maxX = xy[0], minY = xy[1], maxY = xy[1];
    for (std::size_t i = 0; i < n; ++i) {
        minX = std::min(minX, xy[2 * i]);
        maxX = std::max(maxX, xy[2 * i]);
        minY = std::min(minY, xy[2 * i + 1]);
        maxY = std::max(maxY, xy[2 * i + 1]);
    }
    auto inside = [&](float px, float py) {
        bool in = false;
        for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
            const float xi = xy[2 * i], yi = xy[2 * i + 1], xj = xy[2 * j], yj = xy[2 * j + 1];
            if ((yi > py) != (yj > py) && px < (xj - xi) * (py - yi) / (yj - yi) + xi) in = !in;
        }
        return in;
    };
    // 4 x 4 samples per pixel.
    for (int y = static_cast<int>(std::floor(minY)); y < static_cast<int>(std::ceil(maxY)); ++y)
        for (int x = static_cast<int>(std::floor(minX)); x < static_cast<int>(std::ceil(maxX)); ++x) {
            int hits = 0;
            for (int sy = 0; sy < 4; ++sy)
                for (int sx = 0; sx < 4; ++sx)
                    hits += inside(static_cast<float>(x) + (static_cast<float>(sx) + 0.5f) / 4.0f,
                                   static_cast<float>(y) + (static_cast<float>(sy) + 0.5f) / 4.0f);
            if (hits) Blend(x, y, c, static_cast<float>(hits) / 16.0f);
        }
}

float ValueNoise(float x, float y, unsigned seed) {
    auto lattice = [seed](int ix, int iy) {
        unsigned h =
            static_cast<unsigned>(ix) * 374761393u + static_cast<unsigned>(iy) * 668265263u + seed * 2246822519u;
        h = (h ^ (h >> 13)) * 1274126177u;
        return static_cast<float>((h ^ (h >> 16)) & 0xffffu) / 65535.0f;
    };
    const float fx = std::floor(x), fy = std::floor(y);
    const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
    float tx = x - fx, ty = y - fy;
    tx = tx * tx * (3.0f - 2.0f * tx);
    ty = ty * ty * (3.0f - 2.0f * ty);
    const float a = lattice(ix, iy), b = lattice(ix + 1, iy), c = lattice(ix, iy + 1), d = lattice(ix + 1, iy + 1);
    return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

} // namespace tumble::kit
