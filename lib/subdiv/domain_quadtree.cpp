// The parameter-domain quadtree of one quad face: built by splitting the
// squares whose uniform tessellation fails, tessellated by Bfr square by
// square, its squares' sides matched so that the pieces share every point.
#include "domain_quadtree.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <unordered_map>

namespace meshtex::subdiv {

namespace {

struct LeafBox {
    uint32_t x0, y0, x1, y1;
};

LeafBox box(const QuadtreeLeaf& leaf) {
    uint32_t size = kDomainUnit >> leaf.depth;
    return {leaf.i * size, leaf.j * size, (leaf.i + 1) * size, (leaf.j + 1) * size};
}

DomainSquare square(const QuadtreeLeaf& leaf) {
    double size = std::ldexp(1.0, -leaf.depth);
    return {leaf.i * size, leaf.j * size, size};
}

double uniform_error(const LimitSurface::Face& face, const QuadtreeLeaf& node, int rate, const FacetError& measure) {
    FacePatch patch = tessellation_pattern(face, std::vector<int>(5, rate), square(node));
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

// The domain's inner lines: horizontal (t fixed) and vertical (s fixed),
// each with the segments of the leaf sides along it.
class InnerLines {
public:
    explicit InnerLines(const DomainQuadtree& tree) {
        std::unordered_map<uint64_t, std::vector<LineSegment>> sides;
        for (const QuadtreeLeaf& leaf : tree.leaves) {
            LeafBox b = box(leaf);
            int level = leaf.depth + leaf.log_rate;
            auto add = [&](bool vertical, uint32_t at, uint32_t begin, uint32_t end) {
                if (at != 0 && at != kDomainUnit) sides[key(vertical, at)].push_back({begin, end, level});
            };
            add(false, b.y0, b.x0, b.x1);
            add(false, b.y1, b.x0, b.x1);
            add(true, b.x0, b.y0, b.y1);
            add(true, b.x1, b.y0, b.y1);
        }
        for (auto& [k, list] : sides) lines_[k] = merge_sides(std::move(list));
    }

    // The level of a leaf side on an inner line.
    int level(bool vertical, uint32_t at, uint32_t begin, uint32_t end) const {
        return holding(lines_.at(key(vertical, at)), begin, end).level;
    }

private:
    static uint64_t key(bool vertical, uint32_t at) { return (uint64_t(vertical) << 32) | at; }
    std::unordered_map<uint64_t, std::vector<LineSegment>> lines_;
};

// A point of the domain, in units, from the parameter (exact: every
// coordinate here is a dyadic fraction of at most kDomainBits bits).
uint64_t point_key(const double* st) {
    auto unit = [](double x) { return uint64_t(std::llround(x * double(kDomainUnit))); };
    return (unit(st[0]) << 32) | unit(st[1]);
}

// Local edge k's parameter p as domain coordinates (Bfr's edge order:
// bottom, right, top, left, counter-clockwise).
void edge_point(int k, uint32_t p, double st[2]) {
    double x = double(p) / double(kDomainUnit);
    const double s[4] = {x, 1, 1 - x, 0}, t[4] = {0, x, 1, 1 - x};
    st[0] = s[k];
    st[1] = t[k];
}

// Sets node.log_rate to the smallest that meets the tolerance and returns
// true, or false when none up to max_log_rate does (`hopeless`: nor would
// smaller squares, the measure being NaN or infinite). As in a face's rate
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

bool build_quadtree(const LimitSurface::Face& face, double tolerance, const FacetError& measure,
                    FacetBudget& budget, DomainQuadtree& tree) {
    tree = {};
    std::vector<QuadtreeLeaf> pending{QuadtreeLeaf{}};
    while (!pending.empty()) {
        QuadtreeLeaf node = pending.back();
        pending.pop_back();
        bool hopeless = false;
        bool fits = fitting_rate(face, tolerance, measure, node, hopeless);
        if (!fits && !hopeless && node.depth < DomainQuadtree::max_depth) {
            for (uint32_t c = 4; c-- > 0;)   // reversed, so quadrant 0 is visited first
                pending.push_back({node.depth + 1, 0, 2 * node.i + (c & 1), 2 * node.j + (c >> 1)});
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
    for (const QuadtreeLeaf& leaf : tree.leaves) {
        LeafBox b = box(leaf);
        int level = leaf.depth + leaf.log_rate;
        const bool on[4] = {b.y0 == 0, b.x1 == kDomainUnit, b.y1 == kDomainUnit, b.x0 == 0};
        if (!on[k]) continue;
        const uint32_t begin[4] = {b.x0, b.y0, kDomainUnit - b.x1, kDomainUnit - b.y1};
        const uint32_t end[4] = {b.x1, b.y1, kDomainUnit - b.x0, kDomainUnit - b.y0};
        sides.push_back({begin[k], end[k], level});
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
    FacePatch patch;
    std::unordered_map<uint64_t, int> index;
    auto add_point = [&](const double* st) {
        auto [it, fresh] = index.try_emplace(point_key(st), int(index.size()));
        if (fresh) patch.coords.insert(patch.coords.end(), st, st + 2);
        return it->second;
    };
    // The boundary first, corner k then the points inside edge k.
    for (int k = 0; k < 4; ++k) {
        double st[2];
        edge_point(k, 0, st);
        add_point(st);
        for (const LineSegment& s : edges[k]) {
            uint32_t step = kDomainUnit >> s.level;
            for (uint32_t p = s.begin == 0 ? step : s.begin; p < s.end; p += step) {
                edge_point(k, p, st);
                add_point(st);
            }
        }
        patch.rates.push_back(int(segment_count(edges[k])));
    }
    const size_t boundary = index.size();
    InnerLines lines(tree);
    int finest_inner = 1;
    for (const QuadtreeLeaf& leaf : tree.leaves) {
        LeafBox b = box(leaf);
        // The rate of a side with `level`: its length over the spacing.
        auto rate = [&](int level) { return 1 << (level - leaf.depth); };
        auto side = [&](int k, bool vertical, uint32_t at, uint32_t begin, uint32_t end) {
            const bool on_edge[4] = {b.y0 == 0, b.x1 == kDomainUnit, b.y1 == kDomainUnit, b.x0 == 0};
            if (!on_edge[k]) return rate(lines.level(vertical, at, begin, end));
            const uint32_t edge_begin[4] = {b.x0, b.y0, kDomainUnit - b.x1, kDomainUnit - b.y1};
            const uint32_t edge_end[4] = {b.x1, b.y1, kDomainUnit - b.x0, kDomainUnit - b.y0};
            return rate(holding(edges[k], edge_begin[k], edge_end[k]).level);
        };
        std::vector<int> rates = {side(0, false, b.y0, b.x0, b.x1), side(1, true, b.x1, b.y0, b.y1),
                                  side(2, false, b.y1, b.x0, b.x1), side(3, true, b.x0, b.y0, b.y1),
                                  1 << leaf.log_rate};
        finest_inner = std::max(finest_inner, rates.back());
        FacePatch piece = tessellation_pattern(face, std::move(rates), square(leaf));
        std::vector<int> local(piece.coords.size() / 2);
        for (size_t p = 0; p < local.size(); ++p) local[p] = add_point(&piece.coords[2 * p]);
        for (int v : piece.facets) patch.facets.push_back(v < 0 ? v : local[size_t(v)]);
        patch.pieces.resize(patch.facets.size() / 4, uint32_t(&leaf - tree.leaves.data()));
    }
    // Every point a square puts on the boundary is one of the edges' points
    // (else the neighbour across would not have it: a crack).
    for (size_t p = 2 * boundary; p < patch.coords.size(); ++p)
        assert(patch.coords[p] > 0 && patch.coords[p] < 1);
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
            for (uint32_t c = 0; c < 4; ++c) {
                QuadtreeLeaf child{leaf.depth + 1, 0, 2 * leaf.i + (c & 1), 2 * leaf.j + (c >> 1)};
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
