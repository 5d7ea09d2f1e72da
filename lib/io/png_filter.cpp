// PNG row filters and the choice among them (png_filter.h). The loops are
// branch-free so the compiler vectorises them.
#include "png_filter.h"

#include <cassert>
#include <cstdlib>
#include <cstring>

namespace meshtex::io {

namespace {

enum Filter : uint8_t { None = 0, Sub = 1, Up = 2, Average = 3, Paeth = 4 };

// Sum of the filtered bytes read as signed: small when the filter predicts
// well.
uint64_t cost(const uint8_t* out, size_t size) {
    uint64_t sum = 0;
    for (size_t i = 0; i < size; ++i) sum += uint64_t(std::abs(int(int8_t(out[i]))));
    return sum;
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

// The predictor of section 9.4: whichever of left, above and upper left is
// closest to left + above - upper left, ties in that order.
inline uint8_t paeth_predictor(int a, int b, int c) {
    const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
    const int ab = pb < pa ? b : a;
    const int pab = pb < pa ? pb : pa;
    return uint8_t(pc < pab ? c : ab);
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

void filter_png_row(const uint8_t* row, const uint8_t* above, size_t size, size_t bpp, uint8_t* out,
                    std::vector<uint8_t>& scratch) {
    assert(bpp >= 1 && size >= bpp);
    scratch.resize(4 * size);
    uint8_t* candidates[5] = {const_cast<uint8_t*>(row), scratch.data(), scratch.data() + size,
                              scratch.data() + 2 * size, scratch.data() + 3 * size};
    sub(row, size, bpp, candidates[Sub]);
    const int last = above ? Paeth : Sub;
    if (above) {
        up(row, above, size, candidates[Up]);
        average(row, above, size, bpp, candidates[Average]);
        paeth(row, above, size, bpp, candidates[Paeth]);
    }
    int best = None;
    uint64_t best_cost = cost(row, size);
    for (int f = Sub; f <= last; ++f)
        if (uint64_t c = cost(candidates[f], size); c < best_cost) best = f, best_cost = c;
    out[0] = uint8_t(best);
    std::memcpy(out + 1, candidates[best], size);
}

}  // namespace meshtex::io
