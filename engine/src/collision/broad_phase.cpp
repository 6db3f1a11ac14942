// The broad-phase (Section 6.3.2): the move buffer and pair finding of Algorithm 2 on the dynamic trees.
#include "tumble/broad_phase.h"

#include "tumble/error.h"

namespace tumble {

BroadPhase::BroadPhase() {
    m_moveBuffer.reserve(16);
    m_pairBuffer.reserve(16);
}

BroadPhase::~BroadPhase() = default;

// A proxy is in the move buffer exactly when its tree node carries the moved mark; that is what lets
// FindNewPairs tell, from a proxy id alone, whether the other end of a pair will run its own query.

bool BroadPhase::CheckProxy(const char* call, int32_t proxyId) const {
    if (IsProxy(proxyId)) return true;
    TUMBLE_ERROR(call, "invalid proxy id %d", static_cast<int>(proxyId));
    return false;
}

int32_t BroadPhase::CreateProxy(const AABB& aabb, void* userData, uint8_t categoryBits, ProxyTree tree) {
    const int32_t treeIndex = static_cast<int32_t>(tree);
    if (treeIndex < 0 || treeIndex >= proxyTreeCount) {
        TUMBLE_ERROR("BroadPhase::CreateProxy", "no tree %d", static_cast<int>(treeIndex));
        return e_nullProxy;
    }
    const int32_t node = m_trees[treeIndex].CreateProxy(aabb, userData, categoryBits); // reports bad input itself
    if (node == nullNode) return e_nullProxy;
    ++m_proxyCount;
    const int32_t proxyId = ProxyIdOf(node, treeIndex);
    m_moveBuffer.push_back(proxyId); // the tree marked it moved
    return proxyId;
}

void BroadPhase::DestroyProxy(int32_t proxyId) {
    if (!CheckProxy("BroadPhase::DestroyProxy", proxyId)) return;
    if (WasMoved(proxyId)) UnBufferMove(proxyId);
    --m_proxyCount;
    TreeOf(proxyId).DestroyProxy(NodeOf(proxyId));
}

void BroadPhase::MoveProxy(int32_t proxyId, const AABB& aabb, const Vec2& displacement) {
    if (!CheckProxy("BroadPhase::MoveProxy", proxyId)) return;
    const bool buffered = WasMoved(proxyId);
    if (TreeOf(proxyId).MoveProxy(NodeOf(proxyId), aabb, displacement) && !buffered) m_moveBuffer.push_back(proxyId);
}

void BroadPhase::SetCategoryBits(int32_t proxyId, uint8_t categoryBits) {
    if (!CheckProxy("BroadPhase::SetCategoryBits", proxyId)) return;
    TreeOf(proxyId).SetCategoryBits(NodeOf(proxyId), categoryBits);
}

void BroadPhase::TouchProxy(int32_t proxyId) {
    if (!CheckProxy("BroadPhase::TouchProxy", proxyId)) return;
    BufferMove(proxyId);
}

const AABB& BroadPhase::GetFatAABB(int32_t proxyId) const {
    // The tree reports a bad node itself (a negative id gives a negative node).
    return TreeOf(proxyId).GetFatAABB(NodeOf(proxyId));
}

void* BroadPhase::GetUserData(int32_t proxyId) const {
    return TreeOf(proxyId).GetUserData(NodeOf(proxyId));
}

bool BroadPhase::TestOverlap(int32_t proxyIdA, int32_t proxyIdB) const {
    if (!IsProxy(proxyIdA) || !IsProxy(proxyIdB)) {
        TUMBLE_ERROR("BroadPhase::TestOverlap", "invalid proxy ids %d, %d", static_cast<int>(proxyIdA),
                     static_cast<int>(proxyIdB));
        return false;
    }
    return tumble::TestOverlap(TreeOf(proxyIdA).GetNode(NodeOf(proxyIdA)).aabb,
                               TreeOf(proxyIdB).GetNode(NodeOf(proxyIdB)).aabb);
}

void BroadPhase::BufferMove(int32_t proxyId) {
    if (WasMoved(proxyId)) return; // already buffered
    TreeOf(proxyId).SetMoved(NodeOf(proxyId));
    m_moveBuffer.push_back(proxyId);
}

void BroadPhase::UnBufferMove(int32_t proxyId) {
    // Order in the buffer does not matter: swap the last entry into the hole.
    for (std::size_t i = 0; i < m_moveBuffer.size(); ++i) {
        if (m_moveBuffer[i] == proxyId) {
            m_moveBuffer[i] = m_moveBuffer.back();
            m_moveBuffer.pop_back();
            return;
        }
    }
}

void BroadPhase::FindNewPairs() {
    m_pairBuffer.clear();

    // Algorithm 2: each moved proxy queries the trees with its fat AABB: a moving proxy both trees, a static one
    // the moving tree only (two static proxies never pair). A pair of two moved proxies is found by both of their
    // queries; it is kept only from the query of the larger id, so that each pair is recorded exactly once
    // without sorting.
    struct Collector {
        BroadPhase* broadPhase;
        const DynamicTree* tree; // the tree being queried
        int32_t treeIndex;
        int32_t queryProxyId;
        bool QueryCallback(int32_t node) {
            const int32_t proxyId = ProxyIdOf(node, treeIndex);
            if (proxyId == queryProxyId) return true;
            if (tree->GetNode(node).moved != 0 && proxyId > queryProxyId) return true;
            broadPhase->m_pairBuffer.push_back(Pair{Min(proxyId, queryProxyId), Max(proxyId, queryProxyId)});
            return true;
        }
    };
    Collector collector{this, nullptr, 0, nullNode};
    for (const int32_t proxyId : m_moveBuffer) {
        const AABB& box = TreeOf(proxyId).GetNode(NodeOf(proxyId)).aabb;
        collector.queryProxyId = proxyId;
        for (int32_t t = 0; t < proxyTreeCount; ++t) {
            if (t == static_cast<int32_t>(ProxyTree::fixed) && TreeKind(proxyId) == ProxyTree::fixed) continue;
            collector.tree = &m_trees[t];
            collector.treeIndex = t;
            m_trees[t].Query(&collector, box);
        }
    }

    for (const int32_t proxyId : m_moveBuffer)
        TreeOf(proxyId).ClearMoved(NodeOf(proxyId));
    m_moveBuffer.clear();
}

} // namespace tumble
