// The detailed mesh of a transfer bake, prepared once: triangles, normals,
// the ray-casting hierarchy and, when a map reads it, mean curvature.
#include "transfer_source.h"

#include <meshtex/curvature.h>

#include <cmath>

namespace meshtex::bake {

namespace {

Mesh triangulated_with_normals(const Mesh& high) {
    Mesh mesh = high;
    triangulate(mesh);
    if (!mesh.normal.present()) set_smooth_normals(mesh);
    return mesh;
}

// The channel's corner values of the hit triangle, blended by the hit's
// barycentric coordinates into out[0 .. N).
template <size_t N>
void interpolate(const Channel& channel, const raycast::Hit& hit, double (&out)[N]) {
    const size_t c = 3 * size_t(hit.triangle);
    const double b[3] = {1 - hit.b1 - hit.b2, hit.b1, hit.b2};
    for (size_t k = 0; k < N; ++k) out[k] = 0;
    for (size_t i = 0; i < 3; ++i) {
        const double* v = channel.value(channel.indices[c + i]);
        for (size_t k = 0; k < N; ++k) out[k] += v[k] * b[i];
    }
}

}  // namespace

TransferSource::TransferSource(const Mesh& high, Needs needs, const std::string& name)
    : mesh_(triangulated_with_normals(high)), scene_(mesh_, name) {
    if (needs.uv && !mesh_.uv.present())
        throw Error(ExitStatus::InvalidInput, name, "mesh has no UV coordinates to sample its texture through");
    facet_normals_.resize(mesh_.face_count());
    for (size_t f = 0; f < mesh_.face_count(); ++f) {
        const Vec3 a = mesh_.positions[mesh_.face_vertices[3 * f]], b = mesh_.positions[mesh_.face_vertices[3 * f + 1]],
                   c = mesh_.positions[mesh_.face_vertices[3 * f + 2]];
        facet_normals_[f] = normalized(cross(b - a, c - a));
    }
    if (needs.curvature) curvature_ = mean_curvature(mesh_, name);
    diagonal_ = diagonal_length(bounding_box(mesh_.positions));
    offset_ = std::max(256 * scene_.float_spacing(), 1e-9 * diagonal_);
}

Vec3 TransferSource::point(uint32_t triangle, double b1, double b2) const {
    const uint32_t* v = &mesh_.face_vertices[3 * size_t(triangle)];
    const Vec3 p0 = mesh_.positions[v[0]];
    return p0 + (mesh_.positions[v[1]] - p0) * b1 + (mesh_.positions[v[2]] - p0) * b2;
}

Vec3 TransferSource::normal(const raycast::Hit& hit) const {
    double n[3];
    interpolate(mesh_.normal, hit, n);
    return normalized({n[0], n[1], n[2]}, facet_normals_[hit.triangle]);
}

Vec2 TransferSource::uv(const raycast::Hit& hit) const {
    double t[2];
    interpolate(mesh_.uv, hit, t);
    return {t[0], t[1]};
}

double TransferSource::curvature(const raycast::Hit& hit) const {
    const uint32_t* v = &mesh_.face_vertices[3 * size_t(hit.triangle)];
    return curvature_[v[0]] * (1 - hit.b1 - hit.b2) + curvature_[v[1]] * hit.b1 + curvature_[v[2]] * hit.b2;
}

}  // namespace meshtex::bake
