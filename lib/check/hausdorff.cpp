// One-sided Hausdorff distance by bounded refinement (see hausdorff.h).
// Closest points come from CGAL's AABB tree (this translation unit is one
// of the few that compile CGAL); the bounds are computed here.
#include "hausdorff.h"

#include "closest_point.h"

#include <meshtex/adapters/cgal.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

namespace meshtex::diff {

namespace {

using CgalTriangle = CgalKernel::Triangle_3;
using CgalTriangles = std::vector<CgalTriangle>;
using Primitive = CGAL::AABB_triangle_primitive<CgalKernel, CgalTriangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<CgalKernel, Primitive>>;

CgalKernel::Point_3 point(Vec3 p) { return {p.x, p.y, p.z}; }
Vec3 vec(const CgalKernel::Point_3& p) { return {p.x(), p.y(), p.z()}; }

struct Closest {
    double distance;
    uint32_t triangle;   // index into the target's triangles with area
};

// TO's triangles with area, and the tree that finds the one closest to a point.
class Target {
public:
    explicit Target(const TriangleSoup& to) {
        for (const auto& t : to.triangles) {
            const std::array<Vec3, 3> c = {to.positions[t[0]], to.positions[t[1]], to.positions[t[2]]};
            if (!(length(cross(c[1] - c[0], c[2] - c[0])) > 0)) continue;
            corners_.push_back(c);
            vertices_.push_back(t);
            cgal_.emplace_back(point(c[0]), point(c[1]), point(c[2]));
        }
        if (cgal_.empty()) throw Error(ExitStatus::InvalidInput, "", "no triangle of the surface has area");
        weld_vertices(to.positions);
        link_neighbours();
        tree_.insert(cgal_.begin(), cgal_.end());
        tree_.build();
        tree_.accelerate_distance_queries();
        // The distance-query search tree is built on the first query: once
        // here, before queries come from several threads.
        tree_.closest_point(point(corners_[0][0]));
    }

    Closest closest(Vec3 p) const {
        const auto hit = tree_.closest_point_and_primitive(point(p));
        return {length(vec(hit.first) - p), uint32_t(hit.second - cgal_.begin())};
    }

    double distance(Vec3 p, uint32_t triangle) const {
        const std::array<Vec3, 3>& c = corners_[triangle];
        return triangle_distance(p, c[0], c[1], c[2]);
    }

    const std::array<Vec3, 3>& corners(uint32_t triangle) const { return corners_[triangle]; }
    // The triangle's corners as welded vertices: equal positions, one index.
    const std::array<uint32_t, 3>& vertices(uint32_t triangle) const { return vertices_[triangle]; }
    // Across edge e (corners e and e + 1), a triangle sharing it, or kNone.
    const std::array<uint32_t, 3>& neighbours(uint32_t triangle) const { return neighbours_[triangle]; }
    static constexpr uint32_t kNone = UINT32_MAX;

private:
    // Formats that split vertices at UV seams repeat a position under
    // several indices; edges are shared by position.
    void weld_vertices(const std::vector<Vec3>& positions) {
        std::vector<uint32_t> order(positions.size());
        for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
        auto key = [&](uint32_t i) { return std::tuple(positions[i].x, positions[i].y, positions[i].z, i); };
        std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key(a) < key(b); });
        std::vector<uint32_t> weld(positions.size());
        for (size_t k = 0; k < order.size(); ++k)
            weld[order[k]] = k > 0 && positions[order[k]] == positions[order[k - 1]] ? weld[order[k - 1]] : order[k];
        for (auto& t : vertices_)
            for (uint32_t& v : t) v = weld[v];
    }

    // Pairs the triangles on each edge (the first two where more meet).
    void link_neighbours() {
        struct Side {
            uint64_t edge;
            uint32_t triangle, corner;
        };
        std::vector<Side> sides;
        sides.reserve(3 * vertices_.size());
        for (uint32_t t = 0; t < vertices_.size(); ++t)
            for (uint32_t e = 0; e < 3; ++e) {
                const uint32_t a = vertices_[t][e], b = vertices_[t][(e + 1) % 3];
                sides.push_back({uint64_t(std::min(a, b)) << 32 | std::max(a, b), t, e});
            }
        std::sort(sides.begin(), sides.end(), [](const Side& a, const Side& b) {
            return std::tie(a.edge, a.triangle, a.corner) < std::tie(b.edge, b.triangle, b.corner);
        });
        neighbours_.assign(vertices_.size(), {kNone, kNone, kNone});
        for (size_t i = 0; i + 1 < sides.size(); ++i) {
            if (sides[i].edge != sides[i + 1].edge || (i > 0 && sides[i - 1].edge == sides[i].edge)) continue;
            neighbours_[sides[i].triangle][sides[i].corner] = sides[i + 1].triangle;
            neighbours_[sides[i + 1].triangle][sides[i + 1].corner] = sides[i].triangle;
        }
    }

    std::vector<std::array<Vec3, 3>> corners_;
    std::vector<std::array<uint32_t, 3>> vertices_;
    std::vector<std::array<uint32_t, 3>> neighbours_;
    CgalTriangles cgal_;
    Tree tree_;
};

// A sub-triangle of one of FROM's triangles, with its corners' distances
// to TO and the TO triangle each is closest to.
struct Piece {
    std::array<Vec3, 3> p;
    std::array<double, 3> d;
    std::array<uint32_t, 3> nearest;
    uint32_t base;   // the FROM triangle it refines
};

// Two TO triangles sharing an edge ac, j = (a, b, c) and k = (a, c, d),
// flattened into j's plane: k's apex d drops to d' in that plane, at height
// h above it. When the quadrilateral a b c d' is convex it is the convex set
// j + (a, c, d'), and each of its points is within h of j or k (a point
// m_a a + m_c c + m_d d' of the flattened half is m_d h from its twin on k).
struct FlatPair {
    std::array<Vec3, 3> j, flattened_k;
    double height;
};

std::optional<FlatPair> flat_pair(const Target& target, uint32_t j, uint32_t k) {
    const std::array<uint32_t, 3> &vj = target.vertices(j), &vk = target.vertices(k);
    int apex_j = -1, apex_k = -1, shared = 0;
    for (int x = 0; x < 3; ++x) {
        const bool in_k = vj[x] == vk[0] || vj[x] == vk[1] || vj[x] == vk[2];
        shared += in_k;
        if (!in_k) apex_j = x;
        if (vk[x] != vj[0] && vk[x] != vj[1] && vk[x] != vj[2]) apex_k = x;
    }
    if (shared != 2) return std::nullopt;
    const std::array<Vec3, 3>& cj = target.corners(j);
    const Vec3 b = cj[apex_j], a = cj[(apex_j + 1) % 3], c = cj[(apex_j + 2) % 3];
    const Vec3 d = target.corners(k)[apex_k];
    const Vec3 n = normalized(cross(c - a, b - a));
    const double above = dot(d - a, n);
    const Vec3 flat_d = d - n * above;
    // Convex: b and d' on either side of ac, and a and c on either side of bd'.
    auto side = [&](Vec3 from, Vec3 to, Vec3 p) { return dot(cross(to - from, p - from), n); };
    if (!(side(a, c, b) * side(a, c, flat_d) < 0 && side(b, flat_d, a) * side(b, flat_d, c) < 0)) return std::nullopt;
    return FlatPair{cj, {a, c, flat_d}, std::abs(above)};
}

// Over a triangle, the largest of min(F, G), where F and G interpolate
// f and g linearly from its corners: at a corner, or where F = G crosses
// an edge (each region where one is smaller is a polygon with those
// vertices, and a linear function peaks at a vertex).
double min_of_interpolants_peak(const std::array<double, 3>& f, const std::array<double, 3>& g) {
    double peak = 0;
    for (int i = 0; i < 3; ++i) {
        const int n = (i + 1) % 3;
        peak = std::max(peak, std::min(f[i], g[i]));
        const double di = f[i] - g[i], dn = f[n] - g[n];
        if (di * dn < 0) peak = std::max(peak, f[i] + di / (di - dn) * (f[n] - f[i]));
    }
    return peak;
}

// A TO triangle near the piece, with the distances of the piece's corners to it.
struct Candidate {
    uint32_t triangle;
    std::array<double, 3> d;
};

// The TO triangles closest to the piece's corners and centroid, and their
// neighbours across each edge, with the corners' distances to each.
std::vector<Candidate> candidates_of(const Piece& s, const Target& target, uint32_t at_centroid) {
    std::array<uint32_t, 16> ids;
    size_t n = 0;
    for (uint32_t t : {s.nearest[0], s.nearest[1], s.nearest[2], at_centroid}) {
        ids[n++] = t;
        for (uint32_t k : target.neighbours(t))
            if (k != Target::kNone) ids[n++] = k;
    }
    std::sort(ids.begin(), ids.begin() + n);
    std::vector<Candidate> out;
    out.reserve(n);
    for (size_t i = 0; i < n; ++i)
        if (i == 0 || ids[i] != ids[i - 1])
            out.push_back({ids[i], {target.distance(s.p[0], ids[i]), target.distance(s.p[1], ids[i]),
                                    target.distance(s.p[2], ids[i])}});
    return out;
}

// No point of the piece is farther from TO than this (hausdorff.h); stops
// early once the bound is at most `enough`. The distance to one TO
// triangle is convex, so it is at most its linear interpolation from the
// corners; the distance to TO is at most the smallest of those.
double upper_bound(const Piece& s, const Target& target, double enough) {
    const double longest = std::max({length(s.p[1] - s.p[0]), length(s.p[2] - s.p[1]), length(s.p[0] - s.p[2])});
    double bound = std::max({s.d[0], s.d[1], s.d[2]}) + longest * (2.0 / 3.0);
    if (bound <= enough) return bound;
    // Covered by one of its corners' closest triangles (the common case).
    for (int k = 0; k < 3 && bound > enough; ++k) {
        if (k > 0 && s.nearest[k] == s.nearest[k - 1]) continue;
        double farthest = 0;
        for (int i = 0; i < 3 && farthest < bound; ++i) farthest = std::max(farthest, target.distance(s.p[i], s.nearest[k]));
        bound = std::min(bound, farthest);
    }
    if (bound <= enough) return bound;
    // A corner can tie between TO triangles (a cube's corner lies on three
    // faces) and pick one that does not cover the piece, which the
    // centroid's closest triangle usually does; a piece across a TO edge is
    // covered by neither side, and is bounded by pairs.
    const std::vector<Candidate> near =
        candidates_of(s, target, target.closest((s.p[0] + s.p[1] + s.p[2]) * (1.0 / 3.0)).triangle);
    for (const Candidate& c : near) bound = std::min(bound, std::max({c.d[0], c.d[1], c.d[2]}));
    // Two sides of a fold: min of the two interpolants, exact where the
    // piece lies over both faces' interiors (the distances are linear there).
    for (size_t j = 0; j < near.size() && bound > enough; ++j)
        for (size_t k = j + 1; k < near.size() && bound > enough; ++k)
            bound = std::min(bound, min_of_interpolants_peak(near[j].d, near[k].d));
    // Two coplanar sides (a quadrilateral split the other way): flattened
    // into one convex set, exact.
    for (size_t j = 0; j < near.size() && bound > enough; ++j)
        for (uint32_t k : target.neighbours(near[j].triangle)) {
            if (k == Target::kNone || k < near[j].triangle || bound <= enough) continue;
            const std::optional<FlatPair> pair = flat_pair(target, near[j].triangle, k);
            if (!pair) continue;
            double farthest = 0;
            for (const Vec3& corner : s.p) {
                const std::array<Vec3, 3>&j3 = pair->j, &k3 = pair->flattened_k;
                const double to_pair = std::min(triangle_distance(corner, j3[0], j3[1], j3[2]),
                                                triangle_distance(corner, k3[0], k3[1], k3[2]));
                farthest = std::max(farthest, to_pair + pair->height);
            }
            bound = std::min(bound, farthest);
        }
    return bound;
}

Piece corner_piece(const Piece& s, int k, const Closest& a, const Closest& b, const std::array<Vec3, 3>& mid) {
    // Corner k with the midpoints of its two edges: mid[k] on edge (k, k+1),
    // mid[(k + 2) % 3] on edge (k + 2, k).
    const int after = k, before = (k + 2) % 3;
    return {{s.p[k], mid[after], mid[before]}, {s.d[k], a.distance, b.distance},
            {s.nearest[k], a.triangle, b.triangle}, s.base};
}

struct RoundResult {
    std::vector<Piece> open;   // pieces to refine further
    double farthest = 0;       // largest distance at a new midpoint
    double bounded = 0;        // largest upper bound of the pieces closed
};

// One round: every piece either closes (its bound within `enough`) or, when
// `refine`, splits into four whose new corners are measured.
RoundResult refine_round(const std::vector<Piece>& pieces, const Target& target, double enough, bool refine) {
    constexpr size_t kGrain = 256;
    return parallel_reduce(
        pieces.size(), kGrain, RoundResult{},
        [&](size_t begin, size_t end) {
            RoundResult r;
            for (size_t i = begin; i < end; ++i) {
                const Piece& s = pieces[i];
                const double bound = upper_bound(s, target, enough);
                if (bound <= enough || !refine) {
                    r.bounded = std::max(r.bounded, bound);
                    continue;
                }
                const std::array<Vec3, 3> mid = {(s.p[0] + s.p[1]) * 0.5, (s.p[1] + s.p[2]) * 0.5,
                                                 (s.p[2] + s.p[0]) * 0.5};
                const std::array<Closest, 3> m = {target.closest(mid[0]), target.closest(mid[1]),
                                                  target.closest(mid[2])};
                for (const Closest& c : m) r.farthest = std::max(r.farthest, c.distance);
                for (int k = 0; k < 3; ++k) r.open.push_back(corner_piece(s, k, m[k], m[(k + 2) % 3], mid));
                r.open.push_back({mid, {m[0].distance, m[1].distance, m[2].distance},
                                  {m[0].triangle, m[1].triangle, m[2].triangle}, s.base});
            }
            return r;
        },
        [](RoundResult a, RoundResult b) {
            a.open.insert(a.open.end(), b.open.begin(), b.open.end());
            a.farthest = std::max(a.farthest, b.farthest);
            a.bounded = std::max(a.bounded, b.bounded);
            return a;
        });
}

size_t distinct_bases(const std::vector<Piece>& pieces) {
    size_t n = 0;
    for (size_t i = 0; i < pieces.size(); ++i) n += i == 0 || pieces[i].base != pieces[i - 1].base;
    return n;
}

}  // namespace

OneSidedHausdorff one_sided_hausdorff(const TriangleSoup& from, const TriangleSoup& to, double absolute_error,
                                      double relative_error, ProgressCounter& progress, size_t piece_budget) {
    const Target target(to);
    std::vector<Closest> at_vertex(from.positions.size());
    parallel_for(from.positions.size(), 1024, [&](size_t begin, size_t end) {
        for (size_t v = begin; v < end; ++v) at_vertex[v] = target.closest(from.positions[v]);
    });
    OneSidedHausdorff h;
    for (const Closest& c : at_vertex) {
        h.vertex_sum += c.distance;
        h.lower = std::max(h.lower, c.distance);
    }
    std::vector<Piece> open;
    open.reserve(from.triangles.size());
    for (size_t f = 0; f < from.triangles.size(); ++f) {
        const auto& t = from.triangles[f];
        open.push_back({{from.positions[t[0]], from.positions[t[1]], from.positions[t[2]]},
                        {at_vertex[t[0]].distance, at_vertex[t[1]].distance, at_vertex[t[2]].distance},
                        {at_vertex[t[0]].triangle, at_vertex[t[1]].triangle, at_vertex[t[2]].triangle},
                        uint32_t(f)});
    }
    size_t open_bases = open.size();
    h.upper = h.lower;
    while (!open.empty()) {
        h.pieces += open.size();
        const double enough = h.lower + std::max(absolute_error, relative_error * h.lower);
        const bool refine = 4 * open.size() <= piece_budget;
        RoundResult r = refine_round(open, target, enough, refine);
        h.lower = std::max(h.lower, r.farthest);
        h.upper = std::max(h.upper, r.bounded);
        h.stopped = !refine;
        open = std::move(r.open);
        const size_t bases = distinct_bases(open);
        progress.add(open_bases - bases);
        open_bases = bases;
    }
    h.upper = std::max(h.upper, h.lower);
    return h;
}

}  // namespace meshtex::diff
