// Images by rows (image_rows.h).
#include <meshtex/image_rows.h>

#include <algorithm>
#include <cstring>

namespace meshtex {

ImageRows rows_of(const Image& image) {
    ImageRows rows{image.width, image.height, image.channels, {}};
    rows.rows = [&image](size_t first, size_t, float*) {
        return image.pixels.data() + first * size_t(image.width) * size_t(image.channels);
    };
    return rows;
}

Image to_image(const ImageRows& rows) {
    Image image(rows.width, rows.height, rows.channels, Image::Unfilled{});
    const size_t values = rows.row_values();
    parallel_for(size_t(rows.height), 16, [&](size_t begin, size_t end) {
        float* out = image.pixels.data() + begin * values;
        const float* in = rows.rows(begin, end - begin, out);
        if (in != out) std::memcpy(out, in, (end - begin) * values * sizeof(float));
    });
    return image;
}

}  // namespace meshtex
