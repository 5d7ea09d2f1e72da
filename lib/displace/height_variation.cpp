// The block pyramid behind HeightVariation. Its finest level has blocks of
// 2 x 2 texels, which keeps it to a third of the image's size in floats; a
// facet inside one texel is charged its block's variation, which is only
// conservative.
#include "height_variation.h"

#include <algorithm>
#include <cmath>

namespace meshtex::displace {

HeightVariation::HeightVariation(const Image& image, int channel, const texture::Sampler& sampler)
    : width_(image.width), height_(image.height), wrap_(sampler.wrap) {
    margin_ = sampler.filter == texture::Filter::Bicubic ? 2 : 1;
    auto h = [&](int i, int j) {
        return double(image.at(texture::wrap_index(i, width_, wrap_), texture::wrap_index(j, height_, wrap_), channel));
    };
    Level level;
    level.width = (width_ + 1) / 2;
    level.height = (height_ + 1) / 2;
    size_t blocks = size_t(level.width) * size_t(level.height);
    level.low.assign(blocks, HUGE_VALF);
    level.high.assign(blocks, -HUGE_VALF);
    level.curvature.assign(blocks, 0.0f);
    for (int j = 0; j < height_; ++j)
        for (int i = 0; i < width_; ++i) {
            double centre = h(i, j);
            // The spectral norm of a symmetric 2 x 2 matrix is at most its
            // largest diagonal entry plus its off-diagonal one.
            double curvature = std::max(std::abs(h(i + 1, j) - 2 * centre + h(i - 1, j)),
                                        std::abs(h(i, j + 1) - 2 * centre + h(i, j - 1))) +
                               std::abs(h(i + 1, j + 1) - h(i + 1, j) - h(i, j + 1) + centre);
            size_t b = size_t(j / 2) * size_t(level.width) + size_t(i / 2);
            level.low[b] = std::min(level.low[b], float(centre));
            level.high[b] = std::max(level.high[b], float(centre));
            // Rounded up, so the float never understates the bound.
            level.curvature[b] = std::max(level.curvature[b], std::nextafter(float(curvature), HUGE_VALF));
        }
    levels_.push_back(std::move(level));
    while (levels_.back().width > 1 || levels_.back().height > 1) {
        const Level& fine = levels_.back();
        Level coarse;
        coarse.width = (fine.width + 1) / 2;
        coarse.height = (fine.height + 1) / 2;
        size_t count = size_t(coarse.width) * size_t(coarse.height);
        coarse.low.assign(count, HUGE_VALF);
        coarse.high.assign(count, -HUGE_VALF);
        coarse.curvature.assign(count, 0.0f);
        for (int j = 0; j < fine.height; ++j)
            for (int i = 0; i < fine.width; ++i) {
                size_t from = size_t(j) * size_t(fine.width) + size_t(i);
                size_t to = size_t(j / 2) * size_t(coarse.width) + size_t(i / 2);
                coarse.low[to] = std::min(coarse.low[to], fine.low[from]);
                coarse.high[to] = std::max(coarse.high[to], fine.high[from]);
                coarse.curvature[to] = std::max(coarse.curvature[to], fine.curvature[from]);
            }
        levels_.push_back(std::move(coarse));
    }
}

// The texel index ranges [first, last] stands for in an axis of n texels,
// as at most two in-range pieces.
std::vector<std::pair<long long, long long>> HeightVariation::pieces(double first, double last, int n) const {
    if (!(last - first + 1 < n)) return {{0, n - 1}};
    switch (wrap_) {
    case texture::Wrap::Clamp: {
        auto clamp = [n](double i) { return (long long)std::clamp(i, 0.0, double(n - 1)); };
        return {{clamp(first), clamp(last)}};
    }
    case texture::Wrap::Repeat: {
        long long a = (long long)(first - n * std::floor(first / n));
        long long b = a + (long long)(last - first);
        if (b < n) return {{a, b}};
        return {{a, n - 1}, {0, b - n}};
    }
    case texture::Wrap::Mirror:
        break;
    }
    if (first >= 0 && last < n) return {{(long long)first, (long long)last}};
    return {{0, n - 1}};   // a reflected range: the whole axis is conservative
}

void HeightVariation::add_block(const Level& level, int bx, int by, Bounds& bounds) const {
    size_t b = size_t(by) * size_t(level.width) + size_t(bx);
    bounds.low = std::min(bounds.low, double(level.low[b]));
    bounds.high = std::max(bounds.high, double(level.high[b]));
    bounds.curvature = std::max(bounds.curvature, double(level.curvature[b]));
}

HeightVariation::Bounds HeightVariation::over(double u0, double u1, double v0, double v1) const {
    // Texel (i, j) has its centre at u = (i + 0.5) / W, v = 1 - (j + 0.5) / H.
    double x0 = std::floor(u0 * width_ - 0.5) - margin_, x1 = std::ceil(u1 * width_ - 0.5) + margin_;
    double y0 = std::floor((1 - v1) * height_ - 0.5) - margin_, y1 = std::ceil((1 - v0) * height_ - 0.5) + margin_;
    Bounds bounds{HUGE_VAL, -HUGE_VAL, 0};
    for (auto [i0, i1] : pieces(x0, x1, width_))
        for (auto [j0, j1] : pieces(y0, y1, height_)) {
            // The coarsest level whose blocks (2^(k+1) texels) are at least
            // the piece's extent, so it spans at most 2 x 2 of them.
            long long extent = std::max(i1 - i0, j1 - j0) + 1;
            size_t k = 0;
            while (k + 1 < levels_.size() && (2LL << k) < extent) ++k;
            const Level& level = levels_[k];
            int size = 2 << k;
            for (long long by = j0 / size; by <= j1 / size && by < level.height; ++by)
                for (long long bx = i0 / size; bx <= i1 / size && bx < level.width; ++bx)
                    add_block(level, int(bx), int(by), bounds);
        }
    return bounds;
}

}  // namespace meshtex::displace
