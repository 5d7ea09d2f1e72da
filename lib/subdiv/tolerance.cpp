// subdivide() to a tolerance: the limit surface tessellated adaptively, the
// facet error being the measured distance between each facet and the limit.
#include "adaptive.h"

#include <fmt/format.h>

namespace meshtex::subdiv {

SubdivideResult subdivide_to_tolerance(const Mesh& mesh, const SubdivideOptions& options, const std::string& name,
                                       Diagnostics& diag) {
    SubdivideResult result;
    result.tolerance = options.tolerance;
    if (options.tolerance_relative) result.tolerance *= length(bounding_box(mesh.positions).size());
    if (!(result.tolerance > 0))
        throw Error(ExitStatus::InvalidInput, name, "a relative tolerance needs a mesh of non-zero extent");

    // Bfr parameterizes a non-quad face by quadrants whose coordinates jump
    // between tiles; one uniform level first makes every Catmull-Clark and
    // bilinear face a quad with the same limit surface.
    SubdivideOptions surface_options = options;
    Mesh refined;
    const Mesh* base = &mesh;
    int level_offset = 0;
    if (options.scheme != Scheme::Loop && has_non_quads(mesh)) {
        SubdivideOptions once = options;
        once.tolerance = 0;
        once.levels = 1;
        once.limit = once.limit_normals = false;
        Diagnostics quiet;
        SubdivideResult first = subdivide(mesh, once, name, quiet);
        result.angle_creases = first.angle_creases;
        refined = std::move(first.mesh);
        base = &refined;
        level_offset = 1;
        surface_options.crease_angle_degrees = 0;   // already applied: the creases are in `refined`
    }
    LimitSurface surface(*base, surface_options, name);
    if (level_offset == 0) result.angle_creases = surface.angle_creases();

    AdaptiveOptions adaptive;
    adaptive.tolerance = result.tolerance;
    adaptive.level_offset = level_offset;
    adaptive.uvs = mesh.uv.present();
    adaptive.normals = mesh.normal.present() || options.limit_normals;
    AdaptiveResult tessellation =
        tessellate_to_tolerance(surface, adaptive, [](const FacetSamples& s) { return s.position_error; });

    result.mesh = std::move(tessellation.mesh);
    result.max_distance = tessellation.max_error;
    result.tolerance_met = tessellation.met;
    result.max_rate = tessellation.max_rate_used;
    result.faces_without_limit = tessellation.faces_without_limit;
    result.uniform_levels = tessellation.uniform_levels;
    result.uniform_faces = tessellation.uniform_faces;
    if (!result.tolerance_met)
        diag.warn(fmt::format("the tolerance {:g} was not met everywhere: the output is {:.3g} from the limit "
                              "(at most {} segments per base edge; refine the mesh first for a finer result)",
                              result.tolerance, result.max_distance, adaptive.max_rate));
    if (result.faces_without_limit > 0)
        diag.warn(fmt::format("{} faces have no limit surface (holes, or boundary faces with --boundary none) "
                              "and were left out",
                              result.faces_without_limit));
    if (mesh.tangent.present())
        diag.warn("tangents were dropped: they do not fit the subdivided surface (recompute them)");
    return result;
}

}  // namespace meshtex::subdiv
