// Raster overlap test (overlap.h): the texel scanner's strict-inside rule
// over one repeating tile, into a grid of saturating counts.
#include "overlap.h"

#include <meshtex/texel_scan.h>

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

    bool row_done(int row) const { return full_[row].load(std::memory_order_relaxed) == resolution_; }

    // Adds one to `length` consecutive texels of `row` from `first`,
    // wrapping across the tile as often as needed.
    void cover_span(int row, int first, int64_t length) {
        if (length >= 2 * int64_t(resolution_)) {
            // Every texel of the row twice, however many more times.
            for (uint32_t i = 0; i < resolution_; ++i) hit(row, i), hit(row, i);
            return;
        }
        uint32_t column = uint32_t(first);
        for (int64_t k = 0; k < length; ++k) {
            hit(row, column);
            if (++column == resolution_) column = 0;
        }
    }

    void saturate() { saturated_.store(true, std::memory_order_relaxed); }

    OverlapTexelCounts coverage() const {
        OverlapTexelCounts c;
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

OverlapTexelCounts measure_overlap(const Mesh& mesh, int resolution) {
    TexelGrid grid(resolution, thread_count() > 1);
    const TexelScan scan{resolution, resolution, EdgeRule::StrictInside, TexelWrap::Repeat};
    const double r = resolution;
    auto texel_point = [&](uint32_t corner) {
        const double* uv = mesh.uv.value(mesh.uv.indices[corner]);
        return Vec2{uv[0] * r, uv[1] * r};
    };
    parallel_for(mesh.face_count(), 4096, [&](size_t begin, size_t end) {
        for (size_t f = begin; f < end; ++f) {
            const uint32_t c0 = mesh.face_begin(f), size = mesh.face_size(f);
            for (uint32_t k = 1; k + 1 < size; ++k) {
                const Vec2 triangle[3] = {texel_point(c0), texel_point(c0 + k), texel_point(c0 + k + 1)};
                if (scan_texel_centres(triangle, scan, grid) == TexelScanResult::Unscannable) grid.saturate();
            }
        }
    });
    return grid.coverage();
}

}  // namespace meshtex::uv
