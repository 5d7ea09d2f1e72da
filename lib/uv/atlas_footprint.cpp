// A chart's conservative, dilated texel footprint (atlas_bitmap.h).
#include "atlas_bitmap.h"

#include <algorithm>
#include <bit>
#include <cmath>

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

// Row bits shifted by `s` texels towards higher x, ORed into themselves.
void or_shifted(uint64_t* row, int words, int s) {
    const int whole = s >> 6, part = s & 63;
    for (int k = words - 1; k >= whole; --k) {
        uint64_t v = row[k - whole] << part;
        if (part != 0 && k - whole - 1 >= 0) v |= row[k - whole - 1] >> (64 - part);
        row[k] |= v;
    }
}

// Cell (c, r) is set (at texel (c, r) of the footprint, before dilation)
// when a triangle meets the closed square [c, c + 1] x [r, r + 1] (a point
// on a texel line counts for the left one). Row by row, each row's span set
// a word at a time: the cost follows the rows and words, not the texels.
// Not shared with raster's conservative pass: that keeps only squares of positive overlap area.
void set_touched(Footprint& f, const std::vector<Vec2>& q, const std::vector<uint32_t>& face_sizes, int columns,
                 int rows) {
    uint32_t first = 0;
    for (uint32_t n : face_sizes) {
        for (uint32_t k = 1; k + 1 < n; ++k) {
            const Vec2 t[3] = {q[first], q[first + k], q[first + k + 1]};
            const int r0 = int(std::floor(std::min({t[0].y, t[1].y, t[2].y})));
            const int r1 = std::min(rows - 1, int(std::floor(std::max({t[0].y, t[1].y, t[2].y}))));
            for (int r = std::max(r0, 0); r <= r1; ++r) {
                double lo = HUGE_VAL, hi = -HUGE_VAL;
                if (r0 == r1)   // inside one row, as most triangles of a dense mesh: no clipping
                    lo = std::min({t[0].x, t[1].x, t[2].x}), hi = std::max({t[0].x, t[1].x, t[2].x});
                else
                    for (int e = 0; e < 3; ++e) clip_to_slab(t[e], t[(e + 1) % 3], r, r + 1, lo, hi);
                if (lo > hi) continue;
                const int c0 = std::clamp(int(std::floor(lo)), 0, columns - 1);
                const int c1 = std::clamp(int(std::ceil(hi)) - 1, c0, columns - 1);
                set_span(f.bits.data() + size_t(r) * f.words, c0, c1);
            }
        }
        first += n;
    }
}

// Dilation: each set texel spreads over the next 2 * padding texels in x,
// then in y, which centres the cells (c, r) at (c + padding, r + padding)
// with padding texels on every side. By doubling (steps 1, 2, 4, ..., the
// last clipped): O(log padding) passes over the words.
void dilate(Footprint& f, int padding) {
    for (int done = 0; done < 2 * padding;) {
        const int step = std::min(done + 1, 2 * padding - done);
        for (int y = 0; y < f.height; ++y) or_shifted(f.bits.data() + size_t(y) * f.words, f.words, step);
        for (int y = f.height - 1; y >= step; --y)
            for (int k = 0; k < f.words; ++k) f.bits[size_t(y) * f.words + k] |= f.bits[size_t(y - step) * f.words + k];
        done += step;
    }
}

}  // namespace

Footprint chart_footprint(const std::vector<Vec2>& q, const std::vector<uint32_t>& face_sizes, int padding,
                          int limit) {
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
    set_touched(f, q, face_sizes, columns, rows);
    dilate(f, padding);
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
