// The atlas square's taken texels (atlas_bitmap.h): placement tests are
// bit-parallel, a footprint's run of texels tested against up to 64 of the
// square's texels under it at once.
#include "atlas_bitmap.h"

#include <algorithm>
#include <bit>

namespace meshtex::uv {

namespace {

// The last taken texel of a row in [from, to), or -1.
int last_taken(const uint64_t* row, int from, int to) {
    while (to > from) {
        const int w = (to - 1) >> 6, base = w * 64, lo = std::max(from, base);
        const int a = lo - base, b = to - base;
        const uint64_t mask = (b == 64 ? ~uint64_t(0) : (uint64_t(1) << b) - 1) & (~uint64_t(0) << a);
        if (const uint64_t hit = row[w] & mask) return base + 63 - std::countl_zero(hit);
        to = lo;
    }
    return -1;
}

}  // namespace

Occupancy::Occupancy(int size)
    : size_(size), stride_((size + 63) / 64 + 1), bits_(size_t(size) * size_t(stride_), 0),
      free_(size_t(size) * size_t(size)), longest_free_(size, size) {}

std::optional<std::pair<int, int>> Occupancy::first_fit(const Footprint& f, int max_top) const {
    if (f.width > size_ || f.height > size_ || f.texels > free_) return std::nullopt;
    const int last_y = std::min(size_, max_top) - f.height, last_x = size_ - f.width;
    for (int y = 0; y <= last_y; ++y) {
        bool room = true;
        for (int j : f.core_order)
            if (f.core_end[j] - f.core_first[j] > longest_free_[y + j]) {
                room = false;
                break;
            }
        if (!room) continue;
        // A taken texel at column o under a run of the footprint rules out
        // every x that puts the run over o: jump past them all. The rows
        // with the longest runs first, as the likeliest to meet one.
        for (int x = 0; x <= last_x;) {
            int next = x;
            for (int j : f.core_order) {
                const uint64_t* under = row(y + j);
                for (int r = f.row_runs[j]; r < f.row_runs[j + 1] && next == x; ++r)
                    if (const int o = last_taken(under, x + f.run_first[r], x + f.run_end[r]); o >= 0)
                        next = o - f.run_first[r] + 1;
                if (next != x) break;
            }
            if (next == x) return std::pair{x, y};
            x = next;
        }
    }
    return std::nullopt;
}

void Occupancy::add(const Footprint& f, int x, int y) {
    for (int j = 0; j < f.height; ++j) {
        uint64_t* under = bits_.data() + size_t(y + j) * size_t(stride_);
        for (int k = 0; k < f.words; ++k) {
            const uint64_t mine = f.row(j)[k];
            const int at = x + 64 * k, w = at >> 6, s = at & 63;
            under[w] |= mine << s;
            if (s != 0) under[w + 1] |= mine >> (64 - s);
        }
    }
    free_ -= f.texels;
    for (int j = 0; j < f.height; ++j) {
        const uint64_t* r = row(y + j);
        int longest = 0;
        for (int a = find_texel(r, 0, size_, false); a < size_; a = find_texel(r, a, size_, false)) {
            const int b = find_texel(r, a, size_, true);
            longest = std::max(longest, b - a);
            a = b;
        }
        longest_free_[y + j] = longest;
    }
}

}  // namespace meshtex::uv
