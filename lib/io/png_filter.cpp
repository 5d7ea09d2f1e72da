// PNG row filters and the choice among them (png_filter.h). The loops are
// branch-free and in byte or 16-bit arithmetic so the compiler vectorises
// them in the narrowest lanes.
#include "png_filter.h"

#include <algorithm>
#include <cassert>
#include <cstdlib>
#include <cstring>

namespace meshtex::io {

namespace {

enum Filter : uint8_t { None = 0, Sub = 1, Up = 2, Average = 3, Paeth = 4 };

// What a filter's output costs: the sum of its bytes read as signed, small
// when the filter predicts well. |int8(x)| is min(x, 256 - x) in unsigned
// bytes, which keeps the loops in byte and 16-bit lanes; rows are summed in
// blocks whose 16-bit sums cannot overflow (at most 128 a byte).
constexpr size_t kCostBlock = 256;

inline uint8_t magnitude(uint8_t x) { return std::min(x, uint8_t(0u - x)); }

template <class Residual>
uint64_t cost_of(size_t size, Residual residual) {
    uint64_t sum = 0;
    for (size_t begin = 0; begin < size; begin += kCostBlock) {
        const size_t end = std::min(size, begin + kCostBlock);
        uint16_t block = 0;
        for (size_t i = begin; i < end; ++i) block = uint16_t(block + magnitude(residual(i)));
        sum += block;
    }
    return sum;
}

// The predictor of section 9.4: whichever of left, above and upper left is
// closest to left + above - upper left, ties in that order. In 16-bit
// arithmetic (every term fits) so the loops vectorise in 16-bit lanes.
inline uint8_t paeth_predictor(int16_t a, int16_t b, int16_t c) {
    const int16_t pa = int16_t(std::abs(b - c)), pb = int16_t(std::abs(a - c)), pc = int16_t(std::abs(a + b - 2 * c));
    const int16_t ab = pb < pa ? b : a;
    const int16_t pab = pb < pa ? pb : pa;
    return uint8_t(pc < pab ? c : ab);
}

void sub(const uint8_t* row, size_t size, size_t bpp, uint8_t* out) {
    std::memcpy(out, row, bpp);
    for (size_t i = bpp; i < size; ++i) out[i] = uint8_t(row[i] - row[i - bpp]);
}

void up(const uint8_t* row, const uint8_t* above, size_t size, uint8_t* out) {
    for (size_t i = 0; i < size; ++i) out[i] = uint8_t(row[i] - above[i]);
}

void average(const uint8_t* row, const uint8_t* above, size_t size, size_t bpp, uint8_t* out) {
    for (size_t i = 0; i < bpp; ++i) out[i] = uint8_t(row[i] - (above[i] >> 1));
    for (size_t i = bpp; i < size; ++i) out[i] = uint8_t(row[i] - ((row[i - bpp] + above[i]) >> 1));
}

void paeth(const uint8_t* row, const uint8_t* above, size_t size, size_t bpp, uint8_t* out) {
    for (size_t i = 0; i < bpp; ++i) out[i] = uint8_t(row[i] - above[i]);   // a = c = 0: predicts above
    for (size_t i = bpp; i < size; ++i)
        out[i] = uint8_t(row[i] - paeth_predictor(row[i - bpp], above[i], above[i - bpp]));
}

// The inverse filters, in place over `row` (the unfiltered bytes, `above`
// those of the row above). Sub, Average and Paeth carry a dependency from
// each pixel to the one on its left, so they run a pixel at a time, with
// the pixel size a constant for the common layouts so the inner loop over
// its bytes unrolls.
template <size_t Bpp>
void unsub(uint8_t* row, size_t size, size_t bpp) {
    const size_t n = Bpp ? Bpp : bpp;
    for (size_t i = n; i < size; ++i) row[i] = uint8_t(row[i] + row[i - n]);
}

void unup(uint8_t* row, const uint8_t* above, size_t size) {
    for (size_t i = 0; i < size; ++i) row[i] = uint8_t(row[i] + above[i]);
}

template <size_t Bpp>
void unaverage(uint8_t* row, const uint8_t* above, size_t size, size_t bpp) {
    const size_t n = Bpp ? Bpp : bpp;
    for (size_t i = 0; i < n; ++i) row[i] = uint8_t(row[i] + (above[i] >> 1));
    for (size_t i = n; i < size; ++i) row[i] = uint8_t(row[i] + ((row[i - n] + above[i]) >> 1));
}

template <size_t Bpp>
void unpaeth(uint8_t* row, const uint8_t* above, size_t size, size_t bpp) {
    const size_t n = Bpp ? Bpp : bpp;
    for (size_t i = 0; i < n; ++i) row[i] = uint8_t(row[i] + above[i]);
    for (size_t i = n; i < size; ++i) row[i] = uint8_t(row[i] + paeth_predictor(row[i - n], above[i], above[i - n]));
}

template <size_t Bpp>
bool unfilter(uint8_t type, uint8_t* row, const uint8_t* above, size_t size, size_t bpp) {
    switch (type) {
        case None: return true;
        case Sub: unsub<Bpp>(row, size, bpp); return true;
        case Up: unup(row, above, size); return true;
        case Average: unaverage<Bpp>(row, above, size, bpp); return true;
        case Paeth: unpaeth<Bpp>(row, above, size, bpp); return true;
        default: return false;
    }
}

// The first row of an image, where PNG reads the row above as zeros: Up
// adds nothing, Average adds half the left neighbour and Paeth predicts
// the left neighbour, as Sub does.
bool unfilter_first_row(uint8_t type, uint8_t* row, size_t size, size_t bpp) {
    switch (type) {
        case None:
        case Up: return true;
        case Sub:
        case Paeth: unsub<0>(row, size, bpp); return true;
        case Average:
            for (size_t i = bpp; i < size; ++i) row[i] = uint8_t(row[i] + (row[i - bpp] >> 1));
            return true;
        default: return false;
    }
}

}  // namespace

bool unfilter_png_row(uint8_t* row, const uint8_t* above, size_t size, size_t bpp) {
    assert(bpp >= 1 && size >= bpp);
    const uint8_t type = row[0];
    uint8_t* bytes = row + 1;
    if (!above) return unfilter_first_row(type, bytes, size, bpp);
    switch (bpp) {
        case 1: return unfilter<1>(type, bytes, above, size, bpp);
        case 2: return unfilter<2>(type, bytes, above, size, bpp);
        case 3: return unfilter<3>(type, bytes, above, size, bpp);
        case 4: return unfilter<4>(type, bytes, above, size, bpp);
        case 6: return unfilter<6>(type, bytes, above, size, bpp);
        case 8: return unfilter<8>(type, bytes, above, size, bpp);
        default: return unfilter<0>(type, bytes, above, size, bpp);
    }
}

void filter_png_row(const uint8_t* row, const uint8_t* above, size_t size, size_t bpp, uint8_t* out) {
    assert(bpp >= 1 && size >= bpp);
    // Each filter's cost is measured without storing its output and only
    // the cheapest is written: a read of the row per filter and one write
    // (storing all five and copying the best took 2.8x the time).
    // The first pixel's left neighbours are zero: its residuals take the
    // form `first`, the others `rest`, so the long loop has no branch.
    auto cost_from = [&](auto first, auto rest) {
        uint64_t head = 0;
        for (size_t i = 0; i < bpp; ++i) head += magnitude(first(i));
        return head + cost_of(size - bpp, [&](size_t k) { return rest(k + bpp); });
    };
    uint64_t costs[5];
    costs[None] = cost_of(size, [&](size_t i) { return row[i]; });
    costs[Sub] = cost_from([&](size_t i) { return row[i]; }, [&](size_t i) { return uint8_t(row[i] - row[i - bpp]); });
    int last = Sub;
    if (above) {
        last = Paeth;
        costs[Up] = cost_of(size, [&](size_t i) { return uint8_t(row[i] - above[i]); });
        costs[Average] = cost_from([&](size_t i) { return uint8_t(row[i] - (above[i] >> 1)); },
                                   [&](size_t i) { return uint8_t(row[i] - ((row[i - bpp] + above[i]) >> 1)); });
        costs[Paeth] = cost_from([&](size_t i) { return uint8_t(row[i] - above[i]); },
                                 [&](size_t i) {
                                     return uint8_t(row[i] - paeth_predictor(row[i - bpp], above[i], above[i - bpp]));
                                 });
    }
    int best = None;
    for (int f = Sub; f <= last; ++f)
        if (costs[f] < costs[best]) best = f;
    out[0] = uint8_t(best);
    uint8_t* filtered = out + 1;
    switch (best) {
        case None: std::memcpy(filtered, row, size); break;
        case Sub: sub(row, size, bpp, filtered); break;
        case Up: up(row, above, size, filtered); break;
        case Average: average(row, above, size, bpp, filtered); break;
        case Paeth: paeth(row, above, size, bpp, filtered); break;
    }
}

}  // namespace meshtex::io
