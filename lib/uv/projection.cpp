// uv::project (uv.h, "Projections"): checks what every projection needs,
// then hands the mesh to the sphere/cylinder or planar/box mapping.
#include "projection_internal.h"

#include <fmt/format.h>

namespace meshtex::uv {

static bool finite(Vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// What no projection can map: no faces, non-finite positions, a single point.
static void check_mappable(const Mesh& mesh, const std::string& name) {
    if (mesh.face_count() == 0 || mesh.positions.empty())
        throw Error(ExitStatus::InvalidInput, name, "the mesh has no faces to project");
    for (size_t v = 0; v < mesh.positions.size(); ++v)
        if (!finite(mesh.positions[v]))
            throw Error(ExitStatus::InvalidInput, name, "a vertex position is not finite", fmt::format("vertex {}", v));
    if (!(length(bounding_box(mesh.positions).size()) > 0))
        throw Error(ExitStatus::InvalidInput, name, "the mesh has zero extent: all its vertices coincide");
}

static Vec3 box_center(const Box3& box) { return (box.min + box.max) * 0.5; }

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
        detail::project_sphere_or_cylinder(mesh, options, name, length(box.size()), result);
        break;
    case Projection::Planar: detail::project_planar(mesh, options, name, result); break;
    case Projection::Box: detail::project_box(mesh, result); break;
    }
    return result;
}

}  // namespace meshtex::uv
