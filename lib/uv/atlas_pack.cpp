// Chart packing (atlas_internal.h). Written by hand: no Debian library packs
// UV charts (docs/uv-mapping.md, "Libraries"). Each chart is turned to its
// minimal-area bounding rectangle (the optimal rectangle has a side on a
// hull edge, Freeman and Shapira 1975), then packed on texel bitmaps as
// xatlas does (atlas_bitmap.h): the texels a chart touches, dilated by the
// padding, go to the lowest, then leftmost, free place of the square, in the
// quarter turn with the lowest top, largest chart first; so charts fill the
// holes beside, under and inside earlier ones, which a column skyline (8 to
// 13 points of utilisation lower when measured on bunny, spot, kitten and
// teapot) never does. The scale is bisected to the largest
// at which every chart fits the square.
//
// No overlap by construction: footprints are disjoint, each covers its
// chart's closed texels grown by the padding, so charts are 2 * padding
// texels apart and padding from the edges; positions are whole texels.
// Mirrored placements are not tried: a mirror reverses the faces' winding.
#include "atlas_internal.h"

#include "atlas_bitmap.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <atomic>
#include <functional>
#include <numbers>
#include <numeric>
#include <tuple>

namespace meshtex::uv {

namespace {

struct Placement {
    int x = 0, y = 0;
    int turns = 0;   // quarter turns counter-clockwise
};

// A unit direction as whole quarter turns and the rest, in [0, 90) degrees,
// on the rounded angle (decision_key of a quarter turn): a direction a hair
// below an axis counts as on it, as its twin a hair above does, so the
// alignment does not depend on which of a rectangle's sides was chosen, nor
// on the last bits of the chart's UVs.
struct QuarterTurns {
    int turns = 0;
    int64_t rest = 0;
};
QuarterTurns quarter_turns(Vec2 e) {
    const int64_t quarter = decision_key(1), full = 4 * quarter;
    const int64_t k = ((decision_key(std::atan2(e.y, e.x), std::numbers::pi / 2) % full) + full) % full;
    return {int(k / quarter), k % quarter};
}

// Andrew's monotone chain: the hull counter-clockwise, without collinear points.
std::vector<Vec2> convex_hull(std::vector<Vec2> p) {
    std::sort(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    p.erase(std::unique(p.begin(), p.end()), p.end());
    if (p.size() < 3) return p;
    std::vector<Vec2> hull(2 * p.size());
    size_t k = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && cross2(hull[k - 1] - hull[k - 2], p[i] - hull[k - 2]) <= 0) --k;
        hull[k++] = p[i];
    }
    for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross2(hull[k - 1] - hull[k - 2], p[i - 1] - hull[k - 2]) <= 0) --k;
        hull[k++] = p[i - 1];
    }
    hull.resize(k - 1);
    return hull;
}

// Rotates the chart so one hull edge of the minimal-area bounding rectangle
// lies along u, then moves its box to the origin. Returns the box size.
// Ties go to the edge direction closest to u (as an angle modulo a quarter
// turn). The scan over hull edges is O(h^2), fine for chart hulls of a few
// hundred points; the calipers' linear walk is not worth its bookkeeping.
Vec2 align_chart(AtlasChart& chart) {
    const std::vector<Vec2> hull = convex_hull(chart.uv);
    std::vector<std::tuple<double, int64_t, Vec2>> candidates;   // (area, rest of quarter_turns, direction)
    double smallest = HUGE_VAL;
    for (size_t i = 0; i < hull.size() && hull.size() >= 3; ++i) {
        Vec2 e = hull[(i + 1) % hull.size()] - hull[i];
        const double len = std::hypot(e.x, e.y);
        if (!(len > 0)) continue;
        e = e * (1 / len);
        double lo_u = HUGE_VAL, hi_u = -HUGE_VAL, lo_v = HUGE_VAL, hi_v = -HUGE_VAL;
        for (Vec2 p : hull) {
            const double u = p.x * e.x + p.y * e.y, v = -p.x * e.y + p.y * e.x;
            lo_u = std::min(lo_u, u), hi_u = std::max(hi_u, u), lo_v = std::min(lo_v, v), hi_v = std::max(hi_v, v);
        }
        const double area = (hi_u - lo_u) * (hi_v - lo_v);
        smallest = std::min(smallest, area);
        candidates.emplace_back(area, quarter_turns(e).rest, e);
    }
    Vec2 best_axis{1, 0};
    std::pair<int64_t, int64_t> best_key{INT64_MAX, INT64_MAX};
    for (const auto& [area, angle, e] : candidates) {
        // Rounded (decision_key): near ties (mirror-symmetric charts, a
        // square's four sides) go the same way for a moved or turned copy.
        const std::pair<int64_t, int64_t> key{decision_key(area, smallest > 0 ? smallest : 1), angle};
        if (key < best_key) best_key = key, best_axis = e;
    }
    // The edge along u, turned back by its whole quarter turns (exact).
    for (int t = quarter_turns(best_axis).turns; t > 0; --t) best_axis = {best_axis.y, -best_axis.x};
    Vec2 lo{HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL};
    for (Vec2& p : chart.uv) {
        p = {p.x * best_axis.x + p.y * best_axis.y, -p.x * best_axis.y + p.y * best_axis.x};
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)}, hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    for (Vec2& p : chart.uv) p = p - lo;
    return hi - lo;
}

// The chart's corner UVs turned by `turns` quarter turns, minimum at 0.
std::vector<Vec2> turned(const std::vector<Vec2>& uv, int turns) {
    std::vector<Vec2> out(uv);
    for (Vec2& p : out)
        for (int t = 0; t < turns; ++t) p = {-p.y, p.x};
    Vec2 lo{HUGE_VAL, HUGE_VAL};
    for (Vec2 p : out) lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    for (Vec2& p : out) p = p - lo;
    return out;
}

// The area of a chart's fan triangles.
double uv_area(const std::vector<Vec2>& uv, const std::vector<uint32_t>& face_sizes) {
    double doubled = 0;
    uint32_t first = 0;
    for (uint32_t n : face_sizes) {
        for (uint32_t k = 1; k + 1 < n; ++k) doubled += std::abs(cross2(uv[first + k] - uv[first], uv[first + k + 1] - uv[first]));
        first += n;
    }
    return 0.5 * doubled;
}

// The sides of a chart's faces that no other face of it shares (reversed),
// as pairs of corner indices into chart.uv: the chart's outline, for
// chart_footprint. Empty (rasterise the triangles) for single faces, which
// are laid out without the checks that make a chart embedded, and for
// charts where a side appears twice the same way (not a manifold disk).
std::vector<std::array<uint32_t, 2>> chart_outline(const AtlasChart& chart, const Mesh& mesh) {
    if (chart.degenerate || chart.faces.size() < 2) return {};
    struct Side {
        uint32_t from, to, corner, next;   // mesh vertices, corner indices
    };
    std::vector<Side> sides;
    uint32_t corner = 0;
    for (uint32_t f : chart.faces) {
        const uint32_t begin = mesh.face_begin(f), n = mesh.face_size(f);
        for (uint32_t k = 0; k < n; ++k)
            sides.push_back({mesh.face_vertices[begin + k], mesh.face_vertices[begin + (k + 1) % n], corner + k,
                             corner + (k + 1) % n});
        corner += n;
    }
    auto key = [](const Side& s) { return std::pair{s.from, s.to}; };
    std::sort(sides.begin(), sides.end(), [&](const Side& a, const Side& b) { return key(a) < key(b); });
    std::vector<std::array<uint32_t, 2>> outline;
    for (size_t i = 0; i < sides.size(); ++i) {
        if (sides[i].from == sides[i].to || (i + 1 < sides.size() && key(sides[i]) == key(sides[i + 1]))) return {};
        const std::pair reversed{sides[i].to, sides[i].from};
        const auto it = std::lower_bound(sides.begin(), sides.end(), reversed,
                                         [&](const Side& s, const std::pair<uint32_t, uint32_t>& k) { return key(s) < k; });
        if (it == sides.end() || key(*it) != reversed) outline.push_back({sides[i].corner, sides[i].next});
    }
    return outline;
}

// The charts' footprints at one scale, in their four quarter turns. Each is
// independent of the others, so any thread count gives the same ones.
using Footprints = std::vector<std::array<Footprint, 4>>;
Footprints footprints_at(double scale, const std::vector<AtlasChart>& charts,
                         const std::vector<std::array<std::vector<Vec2>, 4>>& turns,
                         const std::vector<std::vector<uint32_t>>& sizes,
                         const std::vector<std::vector<std::array<uint32_t, 2>>>& outlines, int padding, int resolution) {
    Footprints out(charts.size());
    parallel_for(charts.size() * 4, 1, [&](size_t begin, size_t end) {
        for (size_t k = begin; k < end; ++k) {
            const size_t i = k / 4, t = k % 4;
            // Degenerate charts take one texel whatever the scale.
            const double s = charts[i].degenerate ? 1 : scale;
            std::vector<Vec2> q = turns[i][t];
            for (Vec2& p : q) p = p * s;
            out[i][t] = chart_footprint(q, sizes[i], padding, resolution, outlines[i]);
        }
    });
    return out;
}

// What a chart's quarter turns compete on: the row of their footprint's top
// (keeps the layout low and flat) or of its bottom (fills low holes first).
enum class Rest { Top, Bottom };

// Where a chart's footprint goes: at the first fit (lowest, then leftmost)
// of the quarter turn whose top (or bottom) is lowest, ties to the leftmost,
// then the fewest turns; nullopt when no turn fits. The four turns search at
// once, each only as high as the best row any of them has found so far
// allows (the row of the answer, which no search finds below it, stays
// allowed), so the answer is the one the turns give searched in order.
std::optional<Placement> best_turn(const Occupancy& atlas, const std::array<Footprint, 4>& turns, Rest rest,
                                   int resolution) {
    std::atomic<int> best_row{INT32_MAX};
    std::array<std::optional<std::pair<int, int>>, 4> found;   // (x, row) per turn
    parallel_for(4, 1, [&](size_t begin, size_t end) {
        for (size_t t = begin; t < end; ++t) {
            const Footprint& f = turns[t];
            const int lift = rest == Rest::Top ? f.height : 0;
            const auto at = atlas.first_fit(f, [&] {
                const int64_t best = best_row.load(std::memory_order_relaxed);
                return int(std::min<int64_t>(resolution, best == INT32_MAX ? resolution : best - lift + f.height));
            });
            if (!at) continue;
            const int row = at->second + lift;
            found[t] = std::pair{at->first, row};
            for (int seen = best_row.load(); row < seen && !best_row.compare_exchange_weak(seen, row);) {}
        }
    });
    std::optional<Placement> best;
    int best_row_found = INT32_MAX;
    for (int t = 0; t < 4; ++t) {
        if (!found[t]) continue;
        const auto [x, row] = *found[t];
        if (row < best_row_found || (row == best_row_found && x < best->x)) {
            const int lift = rest == Rest::Top ? turns[t].height : 0;
            best = Placement{x, row - lift, t}, best_row_found = row;
        }
    }
    return best;
}

// Places the charts in `order`, each where best_turn says. False as soon as
// one finds no room, or the fewest texels the charts left could take exceed
// the free ones, or `stop` says the result is no longer wanted (checked
// between charts).
bool place_all(const Footprints& footprints, const std::vector<uint32_t>& order, Rest rest, int resolution,
               std::vector<Placement>& placed, const std::function<bool()>& stop) {
    std::vector<size_t> still_needed(order.size() + 1, 0);
    for (size_t k = order.size(); k-- > 0;) {
        size_t least = SIZE_MAX;
        for (const Footprint& f : footprints[order[k]]) least = std::min(least, f.texels);
        still_needed[k] = still_needed[k + 1] + least;
    }
    Occupancy atlas(resolution);
    for (size_t k = 0; k < order.size(); ++k) {
        if (still_needed[k] > atlas.free_texels() || stop()) return false;
        const uint32_t i = order[k];
        const std::optional<Placement> best = best_turn(atlas, footprints[i], rest, resolution);
        if (!best) return false;
        atlas.add(footprints[i][best->turns], best->x, best->y);
        placed[i] = *best;
    }
    return true;
}

// Chart indices by decreasing key, rounded relative to the largest so a
// scaled copy of the mesh sorts the same (ties: index).
std::vector<uint32_t> decreasing(const std::vector<double>& key) {
    double largest = 0;
    for (double k : key) largest = std::max(largest, k);
    std::vector<int64_t> q(key.size());
    for (size_t i = 0; i < key.size(); ++i) q[i] = largest > 0 ? decision_key(key[i], largest) : 0;
    std::vector<uint32_t> order(key.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return q[a] > q[b]; });
    return order;
}

constexpr int kBisectionSteps = 12;

}  // namespace

double pack_charts(std::vector<AtlasChart>& charts, const Mesh& mesh, int resolution, int padding,
                   double texels_per_unit, PackSearch search, PackTrials* trials) {
    const size_t n = charts.size();
    std::vector<std::array<std::vector<Vec2>, 4>> turns(n);
    std::vector<std::vector<uint32_t>> sizes(n);
    std::vector<double> box_area(n), box_perimeter(n), chart_area(n, 0);
    std::vector<std::vector<std::array<uint32_t, 2>>> outlines(n);
    // Each chart on its own, in parallel; the areas are summed in chart order.
    parallel_for(n, 1, [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            outlines[i] = chart_outline(charts[i], mesh);
            const Vec2 size = align_chart(charts[i]);
            if (charts[i].degenerate)
                for (Vec2& p : charts[i].uv) p = p * (1 / std::max({size.x, size.y, 1e-300}));
            for (int t = 0; t < 4; ++t) turns[i][t] = turned(charts[i].uv, t);
            for (uint32_t f : charts[i].faces) sizes[i].push_back(mesh.face_size(f));
            box_area[i] = charts[i].degenerate ? 0 : size.x * size.y;
            box_perimeter[i] = charts[i].degenerate ? 0 : size.x + size.y;
            if (!charts[i].degenerate) chart_area[i] = uv_area(charts[i].uv, sizes[i]);
        }
    });
    double area = 0;
    for (size_t i = 0; i < n; ++i)
        if (!charts[i].degenerate) area += chart_area[i];
    // Three strategies, tried in turn at each scale: largest area first, then
    // longest perimeter first (long thin charts in early, before the square
    // is fragmented), competing on the top; then largest area first on the
    // bottom. A scale fits when one of them fits. None wins on every mesh:
    // each of the three is the best on one of bunny, kitten and teapot, by up
    // to 7 points; a strategy that fails mostly fails early, on the texels.
    const std::array<std::vector<uint32_t>, 2> orders{decreasing(box_area), decreasing(box_perimeter)};
    const std::array<std::pair<const std::vector<uint32_t>*, Rest>, 3> strategies{
        {{&orders[0], Rest::Top}, {&orders[1], Rest::Top}, {&orders[0], Rest::Bottom}}};
    PackTrials count;
    // The placement of the first strategy (in their order) that fits at
    // `scale`, or nullopt. The strategies run in parallel, each given up once
    // an earlier one has fitted; the first that fits is the same whatever
    // ran beside it, so the thread count changes nothing.
    auto fits = [&](double scale) -> std::optional<std::vector<Placement>> {
        ++count.scales;
        const Footprints footprints = footprints_at(scale, charts, turns, sizes, outlines, padding, resolution);
        std::array<std::vector<Placement>, 3> placed;
        std::atomic<size_t> first{strategies.size()};
        std::atomic<size_t> tried{0};
        parallel_for(strategies.size(), 1, [&](size_t k, size_t) {
            if (first.load() < k) return;
            ++tried;
            placed[k].resize(n);
            const auto& [order, rest] = strategies[k];
            if (place_all(footprints, *order, rest, resolution, placed[k], [&] { return first.load() < k; })) {
                size_t seen = first.load();
                while (k < seen && !first.compare_exchange_weak(seen, k)) {}
            }
        });
        count.placements += tried.load();
        if (first.load() == strategies.size()) return std::nullopt;
        return std::move(placed[first.load()]);
    };
    std::optional<std::vector<Placement>> placed;
    double scale = texels_per_unit;
    if (scale > 0) {
        placed = fits(scale);
        if (!placed)
            throw Error(ExitStatus::Usage, "",
                        fmt::format("the charts do not fit a {0}x{0} atlas at this uv::AtlasOptions::texel_density",
                                    resolution))
                .naming({"uv::AtlasOptions::texel_density"});
    } else {
        // Bisection between a scale that fits and one at which the charts'
        // area alone exceeds the square; 12 halvings leave 2^-12 of the
        // scale, at most 0.05 points of utilisation.
        // The bound is rounded to 1/64 octave so the trial scales, and with
        // them every discrete decision, are the same for a scaled or moved
        // copy of the mesh whose normalised areas differ in the last bits.
        double lo = 0, hi = area > 0 ? resolution / std::sqrt(area) : 1;
        hi = std::exp2(std::ceil(std::log2(hi) * 64) / 64);
        int halvings = 0;
        auto trial = [&](double at) {
            if (std::optional<std::vector<Placement>> p = fits(at)) {
                placed = std::move(p), lo = at;
                return true;
            }
            hi = at;
            return false;
        };
        if (search == PackSearch::FromGuess) {
            // The charts of a mesh pack at 0.7 to 0.85 of the bound (bunny,
            // kitten, spot, teapot): the first trial is at 3/4, where plain
            // bisection's second is. When it fits, the interval is the one
            // two halvings leave when 1/2 fits (always so far) and the trial
            // at 1/2, as costly as a layout of every chart, is saved; when it
            // does not, 1/2 is next, as in plain bisection.
            const double half = 0.5 * (lo + hi), three_quarters = 0.5 * (half + hi);
            if (trial(three_quarters))
                halvings = 2;
            else
                halvings = trial(half) ? 2 : 1;
        }
        for (; halvings < kBisectionSteps; ++halvings) trial(0.5 * (lo + hi));
        if (!placed) {
            placed = fits(0);
            if (!placed)
                throw Error(ExitStatus::Usage, "",
                            fmt::format("{0} charts with {1} texels of padding do not fit a {2}x{2} atlas", n,
                                        padding, resolution));
        }
        scale = lo;
    }
    if (trials) *trials = count;
    const double r = resolution;
    for (size_t i = 0; i < n; ++i) {
        const double s = charts[i].degenerate ? 1 : scale;
        const Placement& at = (*placed)[i];
        charts[i].uv = turns[i][at.turns];
        for (Vec2& p : charts[i].uv) p = {(at.x + padding + p.x * s) / r, (at.y + padding + p.y * s) / r};
    }
    return scale;
}

}  // namespace meshtex::uv
