// Height map to normal map over a mesh's UV layout: each texel inside the
// layout is traced to its triangle (raster's texel coverage), the height
// gradient is taken through that triangle's UV-to-surface Jacobian (the
// surface gradient of Mikkelsen 2020, JCGT 9(3)), and the perturbed
// normal is written in the MikkTSpace frame with the exact inverse of the
// renderer's transform (as mikktspace.h asks of bakers), or in object space.
#include <meshtex/imageops.h>
#include <meshtex/normalmap.h>
#include <meshtex/raster.h>

#include "encode.h"
#include "island_gradient.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <span>

namespace meshtex::normalmap {

namespace {

// Unit v, or fallback also where v's length overflows (normalized() lets
// that through).
Vec3 unit_or(Vec3 v, Vec3 fallback) { return std::isfinite(length(v)) ? normalized(v, fallback) : fallback; }

Vec3 corner_normal(const Mesh& m, size_t c) {
    const double* n = m.normal.value(m.normal.indices[c]);
    return {n[0], n[1], n[2]};
}

// What a triangle contributes to every texel it owns.
struct Frame {
    Vec3 grad_u, grad_v;   // world gradients of u and v on the surface
    bool valid = false;    // false: no UV area or no surface area (fallback: the unperturbed normal)
};

Frame uv_frame(const Mesh& m, size_t f, Vec3 normal) {
    const uint32_t c = uint32_t(3 * f);
    Vec3 p0 = m.positions[m.face_vertices[c]], p1 = m.positions[m.face_vertices[c + 1]],
         p2 = m.positions[m.face_vertices[c + 2]];
    const double *t0 = m.uv.value(m.uv.indices[c]), *t1 = m.uv.value(m.uv.indices[c + 1]),
                 *t2 = m.uv.value(m.uv.indices[c + 2]);
    double du1 = t1[0] - t0[0], dv1 = t1[1] - t0[1], du2 = t2[0] - t0[0], dv2 = t2[1] - t0[1];
    double det = du1 * dv2 - du2 * dv1;
    if (!(std::abs(det) > 0)) return {};
    // [P1 - P0, P2 - P0] = [Pu Pv] [[du1 du2]; [dv1 dv2]]
    Vec3 e1 = p1 - p0, e2 = p2 - p0;
    Vec3 pu = (e1 * dv2 - e2 * dv1) * (1 / det), pv = (e2 * du1 - e1 * du2) * (1 / det);
    double volume = dot(normal, cross(pu, pv));
    if (!(std::abs(volume) > 0) || !std::isfinite(volume)) return {};
    return {cross(pv, normal) * (1 / volume), cross(normal, pu) * (1 / volume), true};
}

// The triangles in the texel space of a w x h map.
std::vector<raster::TexelTriangle> texel_triangles(const Mesh& mesh, int w, int h) {
    std::vector<raster::TexelTriangle> triangles(mesh.face_count());
    parallel_for(mesh.face_count(), 4096, [&](size_t begin, size_t end) {
        for (size_t f = begin; f < end; ++f)
            for (int i = 0; i < 3; ++i) {
                const double* t = mesh.uv.value(mesh.uv.indices[3 * f + size_t(i)]);
                triangles[f].p[i] = raster::uv_to_texel({t[0], t[1]}, w, h);
            }
    });
    return triangles;
}

// Every triangle's frame, at the mean of its corner normals.
std::vector<Frame> uv_frames(const Mesh& mesh) {
    std::vector<Frame> frames(mesh.face_count());
    parallel_for(mesh.face_count(), 4096, [&](size_t begin, size_t end) {
        for (size_t f = begin; f < end; ++f) {
            Vec3 n = unit_or(corner_normal(mesh, 3 * f) + corner_normal(mesh, 3 * f + 1) +
                                 corner_normal(mesh, 3 * f + 2),
                             {0, 0, 1});
            frames[f] = uv_frame(mesh, f, n);
        }
    });
    return frames;
}

// The texels inside the layout, before padding.
size_t count_filled(std::span<const uint8_t> filled) {
    return parallel_reduce(
        filled.size(), size_t(1) << 20, size_t(0),
        [&](size_t begin, size_t end) {
            size_t n = 0;
            for (size_t t = begin; t < end; ++t) n += filled[t];
            return n;
        },
        [](size_t a, size_t b) { return a + b; });
}

// Filled texels' normals renormalised (padding averaged them) and encoded,
// the rest flat; in place, each texel's three values replaced by their
// encoding, which saves a second image of the map's size.
void encode_in_place(Image& map, std::span<const uint8_t> filled, int bits) {
    const Vec3 flat{0, 0, 1};
    parallel_for(filled.size(), size_t(1) << 16, [&](size_t begin, size_t end) {
        for (size_t t = begin; t < end; ++t) {
            float* p = &map.pixels[3 * t];
            Vec3 n = filled[t] ? unit_or({p[0], p[1], p[2]}, flat) : flat;
            encode_normal(n, bits, p);
        }
    });
}

}  // namespace

void check_mesh_options(const MeshOptions& options) {
    check_image_options(options.image);
    if (options.padding < 0 || options.padding > 4096)
        throw Error(ExitStatus::Usage, "",
                    fmt::format("normalmap::MeshOptions::padding must be 0 to 4096 texels, not {}", options.padding))
            .naming({"normalmap::MeshOptions::padding"});
}

MeshBakeResult normal_map_from_height(const Image& height, const Mesh& input, const MeshOptions& options,
                                      const std::string& image_name, const std::string& mesh_name) {
    check_mesh_options(options);
    if (!input.uv.present())
        throw Error(ExitStatus::InvalidInput, mesh_name, "mesh has no UV coordinates to bake into (make an atlas with meshtex-atlas: a bake needs UVs that do not overlap)");
    if (input.face_count() == 0) throw Error(ExitStatus::InvalidInput, mesh_name, "mesh has no faces");
    Mesh mesh = input;
    triangulate(mesh);
    if (!mesh.normal.present()) set_smooth_normals(mesh);
    const HeightPlane field(height, options.image.channel, image_name);

    MeshBakeResult result;
    if (options.space == Space::Tangent) mesh.tangent = mikktspace_tangents(mesh, mesh_name);
    const int w = height.width, h = height.height;
    raster::TexelCoverage coverage = raster::rasterize(texel_triangles(mesh, w, h), w, h);
    result.overlapping_texels = coverage.overlapping_centres;
    IslandGradient gradient(field, coverage, mesh, options.image);
    const std::vector<Frame> frames = uv_frames(mesh);
    for (const Frame& frame : frames) result.degenerate_uv_triangles += !frame.valid;

    // Unit normals (tangent or object space), then padding, then encoding.
    // Every texel of both buffers is written here (the normals of empty
    // ones 0, which no later step reads), so their pages are first touched
    // by all threads, not zeroed by one beforehand.
    // The texels computed, the window: the whole map, or for a region the
    // region and, around it, every texel the padding's dilation reaches it
    // from (each pass reads 8-neighbours only, so after `padding` passes a
    // texel depends on those within that many rings). The window's edge is
    // as empty as the texels past it were: the wrong values dilation makes
    // there travel a ring per pass and stop short of the region.
    const bool region = options.region_width > 0;
    const int x0 = region ? std::max(0, options.region_x - options.padding) : 0;
    const int y0 = region ? std::max(0, options.region_y - options.padding) : 0;
    const int x1 = region ? std::min(w, options.region_x + options.region_width + options.padding) : w;
    const int y1 = region ? std::min(h, options.region_y + options.region_height + options.padding) : h;
    const int ww = x1 - x0, wh = y1 - y0;
    Image normals(ww, wh, 3, Image::Unfilled{});
    const size_t texels = size_t(ww) * size_t(wh);
    const std::unique_ptr<uint8_t[]> filled_storage = std::make_unique_for_overwrite<uint8_t[]>(texels);
    const std::span<uint8_t> filled(filled_storage.get(), texels);
    const double k = options.image.strength * options.image.height_range;
    ProgressCounter progress(options.image.progress, size_t(wh));
    parallel_for(size_t(wh), 8, [&](size_t begin, size_t end) {
        for (size_t wy = begin; wy < end; ++wy)
            for (int wx = 0; wx < ww; ++wx) {
                const int x = x0 + wx, y = y0 + int(wy);
                const size_t t = wy * size_t(ww) + size_t(wx);
                float* p = &normals.pixels[3 * t];
                const raster::TexelSample& s = coverage.at(x, y);
                filled[t] = s.coverage != raster::Coverage::None;
                if (!filled[t]) {
                    p[0] = p[1] = p[2] = 0;
                    continue;
                }
                size_t f = s.triangle, c = 3 * f;
                double b[3] = {1.0 - s.b1 - s.b2, s.b1, s.b2};
                Vec3 interpolated = corner_normal(mesh, c) * b[0] + corner_normal(mesh, c + 1) * b[1] +
                                    corner_normal(mesh, c + 2) * b[2];
                Vec3 n = unit_or(interpolated, {0, 0, 1});
                Vec3 perturbed = n;
                if (frames[f].valid) {
                    Vec2 g = gradient.at(x, y);   // data per texel, along x and down the rows
                    double hu = k * g.x * w, hv = -k * g.y * h;   // world units per UV unit, v up
                    perturbed = unit_or(n - (frames[f].grad_u * hu + frames[f].grad_v * hv), n);
                }
                Vec3 out = perturbed;
                if (options.space == Space::Tangent)
                    out = to_tangent_space(tangent_frame(mesh, f, b, options.bitangent), perturbed, options.image.y);
                p[0] = float(out.x), p[1] = float(out.y), p[2] = float(out.z);
            }
    }, progress);
    if (!region) {
        result.covered_texels = count_filled(filled);
        imageops::dilate(normals, filled, options.padding);
        result.map = std::move(normals);
        encode_in_place(result.map, filled, options.image.bits);
    } else {
        const int rx = options.region_x - x0, ry = options.region_y - y0;
        for (int y = ry; y < ry + options.region_height; ++y)
            result.covered_texels +=
                count_filled(filled.subspan(size_t(y) * size_t(ww) + size_t(rx), size_t(options.region_width)));
        imageops::dilate(normals, filled, options.padding);
        result.map = imageops::crop(normals, rx, ry, options.region_width, options.region_height);
        std::vector<uint8_t> region_filled(result.map.pixels.size() / 3);
        for (int y = 0; y < options.region_height; ++y)
            std::copy_n(&filled[size_t(ry + y) * size_t(ww) + size_t(rx)], size_t(options.region_width),
                        &region_filled[size_t(y) * size_t(options.region_width)]);
        encode_in_place(result.map, region_filled, options.image.bits);
    }
    result.mesh = std::move(mesh);
    return result;
}

}  // namespace meshtex::normalmap
