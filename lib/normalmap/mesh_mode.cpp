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

#include <cmath>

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
    std::vector<raster::TexelTriangle> triangles(mesh.face_count());
    for (size_t f = 0; f < mesh.face_count(); ++f)
        for (int i = 0; i < 3; ++i) {
            const double* t = mesh.uv.value(mesh.uv.indices[3 * f + size_t(i)]);
            triangles[f].p[i] = raster::uv_to_texel({t[0], t[1]}, w, h);
        }
    raster::TexelCoverage coverage = raster::rasterize(triangles, w, h);
    result.overlapping_texels = coverage.overlapping_centres;
    IslandGradient gradient(field, coverage, mesh, options.image);

    std::vector<Frame> frames(mesh.face_count());
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        Vec3 n = unit_or(corner_normal(mesh, 3 * f) + corner_normal(mesh, 3 * f + 1) + corner_normal(mesh, 3 * f + 2),
                         {0, 0, 1});
        frames[f] = uv_frame(mesh, f, n);
        result.degenerate_uv_triangles += !frames[f].valid;
    }

    // Unit normals (tangent or object space), then padding, then encoding.
    Image normals(w, h, 3);
    std::vector<uint8_t> filled(size_t(w) * size_t(h), 0);
    const double k = options.image.strength * options.image.height_range;
    ProgressCounter progress(options.image.progress, size_t(h));
    parallel_for(size_t(h), 8, [&](size_t begin, size_t end) {
        for (size_t y = begin; y < end; ++y)
            for (int x = 0; x < w; ++x) {
                const raster::TexelSample& s = coverage.at(x, int(y));
                if (s.coverage == raster::Coverage::None) continue;
                size_t f = s.triangle, c = 3 * f;
                double b[3] = {1.0 - s.b1 - s.b2, s.b1, s.b2};
                Vec3 interpolated = corner_normal(mesh, c) * b[0] + corner_normal(mesh, c + 1) * b[1] +
                                    corner_normal(mesh, c + 2) * b[2];
                Vec3 n = unit_or(interpolated, {0, 0, 1});
                Vec3 perturbed = n;
                if (frames[f].valid) {
                    Vec2 g = gradient.at(x, int(y));   // data per texel, along x and down the rows
                    double hu = k * g.x * w, hv = -k * g.y * h;   // world units per UV unit, v up
                    perturbed = unit_or(n - (frames[f].grad_u * hu + frames[f].grad_v * hv), n);
                }
                Vec3 out = perturbed;
                if (options.space == Space::Tangent)
                    out = to_tangent_space(tangent_frame(mesh, f, b, options.bitangent), perturbed, options.image.y);
                float* p = &normals.pixels[(y * size_t(w) + size_t(x)) * 3];
                p[0] = float(out.x), p[1] = float(out.y), p[2] = float(out.z);
                filled[y * size_t(w) + size_t(x)] = 1;
            }
    }, progress);
    for (uint8_t f : filled) result.covered_texels += f;
    imageops::dilate(normals, filled, options.padding);
    const Vec3 flat{0, 0, 1};
    result.map = Image(w, h, 3, Image::Unfilled{});
    for (size_t t = 0; t < filled.size(); ++t) {
        const float* p = &normals.pixels[3 * t];
        Vec3 n = filled[t] ? unit_or({p[0], p[1], p[2]}, flat) : flat;
        encode_normal(n, options.image.bits, &result.map.pixels[3 * t]);
    }
    result.mesh = std::move(mesh);
    return result;
}

}  // namespace meshtex::normalmap
