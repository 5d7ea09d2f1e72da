// Internal: a face's parameter domain cut into cells, each cell tessellated
// uniformly by Bfr, for the faces a single rate cannot bring within the
// tolerance. Near an extraordinary vertex the error falls only by
// 1/lambda(n) per halving of the facets, not by 4 (Catmull-Clark: 2.45 at
// valence 3; docs/subdivision.md), so one rate for the whole face puts the
// facets the corner needs everywhere; the quadtree refines the cells that
// fail, which near an extraordinary vertex are the ones at its corner (the
// feature-adaptive isolation of Nießner et al. 2012, done in the face's
// parameter domain so that Bfr still evaluates the one base face).
//
// A quad face's cells are squares, each split into four. A triangle's
// (Loop) are triangles of its barycentric domain, each split into four by
// its edge midpoints: three corner triangles of its own orientation and a
// middle one turned half a turn ("inverted"), the split Loop's own
// refinement makes. Either way every cell side lies on a line of one of a
// few families (quads: s or t fixed; triangles: t, s or s + t fixed).
//
// Watertight and free of T-junctions: every point of a cell's side lies
// on the sides of the cells across it. Cells and rates are powers of two,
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

enum class DomainShape { Quad, Triangle };

// A cell tessellated at 2^log_rate, in units of 2^-depth: the square
// [i, i + 1] x [j, j + 1]; in a triangle's domain the triangle (i, j),
// (i + 1, j), (i, j + 1), or when inverted (i + 1, j + 1), (i, j + 1),
// (i + 1, j) (corner 0 first, as the leaf's Bfr tessellation takes them).
struct QuadtreeLeaf {
    int depth = 0, log_rate = 0;
    uint32_t i = 0, j = 0;
    bool inverted = false;
};

struct DomainQuadtree {
    static constexpr int max_depth = 20;        // cells of 2^-20: far below any tolerance's need
    static constexpr int max_log_rate = 4;      // 16 segments per side before a cell splits
    DomainShape shape = DomainShape::Quad;
    std::vector<QuadtreeLeaf> leaves;
    bool met = true;                            // false: a cell at max_depth still failed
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

// Whether build_quadtree can split the face: a quad or a triangle (Bfr's
// quadrants of other faces have no domain of their own to split).
bool splittable(const LimitSurface::Face& face);

// Splits the domain of the quad or triangle face `face` (prepared for its
// finest rate) until each cell's uniform tessellation at some rate up to
// 2^max_log_rate meets `tolerance`. False when `budget` ran out (the tree is
// then incomplete). Deterministic: the cells are visited in one order.
bool build_quadtree(const LimitSurface::Face& face, double tolerance, const FacetError& measure,
                    FacetBudget& budget, DomainQuadtree& tree);

// Refines the leaves listed in `failing` (indices, repeats allowed), whose
// facets failed once their sides were matched to finer neighbours: one more
// rate step, or four children when at the finest rate. False when `budget`
// ran out.
bool refine_leaves(const LimitSurface::Face& face, double tolerance, const FacetError& measure,
                   const std::vector<uint32_t>& failing, FacetBudget& budget, DomainQuadtree& tree);

// The sides of the leaves along base edge k (from corner k to corner k + 1)
// as segments of that edge's parameter, each with its leaf's depth + log_rate.
std::vector<LineSegment> edge_sides(const DomainQuadtree& tree, int k);

// The largest of `sides` (which pairwise nest or are disjoint), each with the
// finest level of the sides within it, in order.
std::vector<LineSegment> merge_sides(std::vector<LineSegment> sides);

// The number of segments along a line cut as `segments` say.
size_t segment_count(const std::vector<LineSegment>& segments);

// The tessellation pattern of the face (points unevaluated): `edges[k]`
// (k below the face's 4 or 3 edges) cuts base edge k, in its own parameter,
// and covers [0, kDomainUnit) with levels no coarser than edge_sides(tree, k)
// asks.
FacePatch quadtree_pattern(const LimitSurface::Face& face, const DomainQuadtree& tree,
                           const std::vector<LineSegment> edges[4]);

}  // namespace meshtex::subdiv
