// A rectangle of an image, copied out row by row.
#include <meshtex/imageops.h>

#include <cassert>
#include <cstring>

namespace meshtex::imageops {

Image crop(const Image& image, int x, int y, int width, int height) {
    assert(x >= 0 && y >= 0 && width >= 0 && height >= 0 && x + width <= image.width && y + height <= image.height);
    Image out(width, height, image.channels, Image::Unfilled{});
    const size_t c = size_t(image.channels), part = size_t(width) * c;
    for (int row = 0; row < height; ++row)
        std::memcpy(&out.pixels[size_t(row) * part], &image.pixels[(size_t(y + row) * size_t(image.width) + size_t(x)) * c],
                    part * sizeof(float));
    return out;
}

}  // namespace meshtex::imageops
