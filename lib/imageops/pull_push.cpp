// Pull-push hole filling (Gortler et al., "The Lumigraph", SIGGRAPH 1996;
// MeshLab's pushpull.h): the fill for texels beyond the shaded gutters, so
// no texel is left empty and the far mip levels never average in black.
// Written here because no library of ours offers it (OpenImageIO's
// fillholes_pushpull needs an alpha channel and an ImageBuf, which stay
// inside io).
#include <meshtex/imageops.h>

#include <algorithm>
#include <cmath>

namespace meshtex::imageops {

namespace {

struct Level {
    int width = 0, height = 0, channels = 0;
    std::vector<float> value;    // premultiplied by weight until normalised
    std::vector<float> weight;   // in [0, 1]
};

// Each coarse texel is the weight-normalised mean of its (up to) 2 x 2
// children, with weight min(1, sum of theirs).
Level pull(const Level& fine) {
    Level coarse{(fine.width + 1) / 2, (fine.height + 1) / 2, fine.channels, {}, {}};
    const int c = fine.channels;
    coarse.value.assign(size_t(coarse.width) * size_t(coarse.height) * size_t(c), 0.0f);
    coarse.weight.assign(size_t(coarse.width) * size_t(coarse.height), 0.0f);
    for (int y = 0; y < coarse.height; ++y)
        for (int x = 0; x < coarse.width; ++x) {
            const size_t out = size_t(y) * size_t(coarse.width) + size_t(x);
            float total = 0;
            for (int dy = 0; dy < 2; ++dy)
                for (int dx = 0; dx < 2; ++dx) {
                    const int fx = 2 * x + dx, fy = 2 * y + dy;
                    if (fx >= fine.width || fy >= fine.height) continue;
                    const size_t in = size_t(fy) * size_t(fine.width) + size_t(fx);
                    const float w = fine.weight[in];
                    total += w;
                    for (int k = 0; k < c; ++k) coarse.value[out * size_t(c) + size_t(k)] += w * fine.value[in * size_t(c) + size_t(k)];
                }
            if (total > 0)
                for (int k = 0; k < c; ++k) coarse.value[out * size_t(c) + size_t(k)] /= total;
            coarse.weight[out] = std::min(1.0f, total);
        }
    return coarse;
}

// Blends each fine texel towards the bilinear value of the (already full)
// coarse level by its missing weight.
void push(Level& fine, const Level& coarse) {
    const int c = fine.channels;
    for (int y = 0; y < fine.height; ++y)
        for (int x = 0; x < fine.width; ++x) {
            const size_t at = size_t(y) * size_t(fine.width) + size_t(x);
            const float w = fine.weight[at];
            if (w >= 1) continue;
            // Fine centre (x + 0.5) / 2 in coarse texels, minus 0.5 for the bilinear grid.
            const double cx = (x + 0.5) / 2 - 0.5, cy = (y + 0.5) / 2 - 0.5;
            const int x0 = int(std::floor(cx)), y0 = int(std::floor(cy));
            const double fx = cx - x0, fy = cy - y0;
            for (int k = 0; k < c; ++k) {
                double sum = 0;
                for (int j = 0; j < 2; ++j)
                    for (int i = 0; i < 2; ++i) {
                        const int sx = std::clamp(x0 + i, 0, coarse.width - 1), sy = std::clamp(y0 + j, 0, coarse.height - 1);
                        const double weight = (i ? fx : 1 - fx) * (j ? fy : 1 - fy);
                        sum += weight * coarse.value[(size_t(sy) * size_t(coarse.width) + size_t(sx)) * size_t(c) + size_t(k)];
                    }
                float& v = fine.value[at * size_t(c) + size_t(k)];
                v = float(w * v + (1 - w) * sum);
            }
            fine.weight[at] = 1;
        }
}

}  // namespace

void pull_push(Image& image, const std::vector<uint8_t>& filled) {
    if (image.empty()) return;
    std::vector<Level> levels(1);
    levels[0] = {image.width, image.height, image.channels, {image.pixels.begin(), image.pixels.end()}, {}};
    levels[0].weight.resize(filled.size());
    bool any = false;
    for (size_t t = 0; t < filled.size(); ++t) levels[0].weight[t] = filled[t] ? 1.0f : 0.0f, any |= filled[t] != 0;
    if (!any) return;   // nothing to spread: the image stays as it is
    while (levels.back().width > 1 || levels.back().height > 1) levels.push_back(pull(levels.back()));
    for (size_t l = levels.size() - 1; l-- > 0;) push(levels[l], levels[l + 1]);
    std::copy(levels[0].value.begin(), levels[0].value.end(), image.pixels.begin());
}

}  // namespace meshtex::imageops
