// The parameter-domain quadtree of one quad or triangle face: built by
// splitting the cells whose uniform tessellation fails, tessellated by Bfr
// cell by cell, its cells' sides matched so that the pieces share every
// point.
#include "domain_quadtree.h"

#include "domain_cells.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <unordered_map>

namespace meshtex::subdiv {

namespace {

DomainShape shape_of(const LimitSurface::Face& face) {
    return face.parameterization().GetType() == Bfr::Parameterization::TRI ? DomainShape::Triangle
                                                                           : DomainShape::Quad;
}

double uniform_error(const LimitSurface::Face& face, const QuadtreeLeaf& node, int rate, const FacetError& measure) {
    int edges = corner_count(shape_of(face));
    FacePatch patch = tessellation_pattern(face, std::vector<int>(size_t(edges) + 1, rate), leaf_cell(node));
    measure_patch(face, patch, measure);
    return patch.error;
}

// The segment of `segments` (sorted, disjoint) that holds [begin, end).
const LineSegment& holding(const std::vector<LineSegment>& segments, uint32_t begin, uint32_t end) {
    auto after = std::upper_bound(segments.begin(), segments.end(), begin,
                                  [](uint32_t b, const LineSegment& s) { return b < s.begin; });
    assert(after != segments.begin());
    const LineSegment& found = *(after - 1);
    assert(found.begin <= begin && end <= found.end);
    (void)end;
    return found;
}

// The domain's inner lines (leaf_side's families), each with the segments
// of the leaf sides along it.
class InnerLines {
public:
    explicit InnerLines(const DomainQuadtree& tree) {
        std::unordered_map<uint64_t, std::vector<LineSegment>> sides;
        for (const QuadtreeLeaf& leaf : tree.leaves) {
            int level = leaf.depth + leaf.log_rate;
            for (int k = 0; k < corner_count(tree.shape); ++k) {
                LeafSide side = leaf_side(leaf, tree.shape, k);
                if (side.base_edge < 0) sides[key(side)].push_back({side.begin, side.end, level});
            }
        }
        for (auto& [k, list] : sides) lines_[k] = merge_sides(std::move(list));
    }

    // The level of a leaf side on an inner line.
    int level(const LeafSide& side) const { return holding(lines_.at(key(side)), side.begin, side.end).level; }

private:
    static uint64_t key(const LeafSide& side) { return (uint64_t(side.family) << 32) | side.at; }
    std::unordered_map<uint64_t, std::vector<LineSegment>> lines_;
};

// A point of the domain, in units, from the parameter (exact: every
// coordinate here is a dyadic fraction of at most kDomainBits bits).
uint64_t point_key(const double* st) {
    auto unit = [](double x) { return uint64_t(std::llround(x * double(kDomainUnit))); };
    return (unit(st[0]) << 32) | unit(st[1]);
}

// Sets node.log_rate to the smallest that meets the tolerance and returns
// true, or false when none up to max_log_rate does (`hopeless`: nor would
// smaller cells, the measure being NaN or infinite). As in a face's rate
// search, the error is taken to fall as the square of the rate to guess the
// next rate to try, so few rates are tried.
bool fitting_rate(const LimitSurface::Face& face, double tolerance, const FacetError& measure, QuadtreeLeaf& node,
                  bool& hopeless) {
    const int finest = DomainQuadtree::max_log_rate;
    auto guess = [&](int from, double error) {
        int step = int(std::ceil(0.5 * std::log2(error / tolerance)));
        return std::min(finest, from + std::max(1, step));
    };
    double error = uniform_error(face, node, 1, measure);
    if (error <= tolerance) return (node.log_rate = 0, true);
    if ((hopeless = !(error < HUGE_VAL))) return false;
    int failed = 0;
    for (int k = guess(0, error);; k = guess(k, error)) {
        error = uniform_error(face, node, 1 << k, measure);
        if (error <= tolerance) {
            while (k - 1 > failed && uniform_error(face, node, 1 << (k - 1), measure) <= tolerance) --k;
            node.log_rate = k;
            return true;
        }
        failed = k;
        if (k == finest) return false;
    }
}

}  // namespace

int DomainQuadtree::finest_level() const {
    int finest = 0;
    for (const QuadtreeLeaf& leaf : leaves) finest = std::max(finest, leaf.depth + leaf.log_rate);
    return finest;
}

bool splittable(const LimitSurface::Face& face) {
    Bfr::Parameterization::Type type = face.parameterization().GetType();
    return type == Bfr::Parameterization::QUAD || type == Bfr::Parameterization::TRI;
}

bool build_quadtree(const LimitSurface::Face& face, double tolerance, const FacetError& measure,
                    FacetBudget& budget, DomainQuadtree& tree) {
    assert(splittable(face));
    tree = {};
    tree.shape = shape_of(face);
    std::vector<QuadtreeLeaf> pending{QuadtreeLeaf{}};
    while (!pending.empty()) {
        QuadtreeLeaf node = pending.back();
        pending.pop_back();
        bool hopeless = false;
        bool fits = fitting_rate(face, tolerance, measure, node, hopeless);
        if (!fits && !hopeless && node.depth < DomainQuadtree::max_depth) {
            std::array<QuadtreeLeaf, 4> children = leaf_children(node, tree.shape);
            pending.insert(pending.end(), children.rbegin(), children.rend());   // the first visited first
            continue;
        }
        if (!fits) {
            node.log_rate = DomainQuadtree::max_log_rate;
            tree.met = false;
        }
        size_t facets = size_t(1) << (2 * node.log_rate);
        tree.facets += facets;
        tree.leaves.push_back(node);
        if (!budget.spend(facets)) return false;
    }
    return true;
}

std::vector<LineSegment> edge_sides(const DomainQuadtree& tree, int k) {
    std::vector<LineSegment> sides;
    for (const QuadtreeLeaf& leaf : tree.leaves)
        for (int corner = 0; corner < corner_count(tree.shape); ++corner) {
            LeafSide side = leaf_side(leaf, tree.shape, corner);
            if (side.base_edge == k) sides.push_back({side.edge_begin, side.edge_end, leaf.depth + leaf.log_rate});
        }
    return sides;
}

std::vector<LineSegment> merge_sides(std::vector<LineSegment> sides) {
    // Outer segments first: by start, the longer first; the ones that
    // follow inside it only refine its level.
    std::sort(sides.begin(), sides.end(), [](const LineSegment& a, const LineSegment& b) {
        return a.begin != b.begin ? a.begin < b.begin : a.end > b.end;
    });
    std::vector<LineSegment> merged;
    for (const LineSegment& side : sides) {
        if (!merged.empty() && side.begin < merged.back().end) {
            assert(side.end <= merged.back().end);
            merged.back().level = std::max(merged.back().level, side.level);
        } else {
            merged.push_back(side);
        }
    }
    return merged;
}

size_t segment_count(const std::vector<LineSegment>& segments) {
    size_t count = 0;
    for (const LineSegment& s : segments) count += size_t(s.end - s.begin) >> (kDomainBits - s.level);
    return count;
}

FacePatch quadtree_pattern(const LimitSurface::Face& face, const DomainQuadtree& tree,
                           const std::vector<LineSegment> edges[4]) {
    assert(tree.shape == shape_of(face));
    const int corners = corner_count(tree.shape);
    FacePatch patch;
    std::unordered_map<uint64_t, int> index;
    auto add_point = [&](const double* st) {
        auto [it, fresh] = index.try_emplace(point_key(st), int(index.size()));
        if (fresh) patch.coords.insert(patch.coords.end(), st, st + 2);
        return it->second;
    };
    // The boundary first, corner k then the points inside edge k.
    for (int k = 0; k < corners; ++k) {
        double st[2];
        base_edge_point(tree.shape, k, 0, st);
        add_point(st);
        for (const LineSegment& s : edges[k]) {
            uint32_t step = kDomainUnit >> s.level;
            for (uint32_t p = s.begin == 0 ? step : s.begin; p < s.end; p += step) {
                base_edge_point(tree.shape, k, p, st);
                add_point(st);
            }
        }
        patch.rates.push_back(int(segment_count(edges[k])));
    }
    const size_t boundary = index.size();
    InnerLines lines(tree);
    int finest_inner = 1;
    for (const QuadtreeLeaf& leaf : tree.leaves) {
        // A side's rate: its length over the spacing of its line's segment.
        auto side_rate = [&](int k) {
            LeafSide side = leaf_side(leaf, tree.shape, k);
            int level = side.base_edge < 0
                            ? lines.level(side)
                            : holding(edges[side.base_edge], side.edge_begin, side.edge_end).level;
            return 1 << (level - leaf.depth);
        };
        std::vector<int> rates;
        for (int k = 0; k < corners; ++k) rates.push_back(side_rate(k));
        // Bfr joins a triangle's finer sides to its inside by a ring of
        // facets larger than the inside's, enough to fail a tolerance the
        // inside just meets (the octahedron took 24 rounds of refining
        // them): a triangle cell is cut at its finest side's rate instead,
        // up to the finest rate, so only a side finer than that leaves a
        // ring. A quad's ring is no coarser than its inside.
        int inner = 1 << leaf.log_rate;
        if (tree.shape == DomainShape::Triangle)
            inner = std::max(inner, std::min(*std::max_element(rates.begin(), rates.end()),
                                             1 << DomainQuadtree::max_log_rate));
        rates.push_back(inner);
        finest_inner = std::max(finest_inner, rates.back());
        FacePatch piece = tessellation_pattern(face, std::move(rates), leaf_cell(leaf));
        std::vector<int> local(piece.coords.size() / 2);
        for (size_t p = 0; p < local.size(); ++p) local[p] = add_point(&piece.coords[2 * p]);
        for (int v : piece.facets) patch.facets.push_back(v < 0 ? v : local[size_t(v)]);
        patch.pieces.resize(patch.facets.size() / 4, uint32_t(&leaf - tree.leaves.data()));
    }
    // Every point a cell puts on the boundary is one of the edges' points
    // (else the neighbour across would not have it: a crack).
    for (size_t p = 2 * boundary; p < patch.coords.size(); p += 2)
        assert(strictly_inside(tree.shape, &patch.coords[p]));
    (void)boundary;
    patch.rates.push_back(finest_inner);
    return patch;
}

bool refine_leaves(const LimitSurface::Face& face, double tolerance, const FacetError& measure,
                   const std::vector<uint32_t>& failing, FacetBudget& budget, DomainQuadtree& tree) {
    std::vector<char> marked(tree.leaves.size(), 0);
    for (uint32_t leaf : failing) marked[leaf] = 1;
    std::vector<QuadtreeLeaf> leaves;
    for (size_t l = 0; l < tree.leaves.size(); ++l) {
        QuadtreeLeaf leaf = tree.leaves[l];
        if (!marked[l]) {
            leaves.push_back(leaf);
            continue;
        }
        tree.facets -= size_t(1) << (2 * leaf.log_rate);
        std::vector<QuadtreeLeaf> finer;
        if (leaf.log_rate < DomainQuadtree::max_log_rate) {
            ++leaf.log_rate;
            finer.push_back(leaf);
        } else if (leaf.depth < DomainQuadtree::max_depth) {
            for (QuadtreeLeaf child : leaf_children(leaf, tree.shape)) {
                bool hopeless = false;
                if (!fitting_rate(face, tolerance, measure, child, hopeless)) child.log_rate = DomainQuadtree::max_log_rate;
                finer.push_back(child);
            }
        } else {
            finer.push_back(leaf);
            tree.met = false;
        }
        for (const QuadtreeLeaf& f : finer) {
            size_t facets = size_t(1) << (2 * f.log_rate);
            tree.facets += facets;
            leaves.push_back(f);
            if (!budget.spend(facets)) return false;
        }
    }
    tree.leaves = std::move(leaves);
    return true;
}

}  // namespace meshtex::subdiv
