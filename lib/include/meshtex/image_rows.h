// An image handed over a band of rows at a time, for a consumer that never
// needs it whole: the PNG encoder asks for each band's rows as it deflates
// them, so a producer that computes rows on demand (meshtex-normalmap's
// image mode) never holds, nor faults in, the whole float image. Part of
// the core module.
#pragma once

#include <meshtex/core.h>

#include <cstddef>
#include <functional>

namespace meshtex {

struct ImageRows {
    int width = 0, height = 0, channels = 0;
    // Rows [first, first + count), count * width * channels floats: written
    // into `scratch` (room for exactly that many) or held elsewhere; returns
    // where they are. Called from several threads at once for disjoint rows;
    // the values must not depend on how the rows are split.
    std::function<const float*(size_t first, size_t count, float* scratch)> rows;

    size_t row_values() const { return size_t(width) * size_t(channels); }
};

// A view of `image`'s rows, copying nothing; `image` must outlive it.
ImageRows rows_of(const Image& image);

// Every row of `rows` in one image, produced on all cores in bands of a
// fixed size.
Image to_image(const ImageRows& rows);

}  // namespace meshtex
