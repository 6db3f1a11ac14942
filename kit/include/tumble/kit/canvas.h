// A pixel buffer that sprites are painted into at start-up (the book's images are not available, so the
// kit draws them). Image coordinates: x right, y down, pixel centres at +0.5. Shapes are antialiased by
// their coverage of each pixel, and colours blend "over" with straight alpha.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace tumble::kit {

/// An 8-bit RGBA colour.
struct Color {
    std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

/// "#rrggbb" or "#rrggbbaa" to a colour; false (and `out` unchanged) when malformed.
bool ParseColor(std::string_view text, Color& out);

/// Linear mix of two colours, t in [0, 1].
Color Mix(Color a, Color b, float t);
/// The colour with each channel multiplied by `k` (clamped), alpha kept.
Color Shade(Color c, float k);
/// The colour with alpha scaled by `k`.
Color Fade(Color c, float k);

static_assert(sizeof(Color) == 4, "a Canvas is written to PNG as bytes");

class Canvas {
  public:
    Canvas() = default;
    Canvas(int width, int height)
        : width_(width), height_(height), pixels_(static_cast<std::size_t>(width * height), Color{0, 0, 0, 0}) {}

    int Width() const { return width_; }
    int Height() const { return height_; }
    /// Row-major RGBA pixels, top row first.
    const std::vector<Color>& Pixels() const { return pixels_; }

    Color Get(int x, int y) const;
    void Set(int x, int y, Color c);
    /// Blends `c` over the pixel with `coverage` (0..1) times its alpha.
    void Blend(int x, int y, Color c, float coverage = 1.0f);

    void Fill(Color c);
    /// Axis-aligned rectangle [x0, x1) x [y0, y1), antialiased at fractional edges.
    void FillRect(float x0, float y0, float x1, float y1, Color c);
    /// Rectangle with rounded corners of radius r.
    void FillRoundedRect(float x0, float y0, float x1, float y1, float r, Color c);
    /// Disc of radius r at (cx, cy).
    void FillCircle(float cx, float cy, float r, Color c);
    /// Ring between radii r0 < r1.
    void FillRing(float cx, float cy, float r0, float r1, Color c);
    /// Segment with round caps, `width` across.
    void DrawLine(float x0, float y0, float x1, float y1, float width, Color c);
    /// Convex or concave simple polygon (even-odd), points as x0, y0, x1, y1, ...
    void FillPolygon(const std::vector<float>& xy, Color c);

    /// Calls shader(x, y) for every pixel centre inside the disc and blends what it returns: for shaded
    /// balls and wood grain.
    template <class Shader>
    void ShadeCircle(float cx, float cy, float r, Shader&& shader) {
        for (int y = static_cast<int>(cy - r - 1); y <= static_cast<int>(cy + r + 1); ++y)
            for (int x = static_cast<int>(cx - r - 1); x <= static_cast<int>(cx + r + 1); ++x) {
                const float cov =
                    CircleCoverage(static_cast<float>(x) + 0.5f - cx, static_cast<float>(y) + 0.5f - cy, r);
                if (cov > 0.0f) Blend(x, y, shader(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f), cov);
            }
    }

    /// Calls shader(x, y) for every pixel of [x0, x1) x [y0, y1) and blends the result.
    template <class Shader>
    void ShadeRect(int x0, int y0, int x1, int y1, Shader&& shader) {
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x)
                Blend(x, y, shader(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f));
    }

    /// Fraction of the pixel at offset (dx, dy) from a disc's centre that the disc of radius r covers.
    static float CircleCoverage(float dx, float dy, float r);

  private:
    int width_ = 0;
    int height_ = 0;
    std::vector<Color> pixels_;
};

/// Smooth value noise in [0, 1] on a lattice of spacing 1, seeded (for wood grain and cloth).
float ValueNoise(float x, float y, unsigned seed);

} // namespace tumble::kit
