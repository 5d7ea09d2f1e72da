// meshtex normalmap: tangent-space normal maps from height maps
// (docs/normal-maps.md). Heights are data in [0, 1];
// a height of 1 stands for height_range world units over texels of
// texel_width x texel_height world units, so slopes have physical meaning
// and one setting carries across resolutions.
#pragma once

#include <meshtex/core.h>
#include <meshtex/image_rows.h>

#include <string>

namespace meshtex::normalmap {

// Derivative filters, all scaled to unit gain on a linear ramp. Measured
// accuracy on plane waves (docs/normal-maps.md): Central4 is the most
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
inline constexpr NamedValue<Filter> kFilterNames[] = {
    {"forward", Filter::Forward}, {"central", Filter::Central}, {"central4", Filter::Central4},
    {"sobel", Filter::Sobel}, {"scharr", Filter::Scharr}
};
constexpr std::string_view name(Filter value) { return name_in(kFilterNames, value); }
constexpr std::optional<Filter> parse_filter(std::string_view text) { return parse_in<Filter>(kFilterNames, text); }

enum class Wrap {
    Repeat,   // the map tiles: stencils wrap around
    Clamp,    // one-sided stencils at the edges, so a ramp keeps its slope there
};
inline constexpr NamedValue<Wrap> kWrapNames[] = {{"repeat", Wrap::Repeat}, {"clamp", Wrap::Clamp}};
constexpr std::string_view name(Wrap value) { return name_in(kWrapNames, value); }
constexpr std::optional<Wrap> parse_wrap(std::string_view text) { return parse_in<Wrap>(kWrapNames, text); }

// Which way the green channel points: OpenGL's +v up (glTF, Blender, Unity,
// Maya) or DirectX's down (Unreal, 3ds Max). They differ only by g -> 1 - g.
enum class YAxis { Up, Down };
inline constexpr NamedValue<YAxis> kYAxisNames[] = {{"up", YAxis::Up}, {"down", YAxis::Down}};
constexpr std::string_view name(YAxis value) { return name_in(kYAxisNames, value); }
constexpr std::optional<YAxis> parse_y_axis(std::string_view text) { return parse_in<YAxis>(kYAxisNames, text); }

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
    // Progress of either normal_map_from_height, in image rows done. Does
    // not change the result.
    ProgressSink progress{};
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

// The same map as rows computed when asked for (write_image encodes a PNG
// from them band by band, so the float map is never held whole). The
// height is checked and the stencils are built here, once; `height` must
// outlive the rows. options.progress is not used: the consumer counts.
ImageRows normal_map_rows(const Image& height, const ImageOptions& options, const std::string& name);

// ---------------------------------------------------------------------------
// Mesh mode: the height map laid over a mesh's UV layout.

enum class Space { Tangent, Object };
inline constexpr NamedValue<Space> kSpaceNames[] = {{"tangent", Space::Tangent}, {"object", Space::Object}};
constexpr std::string_view name(Space value) { return name_in(kSpaceNames, value); }
constexpr std::optional<Space> parse_space(std::string_view text) { return parse_in<Space>(kSpaceNames, text); }

// How the baker rebuilds the bitangent, as the renderer that will read the
// map does: per pixel, w * cross(n, t) from the interpolated n and t
// (Unreal, Blender, Unity HDRP), or interpolated from the vertices'
// (xNormal's default, Unity's built-in pipeline).
enum class Bitangent { PerPixel, PerVertex };
inline constexpr NamedValue<Bitangent> kBitangentNames[] = {
    {"per-pixel", Bitangent::PerPixel}, {"per-vertex", Bitangent::PerVertex}
};
constexpr std::string_view name(Bitangent value) { return name_in(kBitangentNames, value); }
constexpr std::optional<Bitangent> parse_bitangent(std::string_view text) {
    return parse_in<Bitangent>(kBitangentNames, text);
}

struct MeshOptions {
    // Filter, y axis, channel, height_range, strength and bits as in image
    // mode; the texel size comes from the mesh, and stencils never leave a
    // UV island (they fall back to lower-order or one-sided ones at its edge).
    ImageOptions image;
    Space space = Space::Tangent;
    Bitangent bitangent = Bitangent::PerPixel;
    int padding = 16;   // texels of gutter filled around every island
    // region_width > 0: only the texels [region_x, region_x + region_width)
    // x [region_y, region_y + region_height) of the map, each exactly as the
    // whole map has it (one tile of a map computed in parts, tiles.h): the
    // normals are computed `padding` texels around it, the reach of the
    // gutter's dilation, and the rest of the map is left empty.
    int region_x = 0, region_y = 0, region_width = 0, region_height = 0;
};

struct MeshBakeResult {
    Image map;                       // the encoded normal map, the height map's size (or the region's)
    // The triangulated mesh baked against, with the normals used and, in
    // tangent space, the MikkTSpace frames (Mesh::tangent), so a viewer can
    // read the map in exactly its frame.
    Mesh mesh;
    size_t covered_texels = 0;       // texels inside the layout, before padding (in the region)
    size_t overlapping_texels = 0;   // centres inside more than one triangle (overlapping UVs)
    size_t degenerate_uv_triangles = 0;   // no UV or surface area: their texels keep the unperturbed normal
};

void check_mesh_options(const MeshOptions& options);

// For each texel of the layout (raster::rasterize, conservative), the
// surface gradient of the height through its triangle's UV Jacobian:
// grad h = D strength (h_u grad u + h_v grad v) with grad u = (Pv x N) /
// (N . (Pu x Pv)), grad v = (N x Pu) / (N . (Pu x Pv)), and N' =
// normalize(N - grad h) from the interpolated normal N; so stretched,
// sheared and mirrored UVs give the true surface normal. In tangent space,
// N' is written in the MikkTSpace frame of the (fan-)triangulated mesh with
// the exact inverse of normalize(t.x T + t.y B + t.z N) on the unnormalised
// interpolated T, B and N. Then `padding` rings of gutter; the rest is the
// flat normal. A mesh without normals gets smooth area-weighted ones.
// Errors: as the image mode, and Error(InvalidInput, mesh_name) for a mesh
// without UVs or faces.
MeshBakeResult normal_map_from_height(const Image& height, const Mesh& mesh, const MeshOptions& options,
                                      const std::string& image_name, const std::string& mesh_name);

// MikkTSpace tangent frames (Mikkelsen 2008), the convention bakers and
// engines share: per face corner, a unit tangent (xyz) and a handedness
// sign w, +1 where the triangle keeps its UV orientation and -1 where the
// UVs are mirrored; the bitangent is w * cross(n, t). Corners with equal
// position, normal and UV are one vertex; triangles around it connected by
// shared edges with the same orientation share one angle-weighted tangent.
// UVs are v up, the convention the glTF reader and writer convert to, so
// the frames go into a glTF TANGENT attribute as they are (computing on raw
// top-left glTF UVs would flip w, glTF-Sample-Models#174). Returns a
// channel of dimension 4 with one index per corner (equal frames share a
// value). Errors: Error(InvalidInput, name) for a mesh that is not all
// triangles, or lacks UVs or normals. Cost: O(corners log corners).
Channel mikktspace_tangents(const Mesh& mesh, const std::string& name);

// The frame a renderer rebuilds at a point of a triangle from its corners'
// MikkTSpace tangents and normals, interpolated with barycentric weights b
// and not normalised (as a rasterizer interpolates them): t and n
// interpolated, b = sign * cross(n, t) per pixel or interpolated from the
// corners' per vertex, sign the interpolated handedness's.
struct TangentFrame {
    Vec3 tangent, bitangent, normal;
};
// `mesh` is a triangle mesh with normals and tangents; `face` its triangle.
TangentFrame tangent_frame(const Mesh& mesh, size_t face, const double b[3], Bitangent bitangent);

// The tangent-space unit vector t with normalize(t.x T + t.y B + t.z N) =
// `direction` (unit, object space): the exact inverse of the renderer's
// transform (rows B x N, N x T, T x B, signed by the frame's handedness),
// so a baked map shows the baked normal, not an orthonormalised frame's
// approximation. `y` Down negates t.y for DirectX-convention maps. A
// degenerate frame gives (0, 0, 1).
Vec3 to_tangent_space(const TangentFrame& frame, Vec3 direction, YAxis y);

// The unit normal a texel of an encoded map stands for (its inverse up to
// quantisation); for tests and tools that compare maps.
Vec3 decode_normal(const Image& map, int x, int y);

}  // namespace meshtex::normalmap
