// Point sampling with nearest, bilinear and bicubic (Keys a = -0.5)
// filters. Positions are converted to continuous texel coordinates, in
// which texel i's centre is at x = i (docs/architecture.md).
#include <meshtex/texture.h>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace meshtex::texture {

int wrap_index(double i, int n, Wrap wrap) {
    assert(n > 0 && std::isfinite(i));
    double size = n, k = i;
    switch (wrap) {
        case Wrap::Repeat: k = i - size * std::floor(i / size); break;
        case Wrap::Clamp: break;
        case Wrap::Mirror:
            k = i - 2 * size * std::floor(i / (2 * size));   // in [0, 2n)
            if (k >= size) k = 2 * size - 1 - k;
            break;
    }
    // Beyond 2^53 the remainders above lose their exactness; the clamp keeps
    // such indices in range (their texel is arbitrary anyway).
    return int(std::clamp(k, 0.0, size - 1));
}

// Continuous texel coordinate of `t` (u, or 1 - v) in an axis of n texels.
// u = (i + 0.5) / n is rarely exact in binary, so a coordinate within a
// few ulps of a texel centre is snapped onto it: the centres then return
// their texel exactly, and the change elsewhere is below 1e-12 texel.
static double texel_coordinate(double t, int n) {
    double x = t * n - 0.5;
    double centre = std::round(x);
    return std::abs(x - centre) <= 1e-12 * std::max(1.0, std::abs(x)) ? centre : x;
}

static double texel(const Image& image, double i, double j, int channel, Wrap wrap) {
    return image.at(wrap_index(i, image.width, wrap), wrap_index(j, image.height, wrap), channel);
}

// Keys' cubic convolution weights for the taps at -1, 0, 1, 2 around a
// point a fraction t in [0, 1) past tap 0, with a = -0.5 (Keys 1981, eq. 15).
static void keys_weights(double t, double w[4]) {
    double t2 = t * t, t3 = t2 * t;
    w[0] = 0.5 * (-t3 + 2 * t2 - t);
    w[1] = 0.5 * (3 * t3 - 5 * t2 + 2);
    w[2] = 0.5 * (-3 * t3 + 4 * t2 + t);
    w[3] = 0.5 * (t3 - t2);
}

static double bilinear(const Image& image, double x, double y, int channel, Wrap wrap) {
    double i = std::floor(x), j = std::floor(y);
    double s = x - i, t = y - j;
    double top = texel(image, i, j, channel, wrap) * (1 - s) + texel(image, i + 1, j, channel, wrap) * s;
    if (t == 0) return top;
    double bottom = texel(image, i, j + 1, channel, wrap) * (1 - s) + texel(image, i + 1, j + 1, channel, wrap) * s;
    return top * (1 - t) + bottom * t;
}

static double bicubic(const Image& image, double x, double y, int channel, Wrap wrap) {
    double i = std::floor(x), j = std::floor(y);
    double wx[4], wy[4];
    keys_weights(x - i, wx);
    keys_weights(y - j, wy);
    double sum = 0;
    for (int b = 0; b < 4; ++b) {
        if (wy[b] == 0) continue;
        double row = 0;
        for (int a = 0; a < 4; ++a)
            if (wx[a] != 0) row += wx[a] * texel(image, i + a - 1, j + b - 1, channel, wrap);
        sum += wy[b] * row;
    }
    return sum;
}

double sample(const Image& image, Vec2 uv, int channel, const Sampler& sampler) {
    assert(!image.empty() && channel >= 0 && channel < image.channels);
    assert(std::isfinite(uv.x) && std::isfinite(uv.y));
    // Rows count from the top, v from the bottom.
    double x = texel_coordinate(uv.x, image.width), y = texel_coordinate(1 - uv.y, image.height);
    switch (sampler.filter) {
        case Filter::Nearest: return texel(image, std::floor(x + 0.5), std::floor(y + 0.5), channel, sampler.wrap);
        case Filter::Bilinear: return bilinear(image, x, y, channel, sampler.wrap);
        case Filter::Bicubic: return bicubic(image, x, y, channel, sampler.wrap);
    }
    return 0;
}

}  // namespace meshtex::texture
