// The debug-draw interface (the Common module, Section 6.2): the world describes its shapes, joints, AABBs,
// broad-phase pairs, centres of mass and contacts through these calls, and the application (the testbed, a
// game) draws them with whatever renderer it has. The engine itself never draws.
#pragma once

#include <cstdint>

#include "tumble/math.h"

namespace tumble {

/// A colour with red, green, blue and alpha (opacity) components in [0, 1].
struct Color {
    float r = 0.5f; ///< red, 0..1
    float g = 0.5f; ///< green, 0..1
    float b = 0.5f; ///< blue, 0..1
    float a = 1.0f; ///< alpha (opacity), 0..1; 1 is opaque

    constexpr Color() = default;
    constexpr Color(float rIn, float gIn, float bIn, float aIn = 1.0f) : r(rIn), g(gIn), b(bIn), a(aIn) {}

    /// Sets all four components (0..1); alpha defaults to opaque.
    void Set(float rIn, float gIn, float bIn, float aIn = 1.0f) {
        r = rIn;
        g = gIn;
        b = bIn;
        a = aIn;
    }
};

/// Implement this and pass it to World::SetDebugDraw; World::DebugDraw then calls it for what the flags
/// select. Coordinates are world coordinates (m); the implementation maps them to the screen.
class Draw {
  public:
    /// What World::DebugDraw draws; combine with |.
    enum : std::uint32_t {
        e_shapeBit = 0x0001,         ///< draw shapes
        e_jointBit = 0x0002,         ///< draw joint connections
        e_aabbBit = 0x0004,          ///< draw the fat AABBs of the broad-phase
        e_pairBit = 0x0008,          ///< draw broad-phase pairs
        e_centerOfMassBit = 0x0010,  ///< draw each body's centre-of-mass frame
        e_contactPointBit = 0x0020,  ///< draw contact points
        e_contactNormalBit = 0x0040, ///< draw contact normals
    };

    virtual ~Draw() = default;

    /// Replaces the drawing flags.
    void SetFlags(std::uint32_t flags) { m_drawFlags = flags; }
    /// The drawing flags.
    std::uint32_t GetFlags() const { return m_drawFlags; }
    /// Turns the given flags on, leaving the others.
    void AppendFlags(std::uint32_t flags) { m_drawFlags |= flags; }
    /// Turns the given flags off, leaving the others.
    void ClearFlags(std::uint32_t flags) { m_drawFlags &= ~flags; }

    /// A closed polygon outline; vertices in order (m).
    virtual void DrawPolygon(const Vec2* vertices, int32_t vertexCount, const Color& color) = 0;
    /// A filled polygon; vertices in counter-clockwise order (m).
    virtual void DrawSolidPolygon(const Vec2* vertices, int32_t vertexCount, const Color& color) = 0;
    /// A circle outline: centre (m), radius (m).
    virtual void DrawCircle(const Vec2& center, float radius, const Color& color) = 0;
    /// A filled circle: centre (m), radius (m), and a unit axis (the body's x-axis) to show its rotation.
    virtual void DrawSolidCircle(const Vec2& center, float radius, const Vec2& axis, const Color& color) = 0;
    /// A line segment from p1 to p2 (m).
    virtual void DrawSegment(const Vec2& p1, const Vec2& p2, const Color& color) = 0;
    /// A coordinate frame: its origin and its x (red) and y (green) axes.
    virtual void DrawTransform(const Transform& xf) = 0;
    /// A point at p (m), size in pixels.
    virtual void DrawPoint(const Vec2& p, float size, const Color& color) = 0;

  protected:
    std::uint32_t m_drawFlags = 0; ///< the e_...Bit flags in use
};

} // namespace tumble
