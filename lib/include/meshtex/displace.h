// meshtex displace: moving a mesh's vertices along their normals by a height
// map sampled at their UVs (reference: shared/reference/subdiv.md,
// section 6), optionally after uniform subdivision, keeping the surface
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
};

struct DisplaceResult {
    Mesh mesh;
    double max_displacement = 0;     // largest distance a vertex moved
    // |scale| * max |h - midlevel| over every texel of the height channel:
    // no vertex can move further, whatever the mesh.
    double displacement_bound = 0;
    size_t seam_vertices = 0;        // vertices with more than one UV value
    size_t unmoved_vertices = 0;     // vertices without a direction (no face area, zero normal)
};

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
// Errors: Error(InvalidInput, mesh_name) for a mesh without UVs, or without
// normals under NormalSource::Mesh; Error(InvalidInput, image_name) for an
// empty image or a non-finite height (naming the texel); Error(Usage) for a
// channel the image lacks, non-finite scale or midlevel, levels outside
// 0..10, or a scale so large that a position overflows. Subdivision errors
// as subdiv::subdivide.
DisplaceResult displace(const Mesh& mesh, const Image& height, const DisplaceOptions& options,
                        const std::string& mesh_name, const std::string& image_name, Diagnostics& diag);

}  // namespace meshtex::displace
