// Painters for the Eight-Ball Pool End Game (games.md section 1): the table, the balls, the aiming arrow.
// Table geometry follows the rules: the rail tests use the ball's centre, so the cushion faces sit one
// radius inside the margins, 73 px from the left and right edges and 65 px from the top and bottom.
#include "art_painters.h"

#include <algorithm>
#include <cmath>

namespace tumble::kit {

namespace {

int Or(int value, int fallback) {
    return value > 0 ? value : fallback;
}

Canvas PoolTable(const ArtRequest& request) {
    const int w = Or(request.width, 1024), h = Or(request.height, 531);
    const float fw = static_cast<float>(w), fh = static_cast<float>(h);
    Canvas c(w, h);
    const Color woodLight{148, 78, 38, 255}, woodDark{84, 38, 18, 255};
    const Color cloth = request.hasColor ? request.color : Color{24, 112, 62, 255};
    const float faceX = 73.0f, faceY = 65.0f; // cushion faces
    const float woodX = 50.0f, woodY = 42.0f; // where the wood meets the cushions

    // Wood: grain along each rail, a bevel on the outer edge and a shadow where it meets the cushion.
    c.ShadeRect(0, 0, w, h, [&](float x, float y) {
        const bool longRail = std::min(y, fh - y) < std::min(x, fw - x) * (woodY / woodX);
        const float along = longRail ? x : y, across = longRail ? y : x;
        const float edge = longRail ? std::min(y, fh - y) : std::min(x, fw - x);
        const float depth = longRail ? woodY : woodX;
        Color col = WoodColor(along * 0.5f, across * 3.0f, woodLight, woodDark, longRail ? 5u : 9u);
        if (edge < 5.0f) col = Shade(col, 1.25f - 0.05f * edge); // rounded outer edge catches the light
        if (edge > depth - 6.0f) col = Shade(col, 0.75f + 0.04f * (depth - edge));
        return col;
    });

    // Cloth, lit a little more in the middle as if by a lamp over the table, with a fine nap.
    c.ShadeRect(static_cast<int>(woodX), static_cast<int>(woodY), w - static_cast<int>(woodX),
                h - static_cast<int>(woodY), [&](float x, float y) {
                    const float dx = (x - fw / 2) / (fw / 2), dy = (y - fh / 2) / (fh / 2);
                    const float lamp = 1.08f - 0.22f * (dx * dx * 0.6f + dy * dy);
                    const float nap = 0.975f + 0.05f * ValueNoise(0.4f * x, 0.4f * y, 3u); // smooth: compresses well
                    return Shade(cloth, lamp * nap);
                });

    // Cushions: rubber covered in cloth, cut at 45 degrees at the corner pockets and steeper at the sides.
    const Color cushion = Shade(cloth, 0.78f), cushionLit = Shade(cloth, 1.05f);
    const float mid = fw / 2;
    auto longCushion = [&](float x0, float x1, float outer, float face, bool leftIsCorner, bool rightIsCorner) {
        const float d = std::abs(face - outer);
        const float j0 = leftIsCorner ? d : d * 0.45f, j1 = rightIsCorner ? d : d * 0.45f;
        c.FillPolygon({x0, outer, x1, outer, x1 - j1, face, x0 + j0, face}, cushion);
        // The lit nose of the cushion, next to the playing surface.
        const float nose = face + (face > outer ? -4.0f : 4.0f);
        c.FillPolygon({x0 + j0 * 0.8f, nose, x1 - j1 * 0.8f, nose, x1 - j1, face, x0 + j0, face}, cushionLit);
    };
    longCushion(92.0f, mid - 30.0f, woodY, faceY, true, false);
    longCushion(mid + 30.0f, fw - 92.0f, woodY, faceY, false, true);
    longCushion(92.0f, mid - 30.0f, fh - woodY, fh - faceY, true, false);
    longCushion(mid + 30.0f, fw - 92.0f, fh - woodY, fh - faceY, false, true);
    auto shortCushion = [&](float outer, float face) {
        const float d = std::abs(face - outer), s = face > outer ? 1.0f : -1.0f;
        c.FillPolygon({outer, 84.0f, outer, fh - 84.0f, face, fh - 84.0f - d, face, 84.0f + d}, cushion);
        c.FillPolygon({face - 4.0f * s, 84.0f + d * 0.8f, face - 4.0f * s, fh - 84.0f - d * 0.8f, face, fh - 84.0f - d,
                       face, 84.0f + d},
                      cushionLit);
    };
    shortCushion(woodX, faceX);
    shortCushion(fw - woodX, fw - faceX);
    // The cushions' shadow on the cloth.
    for (int i = 0; i < 6; ++i) {
        const float k = 0.16f * (1.0f - static_cast<float>(i) / 6.0f);
        const Color shadow{0, 0, 0, static_cast<std::uint8_t>(255.0f * k)};
        const float fi = static_cast<float>(i);
        c.FillRect(faceX + 8, faceY + fi, fw - faceX - 8, faceY + fi + 1, shadow);
        c.FillRect(faceX + fi, faceY + 8, faceX + fi + 1, fh - faceY - 8, shadow);
    }

    // Pockets: a leather drop around a dark hole that is deeper at the back.
    auto pocket = [&](float cx, float cy, float r) {
        c.FillCircle(cx, cy, r + 6.0f, Color{40, 24, 14, 255});
        c.ShadeCircle(cx, cy, r, [&](float x, float y) {
            const float d = std::hypot(x - cx, y - cy) / r;
            return Shade(Color{34, 30, 28, 255}, 0.25f + 0.6f * d * d);
        });
        c.FillRing(cx, cy, r + 4.0f, r + 6.5f, Color{120, 80, 40, 160});
    };
    pocket(58.0f, 50.0f, 29.0f);
    pocket(fw - 58.0f, 50.0f, 29.0f);
    pocket(58.0f, fh - 50.0f, 29.0f);
    pocket(fw - 58.0f, fh - 50.0f, 29.0f);
    pocket(mid, 40.0f, 25.0f);
    pocket(mid, fh - 40.0f, 25.0f);

    // Mother-of-pearl sights on the rails.
    auto sight = [&](float x, float y) {
        c.FillPolygon({x, y - 5.0f, x + 4.0f, y, x, y + 5.0f, x - 4.0f, y}, Color{236, 230, 206, 255});
    };
    for (int k = 1; k < 8; ++k) {
        if (k == 4) continue;
        const float x = faceX + (fw - 2 * faceX) * static_cast<float>(k) / 8.0f;
        sight(x, woodY * 0.5f);
        sight(x, fh - woodY * 0.5f);
    }
    for (int k = 1; k < 4; ++k) {
        const float y = faceY + (fh - 2 * faceY) * static_cast<float>(k) / 4.0f;
        sight(woodX * 0.5f, y);
        sight(fw - woodX * 0.5f, y);
    }

    // The baseline the cue ball slides along, and the foot spot.
    c.FillRect(294.0f, faceY + 2, 296.0f, fh - faceY - 2, Color{255, 255, 255, 46});
    c.FillCircle(750.0f, fh / 2, 3.5f, Color{255, 255, 255, 110});
    return c;
}

Canvas Ball(const ArtRequest& request, Color fallback) {
    const int size = Or(request.width, 50);
    Canvas c(size, Or(request.height, size));
    const float r = 0.5f * static_cast<float>(size) - 0.5f;
    PaintShinyBall(c, 0.5f * static_cast<float>(c.Width()), 0.5f * static_cast<float>(c.Height()), r,
                   request.hasColor ? request.color : fallback);
    return c;
}

Canvas EightBall(const ArtRequest& request) {
    const int size = Or(request.width, 50);
    Canvas c(size, size);
    const float s = static_cast<float>(size), r = 0.5f * s - 0.5f, cx = 0.5f * s, cy = 0.5f * s;
    PaintShinyBall(c, cx, cy, r, Color{22, 22, 26, 255});
    // The white circle with its 8, turned a little towards the viewer's light.
    const float wx = cx - 0.08f * s, wy = cy - 0.06f * s, wr = 0.2f * s;
    c.FillCircle(wx, wy, wr, Color{240, 238, 228, 255});
    const float lw = std::max(1.2f, 0.035f * s);
    c.FillRing(wx, wy - 0.075f * s, 0.05f * s - lw * 0.5f, 0.05f * s + lw * 0.5f, Color{20, 20, 20, 255});
    c.FillRing(wx, wy + 0.06f * s, 0.062f * s - lw * 0.5f, 0.062f * s + lw * 0.5f, Color{20, 20, 20, 255});
    // The highlight again, over the white circle.
    c.FillCircle(cx - 0.2f * s, cy - 0.22f * s, 0.06f * s, Color{255, 255, 255, 170});
    return c;
}

Canvas GhostBall(const ArtRequest& request) {
    const int size = Or(request.width, 50);
    Canvas c(size, size);
    const float s = static_cast<float>(size), r = 0.5f * s - 1.0f;
    c.FillCircle(0.5f * s, 0.5f * s, r, Color{255, 255, 255, 40});
    c.FillRing(0.5f * s, 0.5f * s, r - 2.0f, r, Color{255, 255, 255, 200});
    return c;
}

Canvas BallShadow(const ArtRequest& request) {
    const int size = Or(request.width, 60);
    Canvas c(size, size);
    const float s = static_cast<float>(size), r = 0.5f * s;
    c.ShadeCircle(r, r, r, [&](float x, float y) {
        const float d = std::hypot(x - r, y - r) / r;
        return Color{0, 0, 0, static_cast<std::uint8_t>(110.0f * std::max(0.0f, 1.0f - d * d))};
    });
    return c;
}

// An arrow pointing right from the sprite's centre, so that drawn at a ball and turned it points away.
Canvas Arrow(const ArtRequest& request) {
    const int w = Or(request.width, 320), h = Or(request.height, 36);
    Canvas c(w, h);
    const float fw = static_cast<float>(w), mid = 0.5f * static_cast<float>(h);
    const Color fill = request.hasColor ? request.color : Color{255, 236, 150, 235};
    const Color edge{40, 30, 10, 200};
    const float x0 = 0.5f * fw + 34.0f, head = fw - 30.0f, tip = fw - 3.0f;
    const float half = 0.42f * static_cast<float>(h);
    c.DrawLine(x0, mid, head, mid, 9.0f, edge);
    c.FillPolygon({head - 2.0f, mid - half - 1.5f, tip + 2.0f, mid, head - 2.0f, mid + half + 1.5f}, edge);
    c.DrawLine(x0, mid, head, mid, 6.0f, fill);
    c.FillPolygon({head, mid - half, tip, mid, head, mid + half}, fill);
    c.DrawLine(x0 + 2.0f, mid - 1.5f, head - 4.0f, mid - 1.5f, 1.5f, Color{255, 255, 255, 150});
    return c;
}

} // namespace

void PaintShinyBall(Canvas& c, float cx, float cy, float r, Color base) {
    // Lambert light from the upper left plus a Phong highlight and a rim of reflected cloth.
    const float lx = -0.45f, ly = -0.55f, lz = 0.70f;
    c.ShadeCircle(cx, cy, r, [&](float x, float y) {
        const float nx = (x - cx) / r, ny = (y - cy) / r;
        const float nz2 = 1.0f - nx * nx - ny * ny;
        const float nz = nz2 > 0.0f ? std::sqrt(nz2) : 0.0f;
        const float diffuse = std::max(0.0f, nx * lx + ny * ly + nz * lz);
        const float rz = 2.0f * diffuse * nz - lz; // reflection of the light towards the viewer
        const float spec = std::pow(std::max(0.0f, rz), 40.0f);
        Color col = Shade(base, 0.35f + 0.8f * diffuse);
        col = Mix(col, Color{255, 255, 255, 255}, 0.9f * spec);
        return col;
    });
}

Color WoodColor(float u, float v, Color light, Color dark, unsigned seed) {
    const float warp = ValueNoise(u * 0.02f, v * 0.05f, seed) * 6.0f;
    const float rings = 0.5f + 0.5f * std::sin(v * 0.35f + warp + ValueNoise(u * 0.01f, v * 0.2f, seed + 1) * 3.0f);
    const float fibre = ValueNoise(u * 0.3f, v * 1.5f, seed + 2);
    return Mix(light, dark, 0.55f * rings + 0.3f * fibre);
}

void RegisterPoolPainters(PainterMap& painters) {
    painters["pooltable"] = PoolTable;
    painters["ball"] = [](const ArtRequest& r) { return Ball(r, Color{200, 30, 30, 255}); };
    painters["cueball"] = [](const ArtRequest& r) { return Ball(r, Color{246, 243, 232, 255}); };
    painters["eightball"] = EightBall;
    painters["ghostball"] = GhostBall;
    painters["ballshadow"] = BallShadow;
    painters["arrow"] = Arrow;
}

} // namespace tumble::kit
