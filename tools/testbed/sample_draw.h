// The engine's debug-draw interface (tumble::Draw) through the testbed's camera into the Render World, and what
// samples draw besides: AABBs, labels in the world. Fills are half-transparent under full outlines, as Box2D's
// testbed draws them.
#pragma once

#include "camera.h"

#include <tumble/aabb.h>
#include <tumble/draw.h>
#include <tumble/kit/render_world.h>

#include <string_view>
#include <vector>

namespace tumble::testbed {

class SampleDraw : public tumble::Draw {
  public:
    SampleDraw(kit::RenderWorld& render, const Camera& camera) : m_render(render), m_camera(camera) {}

    void DrawPolygon(const Vec2* vertices, int32_t vertexCount, const Color& color) override;
    void DrawSolidPolygon(const Vec2* vertices, int32_t vertexCount, const Color& color) override;
    void DrawCircle(const Vec2& center, float radius, const Color& color) override;
    void DrawSolidCircle(const Vec2& center, float radius, const Vec2& axis, const Color& color) override;
    void DrawSegment(const Vec2& p1, const Vec2& p2, const Color& color) override;
    void DrawTransform(const Transform& xf) override;
    void DrawPoint(const Vec2& p, float size, const Color& color) override;

    /// An axis-aligned box outline (m).
    void DrawAABB(const AABB& box, const Color& color);
    /// Text whose left end is at the world point p (m).
    void DrawString(const Vec2& p, std::string_view text, const Color& color);

    /// Engine colour (0..1) to kit colour, alpha scaled.
    static kit::Color ToKit(const Color& c, float alpha = 1.0f);

  private:
    const Vec2* ToScreen(const Vec2* vertices, int32_t count);

    kit::RenderWorld& m_render;
    const Camera& m_camera;
    std::vector<Vec2> m_points;
};

} // namespace tumble::testbed
