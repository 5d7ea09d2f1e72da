// PNG row filtering (PNG specification, section 9): the filter of each row
// chosen by the minimum sum of absolute differences, libpng's heuristic,
// which depends on the row and the one above only, so a band of rows
// filters the same wherever the bands are cut. Internal to the io module.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace meshtex::io {

// Filters one row of `size` bytes into `out` (size + 1 bytes: the filter
// type, then the filtered bytes). `above` is the unfiltered row above, all
// zeros for the first row; `bpp` the bytes of one pixel (at least 1).
// `scratch` is resized as needed and may be reused across calls. Cost: the
// five filters computed once each over the row.
void filter_png_row(const uint8_t* row, const uint8_t* above, size_t size, size_t bpp, uint8_t* out,
                    std::vector<uint8_t>& scratch);

}  // namespace meshtex::io
