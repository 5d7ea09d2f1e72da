// The transfer bake from a detailed mesh: LOW's texel coverage and gutters
// (as the solid bake's), a texel shader per thread casting rays at HIGH,
// the error estimate from probe texels at n and 2n samples, and pull-push
// for whatever no ray reached.
#include <meshtex/bake.h>
#include <meshtex/imageops.h>

#include "transfer_texel.h"

#include <fmt/format.h>

#include <cmath>

namespace meshtex::bake {

namespace {

constexpr size_t kMaxProbes = 4096;

bool is_normal(TransferMap m) { return m == TransferMap::Normal || m == TransferMap::ObjectNormal; }

void check_requests(std::span<const TransferRequest> maps) {
    if (maps.empty())
        throw Error(ExitStatus::Usage, "", "bake::bake_transfer maps: no map to bake").naming({"bake::bake_transfer maps"});
    for (const TransferRequest& r : maps)
        if (r.map == TransferMap::Texture && (!r.texture || r.texture->empty()))
            throw Error(ExitStatus::Usage, "", fmt::format("bake::TransferRequest::texture: map '{}' has no texture", r.name))
                .naming({"bake::TransferRequest::texture"});
}

// LOW's triangles, normals and (for tangent-space normals) MikkTSpace
// frames; the cage, checked against LOW's faces, on the same triangles.
TransferTarget prepare_target(const Mesh& low, const TransferOptions& options, bool tangents,
                              const std::string& low_name, const std::string& cage_name) {
    if (low.face_count() == 0) throw Error(ExitStatus::InvalidInput, low_name, "mesh has no faces");
    if (!low.uv.present())
        throw Error(ExitStatus::InvalidInput, low_name,
                    "mesh has no UV coordinates to bake into (make an atlas with meshtex-atlas or meshtex-uv: a bake "
                    "needs UVs that do not overlap)");
    Mesh mesh = low;
    triangulate(mesh);
    if (!mesh.normal.present()) set_smooth_normals(mesh);
    if (tangents) mesh.tangent = normalmap::mikktspace_tangents(mesh, low_name);
    std::vector<Vec3> cage;
    if (options.cage) {
        const Mesh& c = *options.cage;
        if (c.positions.size() != low.positions.size() || c.face_offsets != low.face_offsets ||
            c.face_vertices != low.face_vertices)
            throw Error(ExitStatus::InvalidInput, cage_name,
                        fmt::format("the cage's topology is not the mesh's ({} vertices and {} faces against {} and {}, "
                                    "or other face corners): a cage is the low mesh with its vertices moved",
                                    c.positions.size(), c.face_count(), low.positions.size(), low.face_count()));
        for (size_t i = 0; i < c.positions.size(); ++i)
            if (!std::isfinite(c.positions[i].x) || !std::isfinite(c.positions[i].y) || !std::isfinite(c.positions[i].z))
                throw Error(ExitStatus::InvalidInput, cage_name, fmt::format("vertex {} has a position that is not finite", i));
        // Fans keep the position indices, so LOW's triangles index the cage too.
        cage = c.positions;
    }
    SurfaceMap map(mesh, options.width, options.height, false);
    return {std::move(mesh), std::move(cage), std::move(map)};
}

// The covered texels the error estimate probes, a fixed stride apart: up to
// 4096, and no more than a sixteenth of them (at least 256), since each
// probe costs five texels' rays (n x n and 2n x 2n samples).
std::vector<uint32_t> probe_texels(const raster::TexelCoverage& coverage, size_t covered) {
    std::vector<uint32_t> probes;
    const size_t wanted = std::min(kMaxProbes, std::max<size_t>(256, covered / 16));
    const size_t stride = std::max<size_t>(1, (covered + wanted - 1) / wanted);
    for (size_t t = 0, k = 0; t < coverage.texels.size(); ++t)
        if (coverage.texels[t].coverage != raster::Coverage::None && k++ % stride == 0) probes.push_back(uint32_t(t));
    return probes;
}

// Per map: RMS over the probes that hit at both n and 2n of the difference of
// their means (degrees between normals).
std::vector<double> estimate_errors(const TransferTarget& target, const TransferSource& source,
                                    const TransferLayout& layout, const TransferReach& reach,
                                    const raster::TexelCoverage& coverage, const std::vector<uint32_t>& probes, int n,
                                    size_t& secondary_rays) {
    const size_t values = size_t(layout.values);
    std::vector<double> coarse(probes.size() * values), fine(probes.size() * values);
    std::vector<uint8_t> both(probes.size(), 0);
    std::vector<size_t> rays(probes.size(), 0);
    parallel_for(probes.size(), 16, [&](size_t begin, size_t end) {
        TexelShader shader(target, source, layout, reach, coverage.width);
        for (size_t i = begin; i < end; ++i) {
            const uint32_t t = probes[i];
            const int x = int(t % uint32_t(coverage.width)), y = int(t / uint32_t(coverage.width));
            const uint32_t id = coverage.texels[t].triangle;
            const auto a = shader.shade(x, y, id, n, false, &coarse[i * values]);
            const auto b = shader.shade(x, y, id, 2 * n, false, &fine[i * values]);
            both[i] = a.hits > 0 && b.hits > 0;
            rays[i] = a.secondary_rays + b.secondary_rays;
        }
    });
    for (size_t r : rays) secondary_rays += r;
    std::vector<double> errors(layout.maps.size(), 0);
    size_t counted = 0;
    for (size_t i = 0; i < probes.size(); ++i) {
        if (!both[i]) continue;
        ++counted;
        for (size_t m = 0; m < layout.maps.size(); ++m) {
            const double* a = &coarse[i * values + size_t(layout.offsets[m])];
            const double* b = &fine[i * values + size_t(layout.offsets[m])];
            const int channels = TransferLayout::channels(layout.maps[m]);
            if (is_normal(layout.maps[m].map)) {
                const double c = std::clamp(a[0] * b[0] + a[1] * b[1] + a[2] * b[2], -1.0, 1.0);
                const double degrees = std::acos(c) * 180 / M_PI;
                errors[m] += degrees * degrees;
            } else {
                for (int k = 0; k < channels; ++k) errors[m] += (a[k] - b[k]) * (a[k] - b[k]) / channels;
            }
        }
    }
    for (double& e : errors) e = counted ? std::sqrt(e / double(counted)) : 0;
    return errors;
}

// Renormalises filled normals and encodes them n / 2 + 1/2.
void encode_normals(Image& image) {
    for (size_t t = 0; t < size_t(image.width) * size_t(image.height); ++t) {
        float* p = &image.pixels[3 * t];
        const Vec3 n = normalized({p[0], p[1], p[2]}, {0, 0, 1});
        p[0] = float(n.x * 0.5 + 0.5), p[1] = float(n.y * 0.5 + 0.5), p[2] = float(n.z * 0.5 + 0.5);
    }
}

}  // namespace

void check_transfer_options(const TransferOptions& o) {
    auto fail = [](const std::string& fields, const std::string& what) {
        const std::string parameter = "bake::TransferOptions::" + fields;
        throw Error(ExitStatus::Usage, "", parameter + " " + what).naming({parameter});
    };
    if (o.width < 1 || o.height < 1 || o.width > 16384 || o.height > 16384)
        fail("{width,height}", fmt::format("{}x{}: width and height must be 1 to 16384", o.width, o.height));
    if (o.samples < 1 || o.samples > 16) fail("samples", fmt::format("{}: must be 1 to 16 (an n x n grid)", o.samples));
    if (o.padding < 0 || o.padding > 4096) fail("padding", fmt::format("{}: must be 0 to 4096 texels", o.padding));
    if (!(o.max_distance > 0) || !std::isfinite(o.max_distance))
        fail("max_distance", fmt::format("{}: must be a finite distance > 0", o.max_distance));
    if (o.ao_rays < 1 || o.ao_rays > 4096) fail("ao_rays", fmt::format("{}: must be 1 to 4096", o.ao_rays));
    if (!(o.ao_distance >= 0) || !std::isfinite(o.ao_distance))
        fail("ao_distance", fmt::format("{}: must be a finite distance >= 0 (0: the detailed mesh's diagonal)", o.ao_distance));
}

TransferResult bake_transfer(const Mesh& low, const Mesh& high, std::span<const TransferRequest> maps,
                             const TransferOptions& options, const std::string& low_name,
                             const std::string& high_name, const std::string& cage_name) {
    check_transfer_options(options);
    check_requests(maps);
    const TransferLayout layout(maps);
    bool tangents = false, uv = false, curvature = false;
    for (const TransferRequest& r : maps) {
        tangents |= r.map == TransferMap::Normal;
        uv |= r.map == TransferMap::Texture;
        curvature |= r.map == TransferMap::Curvature;
    }
    const TransferTarget target = prepare_target(low, options, tangents, low_name, cage_name);
    const TransferSource source(high, {uv, curvature}, high_name);

    TransferResult result;
    TransferReach reach;
    reach.max_distance = options.max_distance_relative
                             ? options.max_distance * diagonal_length(bounding_box(target.mesh.positions))
                             : options.max_distance;
    reach.ao_distance = options.ao_distance > 0 ? options.ao_distance : source.diagonal();
    reach.ao_rays = options.ao_rays;
    reach.y = options.y;
    reach.bitangent = options.bitangent;
    result.max_distance = reach.max_distance;
    result.ao_distance = reach.ao_distance;
    result.samples = options.samples;
    result.float_spacing = source.scene().float_spacing();

    const int w = options.width, h = options.height;
    const raster::TexelCoverage coverage = raster::rasterize(target.map.texel_triangles(), w, h, true);
    const std::vector<uint32_t> nearest = nearest_covered(coverage, options.padding);
    // Gutter texels continue the nearest centre-covered texel's triangle, as
    // in the solid bake (solid_bake.cpp says why).
    const std::vector<uint32_t> nearest_centre = nearest_covered(coverage, options.padding + 2, false);
    result.overlapping_texels = coverage.overlapping_centres;
    for (size_t f = 0; f < target.mesh.face_count(); ++f)
        result.degenerate_uv_triangles += !target.map.triangle(uint32_t(f)).valid;
    for (const raster::TexelSample& s : coverage.texels) result.covered_texels += s.coverage != raster::Coverage::None;

    const std::vector<uint32_t> probes = probe_texels(coverage, result.covered_texels);
    result.probe_texels = probes.size();
    const std::vector<double> errors =
        estimate_errors(target, source, layout, reach, coverage, probes, options.samples, result.secondary_rays);

    const size_t texels = size_t(w) * size_t(h), values = size_t(layout.values);
    std::vector<double> shaded(texels * values, 0.0);
    std::vector<uint8_t> filled(texels, 0);
    result.missed.assign(texels, 0);
    struct RowCounts {
        size_t shaded = 0, missed_texels = 0, missed_samples = 0, secondary = 0;
        double refinement = 0;
    };
    std::vector<RowCounts> rows(static_cast<size_t>(h));
    ProgressCounter progress(options.progress, size_t(h));
    parallel_for(size_t(h), 2, [&](size_t begin, size_t end) {
        TexelShader shader(target, source, layout, reach, w);
        for (size_t y = begin; y < end; ++y) {
            RowCounts& row = rows[y];
            for (int x = 0; x < w; ++x) {
                const size_t t = y * size_t(w) + size_t(x);
                if (nearest[t] == UINT32_MAX) continue;
                const bool gutter = nearest[t] != t;
                const uint32_t seed = gutter && nearest_centre[t] != UINT32_MAX ? nearest_centre[t] : nearest[t];
                const auto outcome = shader.shade(x, int(y), coverage.texels[seed].triangle, options.samples, gutter,
                                                  &shaded[t * values]);
                ++row.shaded;
                row.secondary += outcome.secondary_rays;
                row.refinement = std::max(row.refinement, outcome.refinement);
                if (!gutter) row.missed_samples += size_t(outcome.samples - outcome.hits);
                if (outcome.hits > 0) {
                    filled[t] = 1;
                } else if (!gutter) {
                    ++row.missed_texels;
                    result.missed[t] = 1;
                }
            }
        }
    }, progress);
    size_t shaded_texels = 0;
    for (const RowCounts& row : rows) {
        shaded_texels += row.shaded;
        result.missed_texels += row.missed_texels;
        result.missed_samples += row.missed_samples;
        result.secondary_rays += row.secondary;
        result.refinement = std::max(result.refinement, row.refinement);
    }
    result.gutter_texels = shaded_texels - result.covered_texels;
    result.filled_texels = texels - shaded_texels + result.missed_texels;
    const size_t rays_per_sample = target.cage.empty() ? 2 : 1;
    result.primary_rays = (shaded_texels + probes.size() * 5) * size_t(options.samples) * size_t(options.samples) *
                          rays_per_sample;

    for (size_t m = 0; m < layout.maps.size(); ++m) {
        const TransferRequest& r = layout.maps[m];
        const int channels = TransferLayout::channels(r), first = layout.offsets[m];
        TransferMapResult out;
        out.map = r.map;
        out.name = r.map == TransferMap::Texture ? r.name : std::string(name(r.map));
        out.error_estimate = errors[m];
        out.image = Image(w, h, channels);
        // Secondary maps (ambient occlusion, thickness) vary slowly and cost
        // many rays a sample, a third more in the gutters at a padding of 16:
        // their gutters are filled from the charts' texels by pull-push, as
        // Blender's and xNormal's margins are, instead of traced.
        std::vector<uint8_t> map_filled = filled;
        if (TransferLayout::is_secondary(r.map))
            for (size_t t = 0; t < texels; ++t) map_filled[t] &= nearest[t] == t;
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        for (size_t t = 0; t < texels; ++t) {
            if (!map_filled[t]) continue;
            for (int c = 0; c < channels; ++c) {
                const double v = shaded[t * values + size_t(first + c)];
                out.image.pixels[t * size_t(channels) + size_t(c)] = float(v);
                if (coverage.texels[t].coverage != raster::Coverage::None) lo = std::min(lo, v), hi = std::max(hi, v);
            }
        }
        imageops::pull_push(out.image, map_filled);
        if (is_normal(r.map)) encode_normals(out.image);
        out.min = lo <= hi ? lo : 0;
        out.max = lo <= hi ? hi : 0;
        result.maps.push_back(std::move(out));
    }
    return result;
}

}  // namespace meshtex::bake
