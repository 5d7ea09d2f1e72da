// Texel bitmaps of the raster packer (atlas_pack.cpp): a chart's footprint
// at one scale and turn, and the atlas square's occupancy. Internal to the
// uv module. Written by hand: no Debian library packs irregular shapes on a
// bitmap (docs/uv-mapping.md, "Libraries"); the scheme is xatlas's.
#pragma once

#include <meshtex/core.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace meshtex::uv {

// The first texel of a row at or after x that is set (or clear), or `width`.
inline int find_texel(const uint64_t* row, int x, int width, bool set) {
    while (x < width) {
        const int w = x >> 6;
        if (const uint64_t v = (set ? row[w] : ~row[w]) >> (x & 63)) return std::min(width, x + std::countr_zero(v));
        x = (w + 1) * 64;
    }
    return width;
}

// A chart's texels, dilated by the padding, as rows of 64-bit words (bit b
// of word k in row j is texel x = 64 k + b, y = j). Chart point q (texels,
// minimum at 0) lies in texel (padding + q.x, padding + q.y).
struct Footprint {
    int width = 0, height = 0, words = 0;   // words per row
    std::vector<uint64_t> bits;              // row-major, `words` per row
    // Per row, its longest run of set texels [core_first, core_end): a row
    // of the square with a shorter free run rules the placement out.
    std::vector<int> core_first, core_end;
    std::vector<int> row_order;              // every row once, spread out (the order placements are tested in)
    // Every run of set texels, row by row: row j's are [row_runs[j], row_runs[j + 1]).
    std::vector<int> run_first, run_end, row_runs;
    size_t texels = 0;                       // set bits
    const uint64_t* row(int j) const { return bits.data() + size_t(j) * size_t(words); }
};

// The texels the fan triangles of `q` (corner points in texels, minimum at
// 0; `face_sizes` as the chart's faces) touch, closed texel squares, so the
// footprint is conservative, then dilated by `padding` texels in both axes
// (a square neighbourhood): two footprints that do not intersect keep their
// charts 2 * padding texels apart. A footprint wider or taller than `limit`
// (the square's side) has no texels and size limit + 1: it fits nowhere,
// and a density far too large for the square costs nothing. Cost
// O(triangles + width * height * log(padding) / 64).
// `outline`, when not empty, is the chart's boundary as sides (pairs of
// indices into q) of an embedded chart: one whose triangles do not overlap
// or flip (a validated multi-face chart), so their union is what the
// outline encloses. The same cells come from the outline and the crossings
// of row centre lines with it, in O(outline * rows) instead of O(triangles).
Footprint chart_footprint(const std::vector<Vec2>& q, const std::vector<uint32_t>& face_sizes, int padding,
                          int limit, const std::vector<std::array<uint32_t, 2>>& outline = {});

// The taken texels of a `size` square.
class Occupancy {
public:
    explicit Occupancy(int size);

    // The lowest row, then leftmost column, at which `f` lies inside the
    // square without taking a taken texel, with y + f.height <= max_top;
    // nullopt when there is none. Cost: per candidate row, the rows of the
    // footprint tested until one rules out every column (rows spread out,
    // usually a few), each a few word operations per taken run it meets.
    std::optional<std::pair<int, int>> first_fit(const Footprint& f, int max_top) const;   // (x, y)
    // The same with a bound read again at every candidate row, which other
    // searches running at once may lower: the answer is first_fit(f, m) for
    // the bound m last read, so it is the same whenever the bound never drops
    // below the row of the answer sought.
    std::optional<std::pair<int, int>> first_fit(const Footprint& f, const std::function<int()>& max_top) const;

    // Marks the footprint's texels taken at (x, y); it must fit there.
    void add(const Footprint& f, int x, int y);

    size_t free_texels() const { return free_; }

private:
    const uint64_t* row(int y) const { return bits_.data() + size_t(y) * size_t(stride_); }
    void keep_free_run(uint64_t* mask, int lo, int hi, int y, int first, int end) const;
    int size_ = 0, stride_ = 0;   // words per row, one more than the square needs, left 0
    std::vector<uint64_t> bits_;
    size_t free_ = 0;
    // Per row, its longest run of free texels: a row with less than a
    // footprint row's core rules out a placement without a word test.
    std::vector<int> longest_free_;
    std::vector<std::vector<int>> taken_runs_;   // per row, its runs of taken texels: first, end, first, end, ...
};

}  // namespace meshtex::uv
