// Chart packing (atlas_internal.h). Written by hand: no Debian library packs
// UV charts (shared/reference/uv.md section 2). Each chart is turned to its
// minimal-area bounding rectangle (rotating calipers over the convex hull:
// the optimal rectangle has a side on a hull edge, Freeman and Shapira 1975),
// the rectangles, grown by the padding, go into a skyline (largest first,
// each at the lowest top over both orientations, ties leftmost), and the
// scale is bisected to the largest at which every chart fits the square.
// Positions are whole texels, so charts stay 2 * padding texels apart.
#include "atlas_internal.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>

namespace meshtex::uv {

namespace {

struct Placement {
    int x = 0, y = 0;
    bool turned = false;   // rotated a quarter turn counter-clockwise
};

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
// The scan over hull edges is O(h^2), fine for chart hulls of a few hundred
// points; the calipers' linear walk is not worth its bookkeeping here.
Vec2 align_chart(AtlasChart& chart) {
    const std::vector<Vec2> hull = convex_hull(chart.uv);
    Vec2 best_axis{1, 0};
    double best_area = HUGE_VAL;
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
        if (const double area = (hi_u - lo_u) * (hi_v - lo_v); area < best_area) best_area = area, best_axis = e;
    }
    Vec2 lo{HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL};
    for (Vec2& p : chart.uv) {
        p = {p.x * best_axis.x + p.y * best_axis.y, -p.x * best_axis.y + p.y * best_axis.x};
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)}, hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    for (Vec2& p : chart.uv) p = p - lo;
    return hi - lo;
}

// A chart's rectangle in texels at `scale`, padding included on every side.
struct Rect {
    int w, h;
};

Rect rect_of(Vec2 size, bool degenerate, double scale, int padding) {
    auto texels = [&](double extent) { return degenerate ? 1 : std::max(1, int(std::ceil(extent * scale))); };
    return {texels(size.x) + 2 * padding, texels(size.y) + 2 * padding};
}

// The lowest top over every column window of width w: (top, x) with ties
// leftmost. Sliding-window maximum, O(resolution).
std::pair<int, int> lowest_slot(const std::vector<int>& sky, int w, int h) {
    const int r = int(sky.size());
    std::pair<int, int> best{INT32_MAX, 0};
    std::deque<int> window;   // columns of decreasing height
    for (int x = 0; x < r; ++x) {
        while (!window.empty() && sky[window.back()] <= sky[x]) window.pop_back();
        window.push_back(x);
        if (window.front() <= x - w) window.pop_front();
        if (x >= w - 1) best = std::min(best, {sky[window.front()] + h, x - w + 1});
    }
    return best;
}

// Skyline placement of every rectangle (in `order`), or false when one does
// not fit the square.
bool skyline(const std::vector<Rect>& rects, const std::vector<uint32_t>& order, int resolution,
             std::vector<Placement>& placed) {
    std::vector<int> sky(resolution, 0);
    placed.assign(rects.size(), {});
    for (uint32_t i : order) {
        const Rect r = rects[i];
        std::pair<int, int> best{INT32_MAX, 0};
        bool turned = false;
        if (r.w <= resolution) best = lowest_slot(sky, r.w, r.h);
        if (r.h <= resolution && r.h != r.w)
            if (auto t = lowest_slot(sky, r.h, r.w); t < best) best = t, turned = true;
        if (best.first > resolution) return false;
        const int w = turned ? r.h : r.w;
        placed[i] = {best.second, best.first - (turned ? r.w : r.h), turned};
        std::fill(sky.begin() + best.second, sky.begin() + best.second + w, best.first);
    }
    return true;
}

}  // namespace

double pack_charts(std::vector<AtlasChart>& charts, int resolution, int padding, double texels_per_unit) {
    std::vector<Vec2> size(charts.size());
    double area = 0;
    for (size_t i = 0; i < charts.size(); ++i) {
        size[i] = align_chart(charts[i]);
        if (!charts[i].degenerate) area += size[i].x * size[i].y;
    }
    std::vector<Rect> rects(charts.size());
    std::vector<uint32_t> order(charts.size());
    std::vector<Placement> placed;
    auto fits = [&](double scale) {
        for (size_t i = 0; i < charts.size(); ++i) rects[i] = rect_of(size[i], charts[i].degenerate, scale, padding);
        std::iota(order.begin(), order.end(), 0u);
        std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
            return int64_t(rects[a].w) * rects[a].h > int64_t(rects[b].w) * rects[b].h;
        });
        return skyline(rects, order, resolution, placed);
    };
    double scale = texels_per_unit;
    if (scale > 0) {
        if (!fits(scale))
            throw Error(ExitStatus::Usage, "",
                        fmt::format("the charts do not fit a {0}x{0} atlas at this --texel-density", resolution));
    } else {
        // Bisection between a scale that fits and one whose charts' boxes
        // alone exceed the square; 40 steps reach the last texel.
        double lo = 0, hi = area > 0 ? resolution / std::sqrt(area) : 1;
        if (!fits(lo))
            throw Error(ExitStatus::Usage, "",
                        fmt::format("{0} charts with {1} texels of padding do not fit a {2}x{2} atlas", charts.size(),
                                    padding, resolution));
        for (int step = 0; step < 40; ++step) {
            const double mid = 0.5 * (lo + hi);
            (fits(mid) ? lo : hi) = mid;
        }
        scale = lo;
        fits(scale);
    }
    const double r = resolution;
    for (size_t i = 0; i < charts.size(); ++i) {
        const double s = charts[i].degenerate ? 1 / std::max({size[i].x, size[i].y, 1e-300}) : scale;
        const double extent_y = (rects[i].h - 2 * padding) / s;   // texel box height in chart units
        for (Vec2& p : charts[i].uv) {
            Vec2 q = placed[i].turned ? Vec2{extent_y - p.y, p.x} : p;
            p = {(placed[i].x + padding + q.x * s) / r, (placed[i].y + padding + q.y * s) / r};
        }
    }
    return scale;
}

}  // namespace meshtex::uv
