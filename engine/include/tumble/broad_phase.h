// The broad-phase (the book's Section 6.3.2): finds the pairs of shapes whose fat AABBs overlap, so that
// the narrow-phase only looks at those. Instead of testing all n(n-1)/2 pairs (Algorithm 1), it keeps the
// proxies in a dynamic tree and, each step, queries the tree only with the fat AABBs of the proxies that
// moved (Algorithm 2): time proportional to the moved proxies and the pairs found.
#pragma once

#include <cstdint>
#include <vector>

#include "tumble/aabb.h"
#include "tumble/dynamic_tree.h"
#include "tumble/math.h"

namespace tumble {

/// Which of the broad-phase's two trees holds a proxy. The shapes of static bodies never move and never pair with
/// one another, so they get a tree of their own: a moving proxy's pair search visits both trees, a static proxy's
/// only the moving one, and continuous collision sweeps fast bodies through the static tree alone, which no moving
/// leaf spreads out. (Box2D v3 keeps a tree per body type for the same reasons.)
enum class ProxyTree : uint8_t { moving = 0, fixed = 1 };
inline constexpr int32_t proxyTreeCount = 2;

/// A set of proxies in two trees with a move buffer; UpdatePairs reports the new overlapping pairs once each.
/// A proxy id names the tree and the node: 2 * node + tree. Buffers are reused from call to call: once warm,
/// nothing is allocated.
class BroadPhase {
  public:
    enum { e_nullProxy = -1 };

    BroadPhase();
    ~BroadPhase();
    BroadPhase(const BroadPhase&) = delete;
    BroadPhase& operator=(const BroadPhase&) = delete;

    /// Creates a proxy for aabb (tight box, m) in the given tree, with the given user data and categories
    /// (DynamicTree's), and buffers it as moved, so that its pairs are found at the next UpdatePairs. A bad aabb
    /// or no category is reported; returns e_nullProxy.
    int32_t CreateProxy(const AABB& aabb, void* userData, uint8_t categoryBits = 1, ProxyTree tree = ProxyTree::moving);

    /// Destroys a proxy; it is never reported in a pair again. An invalid id is reported and ignored.
    void DestroyProxy(int32_t proxyId);

    /// The proxy's tight box is now aabb (m) after moving by displacement (m). When the tree re-inserts the
    /// proxy (it left its fat AABB), it is buffered for the next UpdatePairs.
    void MoveProxy(int32_t proxyId, const AABB& aabb, const Vec2& displacement);
    /// True when MoveProxy with these arguments would re-insert the proxy (DynamicTree::WouldMove); changes
    /// nothing, so many threads may ask at once. True for an invalid id (MoveProxy reports it).
    bool WouldMove(int32_t proxyId, const AABB& aabb, const Vec2& displacement) const {
        return !IsProxy(proxyId) || TreeOf(proxyId).WouldMove(NodeOf(proxyId), aabb, displacement);
    }

    /// Changes a proxy's categories (DynamicTree::SetCategoryBits); pairs are not affected. The tree stays:
    /// a proxy that should move to the other tree is destroyed and created again.
    void SetCategoryBits(int32_t proxyId, uint8_t categoryBits);

    /// Buffers the proxy as moved without changing it, so that its pairs are looked for again (e.g. after
    /// a filter change).
    void TouchProxy(int32_t proxyId);

    /// True when proxyId names a live proxy.
    bool IsProxy(int32_t proxyId) const { return proxyId >= 0 && TreeOf(proxyId).IsProxy(NodeOf(proxyId)); }
    /// The tree that holds a proxy (the id says it; no check).
    static ProxyTree TreeKind(int32_t proxyId) { return static_cast<ProxyTree>(proxyId & 1); }
    /// The proxy's fat AABB (m). For an invalid id, reports and returns an empty box at the origin.
    const AABB& GetFatAABB(int32_t proxyId) const;
    /// The user data given to CreateProxy; nullptr (reported) for an invalid id.
    void* GetUserData(int32_t proxyId) const;
    /// True when the proxy is in the move buffer (false for an invalid id).
    bool WasMoved(int32_t proxyId) const { return IsProxy(proxyId) && TreeOf(proxyId).WasMoved(NodeOf(proxyId)); }
    /// True when the two proxies' fat AABBs overlap (touching counts).
    bool TestOverlap(int32_t proxyIdA, int32_t proxyIdB) const;
    /// Live proxies.
    int32_t GetProxyCount() const { return m_proxyCount; }
    /// Proxies buffered for the next UpdatePairs.
    int32_t GetMoveCount() const { return static_cast<int32_t>(m_moveBuffer.size()); }

    /// Calls void T::AddPair(void* userDataA, void* userDataB) once for every pair of proxies whose fat
    /// AABBs overlap, of which at least one was created, re-inserted or touched since the last call and at
    /// least one is in the moving tree (proxy A has the smaller id), then empties the move buffer. A proxy is
    /// never paired with itself. The callback must not create, destroy or move proxies.
    template <typename T>
    void UpdatePairs(T* callback);

    /// Calls bool T::QueryCallback(int32_t proxyId) for each proxy whose fat AABB overlaps aabb and whose
    /// categories meet maskBits: the moving tree's, then the static tree's. The callback returns false to stop.
    template <typename T>
    void Query(T* callback, const AABB& aabb, uint8_t maskBits = DynamicTree::allCategories) const {
        if (QueryTree(ProxyTree::moving, callback, aabb, maskBits))
            QueryTree(ProxyTree::fixed, callback, aabb, maskBits);
    }
    /// Query in one tree only; returns false when the callback stopped it.
    template <typename T>
    bool QueryTree(ProxyTree tree, T* callback, const AABB& aabb, uint8_t maskBits = DynamicTree::allCategories) const;
    /// Ray cast against the fat AABBs of both trees: float T::RayCastCallback(const RayCastInput&, int32_t
    /// proxyId), with DynamicTree::RayCast's clipping rules (a clip in the first tree holds in the second).
    template <typename T>
    void RayCast(T* callback, const RayCastInput& input) const;

    /// The taller tree's height.
    int32_t GetTreeHeight() const { return Max(m_trees[0].GetHeight(), m_trees[1].GetHeight()); }
    /// The largest sibling height difference in either tree.
    int32_t GetTreeBalance() const { return Max(m_trees[0].GetMaxBalance(), m_trees[1].GetMaxBalance()); }
    /// The moving tree's area ratio (DynamicTree::GetAreaRatio): the static tree does not change.
    float GetTreeQuality() const { return m_trees[0].GetAreaRatio(); }
    /// Moves the world origin to newOrigin (m).
    void ShiftOrigin(const Vec2& newOrigin) {
        for (DynamicTree& tree : m_trees)
            tree.ShiftOrigin(newOrigin);
    }

    /// One tree, read-only (tests, debug drawing). Its node ids are proxy ids halved.
    const DynamicTree& GetTree(ProxyTree tree) const { return m_trees[static_cast<int32_t>(tree)]; }

  private:
    friend struct WorldSnapshot; // restores the trees and the move buffer (world_snapshot.cpp)

    struct Pair {
        int32_t proxyIdA; ///< the smaller id
        int32_t proxyIdB;
    };

    static int32_t NodeOf(int32_t proxyId) { return proxyId >> 1; }
    static int32_t ProxyIdOf(int32_t node, int32_t tree) { return 2 * node + tree; }
    const DynamicTree& TreeOf(int32_t proxyId) const { return m_trees[proxyId & 1]; }
    DynamicTree& TreeOf(int32_t proxyId) { return m_trees[proxyId & 1]; }
    /// Reports a bad id for call; returns false. True for a live proxy.
    bool CheckProxy(const char* call, int32_t proxyId) const;

    void BufferMove(int32_t proxyId);
    void UnBufferMove(int32_t proxyId);
    /// Queries the trees with each buffered proxy, fills m_pairBuffer, clears the move buffer and marks.
    void FindNewPairs();

    DynamicTree m_trees[proxyTreeCount]; ///< by ProxyTree
    int32_t m_proxyCount = 0;
    std::vector<int32_t> m_moveBuffer; ///< proxies to query with, each once
    std::vector<Pair> m_pairBuffer;    ///< pairs found by the last FindNewPairs
};

template <typename T>
void BroadPhase::UpdatePairs(T* callback) {
    FindNewPairs();
    // A callback that can tell from the ids alone that it has a pair already (bool HasPair(int32_t, int32_t),
    // void PrefetchPair(int32_t, int32_t)) is asked first, some pairs ahead: most pairs of a moving pile are old
    // ones, and this spares the user-data reads that AddPair would make only to return.
    constexpr bool knowsPairs = requires(T * c, int32_t id) {
        c->HasPair(id, id);
        c->PrefetchPair(id, id);
    };
    constexpr std::size_t ahead = 8;
    const std::size_t count = m_pairBuffer.size();
    for (std::size_t k = 0; k < count; ++k) {
        const Pair& pair = m_pairBuffer[k];
        if constexpr (knowsPairs) {
            if (k + ahead < count)
                callback->PrefetchPair(m_pairBuffer[k + ahead].proxyIdA, m_pairBuffer[k + ahead].proxyIdB);
            if (callback->HasPair(pair.proxyIdA, pair.proxyIdB)) continue;
        }
        callback->AddPair(TreeOf(pair.proxyIdA).GetUserData(NodeOf(pair.proxyIdA)),
                          TreeOf(pair.proxyIdB).GetUserData(NodeOf(pair.proxyIdB)));
    }
}

template <typename T>
bool BroadPhase::QueryTree(ProxyTree tree, T* callback, const AABB& aabb, uint8_t maskBits) const {
    // The tree calls back with its node ids; the caller gets proxy ids.
    struct Relay {
        T* callback;
        int32_t tree;
        bool stopped = false;
        bool QueryCallback(int32_t node) {
            stopped = !callback->QueryCallback(ProxyIdOf(node, tree));
            return !stopped;
        }
    };
    Relay relay{callback, static_cast<int32_t>(tree)};
    m_trees[relay.tree].Query(&relay, aabb, maskBits);
    return !relay.stopped;
}

template <typename T>
void BroadPhase::RayCast(T* callback, const RayCastInput& input) const {
    // The reach the first tree's hits clipped the ray to is where the second tree's cast ends.
    struct Relay {
        T* callback;
        int32_t tree;
        float reach;
        bool stopped = false;
        float RayCastCallback(const RayCastInput& subInput, int32_t node) {
            const float value = callback->RayCastCallback(subInput, ProxyIdOf(node, tree));
            if (value == 0.0f) stopped = true;
            if (value > 0.0f && value < reach) reach = value;
            return value;
        }
    };
    Relay relay{callback, 0, input.maxFraction};
    m_trees[0].RayCast(&relay, input);
    if (relay.stopped) return;
    RayCastInput rest = input;
    rest.maxFraction = relay.reach;
    relay.tree = 1;
    m_trees[1].RayCast(&relay, rest);
}

} // namespace tumble
