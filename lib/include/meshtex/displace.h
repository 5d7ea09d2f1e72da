// meshtex displace: moving a mesh's vertices along their normals by a height
// map sampled at their UVs (RenderMan's PxrDisplace and PxrDispTransform
// conventions), optionally after uniform subdivision, keeping the surface
// welded across UV seams.
#pragma once

#include <meshtex/core.h>
#include <meshtex/subdiv.h>
#include <meshtex/texture.h>

#include <string>

namespace meshtex::displace {

// The direction each vertex moves along.
enum class NormalSource {
    Smooth,   // area-weighted mean of the face normals around the vertex
    Mesh,     // the mesh's own normal channel; several values: their normalised mean
};
inline constexpr NamedValue<NormalSource> kNormalSourceNames[] = {
    {"smooth", NormalSource::Smooth}, {"mesh", NormalSource::Mesh}
};
constexpr std::string_view name(NormalSource value) { return name_in(kNormalSourceNames, value); }
constexpr std::optional<NormalSource> parse_normal_source(std::string_view text) {
    return parse_in<NormalSource>(kNormalSourceNames, text);
}

struct DisplaceOptions {
    double scale = 1;              // object units per unit of height
    double midlevel = 0;           // the height that does not move (0.5 for a centred 8-bit map)
    int channel = 0;               // image channel holding the height
    texture::Sampler sampler;      // bilinear, repeat
    NormalSource normals = NormalSource::Smooth;
    // Uniform subdivision levels applied first (0..10); the remaining
    // subdivision options (scheme, boundary, UV interpolation) come from
    // `subdivision`, whose own `levels` is ignored.
    int levels = 0;
    subdiv::SubdivideOptions subdivision;
    // > 0, instead of levels: tessellate the limit surface adaptively until
    // the displaced output is within this distance of the exact displaced
    // surface (see displace()). Object units, or with tolerance_relative a
    // fraction of the input's bounding-box diagonal.
    double tolerance = 0;
    bool tolerance_relative = false;
};

struct DisplaceResult {
    Mesh mesh;
    double max_displacement = 0;     // largest distance a vertex moved
    // |scale| * max |h - midlevel| over every texel of the height channel:
    // no vertex can move further, whatever the mesh.
    double displacement_bound = 0;
    size_t seam_vertices = 0;        // vertices with more than one UV value
    size_t unmoved_vertices = 0;     // vertices without a direction (no face area, zero normal)

    // With a tolerance:
    double tolerance = 0;            // the absolute tolerance applied
    double max_error = 0;            // estimated error of the output (see displace())
    bool tolerance_met = true;       // false: a limit stopped the refinement (below)
    bool budget_exceeded = false;    // options.subdivision.max_faces stopped it
    int max_rate = 0;                // most segments any base edge was cut into
    size_t split_faces = 0;          // base faces cut into cells (squares, triangles) of their domain
    // The coarsest uniform level that could meet the tolerance (at the level
    // below, some face's estimate fails), and its faces.
    int uniform_levels = 0;
    size_t uniform_faces = 0;
};

// Throws Error(Usage) for options displace() would reject whatever its
// input; lets a program check its flags before reading anything.
void check_displace_options(const DisplaceOptions& options);

// Displaces every vertex v of `mesh` (after subdividing it options.levels
// times) to p + n * scale * (h - midlevel), n the unit direction of
// options.normals and h the height sampled with options.sampler at v's UV.
// A vertex on a UV seam has several UVs; it moves by the mean of the heights
// sampled at its distinct UV values, so the seam's sides stay one position
// and no crack opens. Afterwards the normal channel is replaced by smooth
// area-weighted vertex normals of the displaced surface (one value per
// vertex), and tangents, which no longer fit, are dropped with a warning.
// Cost: O(corners log corners) plus the subdivision.
//
// With a tolerance, the surface displaced is the limit surface S of
// options.subdivision's scheme (bilinear: the mesh's own faces), along its
// unit normal N: D = S + N * scale * (h(uv) - midlevel), h reconstructed by
// the sampler. Each base face is tessellated as finely as the estimated
// error of every facet asks (subdiv::tessellate_to_tolerance), the estimate
// being the sum of
//   - the facet's measured distance from S (at its edge midpoints and centre),
//   - the largest |scale * (h - midlevel)| under it times its normals'
//     measured deviation from N, and
//   - |scale| * c * (r^2 / 2 + 1/4): the interpolation error of the height
//     field, L the facet's diameter in texels, r^2 = L^2 / 4 for a quad and
//     L^2 / 3 for a triangle (the squared radius of the smallest ball around
//     its triangles), and c a bound on the field's second derivative from
//     the second differences of the texels it covers (doubled for bicubic);
//     the 1/4 counts the bilinear reconstruction's kinks at texel centres
//     (1/8 per direction; c L / 2 instead below one texel).
// The nearest filter is refused: its steps cannot be followed to a
// tolerance. Seam vertices still move by their mean height.
//
// Errors: Error(InvalidInput, mesh_name) for a mesh without UVs, or without
// normals under NormalSource::Mesh; Error(InvalidInput, image_name) for an
// empty image or a non-finite height (naming the texel); Error(Usage) for a
// channel the image lacks, non-finite scale or midlevel, levels outside
// 0..10, a scale so large that a position overflows, or a tolerance with
// levels, the nearest filter or NormalSource::Mesh (it displaces along N). Subdivision errors
// as subdiv::subdivide.
DisplaceResult displace(const Mesh& mesh, const Image& height, const DisplaceOptions& options,
                        const std::string& mesh_name, const std::string& image_name, Diagnostics& diag);

}  // namespace meshtex::displace
