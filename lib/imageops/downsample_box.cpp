// Box-filter resolve of a supersampled frame: each output pixel is the mean
// of its factor x factor samples, summed row by row in a fixed order, so the
// result is the same for any thread count.
#include <meshtex/imageops.h>

#include <cassert>

namespace meshtex::imageops {

Image downsample_box(const Image& image, int factor) {
    assert(factor >= 1 && image.width % factor == 0 && image.height % factor == 0);
    const int w = image.width / factor, h = image.height / factor, c = image.channels;
    Image out(w, h, c, Image::Unfilled{});
    const float scale = 1.0f / float(factor * factor);
    parallel_for(size_t(h), 16, [&](size_t begin, size_t end) {
        std::vector<float> sum(size_t(w) * size_t(c));
        for (size_t y = begin; y < end; ++y) {
            std::fill(sum.begin(), sum.end(), 0.0f);
            for (int sy = 0; sy < factor; ++sy) {
                const float* row = &image.pixels[(size_t(y) * size_t(factor) + size_t(sy)) * size_t(image.width) * size_t(c)];
                for (int x = 0; x < w; ++x)
                    for (int sx = 0; sx < factor; ++sx)
                        for (int k = 0; k < c; ++k)
                            sum[size_t(x) * size_t(c) + size_t(k)] += row[(size_t(x) * size_t(factor) + size_t(sx)) * size_t(c) + size_t(k)];
            }
            for (size_t i = 0; i < sum.size(); ++i) out.pixels[size_t(y) * sum.size() + i] = sum[i] * scale;
        }
    });
    return out;
}

}  // namespace meshtex::imageops
