// A chart's conservative, dilated texel footprint (atlas_bitmap.h).
#include "atlas_bitmap.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <utility>

namespace meshtex::uv {

namespace {

// Column span of segment pq clipped to the row slab [y0, y1]: widens [lo, hi].
// A triangle's part in a slab is convex, so the spans of its three sides
// bound exactly the columns it touches there.
void clip_to_slab(Vec2 p, Vec2 q, double y0, double y1, double& lo, double& hi) {
    if (p.y > q.y) std::swap(p, q);
    const double a = std::max(p.y, y0), b = std::min(q.y, y1);
    if (a > b) return;
    if (q.y == p.y) {
        lo = std::min({lo, p.x, q.x}), hi = std::max({hi, p.x, q.x});
        return;
    }
    const double xa = p.x + (q.x - p.x) * (a - p.y) / (q.y - p.y), xb = p.x + (q.x - p.x) * (b - p.y) / (q.y - p.y);
    lo = std::min({lo, xa, xb}), hi = std::max({hi, xa, xb});
}

// Sets bits [first, last] of a row.
void set_span(uint64_t* row, int first, int last) {
    for (int w = first >> 6; w <= last >> 6; ++w) {
        const int a = std::max(first - 64 * w, 0), b = std::min(last - 64 * w, 63);
        row[w] |= (b == 63 ? ~uint64_t(0) : (uint64_t(1) << (b + 1)) - 1) & (~uint64_t(0) << a);
    }
}

// The cells of a chart in a footprint: cell (c, r) is set when the chart
// meets the closed square [c, c + 1] x [r, r + 1] (a point on a texel line
// counts for the left one). Each row's span is set a word at a time and
// already widened by 2 * padding to the right (the dilation in x), so the
// cost follows the rows and words, not the texels.
// Not shared with raster's conservative pass: that keeps only squares of positive overlap area.
struct Cells {
    Footprint& f;
    int columns, rows, spread;   // spread: 2 * padding

    void span(int r, double lo, double hi) {
        const int c0 = std::clamp(int(std::floor(lo)), 0, columns - 1);
        const int c1 = std::clamp(int(std::ceil(hi)) - 1, c0, columns - 1);
        set_span(f.bits.data() + size_t(r) * f.words, c0, c1 + spread);
    }

    void triangle(const Vec2 (&t)[3]) {
        const int r0 = int(std::floor(std::min({t[0].y, t[1].y, t[2].y})));
        const int r1 = std::min(rows - 1, int(std::floor(std::max({t[0].y, t[1].y, t[2].y}))));
        for (int r = std::max(r0, 0); r <= r1; ++r) {
            double lo = HUGE_VAL, hi = -HUGE_VAL;
            if (r0 == r1)   // inside one row, as most triangles of a dense mesh: no clipping
                lo = std::min({t[0].x, t[1].x, t[2].x}), hi = std::max({t[0].x, t[1].x, t[2].x});
            else
                for (int e = 0; e < 3; ++e) clip_to_slab(t[e], t[(e + 1) % 3], r, r + 1, lo, hi);
            if (lo <= hi) span(r, lo, hi);
        }
    }

    // The same cells as the triangle {p, e, e}, with one clip per row.
    void segment(Vec2 p, Vec2 e) {
        const int r0 = int(std::floor(std::min(p.y, e.y)));
        const int r1 = std::min(rows - 1, int(std::floor(std::max(p.y, e.y))));
        for (int r = std::max(r0, 0); r <= r1; ++r) {
            double lo = std::min(p.x, e.x), hi = std::max(p.x, e.x);
            if (r0 != r1) {
                lo = HUGE_VAL, hi = -HUGE_VAL;
                clip_to_slab(p, e, r, r + 1, lo, hi);
                if (e.y >= r && e.y <= r + 1) lo = std::min(lo, e.x), hi = std::max(hi, e.x);
            }
            if (lo <= hi) span(r, lo, hi);
        }
    }

    // Every fan triangle of every face.
    void faces(const std::vector<Vec2>& q, const std::vector<uint32_t>& face_sizes) {
        uint32_t first = 0;
        for (uint32_t n : face_sizes) {
            for (uint32_t k = 1; k + 1 < n; ++k) triangle({q[first], q[first + k], q[first + k + 1]});
            first += n;
        }
    }

    // The same cells from the outline of an embedded chart: a cell the
    // outline does not touch lies wholly inside or wholly outside the
    // triangles' union, and is inside when its centre line is (even-odd
    // crossings of the outline with the line y = r + 1/2). Cost O(outline
    // sides * rows they span), however many triangles lie inside.
    void outline(const std::vector<Vec2>& q, const std::vector<std::array<uint32_t, 2>>& sides);
};

void Cells::outline(const std::vector<Vec2>& q, const std::vector<std::array<uint32_t, 2>>& sides) {
    // Rows whose centre line a side crosses: [first, end), half-open in y
    // so a vertex on a centre line is counted once.
    auto crossed = [&](Vec2 p, Vec2 e) {
        const double lo = std::min(p.y, e.y), hi = std::max(p.y, e.y);
        const int first = std::max(0, int(std::ceil(lo - 0.5)));
        const int end = std::min(rows, int(std::ceil(hi - 0.5)));
        return std::pair{first, p.y == e.y ? first : std::max(first, end)};
    };
    // Crossings bucketed by row: counted, then placed (x per row, sorted).
    std::vector<int> start(rows + 1, 0);
    for (const auto& [a, b] : sides) {
        segment(q[a], q[b]);
        const auto [first, end] = crossed(q[a], q[b]);
        for (int r = first; r < end; ++r) ++start[r + 1];
    }
    for (int r = 0; r < rows; ++r) start[r + 1] += start[r];
    std::vector<double> x(start[rows]);
    std::vector<int> next(start.begin(), start.end() - 1);
    for (const auto& [a, b] : sides) {
        const Vec2 p = q[a], e = q[b];
        const auto [first, end] = crossed(p, e);
        for (int r = first; r < end; ++r) x[next[r]++] = p.x + (r + 0.5 - p.y) * (e.x - p.x) / (e.y - p.y);
    }
    // A centre-line interval [x0, x1]: the cells under it (the outline's
    // own cells at its ends are set already).
    auto fill = [&](int r, double x0, double x1) { span(r, x0, std::max(x0, std::floor(x1) + 1)); };
    for (int r = 0; r < rows; ++r) {
        const int k = start[r], end = start[r + 1];
        if (k == end) continue;
        std::sort(x.begin() + k, x.begin() + end);
        // Closed loops cross a line an even number of times (the tests above
        // are exact); an outline that is not one is filled whole, a superset.
        if ((end - k) % 2 != 0)
            fill(r, x[k], x[end - 1]);
        else
            for (int i = k; i < end; i += 2) fill(r, x[i], x[i + 1]);
    }
}

// Dilation in y (x is done as the cells are set): each row ORed into the
// next 2 * padding, which centres the cells (c, r) at (c + padding,
// r + padding) with padding texels on every side. By doubling (steps 1, 2,
// 4, ..., the last clipped): O(log padding) passes over the words.
void dilate_rows(Footprint& f, int padding) {
    for (int done = 0; done < 2 * padding;) {
        const int step = std::min(done + 1, 2 * padding - done);
        for (int y = f.height - 1; y >= step; --y)
            for (int k = 0; k < f.words; ++k) f.bits[size_t(y) * f.words + k] |= f.bits[size_t(y - step) * f.words + k];
        done += step;
    }
}

}  // namespace

Footprint chart_footprint(const std::vector<Vec2>& q, const std::vector<uint32_t>& face_sizes, int padding,
                          int limit, const std::vector<std::array<uint32_t, 2>>& outline) {
    double max_x = 0, max_y = 0;
    for (Vec2 p : q) max_x = std::max(max_x, p.x), max_y = std::max(max_y, p.y);
    Footprint f;
    // Compared in double: a too large density can take the extent past int.
    if (!(std::floor(max_x) + 1 + 2 * padding <= limit && std::floor(max_y) + 1 + 2 * padding <= limit)) {
        f.width = f.height = limit + 1;
        f.row_runs.assign(1, 0);
        return f;
    }
    const int columns = int(std::floor(max_x)) + 1, rows = int(std::floor(max_y)) + 1;
    f.width = columns + 2 * padding, f.height = rows + 2 * padding, f.words = (f.width + 63) / 64;
    f.bits.assign(size_t(f.words) * f.height, 0);
    Cells cells{f, columns, rows, 2 * padding};
    if (outline.empty())
        cells.faces(q, face_sizes);
    else
        cells.outline(q, outline);
    dilate_rows(f, padding);
    f.core_first.assign(f.height, 0), f.core_end.assign(f.height, 0);
    f.row_runs.assign(1, 0);
    for (int y = 0; y < f.height; ++y) {
        const uint64_t* row = f.row(y);
        for (int x = find_texel(row, 0, f.width, true); x < f.width; x = find_texel(row, x, f.width, true)) {
            const int end = find_texel(row, x, f.width, false);
            f.texels += size_t(end - x);
            f.run_first.push_back(x), f.run_end.push_back(end);
            if (end - x > f.core_end[y] - f.core_first[y]) f.core_first[y] = x, f.core_end[y] = end;
            x = end;
        }
        f.row_runs.push_back(int(f.run_first.size()));
    }
    // Rows spread out: both ends, the middle, the quarters, the eighths, ...
    // A candidate place that meets taken texels usually meets them in a part
    // of the footprint, and neighbouring rows tell little more than one.
    std::vector<bool> listed(f.height, false);
    auto list = [&](int j) {
        if (!listed[j]) listed[j] = true, f.row_order.push_back(j);
    };
    list(0), list(f.height - 1);
    for (int step = int(std::bit_floor(unsigned(f.height))); step >= 1; step /= 2)
        for (int j = 0; j < f.height; j += step) list(j);
    return f;
}

}  // namespace meshtex::uv
