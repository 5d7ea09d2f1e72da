// Raster overlap test (overlap.h): a bounding-box scanline per triangle with
// exact edge functions at texel centres, into a grid of saturating counts.
#include "overlap.h"

#include <atomic>
#include <cmath>

namespace meshtex::uv {

namespace {

// Texel coordinates: texel i's centre is at x = i (x = u * R - 0.5).
struct Point {
    double x, y;
};

// Counts per texel that saturate at 2 (all the test asks), updated with
// atomics so parallel triangles can share the grid: the final counts are
// order-independent, so the result is the same for any thread count. Every
// row also counts its texels that reached 2, so a row that can change no
// more costs nothing to rescan (the copies of a large repeating triangle).
// On one thread plain increments give the same counts at a fraction of the
// cost of locked ones.
class TexelGrid {
public:
    TexelGrid(int resolution, bool shared)
        : resolution_(uint32_t(resolution)), shared_(shared), counts_(size_t(resolution) * resolution, 0),
          full_(resolution) {}

    uint32_t resolution() const { return resolution_; }
    bool row_full(uint32_t row) const { return full_[row].load(std::memory_order_relaxed) == resolution_; }

    // Adds one to `length` consecutive texels of `row` from (unwrapped)
    // column `first`, wrapping across the tile as often as needed.
    void cover_span(uint32_t row, int64_t first, int64_t length) {
        const int64_t r = resolution_;
        if (length >= 2 * r) {
            // Every texel of the row twice, however many more times.
            for (uint32_t i = 0; i < resolution_; ++i) hit(row, i), hit(row, i);
            return;
        }
        uint32_t column = uint32_t(((first % r) + r) % r);
        for (int64_t k = 0; k < length; ++k) {
            hit(row, column);
            if (++column == resolution_) column = 0;
        }
    }

    void saturate() { saturated_.store(true, std::memory_order_relaxed); }

    TexelCoverage coverage() const {
        TexelCoverage c;
        if (saturated_) return {counts_.size(), counts_.size()};
        for (uint8_t n : counts_) c.covered += n >= 1, c.overlapped += n >= 2;
        return c;
    }

private:
    // The load keeps a saturated texel read-only; racing threads may push a
    // count a little past 2 (at most 1 + threads), never round 255, and
    // exactly one of them sees the step from 1 to 2.
    void hit(uint32_t row, uint32_t column) {
        uint8_t& cell = counts_[size_t(row) * resolution_ + column];
        if (!shared_) {
            if (cell < 2 && ++cell == 2) full_[row].store(full_[row].load(std::memory_order_relaxed) + 1,
                                                          std::memory_order_relaxed);
            return;
        }
        std::atomic_ref<uint8_t> count(cell);
        if (count.load(std::memory_order_relaxed) >= 2) return;
        if (count.fetch_add(1, std::memory_order_relaxed) == 1) full_[row].fetch_add(1, std::memory_order_relaxed);
    }

    uint32_t resolution_;
    bool shared_;
    std::vector<uint8_t> counts_;
    std::vector<std::atomic<uint32_t>> full_;
    std::atomic<bool> saturated_{false};
};

// sign * cross(b - a, p - a) with a < b lexicographically: the two triangles
// beside an edge evaluate the same products in the same order, so a point
// can be strictly inside at most one of them. Along a row the rounded value
// is monotone in x, so each edge's inside set of a row is a half-line.
struct EdgeFunction {
    Point a;
    double dx, dy, sign;
    double operator()(double x, double y) const { return sign * (dx * (y - a.y) - dy * (x - a.x)); }
};

EdgeFunction edge_function(Point from, Point to, double orientation) {
    bool swap = to.x < from.x || (to.x == from.x && to.y < from.y);
    if (swap) std::swap(from, to), orientation = -orientation;
    return {from, to.x - from.x, to.y - from.y, orientation};
}

// Beyond this a texture repeats so often on one triangle that scanning it is
// not worth it; far beyond double's integers, texel indices lose meaning.
constexpr double kMaxTiles = 256;
constexpr double kMaxTexel = 0x1p50;

void scan_triangle(const Point p[3], TexelGrid& grid) {
    const double det = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x);
    if (det == 0) return;   // no centre is strictly inside
    const double r = grid.resolution();
    const double xmin = std::min({p[0].x, p[1].x, p[2].x}), xmax = std::max({p[0].x, p[1].x, p[2].x});
    const double ymin = std::min({p[0].y, p[1].y, p[2].y}), ymax = std::max({p[0].y, p[1].y, p[2].y});
    if (!(xmax - xmin <= kMaxTiles * r && ymax - ymin <= kMaxTiles * r && std::abs(xmin) < kMaxTexel &&
          std::abs(xmax) < kMaxTexel && std::abs(ymin) < kMaxTexel && std::abs(ymax) < kMaxTexel)) {
        grid.saturate();   // also catches a NaN det
        return;
    }
    const double orientation = det > 0 ? 1 : -1;
    const EdgeFunction edges[3] = {edge_function(p[0], p[1], orientation), edge_function(p[1], p[2], orientation),
                                   edge_function(p[2], p[0], orientation)};
    auto inside = [&](int64_t i, double y) {
        double x = double(i);
        return edges[0](x, y) > 0 && edges[1](x, y) > 0 && edges[2](x, y) > 0;
    };
    const int64_t i_first = int64_t(std::ceil(xmin)), i_last = int64_t(std::floor(xmax));
    const int64_t rows = int64_t(r);
    for (int64_t j = int64_t(std::ceil(ymin)); j <= int64_t(std::floor(ymax)); ++j) {
        uint32_t row = uint32_t(((j % rows) + rows) % rows);
        if (grid.row_full(row)) continue;
        const double y = double(j);
        // The row's section from the edges it crosses; only a guess for the
        // exact predicates, which then move each end by a step or two.
        double left = HUGE_VAL, right = -HUGE_VAL;
        for (int k = 0; k < 3; ++k) {
            Point a = p[k], b = p[(k + 1) % 3];
            if (a.y == b.y || y < std::min(a.y, b.y) || y > std::max(a.y, b.y)) continue;
            double x = a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y);
            left = std::min(left, x), right = std::max(right, x);
        }
        if (left > right) continue;
        int64_t i0 = std::max(i_first, int64_t(std::floor(left)) - 1);
        int64_t i1 = std::min(i_last, int64_t(std::ceil(right)) + 1);
        while (i0 <= i1 && !inside(i0, y)) ++i0;
        while (i1 >= i0 && !inside(i1, y)) --i1;
        if (i0 <= i1) grid.cover_span(row, i0, i1 - i0 + 1);
    }
}

}  // namespace

TexelCoverage measure_overlap(const Mesh& mesh, int resolution) {
    TexelGrid grid(resolution, thread_count() > 1);
    const double r = resolution;
    auto texel_point = [&](uint32_t corner) {
        const double* uv = mesh.uv.value(mesh.uv.indices[corner]);
        return Point{uv[0] * r - 0.5, uv[1] * r - 0.5};
    };
    parallel_for(mesh.face_count(), 4096, [&](size_t begin, size_t end) {
        for (size_t f = begin; f < end; ++f) {
            const uint32_t c0 = mesh.face_begin(f), size = mesh.face_size(f);
            for (uint32_t k = 1; k + 1 < size; ++k) {
                const Point triangle[3] = {texel_point(c0), texel_point(c0 + k), texel_point(c0 + k + 1)};
                scan_triangle(triangle, grid);
            }
        }
    });
    return grid.coverage();
}

}  // namespace meshtex::uv
