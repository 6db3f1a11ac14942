// An outside program using the installed Tumble package: the engine's math and Part I's classic library.
#include <tumble/classic.h>
#include <tumble/tumble.h>

#include <cstdio>

int main() {
    const tumble::Transform xf(tumble::Vec2(1.0f, 2.0f), tumble::Rot(0.5f * tumble::pi));
    const tumble::Vec2 p = tumble::Mul(xf, tumble::Vec2(1.0f, 0.0f));
    const tumble::Vec2 back = tumble::MulT(xf, p);
    if (tumble::Distance(back, tumble::Vec2(1.0f, 0.0f)) > 1e-5f) return 1;

    // A ball moving down-right reflects off a floor (normal up) into up-right.
    const tumble::Vec2 r = tumble::classic::Reflect(tumble::Vec2(3.0f, -4.0f), tumble::Vec2(0.0f, 1.0f));
    if (r != tumble::Vec2(3.0f, 4.0f)) return 2;

    std::printf("ok %.3f %.3f\n", static_cast<double>(p.x), static_cast<double>(p.y));
    return 0;
}
