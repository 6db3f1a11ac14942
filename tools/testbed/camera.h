// Where the testbed looks: a centre in the world (m) and a zoom (px per m), mapping world points to the Render
// World's pixels (y up) and window pixels (y down, as the mouse reports them) back to the world.
#pragma once

#include <tumble/math.h>

namespace tumble::testbed {

struct Camera {
    Vec2 centre{0.0f, 15.0f}; ///< world point at the middle of the window (m)
    float zoom = 18.0f;       ///< px per m
    float width = 1280.0f;    ///< window width (px)
    float height = 720.0f;    ///< window height (px)

    /// World (m) to Render World (px, origin bottom-left, y up).
    Vec2 ToRender(const Vec2& p) const {
        return {0.5f * width + (p.x - centre.x) * zoom, 0.5f * height + (p.y - centre.y) * zoom};
    }
    /// Window pixels (origin top-left, y down) to world (m).
    Vec2 FromWindow(float x, float y) const {
        return {centre.x + (x - 0.5f * width) / zoom, centre.y + (0.5f * height - y) / zoom};
    }
    /// Zooms by `factor` keeping the world point under the window pixel (x, y) where it is; the zoom stays in
    /// 0.5 .. 2000 px per m.
    void ZoomAt(float x, float y, float factor);
};

} // namespace tumble::testbed
