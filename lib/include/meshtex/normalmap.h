// meshtex normalmap: tangent-space normal maps from height maps
// (reference: shared/reference/normalmap.md). Heights are data in [0, 1];
// a height of 1 stands for height_range world units over texels of
// texel_width x texel_height world units, so slopes have physical meaning
// and one setting carries across resolutions.
#pragma once

#include <meshtex/core.h>

#include <string>

namespace meshtex::normalmap {

// Derivative filters, all scaled to unit gain on a linear ramp. Measured
// accuracy on plane waves (normalmap.md, section 1): Central4 is the most
// accurate by 10-30x below a wavelength of 8 texels; Scharr is the most
// isotropic 3 x 3; Forward is shifted by half a texel and kept only to
// match tools that use it.
enum class Filter {
    Forward,    // h(x+1) - h(x)
    Central,    // (h(x+1) - h(x-1)) / 2
    Central4,   // (h(x-2) - 8 h(x-1) + 8 h(x+1) - h(x+2)) / 12, fourth order
    Sobel,      // central, smoothed (1 2 1) / 4 across
    Scharr,     // central, smoothed (3 10 3) / 16 across
};

enum class Wrap {
    Repeat,   // the map tiles: stencils wrap around
    Clamp,    // one-sided stencils at the edges, so a ramp keeps its slope there
};

// Which way the green channel points: OpenGL's +v up (glTF, Blender, Unity,
// Maya) or DirectX's down (Unreal, 3ds Max). They differ only by g -> 1 - g.
enum class YAxis { Up, Down };

struct ImageOptions {
    Filter filter = Filter::Central4;
    Wrap wrap = Wrap::Repeat;
    YAxis y = YAxis::Up;
    int channel = 0;             // the image channel holding the height
    double height_range = 1;     // world units of a height of 1
    double texel_width = 1;      // world units per texel, along the columns
    double texel_height = 1;     // and along the rows
    double strength = 1;         // a plain multiplier on the slopes
    // Output quantisation: 8 or 16 rounds each channel to the nearest of
    // 2^bits - 1 levels (so the writer's conversion is exact); 32 keeps
    // full float precision (half EXR rounds it in the writer).
    int bits = 8;
};

// Throws Error(Usage) for options normal_map_from_height would reject.
void check_image_options(const ImageOptions& options);

// The encoded normal map of the height channel: 3 channels holding
// n * 0.5 + 0.5 of the unit normal n = normalize(-kx gx, +-ky gy, 1), gx and
// gy the filter's derivatives along columns and rows (per texel), kx =
// strength * height_range / texel_width and ky likewise; the sign of the y
// term follows options.y (rows run down, OpenGL's y up). Rounded, not
// truncated: a flat texel is (128, 128, 255) in 8 bits and exactly
// (0.5, 0.5, 1) in float; z stays above 0.5.
// Cost: O(texels), parallel over rows, deterministic.
// Errors: Error(InvalidInput, name) for an empty image or a non-finite
// height (naming the texel); Error(Usage) for a channel the image lacks or
// bad options.
Image normal_map_from_height(const Image& height, const ImageOptions& options, const std::string& name);

// MikkTSpace tangent frames (Mikkelsen 2008), the convention bakers and
// engines share: per face corner, a unit tangent (xyz) and a handedness
// sign w, +1 where the triangle keeps its UV orientation and -1 where the
// UVs are mirrored; the bitangent is w * cross(n, t). Corners with equal
// position, normal and UV are one vertex; triangles around it connected by
// shared edges with the same orientation share one angle-weighted tangent.
// UVs here are v up (OBJ); for glTF's top-left UVs negate w. Returns a
// channel of dimension 4 with one index per corner (equal frames share a
// value). Errors: Error(InvalidInput, name) for a mesh that is not all
// triangles, or lacks UVs or normals. Cost: O(corners log corners).
Channel mikktspace_tangents(const Mesh& mesh, const std::string& name);

// The unit normal a texel of an encoded map stands for (its inverse up to
// quantisation); for tests and tools that compare maps.
Vec3 decode_normal(const Image& map, int x, int y);

}  // namespace meshtex::normalmap
