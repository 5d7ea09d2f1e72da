// Mip pyramids by exact area averaging (a polyphase box). In an axis of n
// texels reduced to m = max(1, floor(n / 2)), output texel k covers input
// [k n / m, (k + 1) n / m); in units of 1/m that is the integer interval
// [k n, (k + 1) n), and input texel i is [i m, (i + 1) m), so each weight is
// an exact integer overlap divided by n. Even n gives (1/2, 1/2); odd
// n = 2m + 1 gives the 3-tap ((m - k), m, (k + 1)) / n of NVIDIA's
// "Non-Power-of-Two Mipmapping" whitepaper; n = 1 gives the identity. Every
// input texel's weights sum to m / n, which is why the mean is preserved.
#include <meshtex/imageops.h>
#include <meshtex/texture.h>

#include <cassert>

namespace meshtex::texture {

namespace {

struct AxisTaps {
    int first = 0, count = 0;
    double weight[3] = {0, 0, 0};
};

std::vector<AxisTaps> axis_taps(int n, int m) {
    std::vector<AxisTaps> taps(m);
    for (int k = 0; k < m; ++k) {
        long long begin = (long long)k * n, end = (long long)(k + 1) * n;   // in units of 1/m
        AxisTaps& t = taps[k];
        t.first = int(begin / m);
        for (long long i = t.first; i * m < end; ++i) {
            long long overlap = std::min(end, (i + 1) * m) - std::max(begin, i * m);
            assert(t.count < 3 && overlap > 0);
            t.weight[t.count++] = double(overlap) / n;
        }
    }
    return taps;
}

Image downsample(const Image& in) {
    int w = std::max(1, in.width / 2), h = std::max(1, in.height / 2), channels = in.channels;
    Image out(w, h, channels, Image::Unfilled{});
    std::vector<AxisTaps> tx = axis_taps(in.width, w), ty = axis_taps(in.height, h);
    size_t grain = std::max<size_t>(1, (1 << 14) / size_t(w));
    parallel_for(size_t(h), grain, [&](size_t row_begin, size_t row_end) {
        double sum[16];
        std::vector<double> wide(channels > 16 ? channels : 0);
        double* acc = channels > 16 ? wide.data() : sum;
        for (size_t y = row_begin; y < row_end; ++y) {
            const AxisTaps& ay = ty[y];
            for (int x = 0; x < w; ++x) {
                const AxisTaps& ax = tx[x];
                std::fill(acc, acc + channels, 0.0);
                for (int b = 0; b < ay.count; ++b)
                    for (int a = 0; a < ax.count; ++a) {
                        double weight = ay.weight[b] * ax.weight[a];
                        const float* texel = &in.pixels[(size_t(ay.first + b) * in.width + ax.first + a) * channels];
                        for (int c = 0; c < channels; ++c) acc[c] += weight * texel[c];
                    }
                float* o = &out.pixels[(y * size_t(w) + x) * channels];
                for (int c = 0; c < channels; ++c) o[c] = float(acc[c]);
            }
        }
    });
    return out;
}

Image linear_copy(const Image& image, const MipOptions& options) {
    Image out = image;
    if (!options.srgb) return out;
    int colour = options.colour_channels >= 0 ? options.colour_channels : image.channels >= 3 ? 3 : 1;
    assert(colour <= image.channels);
    size_t texels = size_t(image.width) * image.height;
    parallel_for(texels, 1 << 14, [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i)
            for (int c = 0; c < colour; ++c) {
                float& v = out.pixels[i * image.channels + c];
                v = imageops::srgb_to_linear(v);
            }
    });
    return out;
}

}  // namespace

int mip_level_count(int width, int height) {
    assert(width > 0 && height > 0);
    int n = std::max(width, height), levels = 1;
    while (n > 1) n /= 2, ++levels;
    return levels;
}

MipMap build_mipmap(const Image& image, const MipOptions& options) {
    assert(!image.empty());
    MipMap map;
    map.levels.reserve(mip_level_count(image.width, image.height));
    map.levels.push_back(linear_copy(image, options));
    while (map.levels.back().width > 1 || map.levels.back().height > 1)
        map.levels.push_back(downsample(map.levels.back()));
    return map;
}

}  // namespace meshtex::texture
