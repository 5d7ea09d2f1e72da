// Linear light to sRGB for 8-bit files, texel by texel (the transfer
// function is in srgb_transfer.cpp).
#include <meshtex/imageops.h>

namespace meshtex::imageops {

Image encode_srgb(const Image& linear) {
    Image out(linear.width, linear.height, linear.channels, Image::Unfilled{});
    const size_t row = size_t(linear.width) * size_t(linear.channels);
    parallel_for(size_t(linear.height), 16, [&](size_t begin, size_t end) {
        for (size_t i = begin * row; i < end * row; ++i) out.pixels[i] = linear_to_srgb(linear.pixels[i]);
    });
    return out;
}

}  // namespace meshtex::imageops
