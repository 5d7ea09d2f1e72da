// Raster overlap test (overlap.h): a bounding-box scanline per triangle with
// exact edge functions at texel centres, into a grid of saturating counts.
#include "overlap.h"
#include "texel_scan.h"

#include <atomic>
#include <cmath>

namespace meshtex::uv {

namespace {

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
