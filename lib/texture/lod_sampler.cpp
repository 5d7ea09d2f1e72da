// Level-of-detail sampling of a mip pyramid from analytic derivatives, per
// Vulkan's textures.adoc: scale factors rho_x, rho_y from the derivatives in
// level-0 texels, lambda = log2(rho_max) (isotropic) or log2(rho_max / eta)
// with N = ceil(eta) probes (anisotropic), clamping, and trilinear blending
// of floor(lambda) and the next level. Texel coordinates follow the
// convention of docs/architecture.md (Vulkan's i0 = floor(u W - 0.5)). Texel positions
// are computed in double so that large UVs keep sub-texel precision;
// weights and sums are float.
#include <meshtex/texture.h>

#include <cassert>
#include <cmath>
#include <cstdint>

namespace meshtex::texture {

namespace {

int wrap_texel(int64_t i, int n, Wrap wrap) {
    switch (wrap) {
        case Wrap::Repeat: {
            int64_t r = i % n;
            return int(r < 0 ? r + n : r);
        }
        case Wrap::Clamp: return int(i < 0 ? 0 : i >= n ? n - 1 : i);
        case Wrap::Mirror: {
            int64_t period = 2 * int64_t(n), r = i % period;
            if (r < 0) r += period;
            return int(r >= n ? period - 1 - r : r);
        }
    }
    return 0;
}

// A double floored into int64 range (beyond +-2^62 no texel is meaningful).
int64_t floor_index(double x) { return int64_t(std::clamp(std::floor(x), -0x1p62, 0x1p62)); }

struct AxisTaps {
    int i0, i1;
    float f;   // weight of i1
};

AxisTaps axis_taps(double x, int n, Wrap wrap) {
    int64_t i = floor_index(x);
    float f = float(x - std::floor(x));
    if (i >= 0 && i + 1 < n) return {int(i), int(i + 1), f};
    return {wrap_texel(i, n, wrap), wrap_texel(i + 1, n, wrap), f};
}

// out += weight * bilinear(level, uv). C is the channel count, 0 when only
// known at run time.
template <int C>
void add_bilinear(const Image& level, Vec2 uv, Wrap wrap_u, Wrap wrap_v, float weight, float* out) {
    const int channels = C ? C : level.channels;
    AxisTaps ax = axis_taps(uv.x * level.width - 0.5, level.width, wrap_u);
    AxisTaps ay = axis_taps((1 - uv.y) * level.height - 0.5, level.height, wrap_v);
    const float* p = level.pixels.data();
    size_t row0 = size_t(ay.i0) * level.width, row1 = size_t(ay.i1) * level.width;
    const float* t00 = p + (row0 + ax.i0) * channels;
    const float* t10 = p + (row0 + ax.i1) * channels;
    const float* t01 = p + (row1 + ax.i0) * channels;
    const float* t11 = p + (row1 + ax.i1) * channels;
    float wy1 = ay.f * weight, wy0 = weight - wy1;
    float w00 = wy0 * (1 - ax.f), w10 = wy0 * ax.f, w01 = wy1 * (1 - ax.f), w11 = wy1 * ax.f;
    for (int c = 0; c < channels; ++c) out[c] += w00 * t00[c] + w10 * t10[c] + w01 * t01[c] + w11 * t11[c];
}

template <int C>
void add_trilinear(const MipMap& map, const LodSelection& lod, Vec2 uv, const SampleOptions& o, float weight,
                   float* out) {
    float w1 = weight * lod.blend;
    add_bilinear<C>(map.levels[lod.level0], uv, o.wrap_u, o.wrap_v, weight - w1, out);
    if (w1 != 0) add_bilinear<C>(map.levels[lod.level1], uv, o.wrap_u, o.wrap_v, w1, out);
}

template <int C>
void sample_with(const MipMap& map, Vec2 uv, const LodSelection& lod, const SampleOptions& o, float* out) {
    const int channels = C ? C : map.channels();
    const Image& base = map.levels[0];
    if (o.filter == MipFilter::Nearest) {
        // Vulkan: i = floor(u W), j = floor(v' H), v' counted from the top.
        int i = wrap_texel(floor_index(uv.x * base.width), base.width, o.wrap_u);
        int j = wrap_texel(floor_index((1 - uv.y) * base.height), base.height, o.wrap_v);
        const float* t = &base.pixels[(size_t(j) * base.width + i) * channels];
        for (int c = 0; c < channels; ++c) out[c] = t[c];
        return;
    }
    for (int c = 0; c < channels; ++c) out[c] = 0;
    switch (o.filter) {
        case MipFilter::Nearest: break;
        case MipFilter::Bilinear: add_bilinear<C>(base, uv, o.wrap_u, o.wrap_v, 1, out); break;
        case MipFilter::Trilinear: add_trilinear<C>(map, lod, uv, o, 1, out); break;
        case MipFilter::Anisotropic: {
            float weight = 1.0f / lod.probes;
            for (int k = 0; k < lod.probes; ++k) add_trilinear<C>(map, lod, probe_uv(lod, uv, k), o, weight, out);
            break;
        }
    }
}

}  // namespace

LodSelection select_lod(const MipMap& map, Vec2 duv_dx, Vec2 duv_dy, const SampleOptions& o) {
    assert(!map.empty());
    assert(std::isfinite(duv_dx.x) && std::isfinite(duv_dx.y) && std::isfinite(duv_dy.x) && std::isfinite(duv_dy.y));
    assert(o.max_anisotropy >= 1 && o.max_anisotropy <= 16);
    const Image& base = map.levels[0];
    LodSelection lod;
    float mux = float(duv_dx.x * base.width), mvx = float(duv_dx.y * base.height);
    float muy = float(duv_dy.x * base.width), mvy = float(duv_dy.y * base.height);
    lod.rho_x = std::sqrt(mux * mux + mvx * mvx);
    lod.rho_y = std::sqrt(muy * muy + mvy * mvy);
    bool x_major = lod.rho_x >= lod.rho_y;
    float rho_max = x_major ? lod.rho_x : lod.rho_y, rho_min = x_major ? lod.rho_y : lod.rho_x;
    lod.major_axis = x_major ? duv_dx : duv_dy;
    if (o.filter == MipFilter::Anisotropic) {
        lod.eta = rho_min > 0 ? std::min(rho_max / rho_min, o.max_anisotropy) : rho_max > 0 ? o.max_anisotropy : 1;
        lod.probes = std::max(1, int(std::ceil(lod.eta - 0x1p-10f)));
        lod.lambda = std::log2(rho_max / lod.eta) + o.lod_bias;
    } else {
        lod.lambda = std::log2(rho_max) + o.lod_bias;
    }
    if (o.filter == MipFilter::Nearest || o.filter == MipFilter::Bilinear) return lod;   // level 0
    // Written so that a NaN lambda (from NaN derivatives, which only the
    // asserts rule out) lands on level 0 instead of indexing out of range.
    float level = std::clamp(lod.lambda, o.min_lod, o.max_lod);
    lod.level = level > 0 ? std::min(level, float(map.level_count() - 1)) : 0;
    lod.level0 = int(lod.level);
    lod.level1 = std::min(lod.level0 + 1, map.level_count() - 1);
    lod.blend = lod.level1 == lod.level0 ? 0 : lod.level - float(lod.level0);
    return lod;
}

Vec2 probe_uv(const LodSelection& lod, Vec2 uv, int k) {
    assert(k >= 0 && k < lod.probes);
    return uv + lod.major_axis * ((k + 0.5) / lod.probes - 0.5);
}

void sample(const MipMap& map, Vec2 uv, const LodSelection& lod, const SampleOptions& options, float* out) {
    assert(!map.empty() && std::isfinite(uv.x) && std::isfinite(uv.y));
    assert(lod.level0 >= 0 && lod.level1 < map.level_count() && lod.probes >= 1);
    switch (map.channels()) {
        case 1: return sample_with<1>(map, uv, lod, options, out);
        case 2: return sample_with<2>(map, uv, lod, options, out);
        case 3: return sample_with<3>(map, uv, lod, options, out);
        case 4: return sample_with<4>(map, uv, lod, options, out);
        default: return sample_with<0>(map, uv, lod, options, out);
    }
}

void sample(const MipMap& map, Vec2 uv, Vec2 duv_dx, Vec2 duv_dy, const SampleOptions& options, float* out) {
    sample(map, uv, select_lod(map, duv_dx, duv_dy, options), options, out);
}

void sample_level(const MipMap& map, int level, Vec2 uv, Wrap wrap_u, Wrap wrap_v, float* out) {
    assert(level >= 0 && level < map.level_count() && std::isfinite(uv.x) && std::isfinite(uv.y));
    for (int c = 0; c < map.channels(); ++c) out[c] = 0;
    add_bilinear<0>(map.levels[level], uv, wrap_u, wrap_v, 1, out);
}

}  // namespace meshtex::texture
