// The picture of where two images differ, for meshtex-diff -o; the
// statistics of the difference are diff::compare_images (lib/check).
#include <meshtex/imageops.h>

#include <algorithm>
#include <cmath>

namespace meshtex::imageops {

Image difference_image(const Image& a, const Image& b, double scale) {
    Image out(a.width, a.height, a.channels);
    for (size_t i = 0; i < out.pixels.size() && i < b.pixels.size(); ++i)
        out.pixels[i] = float(std::clamp(std::abs(double(a.pixels[i]) - b.pixels[i]) * scale, 0.0, 1.0));
    return out;
}

}  // namespace meshtex::imageops
