// Image statistics for meshtex-diff, in double, in row order (so the first
// largest difference is the one reported).
#include <meshtex/diff.h>

#include <fmt/format.h>

#include <cmath>

namespace meshtex::diff {

ImageDifference compare_images(const Image& a, const Image& b, double threshold, const std::string& name_a,
                               const std::string& name_b) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels)
        throw Error(ExitStatus::InvalidInput, name_b,
                    fmt::format("{} x {} with {} channels, but {} is {} x {} with {}", b.width, b.height, b.channels,
                                name_a, a.width, a.height, a.channels));
    ImageDifference d;
    double sum = 0, squares = 0;
    const int c = a.channels;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            bool over = false;
            for (int k = 0; k < c; ++k) {
                double va = a.at(x, y, k), vb = b.at(x, y, k);
                if (!std::isfinite(va) || !std::isfinite(vb))
                    throw Error(ExitStatus::InvalidInput, std::isfinite(va) ? name_b : name_a,
                                "a texel is not a finite number", fmt::format("texel ({}, {}) channel {}", x, y, k));
                double e = std::abs(va - vb);
                sum += e;
                squares += e * e;
                over |= e > threshold;
                if (e > d.max) d.max = e, d.max_x = x, d.max_y = y, d.max_channel = k;
            }
            d.over_threshold += over;
        }
    double count = double(a.width) * a.height * c;
    if (count > 0) {
        d.mean = sum / count;
        d.rms = std::sqrt(squares / count);
        d.percent_over = 100.0 * double(d.over_threshold) / (double(a.width) * a.height);
    }
    d.psnr = d.rms > 0 ? 10 * std::log10(1 / (d.rms * d.rms)) : HUGE_VAL;
    return d;
}

}  // namespace meshtex::diff
