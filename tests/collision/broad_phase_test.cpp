// BroadPhase (Section 6.3.2): the pairs of Algorithm 2 equal the brute-force pairs of Algorithm 1 among
// the moved proxies, each once; destroyed proxies never appear; bad input is reported.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "error_capture.h"
#include "tumble/broad_phase.h"

namespace {

using tumble::AABB;
using tumble::BroadPhase;
using tumble::ProxyTree;
using tumble::Vec2;

using IdPair = std::pair<int32_t, int32_t>;

AABB Box(float x0, float y0, float x1, float y1) {
    return AABB{Vec2(x0, y0), Vec2(x1, y1)};
}

class Rng {
  public:
    explicit Rng(uint32_t seed) : state_(seed) {}
    uint32_t Next() {
        state_ ^= state_ << 13;
        state_ ^= state_ >> 17;
        state_ ^= state_ << 5;
        return state_;
    }
    float Uniform(float lo, float hi) { return lo + (hi - lo) * static_cast<float>(Next() >> 8) / 16777216.0f; }
    int Index(int n) { return static_cast<int>(Next() % static_cast<uint32_t>(n)); }

  private:
    uint32_t state_;
};

// User data carries the proxy id + 1, so that the callback can name the proxies it was given.
void* Tag(int32_t id) {
    return reinterpret_cast<void*>(static_cast<intptr_t>(id + 1));
}
int32_t Untag(void* p) {
    return static_cast<int32_t>(reinterpret_cast<intptr_t>(p) - 1);
}

struct PairLog {
    std::vector<IdPair> pairs;
    void AddPair(void* a, void* b) { pairs.emplace_back(Untag(a), Untag(b)); }
    std::vector<IdPair> Normalized() const {
        std::vector<IdPair> out;
        for (auto [a, b] : pairs)
            out.emplace_back(std::min(a, b), std::max(a, b));
        std::sort(out.begin(), out.end());
        return out;
    }
};

/// A broad-phase whose proxies' user data is their own id, plus its tight boxes.
struct World {
    BroadPhase bp;
    std::map<int32_t, AABB> tight;
    Rng rng{2024u};

    int32_t Add(const AABB& box) {
        // The id is not known before CreateProxy; the tag is fixed up by re-creating with the right one.
        const int32_t id = bp.CreateProxy(box, nullptr);
        bp.DestroyProxy(id);
        const int32_t again = bp.CreateProxy(box, Tag(id));
        EXPECT_EQ(again, id); // the freed node is reused first
        tight[id] = box;
        return id;
    }
    AABB RandomBox() {
        const Vec2 c(rng.Uniform(-40, 40), rng.Uniform(-40, 40));
        const Vec2 h(rng.Uniform(0.1f, 1.5f), rng.Uniform(0.1f, 1.5f));
        return AABB{c - h, c + h};
    }
    /// Algorithm 1 restricted to the moved proxies: every overlapping pair with a moved member.
    std::vector<IdPair> BruteForce(const std::set<int32_t>& moved) const {
        std::vector<IdPair> out;
        for (auto i = tight.begin(); i != tight.end(); ++i) {
            for (auto j = std::next(i); j != tight.end(); ++j) {
                if (!moved.count(i->first) && !moved.count(j->first)) continue;
                if (tumble::TestOverlap(bp.GetFatAABB(i->first), bp.GetFatAABB(j->first)))
                    out.emplace_back(i->first, j->first);
            }
        }
        return out;
    }
    std::set<int32_t> Moved() const {
        std::set<int32_t> moved;
        for (const auto& kv : tight)
            if (bp.WasMoved(kv.first)) moved.insert(kv.first);
        return moved;
    }
    void ExpectPairsMatchBruteForce() {
        const std::set<int32_t> moved = Moved();
        EXPECT_EQ(bp.GetMoveCount(), static_cast<int32_t>(moved.size()));
        const std::vector<IdPair> want = BruteForce(moved);
        PairLog log;
        bp.UpdatePairs(&log);
        for (auto [a, b] : log.pairs) {
            EXPECT_LT(a, b) << "proxy A has the smaller id, never the same";
            EXPECT_TRUE(tight.count(a) && tight.count(b)) << "a destroyed proxy was reported";
        }
        const std::vector<IdPair> got = log.Normalized();
        EXPECT_TRUE(std::adjacent_find(got.begin(), got.end()) == got.end()) << "a pair was reported twice";
        EXPECT_EQ(got, want);
        EXPECT_EQ(bp.GetMoveCount(), 0);
        EXPECT_TRUE(Moved().empty());
    }
};

TEST(BroadPhase, RandomStepsMatchTheBruteForcePairs) {
    World w;
    for (int i = 0; i < 800; ++i)
        w.Add(w.RandomBox());
    EXPECT_EQ(w.bp.GetProxyCount(), 800);
    w.ExpectPairsMatchBruteForce(); // all new: every overlapping pair

    for (int step = 0; step < 20; ++step) {
        // Move some a little (mostly not re-inserted), some a lot; destroy a few, create a few, touch one.
        std::vector<int32_t> ids;
        for (const auto& kv : w.tight)
            ids.push_back(kv.first);
        for (int k = 0; k < 200; ++k) {
            const int32_t id = ids[static_cast<std::size_t>(w.rng.Index(static_cast<int>(ids.size())))];
            if (!w.tight.count(id)) continue;
            const float s = w.rng.Index(3) == 0 ? 2.0f : 0.04f;
            const Vec2 d(w.rng.Uniform(-s, s), w.rng.Uniform(-s, s));
            AABB b = w.tight[id];
            b.lowerBound += d;
            b.upperBound += d;
            w.bp.MoveProxy(id, b, d);
            w.tight[id] = b;
        }
        for (int k = 0; k < 10; ++k) {
            auto it = w.tight.begin();
            std::advance(it, w.rng.Index(static_cast<int>(w.tight.size())));
            w.bp.DestroyProxy(it->first);
            w.tight.erase(it);
        }
        for (int k = 0; k < 10; ++k)
            w.Add(w.RandomBox());
        w.bp.TouchProxy(w.tight.begin()->first);
        EXPECT_EQ(w.bp.GetProxyCount(), static_cast<int32_t>(w.tight.size()));
        w.ExpectPairsMatchBruteForce();
    }
    tumble::testing::ErrorCapture capture;
    w.bp.GetTree(ProxyTree::moving).Validate();
    w.bp.GetTree(ProxyTree::fixed).Validate();
    EXPECT_EQ(capture.Count(), 0u);
}

TEST(BroadPhase, NothingMovedMeansNoPairs) {
    World w;
    w.Add(Box(0, 0, 1, 1));
    w.Add(Box(0.5f, 0.5f, 1.5f, 1.5f));
    PairLog first;
    w.bp.UpdatePairs(&first);
    ASSERT_EQ(first.pairs.size(), 1u);
    PairLog second;
    w.bp.UpdatePairs(&second);
    EXPECT_TRUE(second.pairs.empty());
}

TEST(BroadPhase, TouchProxyFindsItsPairsAgainOnce) {
    World w;
    const int32_t a = w.Add(Box(0, 0, 1, 1));
    const int32_t b = w.Add(Box(0.5f, 0, 1.5f, 1));
    const int32_t c = w.Add(Box(10, 0, 11, 1));
    PairLog first;
    w.bp.UpdatePairs(&first);
    EXPECT_EQ(first.Normalized(), (std::vector<IdPair>{{a, b}}));

    w.bp.TouchProxy(a);
    w.bp.TouchProxy(a); // buffered once
    w.bp.TouchProxy(b); // both ends moved: still one pair
    w.bp.TouchProxy(c);
    EXPECT_EQ(w.bp.GetMoveCount(), 3);
    PairLog again;
    w.bp.UpdatePairs(&again);
    EXPECT_EQ(again.Normalized(), (std::vector<IdPair>{{a, b}}));
}

TEST(BroadPhase, MovingTwiceBeforeUpdateReportsOnce) {
    World w;
    const int32_t a = w.Add(Box(0, 0, 1, 1));
    const int32_t b = w.Add(Box(5, 0, 6, 1));
    PairLog first;
    w.bp.UpdatePairs(&first);
    EXPECT_TRUE(first.pairs.empty());
    w.bp.MoveProxy(a, Box(3, 0, 4, 1), Vec2(3, 0));
    w.bp.MoveProxy(a, Box(4.5f, 0, 5.5f, 1), Vec2(1.5f, 0));
    EXPECT_EQ(w.bp.GetMoveCount(), 1);
    EXPECT_TRUE(w.bp.TestOverlap(a, b));
    PairLog log;
    w.bp.UpdatePairs(&log);
    EXPECT_EQ(log.Normalized(), (std::vector<IdPair>{{a, b}}));
}

TEST(BroadPhase, DestroyedProxiesAreNeverReported) {
    World w;
    const int32_t a = w.Add(Box(0, 0, 1, 1));
    const int32_t b = w.Add(Box(0.5f, 0, 1.5f, 1));
    w.bp.DestroyProxy(b); // destroyed while still in the move buffer
    w.tight.erase(b);
    EXPECT_EQ(w.bp.GetProxyCount(), 1);
    PairLog log;
    w.bp.UpdatePairs(&log);
    EXPECT_TRUE(log.pairs.empty());

    // Its id is reused by a new proxy, which is reported under its new user data only.
    const int32_t c = w.Add(Box(0.2f, 0, 1.2f, 1));
    EXPECT_EQ(c, b);
    PairLog again;
    w.bp.UpdatePairs(&again);
    EXPECT_EQ(again.Normalized(), (std::vector<IdPair>{{a, c}}));
}

TEST(BroadPhase, QueryRayCastAndTreeMetricsForwardToTheTree) {
    World w;
    for (int i = 0; i < 100; ++i)
        w.Add(Box(float(i), 0, float(i) + 0.5f, 0.5f));
    struct Count {
        int n = 0;
        bool QueryCallback(int32_t) {
            ++n;
            return true;
        }
        float RayCastCallback(const tumble::RayCastInput& input, int32_t) {
            ++n;
            return input.maxFraction;
        }
    } q, r;
    w.bp.Query(&q, Box(9.7f, 0, 12.2f, 1)); // fat boxes of 9, 10, 11, 12 (9's reaches 9.6, so not 9)
    EXPECT_EQ(q.n, 3);
    tumble::RayCastInput input;
    input.p1 = Vec2(-1, 0.25f);
    input.p2 = Vec2(200, 0.25f);
    w.bp.RayCast(&r, input);
    EXPECT_EQ(r.n, 100);
    EXPECT_GE(w.bp.GetTreeHeight(), 7);
    EXPECT_LE(w.bp.GetTreeBalance(), 1);
    EXPECT_GT(w.bp.GetTreeQuality(), 1.0f);
    w.bp.ShiftOrigin(Vec2(10, 0));
    EXPECT_FLOAT_EQ(w.bp.GetFatAABB(0).lowerBound.x, -10.1f);
}

TEST(BroadPhase, StaticProxiesHaveATreeOfTheirOwnAndNeverPairWithOneAnother) {
    BroadPhase bp;
    // Two overlapping static boxes and a moving box over both; user data: 0, 1, 2.
    const int32_t s1 = bp.CreateProxy(Box(0, 0, 2, 1), Tag(0), 1, ProxyTree::fixed);
    const int32_t s2 = bp.CreateProxy(Box(1, 0, 3, 1), Tag(1), 1, ProxyTree::fixed);
    const int32_t m = bp.CreateProxy(Box(0.5f, 0.5f, 2.5f, 2), Tag(2));
    EXPECT_EQ(BroadPhase::TreeKind(s1), ProxyTree::fixed);
    EXPECT_EQ(BroadPhase::TreeKind(s2), ProxyTree::fixed);
    EXPECT_EQ(BroadPhase::TreeKind(m), ProxyTree::moving);
    EXPECT_EQ(bp.GetTree(ProxyTree::fixed).GetProxyCount(), 2);
    EXPECT_EQ(bp.GetTree(ProxyTree::moving).GetProxyCount(), 1);
    EXPECT_EQ(bp.GetProxyCount(), 3);
    EXPECT_TRUE(bp.TestOverlap(s1, s2));
    EXPECT_TRUE(bp.TestOverlap(s2, m));
    PairLog log;
    bp.UpdatePairs(&log);
    EXPECT_EQ(log.Normalized(), (std::vector<IdPair>{{0, 2}, {1, 2}}));
    // Touching a static proxy finds its pair with the moving one again, never the other static one.
    bp.TouchProxy(s2);
    log.pairs.clear();
    bp.UpdatePairs(&log);
    EXPECT_EQ(log.Normalized(), (std::vector<IdPair>{{1, 2}}));

    // A query visits both trees, or one when told; a callback that stops ends it in both.
    struct Count {
        int n = 0;
        int stopAfter = 1000;
        bool QueryCallback(int32_t) { return ++n < stopAfter; }
    };
    Count all, fixed, moving, first;
    first.stopAfter = 1;
    bp.Query(&all, Box(0, 0, 3, 2));
    bp.QueryTree(ProxyTree::fixed, &fixed, Box(0, 0, 3, 2));
    bp.QueryTree(ProxyTree::moving, &moving, Box(0, 0, 3, 2));
    bp.Query(&first, Box(0, 0, 3, 2));
    EXPECT_EQ(all.n, 3);
    EXPECT_EQ(fixed.n, 2);
    EXPECT_EQ(moving.n, 1);
    EXPECT_EQ(first.n, 1);

    // Destroying frees the id in its own tree only.
    bp.DestroyProxy(s1);
    EXPECT_FALSE(bp.IsProxy(s1));
    EXPECT_TRUE(bp.IsProxy(s2));
    EXPECT_TRUE(bp.IsProxy(m));
    bp.GetTree(ProxyTree::fixed).Validate();
    bp.GetTree(ProxyTree::moving).Validate();
}

TEST(BroadPhase, AClosestHitRayCastClipsAcrossTheTrees) {
    // A closest-hit cast clips the ray at each hit; the clip made in the moving tree (searched first) holds in the
    // static tree, and a nearer static hit is still found after a farther moving one.
    struct Closest {
        const BroadPhase* bp;
        std::vector<int32_t> visited;
        int32_t hit = -1;
        float RayCastCallback(const tumble::RayCastInput& input, int32_t proxyId) {
            visited.push_back(proxyId);
            // The fraction where the ray (along +x from x = 0, 20 m long) meets the fat box's left side.
            const float fraction = bp->GetFatAABB(proxyId).lowerBound.x / 20.0f;
            if (fraction >= input.maxFraction) return input.maxFraction;
            hit = proxyId;
            return fraction;
        }
    };
    tumble::RayCastInput input;
    input.p1 = Vec2(0, 0.5f);
    input.p2 = Vec2(20, 0.5f);
    input.maxFraction = 1.0f;
    {
        BroadPhase bp;
        const int32_t near = bp.CreateProxy(Box(5, 0, 6, 1), nullptr);
        bp.CreateProxy(Box(10, 0, 11, 1), nullptr, 1, ProxyTree::fixed);
        Closest cast{&bp, {}, -1};
        bp.RayCast(&cast, input);
        EXPECT_EQ(cast.hit, near);
        EXPECT_EQ(cast.visited, std::vector<int32_t>{near}) << "the static box beyond the clip is not visited";
    }
    {
        BroadPhase bp;
        const int32_t far = bp.CreateProxy(Box(10, 0, 11, 1), nullptr);
        const int32_t near = bp.CreateProxy(Box(5, 0, 6, 1), nullptr, 1, ProxyTree::fixed);
        Closest cast{&bp, {}, -1};
        bp.RayCast(&cast, input);
        EXPECT_EQ(cast.hit, near);
        EXPECT_EQ(cast.visited, (std::vector<int32_t>{far, near}));
    }
}

TEST(BroadPhase, BadInputIsReportedAndRefused) {
    tumble::testing::ErrorCapture capture;
    BroadPhase bp;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(bp.CreateProxy(Box(nan, 0, 1, 1), nullptr), BroadPhase::e_nullProxy);
    EXPECT_EQ(bp.GetProxyCount(), 0);
    EXPECT_EQ(bp.GetMoveCount(), 0);
    const int32_t a = bp.CreateProxy(Box(0, 0, 1, 1), nullptr);
    bp.DestroyProxy(-1);
    bp.DestroyProxy(a + 5);
    EXPECT_TRUE(capture.Saw("BroadPhase::DestroyProxy"));
    bp.MoveProxy(77, Box(0, 0, 1, 1), Vec2(0, 0));
    EXPECT_TRUE(capture.Saw("BroadPhase::MoveProxy"));
    bp.MoveProxy(a, Box(0, 0, 1, 1), Vec2(nan, 0));
    EXPECT_TRUE(capture.Saw("DynamicTree::MoveProxy"));
    bp.TouchProxy(-3);
    EXPECT_TRUE(capture.Saw("BroadPhase::TouchProxy"));
    EXPECT_FALSE(bp.TestOverlap(a, 42));
    EXPECT_TRUE(capture.Saw("BroadPhase::TestOverlap"));
    EXPECT_EQ(bp.GetProxyCount(), 1);
    EXPECT_EQ(bp.GetMoveCount(), 1);
    PairLog log;
    bp.UpdatePairs(&log);
    EXPECT_TRUE(log.pairs.empty());
}

} // namespace
