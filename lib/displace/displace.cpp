// Height-map displacement along vertex normals (RenderMan's convention:
// P += amplitude * N in object space, "centred" by a midlevel), welded at UV
// seams by averaging the heights a seam vertex's UVs sample.
#include <meshtex/displace.h>

#include "height_variation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace meshtex::displace {

// The parameters the messages name (core.h, above Error).
constexpr const char* kScale = "displace::DisplaceOptions::scale";
constexpr const char* kMidlevel = "displace::DisplaceOptions::midlevel";
constexpr const char* kLevels = "displace::DisplaceOptions::levels";
constexpr const char* kTolerance = "displace::DisplaceOptions::tolerance";
constexpr const char* kToleranceRelative = "displace::DisplaceOptions::tolerance_relative";
constexpr const char* kMeshNormals = "displace::NormalSource::Mesh";
constexpr const char* kSmoothNormals = "displace::NormalSource::Smooth";

// Calls visit(vertex, value index) once for each distinct value (compared by
// content, so duplicated values count once) that a vertex's corners use.
template <class Visit>
static void for_each_distinct_value(const Mesh& mesh, const Channel& channel, Visit visit) {
    using Ref = std::pair<uint32_t, uint32_t>;
    std::vector<Ref> refs(mesh.corner_count());
    for (size_t c = 0; c < refs.size(); ++c) refs[c] = {mesh.face_vertices[c], channel.indices[c]};
    int d = channel.dimension;
    auto less = [&](const Ref& a, const Ref& b) {
        if (a.first != b.first) return a.first < b.first;
        return std::lexicographical_compare(channel.value(a.second), channel.value(a.second) + d,
                                            channel.value(b.second), channel.value(b.second) + d);
    };
    auto same = [&](const Ref& a, const Ref& b) {
        return a.first == b.first && std::equal(channel.value(a.second), channel.value(a.second) + d,
                                                channel.value(b.second));
    };
    std::sort(refs.begin(), refs.end(), less);
    refs.erase(std::unique(refs.begin(), refs.end(), same), refs.end());
    for (const Ref& r : refs) visit(r.first, r.second);
}

// The normalised mean of each vertex's distinct (normalised) normal values.
static std::vector<Vec3> mesh_normals(const Mesh& mesh) {
    std::vector<Vec3> sums(mesh.vertex_count());
    for_each_distinct_value(mesh, mesh.normal, [&](uint32_t v, uint32_t i) {
        const double* n = mesh.normal.value(i);
        sums[v] = sums[v] + normalized({n[0], n[1], n[2]});
    });
    for (Vec3& n : sums) n = normalized(n);
    return sums;
}

// Checks every texel of the height channel is finite; returns max |h - midlevel|.
static double height_range(const Image& image, const DisplaceOptions& options, const std::string& image_name) {
    double worst = 0;
    for (int j = 0; j < image.height; ++j)
        for (int i = 0; i < image.width; ++i) {
            float h = image.at(i, j, options.channel);
            if (!std::isfinite(h))
                throw Error(ExitStatus::InvalidInput, image_name,
                            fmt::format("height is {} (channel {})", h, options.channel),
                            fmt::format("texel ({}, {})", i, j));
            worst = std::max(worst, std::abs(double(h) - options.midlevel));
        }
    return worst;
}

void check_displace_options(const DisplaceOptions& options) {
    if (!std::isfinite(options.scale) || !std::isfinite(options.midlevel))
        throw Error(ExitStatus::Usage, "", fmt::format("{} and {} must be finite", kScale, kMidlevel))
            .naming({kScale, kMidlevel});
    if (options.levels < 0 || options.levels > 10)
        throw Error(ExitStatus::Usage, "", fmt::format("{} must be 0 to 10, not {}", kLevels, options.levels))
            .naming({kLevels});
    if (!(options.tolerance >= 0 && options.tolerance < HUGE_VAL))
        throw Error(ExitStatus::Usage, "", "the tolerance must be a finite positive number");
    if (options.tolerance_relative && options.tolerance == 0)
        throw Error(ExitStatus::Usage, "", fmt::format("{} needs {}", kToleranceRelative, kTolerance))
            .naming({kToleranceRelative, kTolerance});
    if (options.tolerance > 0 && options.levels > 0)
        throw Error(ExitStatus::Usage, "", "a tolerance chooses the refinement itself; drop the levels");
    if (options.tolerance > 0 && options.sampler.filter == texture::Filter::Nearest)
        throw Error(ExitStatus::Usage, "",
                    "the nearest filter makes the surface step at texel edges, which no tolerance can follow; "
                    "use bilinear or bicubic");
    if (options.tolerance > 0 && options.normals == NormalSource::Mesh)
        throw Error(ExitStatus::Usage, "",
                    fmt::format("a tolerance displaces along the limit surface's normals; drop {}", kMeshNormals))
            .naming({kMeshNormals});
}

static void check_inputs(const Mesh& mesh, const Image& height, const DisplaceOptions& options,
                         const std::string& mesh_name, const std::string& image_name) {
    check_displace_options(options);
    if (height.empty())
        throw Error(ExitStatus::InvalidInput, image_name,
                    fmt::format("height map is empty ({} x {} with {} channels)", height.width, height.height,
                                height.channels));
    if (options.channel < 0 || options.channel >= height.channels)
        throw Error(ExitStatus::Usage, image_name,
                    fmt::format("no channel {}: the height map has {} channel{}", options.channel, height.channels,
                                height.channels == 1 ? "" : "s"));
    if (!mesh.uv.present())
        throw Error(ExitStatus::InvalidInput, mesh_name,
                    "mesh has no UV coordinates to sample the height map at (assign them with meshtex-uv or meshtex-atlas)");
    if (options.normals == NormalSource::Mesh && !mesh.normal.present())
        throw Error(ExitStatus::InvalidInput, mesh_name,
                    fmt::format("mesh has no normals to displace along (use {})", kSmoothNormals))
            .naming({kSmoothNormals});
}

// The limit surface tessellated finely enough for the displaced surface's
// estimated error (see displace.h) to meet the tolerance; fills the result's
// tolerance figures.
static Mesh tessellate_for_tolerance(const Mesh& input, const Image& height, const DisplaceOptions& options,
                                     const std::string& mesh_name, DisplaceResult& result) {
    result.tolerance = options.tolerance;
    if (options.tolerance_relative) result.tolerance *= length(bounding_box(input.positions).size());
    if (!(result.tolerance > 0))
        throw Error(ExitStatus::InvalidInput, mesh_name, "a relative tolerance needs a mesh of non-zero extent");
    HeightVariation variation(height, options.channel, options.sampler);
    const double scale = std::abs(options.scale);
    const double smoothness = options.sampler.filter == texture::Filter::Bicubic ? 2 : 1;
    auto estimate = [&](const subdiv::FacetSamples& s) {
        double u0 = HUGE_VAL, u1 = -HUGE_VAL, v0 = HUGE_VAL, v1 = -HUGE_VAL, diameter = 0;
        for (int i = 0; i < s.corner_count; ++i) {
            const double* a = s.corners[i]->uv;
            u0 = std::min(u0, a[0]), u1 = std::max(u1, a[0]), v0 = std::min(v0, a[1]), v1 = std::max(v1, a[1]);
            for (int j = 0; j < i; ++j) {
                const double* b = s.corners[j]->uv;
                diameter = std::max(diameter, std::hypot((a[0] - b[0]) * variation.width(),
                                                         (a[1] - b[1]) * variation.height()));
            }
        }
        HeightVariation::Bounds bounds = variation.over(u0, u1, v0, v1);
        double reach = scale * std::max(std::abs(bounds.high - options.midlevel), std::abs(bounds.low - options.midlevel));
        // Linear interpolation over a simplex errs by at most half the second
        // derivative's norm times the squared radius of its smallest
        // enclosing ball: (L/2)^2 for a quad's triangles (L its longer
        // diagonal), L^2/3 for any triangle. The bilinear reconstruction's
        // kinks at texel centres add at most 1/8 texel of slope jump per
        // direction over that (exact for the worst placement in 1D); below
        // one texel a facet holds at most one kink per direction, L/4 each.
        double radius2 = s.corner_count == 4 ? diameter * diameter / 4 : diameter * diameter / 3;
        double reach_of_kinks = diameter < 1 ? diameter / 2 : radius2 / 2 + 0.25;
        double interpolation = scale * smoothness * bounds.curvature * reach_of_kinks;
        return s.position_error + reach * s.normal_error + interpolation;
    };
    subdiv::TessellationResult tessellation =
        subdiv::tessellate_to_tolerance(input, options.subdivision, result.tolerance, estimate, true, mesh_name);
    result.max_error = tessellation.max_error;
    result.tolerance_met = tessellation.met;
    result.max_rate = tessellation.max_rate;
    result.budget_exceeded = tessellation.budget_exceeded;
    result.split_faces = tessellation.split_faces;
    result.uniform_levels = tessellation.uniform_levels;
    result.uniform_faces = tessellation.uniform_faces;
    return std::move(tessellation.mesh);
}

DisplaceResult displace(const Mesh& input, const Image& height, const DisplaceOptions& options,
                        const std::string& mesh_name, const std::string& image_name, Diagnostics& diag) {
    check_inputs(input, height, options, mesh_name, image_name);
    DisplaceResult result;
    result.displacement_bound = std::abs(options.scale) * height_range(height, options, image_name);
    if (options.tolerance > 0) {
        result.mesh = tessellate_for_tolerance(input, height, options, mesh_name, result);
        if (!input.extra_uvs.empty())
            diag.warn(fmt::format("the adaptive tessellation carries UV set 0 only: UV sets 1 to {} dropped "
                                  "(displace by --levels to keep them)",
                                  input.extra_uvs.size()));
        if (result.budget_exceeded)
            diag.warn(fmt::format("the tolerance {:g} was not met: the face budget "
                                  "subdiv::SubdivideOptions::max_faces {} stops the refinement at an estimate of "
                                  "{:.3g}",
                                  result.tolerance, options.subdivision.max_faces, result.max_error),
                      {"subdiv::SubdivideOptions::max_faces"});
        else if (!result.tolerance_met)
            diag.warn(fmt::format("the tolerance {:g} was not met everywhere: the estimate stays at {:.3g} "
                                  "(cells of 2^-20 of a face's domain at most; refine the mesh first for a "
                                  "finer result)",
                                  result.tolerance, result.max_error));
    } else if (options.levels > 0) {
        subdiv::SubdivideOptions refine = options.subdivision;
        refine.levels = options.levels;
        refine.limit = refine.limit_normals = false;
        result.mesh = subdiv::subdivide(input, refine, mesh_name, diag).mesh;
    } else {
        result.mesh = input;
    }
    Mesh& mesh = result.mesh;

    std::vector<double> height_sum(mesh.vertex_count(), 0.0);
    std::vector<uint32_t> uv_count(mesh.vertex_count(), 0);
    for_each_distinct_value(mesh, mesh.uv, [&](uint32_t v, uint32_t i) {
        const double* uv = mesh.uv.value(i);
        height_sum[v] += texture::sample(height, {uv[0], uv[1]}, options.channel, options.sampler);
        ++uv_count[v];
    });
    // A tessellation's normals are the limit surface's, the tolerance's N.
    std::vector<Vec3> directions = options.normals == NormalSource::Mesh || options.tolerance > 0
                                       ? mesh_normals(mesh)
                                       : smooth_vertex_normals(mesh, mesh.positions);

    for (size_t v = 0; v < mesh.vertex_count(); ++v) {
        if (uv_count[v] > 1) ++result.seam_vertices;
        if (uv_count[v] == 0 || directions[v] == Vec3{}) {
            ++result.unmoved_vertices;
            continue;
        }
        double amount = options.scale * (height_sum[v] / uv_count[v] - options.midlevel);
        Vec3 moved = mesh.positions[v] + directions[v] * amount;
        if (!std::isfinite(moved.x) || !std::isfinite(moved.y) || !std::isfinite(moved.z))
            throw Error(ExitStatus::Usage, "",
                        fmt::format("{} {} moves vertex {} beyond the range of double", kScale, options.scale, v))
                .naming({kScale});
        mesh.positions[v] = moved;
        result.max_displacement = std::max(result.max_displacement, std::abs(amount));
    }
    set_smooth_normals(mesh);
    if (mesh.tangent.present()) {
        mesh.tangent.values.clear();
        mesh.tangent.indices.clear();
        diag.warn("tangents dropped: they no longer fit the displaced surface");
    }
    return result;
}

}  // namespace meshtex::displace
