// Debug drawing through the camera (sample_draw.h).
#include "sample_draw.h"

#include <algorithm>

namespace tumble::testbed {

kit::Color SampleDraw::ToKit(const Color& c, float alpha) {
    auto byte = [](float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
    return {byte(c.r), byte(c.g), byte(c.b), byte(c.a * alpha)};
}

const Vec2* SampleDraw::ToScreen(const Vec2* vertices, int32_t count) {
    m_points.resize(static_cast<std::size_t>(std::max(count, 0)));
    for (int32_t i = 0; i < count; ++i)
        m_points[static_cast<std::size_t>(i)] = m_camera.ToRender(vertices[i]);
    return m_points.data();
}

void SampleDraw::DrawPolygon(const Vec2* vertices, int32_t vertexCount, const Color& color) {
    m_render.DrawPolygon(ToScreen(vertices, vertexCount), vertexCount, ToKit(color));
}

void SampleDraw::DrawSolidPolygon(const Vec2* vertices, int32_t vertexCount, const Color& color) {
    const Vec2* points = ToScreen(vertices, vertexCount);
    m_render.DrawSolidPolygon(points, vertexCount, ToKit(color, 0.5f));
    m_render.DrawPolygon(points, vertexCount, ToKit(color));
}

void SampleDraw::DrawCircle(const Vec2& center, float radius, const Color& color) {
    m_render.DrawCircle(m_camera.ToRender(center), radius * m_camera.zoom, ToKit(color));
}

void SampleDraw::DrawSolidCircle(const Vec2& center, float radius, const Vec2& axis, const Color& color) {
    const Vec2 c = m_camera.ToRender(center);
    const float r = radius * m_camera.zoom;
    m_render.DrawSolidCircle(c, r, ToKit(color, 0.5f));
    m_render.DrawCircle(c, r, ToKit(color));
    m_render.DrawSegment(c, c + r * axis, ToKit(color));
}

void SampleDraw::DrawSegment(const Vec2& p1, const Vec2& p2, const Color& color) {
    m_render.DrawSegment(m_camera.ToRender(p1), m_camera.ToRender(p2), ToKit(color));
}

void SampleDraw::DrawTransform(const Transform& xf) {
    const float axis = 0.4f; // m, as Box2D's testbed draws a frame
    DrawSegment(xf.p, xf.p + axis * xf.q.GetXAxis(), Color(1.0f, 0.0f, 0.0f));
    DrawSegment(xf.p, xf.p + axis * xf.q.GetYAxis(), Color(0.0f, 1.0f, 0.0f));
}

void SampleDraw::DrawPoint(const Vec2& p, float size, const Color& color) {
    const Vec2 c = m_camera.ToRender(p);
    const float h = 0.5f * size;
    m_render.FillRect({c.x - h, c.y - h}, {c.x + h, c.y + h}, ToKit(color));
}

void SampleDraw::DrawAABB(const AABB& box, const Color& color) {
    const Vec2 corners[4] = {box.lowerBound, Vec2(box.upperBound.x, box.lowerBound.y), box.upperBound,
                             Vec2(box.lowerBound.x, box.upperBound.y)};
    DrawPolygon(corners, 4, color);
}

void SampleDraw::DrawString(const Vec2& p, std::string_view text, const Color& color) {
    kit::TextStyle style;
    style.size = 14.0f;
    style.color = ToKit(color);
    m_render.DrawText(text, m_camera.ToRender(p), style);
}

} // namespace tumble::testbed
