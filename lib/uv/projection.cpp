// uv::project (uv.h, "Projections"): checks what every projection needs,
// then hands the mesh to the sphere/cylinder or planar/box mapping.
#include "projection_internal.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace meshtex::uv {

static bool finite(Vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Whether face f has area: its vector area (a fan from the first corner) is
// more than 1e-12 times the largest squared distance from that corner
// (relative, as the atlas' rule, so scale does not change it; collinear
// corners fail it). Computed in units of a power of two near the face's
// size, so faces near 1e200 do not overflow; the differences themselves
// are finite once the extent is.
static bool has_area(const Mesh& mesh, size_t f) {
    const uint32_t begin = mesh.face_begin(f), end = mesh.face_begin(f + 1);
    const Vec3 origin = mesh.positions[mesh.face_vertices[begin]];
    auto offset = [&](uint32_t c) { return mesh.positions[mesh.face_vertices[c]] - origin; };
    double largest = 0;
    for (uint32_t c = begin + 1; c < end; ++c) {
        const Vec3 d = offset(c);
        largest = std::max({largest, std::abs(d.x), std::abs(d.y), std::abs(d.z)});
    }
    if (!(largest > 0)) return false;
    const double unit = 1 / power_of_two_unit(largest);
    Vec3 twice;
    double reach = 0;
    for (uint32_t c = begin + 1; c < end; ++c) {
        const Vec3 d = offset(c) * unit;
        reach = std::max(reach, dot(d, d));
        if (c + 1 < end) twice = twice + cross(d, offset(c + 1) * unit);
    }
    return length(twice) > 1e-12 * reach;
}

// What no projection can map: no faces, non-finite positions, a single
// point, an extent beyond double's range, faces that all lack area.
static void check_mappable(const Mesh& mesh, const std::string& name) {
    if (mesh.face_count() == 0 || mesh.positions.empty())
        throw Error(ExitStatus::InvalidInput, name, "the mesh has no faces to project");
    for (size_t v = 0; v < mesh.positions.size(); ++v)
        if (!finite(mesh.positions[v]))
            throw Error(ExitStatus::InvalidInput, name, "a vertex position is not finite", fmt::format("vertex {}", v));
    const double diagonal = diagonal_length(bounding_box(mesh.positions));
    if (!std::isfinite(diagonal))
        throw Error(ExitStatus::InvalidInput, name, "the mesh's extent overflows double precision (its diagonal is over 1.8e308)");
    if (!(diagonal > 0))
        throw Error(ExitStatus::InvalidInput, name, "the mesh has zero extent: all its vertices coincide");
    bool any_area = false;
    for (size_t f = 0; f < mesh.face_count() && !any_area; ++f) any_area = has_area(mesh, f);
    if (!any_area)
        throw Error(ExitStatus::InvalidInput, name,
                    "every face has zero area (its corners are collinear or repeated): nothing to project");
}

static Vec3 box_center(const Box3& box) { return box.min * 0.5 + box.max * 0.5; }   // halves first: no overflow

ProjectionResult project(Mesh& mesh, const ProjectionOptions& options, const std::string& name) {
    if (mesh.uv.present() && !options.replace)
        throw Error(ExitStatus::Usage, name,
                    "the mesh already has UVs; pass uv::ProjectionOptions::replace to overwrite them")
            .naming({"uv::ProjectionOptions::replace"});
    check_mappable(mesh, name);
    const Box3 box = bounding_box(mesh.positions);
    ProjectionResult result;
    result.center = options.center.value_or(box_center(box));
    if (!finite(result.center)) throw Error(ExitStatus::Usage, name, "the projection centre must be finite");
    mesh.uv = Channel{2, {}, {}};
    switch (options.map) {
    case Projection::Sphere:
    case Projection::Cylinder:
        detail::project_sphere_or_cylinder(mesh, options, name, diagonal_length(box), result);
        break;
    case Projection::Planar: detail::project_planar(mesh, options, name, result); break;
    case Projection::Box: detail::project_box(mesh, result); break;
    }
    return result;
}

}  // namespace meshtex::uv
