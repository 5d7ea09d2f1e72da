// meshtex bake: solid (3D procedural) textures baked into a mesh's UV atlas
// (reference: shared/reference/solid.md). Each texel is traced to its
// surface point through the texel-space rasterizer (raster::rasterize) and
// the owning triangle's affine UV-to-surface map, the texture is averaged
// over the texel's footprint on a regular n x n grid, and the gutters
// around every chart are shaded with the texture itself, evaluated where
// the chart's triangles continue past their edges, so both sides of a seam
// sample one continuous field; whatever lies beyond the padding is filled
// by pull-push.
#pragma once

#include <meshtex/core.h>
#include <meshtex/texture.h>

#include <string>
#include <string_view>
#include <vector>

namespace meshtex::bake {

// ===========================================================================
// Texture specification (lib/bake/solid_texture.cpp, colour_ramp.cpp)

// Which coordinates feed the texture. meshtex's readers apply every
// transform a file carries (glTF node matrices) and hand over one mesh, so
// for any mesh read from a file Object and World are the same positions,
// the raw ones; both names exist so that pipelines can say what they mean.
// Normalised maps the bounding box into the unit cube, p' = (p - min) / L
// with L the longest side of the box (aspect kept), so a texture's scale
// means the same on every mesh whatever its units.
enum class Space : uint8_t { Object, World, Normalised };

// A colour ramp: stops at ascending positions, each a linear RGB colour;
// values between stops interpolate in linear light, values outside clamp to
// the end stops. Empty: no ramp (grey data output).
struct RampStop {
    double position = 0;
    Vec3 linear;
};
struct Ramp {
    std::vector<RampStop> stops;
    bool empty() const { return stops.empty(); }
    // The colour at t. Precondition: not empty. Cost: a search over the stops.
    Vec3 at(double t) const;
};

// Parses a ramp: a name (grey, marble, wood, granite) or stops
// "POS:RRGGBB,POS:RRGGBB,..." with POS ascending numbers and RRGGBB sRGB
// hex colours (decoded with texture::srgb_to_linear). Throws
// Error(Usage) naming the malformed stop. Cost: linear in the text.
Ramp parse_ramp(std::string_view text);

// The expression a built-in texture name stands for, or `text` itself when
// it is not one: stripes = stripes(x), marble = marble(p), wood = wood(p),
// granite = granite(p), checker-3d (or checker) = checker(p). Parameters are
// given through the expression form, e.g. "marble(p, 2, 4, 2, 8)".
std::string texture_expression(std::string_view text);

// A solid texture as both the baker and the renderer (meshtex-render
// --solid) evaluate it: the expression, the map from object coordinates to
// texture coordinates, and the ramp. Thread-safe (const).
class SolidTexture final : public texture::SolidShader {
public:
    // Compiles `texture` (a built-in name or an expression). `bounds` (the
    // mesh's bounding box) is used by Space::Normalised only. Throws
    // Error(Usage, "", "bake::SolidTexture(texture) 'TEXT': column N: ...") for a bad
    // expression, Error(InvalidInput) for Normalised with an empty or
    // non-finite box.
    SolidTexture(std::string_view texture, Ramp ramp, Space space, const Box3& bounds);

    // The scalar texture at object-space point p, filtered over an object-space
    // footprint of width `footprint` (0: a point sample).
    double value(Vec3 p, double footprint = 0) const;
    // value() through the ramp, in linear RGB; (v, v, v) without a ramp.
    Vec3 colour(Vec3 p, double footprint = 0) const override;
    bool coloured() const { return !ramp_.empty(); }

    // Texture coordinates are (p - origin) * scale.
    Vec3 origin() const { return origin_; }
    double scale() const { return scale_; }

private:
    texture::SolidExpression expression_;
    Ramp ramp_;
    Vec3 origin_;
    double scale_ = 1;
};

// ===========================================================================
// The bake (lib/bake/solid_bake.cpp)

// What the samples past a UV seam evaluate (gutters and the outer halves of
// border texels).
enum class Gutter : uint8_t {
    // Fold about the shared 3D edge onto the adjacent face: the gutter holds
    // what the surface holds across the seam (Blender's adjacent-faces
    // margin, in 3D).
    Fold,
    // Extend the triangle's plane past the seam: the texture along straight
    // lines, so filtering across the chart's edge sees a smooth function
    // instead of the fold's kink.
    Extend,
};

struct BakeOptions {
    int width = 1024, height = 1024;   // 1 .. 16384 each
    // n: a regular n x n grid of sub-samples per texel (1 .. 16). Each
    // sub-sample is clamped at the texel's footprint / n, so that octaves a
    // sub-sample grid cannot hold fade out instead of aliasing.
    int samples = 2;
    // > 0: ignore `samples` and pick the smallest n in {1, 2, 4, 8, 16} whose
    // estimated error (see BakeResult::error_estimate) is at most this.
    double tolerance = 0;
    // Gutter texels (rings around every chart) shaded with the texture;
    // mip level L stays seamless with at least 2^L. 0 .. 4096.
    int padding = 16;
    Gutter gutter = Gutter::Extend;
};

// Throws Error(Usage) naming the first option out of range.
void check_bake_options(const BakeOptions& options);

struct BakeResult {
    // width x height; 1 channel (the value) without a ramp, else 3 (linear
    // RGB); unclamped. Every texel is set.
    Image image;
    int samples = 0;                 // n used
    // RMS over a fixed subset of up to 4096 covered texels of the difference
    // between each texel's n x n and 2n x 2n means (of the value): an
    // estimate of the error left by n x n sampling.
    double error_estimate = 0;
    size_t probe_texels = 0;         // the subset's size
    size_t covered_texels = 0;       // owned by a triangle (centre or conservative)
    size_t gutter_texels = 0;        // shaded within the padding
    size_t filled_texels = 0;        // beyond it, filled by pull-push
    size_t overlapping_texels = 0;   // centres under more than one triangle
    size_t degenerate_uv_triangles = 0;
    size_t folded_samples = 0;       // sub-samples folded across a UV seam
    size_t evaluations = 0;          // texture evaluations, probes included
};

// Bakes `texture` into `mesh`'s UV layout (polygons triangulated as fans).
// Texel (i, j) covers [i, i+1) x [j, j+1) in texel space (raster.h); its
// sub-samples sit at (i + (a + 0.5) / n, j + (b + 0.5) / n) and map to the
// surface through the owning triangle, or, past its edges, through the
// neighbour sharing that edge in UV (walking up to 8 triangles), and past a
// UV seam as options.gutter says (a mesh boundary always extends the plane).
// Footprint: the longer of the surface's steps per texel along x and y
// (|J e_x|, |J e_y| of the triangle's Jacobian). Gutter texels (up to
// `padding` rings away from the covered ones) take the triangle of their
// nearest covered texel (Euclidean, rings propagated in a fixed order).
// Measured seam jumps (tests/bake/test_bake_seams.cpp, a cube of six
// islands at 1024 x 1024, bilinear fetches of both sides at mip levels
// 0-3): on a field smooth at the texel scale, extended gutters stay below
// 0.0008 at every level, folded ones reach 0.008 at level 3; on the 6-octave
// marble both are dominated by the islands' different texel grids (RMS
// 0.005-0.056 either way, folding some 1.5 times lower). Deterministic for
// any thread count. Throws Error(InvalidInput, mesh_name) when the mesh has
// no UVs or no faces. Cost: (covered + gutter texels) n^2 evaluations plus
// the probes; memory about 30 bytes per texel besides the image.
BakeResult bake_solid(const Mesh& mesh, const SolidTexture& texture, const BakeOptions& options,
                      const std::string& mesh_name = "");

// Fills the texels of `image` whose `filled` entry is 0 by pull-push
// (Gortler et al. 1996): a coverage-weighted pyramid is pulled down to
// 1 x 1, then each empty texel takes the bilinear value of the level
// below it. Deterministic. Cost: 4/3 of the image in memory and time.
void pull_push(Image& image, const std::vector<uint8_t>& filled);

}  // namespace meshtex::bake
