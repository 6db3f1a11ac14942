// The contact manager: owns the broad-phase and the contact list; creates contacts for new broad-phase pairs
// (Section 6.3.2), updates them every step (narrow phase) and destroys them when their fat AABBs part.
#pragma once

#include <cstdint>
#include <vector>

#include "tumble/broad_phase.h"
#include "tumble/collision_statistics.h"
#include "tumble/pair_set.h"

namespace tumble {

class BlockAllocator;
class Contact;
class ContactFilter;
class ContactListener;

class ContactManager {
  public:
    ContactManager();

    /// The broad-phase pair callback (BroadPhase::UpdatePairs): creates a contact when the filter allows.
    void AddPair(void* proxyUserDataA, void* proxyUserDataB);
    /// True when the two proxies have a contact (BroadPhase::UpdatePairs asks before AddPair).
    bool HasPair(int32_t proxyIdA, int32_t proxyIdB) const {
        return m_pairs.Contains(PairSet::Key(proxyIdA, proxyIdB));
    }
    void PrefetchPair(int32_t proxyIdA, int32_t proxyIdB) const { m_pairs.Prefetch(PairSet::Key(proxyIdA, proxyIdB)); }
    /// Reports the new pairs of the proxies that moved.
    void FindNewContacts();
    /// Destroys a contact, telling the listener EndContact when it was touching.
    void Destroy(Contact* contact);
    /// Puts a new contact at the head of the world's list and of its two bodies' lists (AddPair, and a snapshot's
    /// restore, which places it in the array and the pair set itself).
    void LinkContact(Contact* contact);

    /// The fixtures' proxies (one per shape child).
    BroadPhase m_broadPhase;
    /// Every contact, touching or not (the world's GetContactList).
    Contact* m_contactList = nullptr;
    int32_t m_contactCount = 0;
    /// The same contacts in an array (Contact::m_managerIndex is each one's place): the narrow phase walks it, so
    /// the memory reads of consecutive contacts do not wait on each other as a linked list's do.
    std::vector<Contact*> m_contacts;
    /// What the last narrow phase (World::Step) left for the solver: enabled, non-sensor contacts with solver
    /// points and an awake body, in the contacts' order. Valid only until the step's solve.
    std::vector<Contact*> m_solverContacts;
    /// Never null: the world's default filter unless the program set one.
    ContactFilter* m_contactFilter;
    /// The world's own filter: while it is the one in use, its category/mask/group rule runs first, before the
    /// pair lookup and the walk of the joint list, since it is the cheapest test and rejects most pairs of
    /// scenes that filter (a joint grid's links, a ragdoll's limbs).
    ContactFilter* m_defaultFilter = nullptr;
    /// May be null.
    ContactListener* m_contactListener = nullptr;
    /// The step time the speculative margin is scaled by (s); set by World::Step before Collide.
    float m_speculativeTime = 0.0f;
    /// How many steps have run the narrow phase (mod 2^32, saved in snapshots): with a contact's pair key it says
    /// in which steps a resting polygon pair re-runs its separating-axis search (Contact::UpdateManifold).
    uint32_t m_stepIndex = 0;
    /// The world's query counters (World::GetStatistics): sensors' overlap tests and continuous collision count here.
    CollisionStatistics m_statistics;
    /// The world's allocator, for contacts.
    BlockAllocator* m_allocator = nullptr;
    /// The proxy pairs that have a contact.
    PairSet m_pairs;
};

} // namespace tumble
