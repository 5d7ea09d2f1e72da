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

}  // namespace

void filter_png_row(const uint8_t* row, const uint8_t* above, size_t size, size_t bpp, uint8_t* out,
                    std::vector<uint8_t>& scratch) {
    assert(bpp >= 1 && size >= bpp);
    scratch.resize(4 * size);
    uint8_t* candidates[5] = {const_cast<uint8_t*>(row), scratch.data(), scratch.data() + size,
                              scratch.data() + 2 * size, scratch.data() + 3 * size};
    sub(row, size, bpp, candidates[Sub]);
    up(row, above, size, candidates[Up]);
    average(row, above, size, bpp, candidates[Average]);
    paeth(row, above, size, bpp, candidates[Paeth]);
    int best = None;
    uint64_t best_cost = cost(row, size);
    for (int f = Sub; f <= Paeth; ++f)
        if (uint64_t c = cost(candidates[f], size); c < best_cost) best = f, best_cost = c;
    out[0] = uint8_t(best);
    std::memcpy(out + 1, candidates[best], size);
}

}  // namespace meshtex::io
