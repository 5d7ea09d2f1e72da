// Internal: how much a sampled height field can vary under one facet, for
// the error estimate of displace's tolerance: the range of heights and the
// largest second difference over the texels a UV rectangle reads, from a
// pyramid of block minima and maxima (O(1) per query, four blocks).
#pragma once

#include <meshtex/core.h>
#include <meshtex/texture.h>

#include <utility>
#include <vector>

namespace meshtex::displace {

class HeightVariation {
public:
    // Precondition: the image is not empty and has `channel`.
    HeightVariation(const Image& image, int channel, const texture::Sampler& sampler);

    struct Bounds {
        double low = 0, high = 0;   // range of the texel heights
        // Largest max(|h(i+1,j) - 2h(i,j) + h(i-1,j)|, |h(i,j+1) - 2h(i,j) + h(i,j-1)|)
        // + |h(i+1,j+1) - h(i+1,j) - h(i,j+1) + h(i,j)|: a bound on the norm of
        // the field's second derivative, per texel squared (the slope jump
        // at a texel centre, for the bilinear reconstruction's kinks).
        double curvature = 0;
    };

    // Over every texel the sampler reads for points with u in [u0, u1] and v
    // in [v0, v1] (any finite values; wrapped as the sampler wraps).
    // Conservative: it may include some texels more.
    Bounds over(double u0, double u1, double v0, double v1) const;

    int width() const { return width_; }
    int height() const { return height_; }

private:
    struct Level {
        int width = 0, height = 0;   // in blocks
        std::vector<float> low, high, curvature;
    };
    void add_block(const Level& level, int bx, int by, Bounds& bounds) const;
    std::vector<std::pair<long long, long long>> pieces(double first, double last, int n) const;

    int width_ = 0, height_ = 0;
    int margin_ = 1;               // texels the filter reads beyond the nearest
    texture::Wrap wrap_;
    std::vector<Level> levels_;    // levels_[k]: blocks of 2^(k+1) texels square
};

}  // namespace meshtex::displace
