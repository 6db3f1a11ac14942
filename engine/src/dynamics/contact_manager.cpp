// The contact manager: broad-phase pairs to contacts (Section 6.3.2), the narrow-phase update, and the book's
// filtering rules (Section 6.5.2).
#include "tumble/contact_manager.h"

#include "tumble/block_allocator.h"
#include "tumble/body.h"
#include "tumble/contact.h"
#include "tumble/fixture.h"
#include "tumble/world_callbacks.h"

namespace tumble {

bool ContactFilter::ShouldCollide(Fixture* fixtureA, Fixture* fixtureB) {
    const Filter& filterA = fixtureA->GetFilterData();
    const Filter& filterB = fixtureB->GetFilterData();
    // The group takes precedence over the categories.
    if (filterA.groupIndex == filterB.groupIndex && filterA.groupIndex != 0) return filterA.groupIndex > 0;
    return (filterA.maskBits & filterB.categoryBits) != 0 && (filterA.categoryBits & filterB.maskBits) != 0;
}

ContactManager::ContactManager() : m_contactFilter(nullptr) {}

void ContactManager::Destroy(Contact* c) {
    Fixture* fixtureA = c->GetFixtureA();
    Fixture* fixtureB = c->GetFixtureB();
    Body* bodyA = fixtureA->GetBody();
    Body* bodyB = fixtureB->GetBody();

    if (m_contactListener != nullptr && c->IsTouching()) m_contactListener->EndContact(c);

    // Out of the world's list.
    if (c->m_prev != nullptr) c->m_prev->m_next = c->m_next;
    if (c->m_next != nullptr) c->m_next->m_prev = c->m_prev;
    if (c == m_contactList) m_contactList = c->m_next;

    // Out of body A's list.
    if (c->m_nodeA.prev != nullptr) c->m_nodeA.prev->next = c->m_nodeA.next;
    if (c->m_nodeA.next != nullptr) c->m_nodeA.next->prev = c->m_nodeA.prev;
    if (&c->m_nodeA == bodyA->m_contactList) bodyA->m_contactList = c->m_nodeA.next;

    // Out of body B's list.
    if (c->m_nodeB.prev != nullptr) c->m_nodeB.prev->next = c->m_nodeB.next;
    if (c->m_nodeB.next != nullptr) c->m_nodeB.next->prev = c->m_nodeB.prev;
    if (&c->m_nodeB == bodyB->m_contactList) bodyB->m_contactList = c->m_nodeB.next;

    // Out of the array: the last contact takes its place.
    const std::size_t index = static_cast<std::size_t>(c->m_managerIndex);
    Contact* last = m_contacts.back();
    m_contacts[index] = last;
    last->m_managerIndex = static_cast<int32_t>(index);
    m_contacts.pop_back();

    m_pairs.Erase(c->m_pairKey);
    Contact::Destroy(c, m_allocator);
    --m_contactCount;
}

void ContactManager::FindNewContacts() {
    m_broadPhase.UpdatePairs(this);
}

void ContactManager::AddPair(void* proxyUserDataA, void* proxyUserDataB) {
    const FixtureProxy* proxyA = static_cast<const FixtureProxy*>(proxyUserDataA);
    const FixtureProxy* proxyB = static_cast<const FixtureProxy*>(proxyUserDataB);
    Fixture* fixtureA = proxyA->fixture;
    Fixture* fixtureB = proxyB->fixture;
    const int32_t indexA = proxyA->childIndex;
    const int32_t indexB = proxyB->childIndex;
    Body* bodyA = fixtureA->GetBody();
    Body* bodyB = fixtureB->GetBody();

    // Fixtures of one body never collide.
    if (bodyA == bodyB) return;

    const bool defaultFilter = m_contactFilter == m_defaultFilter;
    if (defaultFilter && !m_contactFilter->ContactFilter::ShouldCollide(fixtureA, fixtureB)) return;

    // Already a contact for this pair of children?
    const uint64_t pairKey = PairSet::Key(proxyA->proxyId, proxyB->proxyId);
    if (m_pairs.Contains(pairKey)) return;

    if (!bodyB->ShouldCollide(bodyA)) return;
    // A program's own filter runs last, as in Box2D: only for pairs the bodies allow.
    if (!defaultFilter && m_contactFilter != nullptr && !m_contactFilter->ShouldCollide(fixtureA, fixtureB)) return;

    Contact* c = Contact::Create(fixtureA, indexA, fixtureB, indexB, m_allocator);
    if (c == nullptr) return;

    LinkContact(c);

    c->m_pairKey = pairKey;
    c->m_managerIndex = static_cast<int32_t>(m_contacts.size());
    m_contacts.push_back(c);
    m_pairs.Insert(pairKey);
    ++m_contactCount;
}

void ContactManager::LinkContact(Contact* c) {
    // The bodies as the contact has them: the pair table may have swapped the fixtures.
    Body* bodyA = c->m_bodyA;
    Body* bodyB = c->m_bodyB;
    c->m_prev = nullptr;
    c->m_next = m_contactList;
    if (m_contactList != nullptr) m_contactList->m_prev = c;
    m_contactList = c;

    c->m_nodeA.contact = c;
    c->m_nodeA.other = bodyB;
    c->m_nodeA.prev = nullptr;
    c->m_nodeA.next = bodyA->m_contactList;
    if (bodyA->m_contactList != nullptr) bodyA->m_contactList->prev = &c->m_nodeA;
    bodyA->m_contactList = &c->m_nodeA;

    c->m_nodeB.contact = c;
    c->m_nodeB.other = bodyA;
    c->m_nodeB.prev = nullptr;
    c->m_nodeB.next = bodyB->m_contactList;
    if (bodyB->m_contactList != nullptr) bodyB->m_contactList->prev = &c->m_nodeB;
    bodyB->m_contactList = &c->m_nodeB;
}

} // namespace tumble
