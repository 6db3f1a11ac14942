// The engine's debug-draw interface (tumble::Draw, Section 6.2) drawn into the Render World: Physics World
// metres become Render World pixels with PW2RW, engine colours become kit colours. A Part II game hands one
// to World::SetDebugDraw and calls World::DebugDraw in its draw section for an overlay.
#pragma once

#include <tumble/draw.h>
#include <tumble/kit/render_world.h>
#include <tumble/kit/units.h>

#include <algorithm>
#include <vector>

namespace tumble::kit {

class DebugDraw : public tumble::Draw {
  public:
    explicit DebugDraw(RenderWorld& render) : render_(render) {}

    void DrawPolygon(const Vec2* vertices, int32_t vertexCount, const tumble::Color& color) override {
        render_.DrawPolygon(Convert(vertices, vertexCount), vertexCount, ToKit(color));
    }
    void DrawSolidPolygon(const Vec2* vertices, int32_t vertexCount, const tumble::Color& color) override {
        const Vec2* points = Convert(vertices, vertexCount);
        render_.DrawSolidPolygon(points, vertexCount, ToKit(color, 0.5f));
        render_.DrawPolygon(points, vertexCount, ToKit(color));
    }
    void DrawCircle(const Vec2& center, float radius, const tumble::Color& color) override {
        render_.DrawCircle(PW2RW(center), PW2RW(radius), ToKit(color));
    }
    void DrawSolidCircle(const Vec2& center, float radius, const Vec2& axis, const tumble::Color& color) override {
        const Vec2 c = PW2RW(center);
        render_.DrawSolidCircle(c, PW2RW(radius), ToKit(color, 0.5f));
        render_.DrawCircle(c, PW2RW(radius), ToKit(color));
        render_.DrawSegment(c, c + PW2RW(radius) * axis, ToKit(color));
    }
    void DrawSegment(const Vec2& p1, const Vec2& p2, const tumble::Color& color) override {
        render_.DrawSegment(PW2RW(p1), PW2RW(p2), ToKit(color));
    }
    void DrawTransform(const Transform& xf) override {
        const Vec2 o = PW2RW(xf.p);
        const float axis = 0.4f * pixelsPerMetre; // 0.4 m, as Box2D's testbed draws a frame
        render_.DrawSegment(o, o + axis * xf.q.GetXAxis(), {255, 0, 0, 255});
        render_.DrawSegment(o, o + axis * xf.q.GetYAxis(), {0, 255, 0, 255});
    }
    void DrawPoint(const Vec2& p, float size, const tumble::Color& color) override {
        const Vec2 c = PW2RW(p);
        const float h = 0.5f * size;
        render_.FillRect({c.x - h, c.y - h}, {c.x + h, c.y + h}, ToKit(color));
    }

    /// Engine colour (0..1 floats) to kit colour, alpha scaled by `alpha`.
    static kit::Color ToKit(const tumble::Color& c, float alpha = 1.0f) {
        auto byte = [](float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
        return {byte(c.r), byte(c.g), byte(c.b), byte(c.a * alpha)};
    }

  private:
    const Vec2* Convert(const Vec2* vertices, int32_t count) {
        points_.resize(static_cast<std::size_t>(std::max(count, 0)));
        for (int32_t i = 0; i < count; ++i)
            points_[static_cast<std::size_t>(i)] = PW2RW(vertices[i]);
        return points_.data();
    }

    RenderWorld& render_;
    std::vector<Vec2> points_;
};

} // namespace tumble::kit
