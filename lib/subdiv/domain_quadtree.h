// Internal: a quad face's parameter domain cut into squares, each square
// tessellated uniformly by Bfr, for the faces a single rate cannot bring
// within the tolerance. Near an extraordinary vertex Catmull-Clark's error
// falls only by 1/lambda(n) (2.45 at valence 3) per halving of the facets, not
// by 4 (docs/subdivision.md), so one rate for the whole face puts the
// facets the corner needs everywhere; the quadtree refines the squares that
// fail, which near an extraordinary vertex are the ones at its corner (the
// feature-adaptive isolation of Nießner et al. 2012, done in the face's
// parameter domain so that Bfr still evaluates the one base face).
//
// Watertight and free of T-junctions: every point of a square's side lies
// on the sides of the squares across it. Squares and rates are powers of two,
// so the sides along one line nest, and all the sides within the largest of
// them (a "segment") take the finest spacing any of them asks for; a base
// edge is such a line shared with the faces across it.
#pragma once

#include "face_patch.h"

#include <atomic>
#include <cstdint>
#include <vector>

namespace meshtex::subdiv {

// Coordinates along a side or base edge in units of 2^-kDomainBits.
inline constexpr int kDomainBits = 30;
inline constexpr uint32_t kDomainUnit = uint32_t(1) << kDomainBits;

// [begin, end) of a line, cut into pieces of 2^-level (level <= kDomainBits).
struct LineSegment {
    uint32_t begin = 0, end = kDomainUnit;
    int level = 0;
};

// The square [i, i + 1] x [j, j + 1] * 2^-depth, tessellated at 2^log_rate.
struct QuadtreeLeaf {
    int depth = 0, log_rate = 0;
    uint32_t i = 0, j = 0;
};

struct DomainQuadtree {
    static constexpr int max_depth = 20;        // squares of 2^-20: far below any tolerance's need
    static constexpr int max_log_rate = 4;      // 16 segments per side before a square splits
    std::vector<QuadtreeLeaf> leaves;
    bool met = true;                            // false: a square at max_depth still failed
    size_t facets = 0;                          // the leaves' facets, sides at their own rates
    int finest_level() const;                   // the largest depth + log_rate
};

// Output facets spent so far against a budget, shared between threads.
struct FacetBudget {
    explicit FacetBudget(size_t limit) : limit(limit) {}
    size_t limit;
    std::atomic<size_t> spent{0};
    // Adds n; false once the total is over the limit.
    bool spend(size_t n) { return spent.fetch_add(n, std::memory_order_relaxed) + n <= limit; }
    bool exceeded() const { return spent.load(std::memory_order_relaxed) > limit; }
};

// Splits the domain of the quad face `face` (prepared for its finest rate)
// until each square's uniform tessellation at some rate up to
// 2^max_log_rate meets `tolerance`. False when `budget` ran out (the tree is
// then incomplete). Deterministic: the squares are visited in one order.
bool build_quadtree(const LimitSurface::Face& face, double tolerance, const FacetError& measure,
                    FacetBudget& budget, DomainQuadtree& tree);

// Refines the leaves listed in `failing` (indices, repeats allowed), whose
// facets failed once their sides were matched to finer neighbours: one more
// rate step, or four children when at the finest rate. False when `budget`
// ran out.
bool refine_leaves(const LimitSurface::Face& face, double tolerance, const FacetError& measure,
                   const std::vector<uint32_t>& failing, FacetBudget& budget, DomainQuadtree& tree);

// The sides of the leaves along local edge k (from corner k to corner k + 1)
// as segments of that edge's parameter, each with its leaf's depth + log_rate.
std::vector<LineSegment> edge_sides(const DomainQuadtree& tree, int k);

// The largest of `sides` (which pairwise nest or are disjoint), each with the
// finest level of the sides within it, in order.
std::vector<LineSegment> merge_sides(std::vector<LineSegment> sides);

// The number of segments along a line cut as `segments` say.
size_t segment_count(const std::vector<LineSegment>& segments);

// The tessellation pattern of the face (points unevaluated): `edges[k]` cuts
// local edge k, in its own parameter, and covers [0, kDomainUnit) with
// levels no coarser than edge_sides(tree, k) asks.
FacePatch quadtree_pattern(const LimitSurface::Face& face, const DomainQuadtree& tree,
                           const std::vector<LineSegment> edges[4]);

}  // namespace meshtex::subdiv
