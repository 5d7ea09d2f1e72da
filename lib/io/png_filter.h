// PNG row filtering (PNG specification, section 9): the filter of each row
// chosen by the minimum sum of absolute differences, libpng's heuristic,
// which depends on the row and the one above only, so a band of rows
// filters the same wherever the bands are cut. Internal to the io module.
#pragma once

#include <cstddef>
#include <cstdint>

namespace meshtex::io {

// Filters one row of `size` bytes into `out` (size + 1 bytes: the filter
// type, then the filtered bytes). `above` is the unfiltered row above, all
// zeros for the first row, or null for a row that must decode without the
// one above (the first row of an independent band: None or Sub only);
// `bpp` the bytes of one pixel (at least 1). Cost: a read of the row for
// each of the five filters and one write of the chosen one.
void filter_png_row(const uint8_t* row, const uint8_t* above, size_t size, size_t bpp, uint8_t* out);

// Reverses the filter of one row in place: `row` holds the filter type and
// then `size` filtered bytes, which become the unfiltered bytes (from
// row + 1). `above` is the unfiltered row above (size bytes), or null for
// the image's first row, where PNG reads the row above as zeros. Returns
// false for a filter type outside 0-4.
bool unfilter_png_row(uint8_t* row, const uint8_t* above, size_t size, size_t bpp);

}  // namespace meshtex::io
