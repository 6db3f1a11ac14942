// The joint base class: the fields every joint shares, and the default debug drawing.
#include "tumble/joint.h"

#include "tumble/body.h"
#include "tumble/draw.h"

namespace tumble {

Joint::Joint(const JointDef* def)
    : m_type(def->type), m_bodyA(def->bodyA), m_bodyB(def->bodyB), m_collideConnected(def->collideConnected),
      m_userData(def->userData) {}

void Joint::WakeBodies() {
    m_bodyA->SetAwake(true);
    m_bodyB->SetAwake(true);
}

bool Joint::IsEnabled() const {
    return m_bodyA->IsEnabled() && m_bodyB->IsEnabled();
}

void Joint::Draw(tumble::Draw* draw) const {
    const Vec2 x1 = m_bodyA->GetTransform().p;
    const Vec2 x2 = m_bodyB->GetTransform().p;
    const Vec2 p1 = GetAnchorA();
    const Vec2 p2 = GetAnchorB();
    const Color color(0.5f, 0.8f, 0.8f);
    draw->DrawSegment(x1, p1, color);
    draw->DrawSegment(p1, p2, color);
    draw->DrawSegment(x2, p2, color);
}

} // namespace tumble
