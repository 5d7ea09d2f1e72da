// The solid-texture bake: texel coverage, regular n x n sampling over each
// texel's footprint, gutters shaded through the seam fold, pull-push for
// the rest (docs/solid-textures.md).
#include <meshtex/bake.h>
#include <meshtex/imageops.h>

#include "surface_map.h"

#include <fmt/format.h>

#include <map>
#include <cmath>

namespace meshtex::bake {

namespace {

constexpr size_t kMaxProbes = 4096;

// The texture averaged over the n x n regular grid of texel (x, y), through
// triangle `id`: the value (channel 0) or the ramped colour (3 channels).
struct TexelSampler {
    const SurfaceMap& map;
    const texture::SolidTexture& texture;

    // Inside a chart (`gutter` false) every sample finds its own triangle;
    // a gutter texel's samples all follow its centre's continuation.
    template <class Value>
    Value mean(int x, int y, uint32_t id, int n, bool gutter, size_t& folded,
               Value (*shade)(const texture::SolidTexture&, Vec3, double)) const {
        const double footprint = map.triangle(id).footprint / n;
        const SurfaceMap::Continuation centre = map.continuation({x + 0.5, y + 0.5}, id);
        Value sum{};
        for (int b = 0; b < n; ++b)
            for (int a = 0; a < n; ++a) {
                const Vec2 q{x + (a + 0.5) / n, y + (b + 0.5) / n};
                const SurfaceMap::Continuation c = gutter ? centre : map.continuation(q, id);
                folded += c.fold_edge >= 0;
                sum = sum + shade(texture, map.point(q, c), footprint);
            }
        return sum * (1.0 / (n * n));
    }
};

double shade_value(const texture::SolidTexture& t, Vec3 p, double footprint) { return t.value(p, footprint); }
Vec3 shade_colour(const texture::SolidTexture& t, Vec3 p, double footprint) { return t.colour(p, footprint); }

struct Probes {
    std::vector<uint32_t> texels;   // indices of covered texels, a fixed stride apart
    std::map<int, std::vector<double>> means;   // by n, computed on first use (map: references stay valid)
};

const std::vector<double>& probe_means(Probes& probes, const TexelSampler& sampler, const raster::TexelCoverage& coverage,
                                       int n, size_t& evaluations) {
    std::vector<double>& means = probes.means[n];
    if (!means.empty() || probes.texels.empty()) return means;
    means.resize(probes.texels.size());
    parallel_for(probes.texels.size(), 64, [&](size_t begin, size_t end) {
        size_t folded = 0;
        for (size_t i = begin; i < end; ++i) {
            const uint32_t t = probes.texels[i];
            const int x = int(t % uint32_t(coverage.width)), y = int(t / uint32_t(coverage.width));
            means[i] = sampler.mean<double>(x, y, coverage.texels[t].triangle, n, false, folded, shade_value);
        }
    });
    evaluations += probes.texels.size() * size_t(n) * size_t(n);
    return means;
}

// RMS difference between the n x n and 2n x 2n probe means.
double estimate(Probes& probes, const TexelSampler& sampler, const raster::TexelCoverage& coverage, int n,
                size_t& evaluations) {
    const std::vector<double>& a = probe_means(probes, sampler, coverage, n, evaluations);
    const std::vector<double>& b = probe_means(probes, sampler, coverage, 2 * n, evaluations);
    if (a.empty()) return 0;
    double sum = 0;
    for (size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
    return std::sqrt(sum / double(a.size()));
}

}  // namespace

// Each message begins with the fields it is about (core.h, above Error).
void check_bake_options(const BakeOptions& o) {
    auto fail = [](const std::string& fields, const std::string& what) {
        const std::string parameter = "bake::BakeOptions::" + fields;
        throw Error(ExitStatus::Usage, "", parameter + " " + what).naming({parameter});
    };
    if (o.width < 1 || o.height < 1 || o.width > 16384 || o.height > 16384)
        fail("{width,height}", fmt::format("{}x{}: width and height must be 1 to 16384", o.width, o.height));
    if (o.samples < 1 || o.samples > 16) fail("samples", fmt::format("{}: must be 1 to 16 (an n x n grid)", o.samples));
    if (!(o.tolerance >= 0) || !std::isfinite(o.tolerance))
        fail("tolerance", fmt::format("{}: must be a finite number >= 0", o.tolerance));
    if (o.padding < 0 || o.padding > 4096) fail("padding", fmt::format("{}: must be 0 to 4096 texels", o.padding));
    if (o.region_width > 0 && (o.region_x < 0 || o.region_y < 0 || o.region_height < 1 ||
                               o.region_x + o.region_width > o.width || o.region_y + o.region_height > o.height))
        fail("region_{x,y,width,height}", fmt::format("{},{},{},{}: must lie inside the image", o.region_x,
                                                      o.region_y, o.region_width, o.region_height));
}

BakeResult bake_solid(const Mesh& input, const texture::SolidTexture& texture, const BakeOptions& options,
                      const std::string& mesh_name) {
    check_bake_options(options);
    if (input.face_count() == 0) throw Error(ExitStatus::InvalidInput, mesh_name, "mesh has no faces");
    if (!input.uv.present())
        throw Error(ExitStatus::InvalidInput, mesh_name,
                    "mesh has no UV coordinates to bake into (make an atlas with meshtex-atlas: a bake needs UVs that do not overlap)");
    Mesh mesh = input;
    triangulate(mesh);
    const int w = options.width, h = options.height;
    const SurfaceMap map(mesh, w, h, options.gutter == Gutter::Fold);
    const raster::TexelCoverage coverage = raster::rasterize(map.texel_triangles(), w, h, true);
    const std::vector<uint32_t> nearest = nearest_covered(coverage, options.padding);
    // Gutter texels continue the triangle of the nearest texel whose centre
    // a triangle holds: a sliver that owns only conservative border texels
    // (thin in UV, so its plane runs far off the surface within a few texels)
    // would otherwise shade a whole stretch of gutter. On spot at 1024 x 1024
    // that takes the gutter and fill texels' RMS difference between 2x2 and
    // 8x8 bakes from 0.0085 to 0.0065, with the sliver stop of
    // SurfaceMap::continuation to 0.0064 (charts: 0.0016).
    const std::vector<uint32_t> nearest_centre = nearest_covered(coverage, options.padding + 2, false);

    BakeResult result;
    result.overlapping_texels = coverage.overlapping_centres;
    for (size_t f = 0; f < mesh.face_count(); ++f) result.degenerate_uv_triangles += !map.triangle(uint32_t(f)).valid;
    Probes probes;
    for (size_t t = 0; t < coverage.texels.size(); ++t)
        if (coverage.texels[t].coverage != raster::Coverage::None) ++result.covered_texels;
    const size_t stride = std::max<size_t>(1, (result.covered_texels + kMaxProbes - 1) / kMaxProbes);
    for (size_t t = 0, k = 0; t < coverage.texels.size(); ++t)
        if (coverage.texels[t].coverage != raster::Coverage::None && k++ % stride == 0)
            probes.texels.push_back(uint32_t(t));
    result.probe_texels = probes.texels.size();

    const TexelSampler sampler{map, texture};
    int n = options.samples;
    if (options.tolerance > 0) {
        // The smallest grid whose estimate meets the target, 16 x 16 at most.
        for (n = 1; n < 16; n *= 2)
            if (estimate(probes, sampler, coverage, n, result.evaluations) <= options.tolerance) break;
    }
    result.samples = n;
    result.error_estimate = estimate(probes, sampler, coverage, n, result.evaluations);

    const int channels = texture.coloured() ? 3 : 1;
    result.image = Image(w, h, channels);
    std::vector<uint8_t> filled(coverage.texels.size(), 0);
    std::vector<size_t> folded_rows(size_t(h), 0), shaded_rows(size_t(h), 0);
    const bool windowed = options.region_width > 0;
    const int x0 = windowed ? options.region_x : 0, x1 = windowed ? options.region_x + options.region_width : w;
    const int y0 = windowed ? options.region_y : 0, y1 = windowed ? options.region_y + options.region_height : h;
    ProgressCounter progress(options.progress, size_t(y1 - y0));
    parallel_for(size_t(y1 - y0), 4, [&](size_t begin, size_t end) {
        for (size_t y = size_t(y0) + begin; y < size_t(y0) + end; ++y)
            for (int x = x0; x < x1; ++x) {
                const size_t t = y * size_t(w) + size_t(x);
                if (nearest[t] == UINT32_MAX) continue;
                const bool gutter = nearest[t] != t;
                const uint32_t seed = gutter && nearest_centre[t] != UINT32_MAX ? nearest_centre[t] : nearest[t];
                const uint32_t id = coverage.texels[seed].triangle;
                float* out = &result.image.pixels[t * size_t(channels)];
                if (channels == 1) {
                    out[0] = float(sampler.mean<double>(x, int(y), id, n, gutter, folded_rows[y], shade_value));
                } else {
                    const Vec3 c = sampler.mean<Vec3>(x, int(y), id, n, gutter, folded_rows[y], shade_colour);
                    out[0] = float(c.x), out[1] = float(c.y), out[2] = float(c.z);
                }
                filled[t] = 1;
                ++shaded_rows[y];
            }
    }, progress);
    size_t shaded = 0;
    for (size_t y = 0; y < size_t(h); ++y) result.folded_samples += folded_rows[y], shaded += shaded_rows[y];
    // A region's counts are the region's: its covered texels, and the rest
    // of its texels shaded (gutter) or left to the fill.
    size_t covered = result.covered_texels;
    if (windowed) {
        covered = 0;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x)
                covered += coverage.texels[size_t(y) * size_t(w) + size_t(x)].coverage != raster::Coverage::None;
        result.covered_texels = covered;
    }
    result.gutter_texels = shaded - covered;
    result.filled_texels = size_t(x1 - x0) * size_t(y1 - y0) - shaded;
    result.evaluations += shaded * size_t(n) * size_t(n);
    if (options.fill) imageops::pull_push(result.image, filled);
    else result.shaded = std::move(filled);
    return result;
}

}  // namespace meshtex::bake
