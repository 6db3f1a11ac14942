// Zooming about the cursor (camera.h).
#include "camera.h"

#include <algorithm>

namespace tumble::testbed {

void Camera::ZoomAt(float x, float y, float factor) {
    const Vec2 before = FromWindow(x, y);
    zoom = std::clamp(zoom * factor, 0.5f, 2000.0f);
    const Vec2 after = FromWindow(x, y);
    centre += before - after;
}

} // namespace tumble::testbed
