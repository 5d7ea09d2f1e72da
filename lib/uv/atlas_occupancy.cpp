// The atlas square's taken texels (atlas_bitmap.h): placement tests are
// bit-parallel over columns, every column of a candidate row at once, and
// each footprint row is tested against the list of the square row's taken
// runs, so a test costs a few word operations per taken run it meets.
#include "atlas_bitmap.h"

#include <algorithm>
#include <bit>

namespace meshtex::uv {

namespace {

// Clears bits [first, last] of a mask (both within its words).
void clear_bits(uint64_t* mask, int first, int last) {
    for (int w = first >> 6; w <= last >> 6; ++w) {
        const int a = std::max(first - 64 * w, 0), b = std::min(last - 64 * w, 63);
        mask[w] &= ~((b == 63 ? ~uint64_t(0) : (uint64_t(1) << (b + 1)) - 1) & (~uint64_t(0) << a));
    }
}

}  // namespace

Occupancy::Occupancy(int size)
    : size_(size), stride_((size + 63) / 64 + 1), bits_(size_t(size) * size_t(stride_), 0),
      free_(size_t(size) * size_t(size)), longest_free_(size, size), taken_runs_(size) {}

// Clears the bits of `mask` (words [lo, hi], bit x: placement at column x)
// at which the run [first, end) of a footprint row would meet a taken texel
// of square row y: each taken run [s, e) of the row rules out the columns
// (s - end, e - first), a few word operations for each.
void Occupancy::keep_free_run(uint64_t* mask, int lo, int hi, int y, int first, int end) const {
    const std::vector<int>& taken = taken_runs_[y];
    const int from = 64 * lo, to = 64 * hi + 63;
    // Binary search for the first taken run that rules out a column >= from.
    size_t k = 0, past = taken.size() / 2;
    while (k < past) {
        const size_t m = (k + past) / 2;
        if (taken[2 * m + 1] - first - 1 < from)
            k = m + 1;
        else
            past = m;
    }
    for (; 2 * k < taken.size(); ++k) {
        const int s = taken[2 * k], e = taken[2 * k + 1];
        const int blocked_first = std::max(s - end + 1, from), blocked_last = std::min(e - first - 1, to);
        if (s - end + 1 > to) break;
        if (blocked_first <= blocked_last) clear_bits(mask, blocked_first, blocked_last);
    }
}

std::optional<std::pair<int, int>> Occupancy::first_fit(const Footprint& f, int max_top) const {
    return first_fit(f, [max_top] { return max_top; });
}

std::optional<std::pair<int, int>> Occupancy::first_fit(const Footprint& f, const std::function<int()>& max_top) const {
    if (f.width > size_ || f.height > size_ || f.texels > free_) return std::nullopt;
    const int last_y = size_ - f.height, last_x = size_ - f.width;
    if (last_y < 0) return std::nullopt;
    const int mask_words = last_x / 64 + 1;
    std::vector<uint64_t> mask(mask_words);
    // The square's row that last ruled out a candidate row: tested first at
    // the next, as the likeliest to rule it out again. The answer does not
    // depend on the order of the tests, only their number does.
    int hot = -1;
    for (int y = 0; y <= last_y && y + f.height <= max_top(); ++y) {
        // Every column at once: bit x of the mask says the footprint at
        // (x, y) meets no taken texel in the rows tested so far.
        std::fill(mask.begin(), mask.end(), ~uint64_t(0));
        if ((last_x & 63) != 63) mask.back() = (uint64_t(1) << ((last_x & 63) + 1)) - 1;
        int lo = 0, hi = mask_words - 1;
        // Row j of the footprint against row y + j of the square: first its
        // longest run against the square row's longest free one, then every
        // run at every column; false once no column is left.
        auto room = [&](int j) {
            if (f.core_end[j] - f.core_first[j] > longest_free_[y + j]) return false;
            for (int r = f.row_runs[j]; r < f.row_runs[j + 1]; ++r) {
                keep_free_run(mask.data(), lo, hi, y + j, f.run_first[r], f.run_end[r]);
            }
            while (lo <= hi && mask[lo] == 0) ++lo;
            while (hi >= lo && mask[hi] == 0) --hi;
            return lo <= hi;
        };
        if (hot >= y && hot < y + f.height && !room(hot - y)) continue;
        bool fits = true;
        for (int j : f.row_order)
            if (!room(j)) {
                hot = y + j, fits = false;
                break;
            }
        if (fits) return std::pair{64 * lo + std::countr_zero(mask[lo]), y};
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
        std::vector<int>& taken = taken_runs_[y + j];
        taken.clear();
        for (int a = 0; a < size_;) {   // a free run [a, b), then a taken one [b, c)
            const int b = find_texel(r, a, size_, true), c = find_texel(r, b, size_, false);
            longest = std::max(longest, b - a);
            if (b < size_) taken.push_back(b), taken.push_back(c);
            a = c;
        }
        longest_free_[y + j] = longest;
    }
}

}  // namespace meshtex::uv
