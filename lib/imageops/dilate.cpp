// Gutter padding by repeated one-ring dilation (Blender's EXTEND margin):
// each pass reads only the previous pass's values, so the result does not
// depend on the order texels are visited.
#include <meshtex/imageops.h>

#include <vector>

namespace meshtex::imageops {

void dilate(Image& image, std::vector<uint8_t>& filled, int texels) {
    const int w = image.width, h = image.height, c = image.channels;
    std::vector<size_t> grow;
    std::vector<float> sums(static_cast<size_t>(c));
    for (int pass = 0; pass < texels; ++pass) {
        grow.clear();
        std::vector<float> values;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                size_t index = size_t(y) * size_t(w) + size_t(x);
                if (filled[index]) continue;
                int count = 0;
                std::fill(sums.begin(), sums.end(), 0.0f);
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        int nx = x + dx, ny = y + dy;
                        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                        size_t n = size_t(ny) * size_t(w) + size_t(nx);
                        if (!filled[n]) continue;
                        ++count;
                        for (int k = 0; k < c; ++k) sums[size_t(k)] += image.pixels[n * size_t(c) + size_t(k)];
                    }
                if (count == 0) continue;
                grow.push_back(index);
                for (int k = 0; k < c; ++k) values.push_back(sums[size_t(k)] / float(count));
            }
        if (grow.empty()) return;
        for (size_t i = 0; i < grow.size(); ++i) {
            filled[grow[i]] = 1;
            std::copy_n(&values[i * size_t(c)], c, &image.pixels[grow[i] * size_t(c)]);
        }
    }
}

}  // namespace meshtex::imageops
