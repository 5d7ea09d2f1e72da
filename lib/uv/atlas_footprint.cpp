// A chart's conservative, dilated texel footprint (atlas_bitmap.h).
#include "atlas_bitmap.h"

#include <algorithm>
#include <cmath>

namespace meshtex::uv {

namespace {

// Row span of segment pq clipped to the column slab [x0, x1]: widens [lo, hi].
// A triangle's part in a slab is convex, so the spans of its three sides
// bound exactly the rows it touches there.
void clip_to_slab(Vec2 p, Vec2 q, double x0, double x1, double& lo, double& hi) {
    if (p.x > q.x) std::swap(p, q);
    const double a = std::max(p.x, x0), b = std::min(q.x, x1);
    if (a > b) return;
    if (q.x == p.x) {
        lo = std::min({lo, p.y, q.y}), hi = std::max({hi, p.y, q.y});
        return;
    }
    const double ya = p.y + (q.y - p.y) * (a - p.x) / (q.x - p.x), yb = p.y + (q.y - p.y) * (b - p.x) / (q.x - p.x);
    lo = std::min({lo, ya, yb}), hi = std::max({hi, ya, yb});
}

// Undilated: cell (c, r) set when a triangle meets the closed square
// [c, c + 1] x [r, r + 1] (a point on a texel line counts for the lower one).
std::vector<uint8_t> touched_cells(const std::vector<Vec2>& q, const std::vector<uint32_t>& face_sizes, int columns,
                                   int rows) {
    std::vector<uint8_t> cell(size_t(columns) * size_t(rows), 0);
    uint32_t first = 0;
    for (uint32_t n : face_sizes) {
        for (uint32_t k = 1; k + 1 < n; ++k) {
            const Vec2 t[3] = {q[first], q[first + k], q[first + k + 1]};
            const int c0 = int(std::floor(std::min({t[0].x, t[1].x, t[2].x})));
            const int c1 = std::min(columns - 1, int(std::floor(std::max({t[0].x, t[1].x, t[2].x}))));
            for (int c = std::max(c0, 0); c <= c1; ++c) {
                double lo = HUGE_VAL, hi = -HUGE_VAL;
                for (int e = 0; e < 3; ++e) clip_to_slab(t[e], t[(e + 1) % 3], c, c + 1, lo, hi);
                if (lo > hi) continue;
                const int r0 = std::clamp(int(std::floor(lo)), 0, rows - 1);
                const int r1 = std::clamp(int(std::ceil(hi)) - 1, r0, rows - 1);
                for (int r = r0; r <= r1; ++r) cell[size_t(r) * columns + c] = 1;
            }
        }
        first += n;
    }
    return cell;
}

// Dilation by `padding` in x then y with sliding-window counts: output
// (x, y) is set when any input cell (c, r) has x - 2p <= c <= x and
// y - 2p <= r <= y, which shifts the cells by the padding.
std::vector<uint8_t> dilated(const std::vector<uint8_t>& cell, int columns, int rows, int padding) {
    const int w = columns + 2 * padding, h = rows + 2 * padding, reach = 2 * padding + 1;
    std::vector<uint8_t> wide(size_t(w) * rows, 0);
    for (int r = 0; r < rows; ++r) {
        const uint8_t* in = cell.data() + size_t(r) * columns;
        uint8_t* out = wide.data() + size_t(r) * w;
        int count = 0;
        for (int x = 0; x < w; ++x) {
            if (x < columns) count += in[x];
            if (x - reach >= 0 && x - reach < columns) count -= in[x - reach];
            out[x] = count > 0;
        }
    }
    std::vector<uint8_t> full(size_t(w) * h, 0);
    std::vector<int> count(w, 0);
    for (int y = 0; y < h; ++y) {
        if (y < rows)
            for (int x = 0; x < w; ++x) count[x] += wide[size_t(y) * w + x];
        if (y - reach >= 0 && y - reach < rows)
            for (int x = 0; x < w; ++x) count[x] -= wide[size_t(y - reach) * w + x];
        for (int x = 0; x < w; ++x) full[size_t(y) * w + x] = count[x] > 0;
    }
    return full;
}

}  // namespace

Footprint chart_footprint(const std::vector<Vec2>& q, const std::vector<uint32_t>& face_sizes, int padding) {
    double max_x = 0, max_y = 0;
    for (Vec2 p : q) max_x = std::max(max_x, p.x), max_y = std::max(max_y, p.y);
    const int columns = int(std::floor(max_x)) + 1, rows = int(std::floor(max_y)) + 1;
    const std::vector<uint8_t> texel = dilated(touched_cells(q, face_sizes, columns, rows), columns, rows, padding);
    Footprint f;
    f.width = columns + 2 * padding, f.height = rows + 2 * padding, f.words = (f.width + 63) / 64;
    f.bits.assign(size_t(f.words) * f.height, 0);
    f.core_first.assign(f.height, 0), f.core_end.assign(f.height, 0);
    for (int y = 0; y < f.height; ++y) {
        const uint8_t* in = texel.data() + size_t(y) * f.width;
        uint64_t* out = f.bits.data() + size_t(y) * f.words;
        for (int x = 0, run = 0; x < f.width; ++x) {
            if (!in[x]) {
                run = 0;
                continue;
            }
            out[x >> 6] |= uint64_t(1) << (x & 63);
            ++f.texels;
            if (++run > f.core_end[y] - f.core_first[y]) f.core_first[y] = x + 1 - run, f.core_end[y] = x + 1;
        }
    }
    f.core_order.resize(f.height);
    for (int y = 0; y < f.height; ++y) f.core_order[y] = y;
    std::stable_sort(f.core_order.begin(), f.core_order.end(), [&](int a, int b) {
        return f.core_end[a] - f.core_first[a] > f.core_end[b] - f.core_first[b];
    });
    return f;
}

}  // namespace meshtex::uv
