// The limit surface tessellated to a tolerance: subdivide()'s, whose facet
// error is the measured distance between each facet and the limit, and any
// other measure's through tessellate_to_tolerance().
#include "adaptive.h"

#include <fmt/format.h>

namespace meshtex::subdiv {

TessellationResult tessellate_to_tolerance(const Mesh& mesh, const SubdivideOptions& options, double tolerance,
                                           const FacetError& error, bool normals, const std::string& name) {
    if (!(tolerance > 0 && tolerance < HUGE_VAL))
        throw Error(ExitStatus::Usage, "", "the tolerance must be a finite positive number");
    if (mesh.face_count() == 0) throw Error(ExitStatus::InvalidInput, name, "the mesh has no faces to subdivide");
    // Bfr parameterizes a non-quad face by quadrants whose coordinates jump
    // between tiles; one uniform level first makes every Catmull-Clark and
    // bilinear face a quad with the same limit surface.
    SubdivideOptions surface_options = options;
    surface_options.levels = 0;
    surface_options.limit = surface_options.limit_normals = false;
    surface_options.tolerance = 0;
    surface_options.tolerance_relative = false;
    Mesh refined;
    const Mesh* base = &mesh;
    size_t angle_creases = 0;
    AdaptiveOptions adaptive;
    if (options.scheme != Scheme::Loop && has_non_quads(mesh)) {
        SubdivideOptions once = surface_options;
        once.levels = 1;
        once.progress = nullptr;   // a small part of the work
        Diagnostics quiet;
        SubdivideResult first = subdivide(mesh, once, name, quiet);
        angle_creases = first.angle_creases;
        refined = std::move(first.mesh);
        base = &refined;
        adaptive.level_offset = 1;
        surface_options.crease_angle_degrees = 0;   // already applied: the creases are in `refined`
    }
    LimitSurface surface(*base, surface_options, name);
    if (adaptive.level_offset == 0) angle_creases = surface.angle_creases();

    adaptive.tolerance = tolerance;
    adaptive.uvs = mesh.uv.present();
    adaptive.normals = normals;
    adaptive.progress = options.progress;
    adaptive.face_material = &base->face_material;   // refined once, the faces carry theirs
    adaptive.max_facets = options.max_faces;
    TessellationResult result = tessellate_surface(surface, adaptive, error);
    // Over the face budget: the finest tessellation within it, found by
    // relaxing the tolerance 4 times a step (each step cuts the faces about
    // 4 times where the error falls as the square of the rate). Each failed
    // step stops once it has spent the budget, so the search costs a few
    // runs of the budget's size.
    for (int step = 0; result.budget_exceeded; ++step) {
        if (step == 32)
            throw Error(ExitStatus::InvalidInput, name,
                        fmt::format("the coarsest tessellation of the mesh has more faces than "
                                    "subdiv::SubdivideOptions::max_faces {}",
                                    options.max_faces))
                .naming({"subdiv::SubdivideOptions::max_faces"});
        adaptive.tolerance *= 4;
        adaptive.progress = nullptr;
        result = tessellate_surface(surface, adaptive, error);
        if (!result.budget_exceeded) {
            result.budget_exceeded = true;
            result.met = false;
            break;
        }
    }
    if (!result.mesh.face_material.empty()) result.mesh.materials = mesh.materials;
    result.angle_creases = angle_creases;
    return result;
}

SubdivideResult subdivide_to_tolerance(const Mesh& mesh, const SubdivideOptions& options, const std::string& name,
                                       Diagnostics& diag) {
    SubdivideResult result;
    result.tolerance = options.tolerance;
    if (options.tolerance_relative) result.tolerance *= length(bounding_box(mesh.positions).size());
    if (!(result.tolerance > 0))
        throw Error(ExitStatus::InvalidInput, name, "a relative tolerance needs a mesh of non-zero extent");

    TessellationResult tessellation = tessellate_to_tolerance(
        mesh, options, result.tolerance, [](const FacetSamples& s) { return s.position_error; },
        mesh.normal.present() || options.limit_normals, name);

    result.mesh = std::move(tessellation.mesh);
    if (!mesh.extra_uvs.empty())
        diag.warn(fmt::format("the adaptive tessellation carries UV set 0 only: UV sets 1 to {} dropped (subdivide "
                              "by --levels to keep them)",
                              mesh.extra_uvs.size()));
    result.angle_creases = tessellation.angle_creases;
    result.max_distance = tessellation.max_error;
    result.tolerance_met = tessellation.met;
    result.max_rate = tessellation.max_rate;
    result.budget_exceeded = tessellation.budget_exceeded;
    result.rate_capped = !result.tolerance_met && !result.budget_exceeded;
    result.split_faces = tessellation.split_faces;
    result.faces_without_limit = tessellation.faces_without_limit;
    result.uniform_levels = tessellation.uniform_levels;
    result.uniform_faces = tessellation.uniform_faces;
    if (result.budget_exceeded)
        diag.warn(fmt::format("the tolerance {:g} was not met: the face budget subdiv::SubdivideOptions::max_faces "
                              "{} stops the refinement {:.3g} from the limit",
                              result.tolerance, options.max_faces, result.max_distance),
                  {"subdiv::SubdivideOptions::max_faces"});
    else if (result.rate_capped)
        diag.warn(fmt::format("the tolerance {:g} was not met everywhere: the output is {:.3g} from the limit "
                              "(cells of 2^-20 of a face's domain at most; refine the mesh first for a finer "
                              "result)",
                              result.tolerance, result.max_distance));
    if (result.faces_without_limit > 0)
        diag.warn(fmt::format("{} faces have no limit surface (holes, or boundary faces with subdiv::Boundary::None) "
                              "and were left out",
                              result.faces_without_limit),
                  {"subdiv::Boundary::None"});
    if (mesh.tangent.present())
        diag.warn("tangents were dropped: they do not fit the subdivided surface (recompute them)");
    return result;
}

}  // namespace meshtex::subdiv
