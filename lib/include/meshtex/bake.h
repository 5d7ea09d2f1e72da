// meshtex bake: solid (3D procedural) textures baked into a mesh's UV atlas
// (docs/solid-textures.md). Each texel is traced to its
// surface point through the texel-space rasterizer (raster::rasterize) and
// the owning triangle's affine UV-to-surface map, the texture is averaged
// over the texel's footprint on a regular n x n grid, and the gutters
// around every chart are shaded with the texture itself, evaluated where
// the chart's triangles continue past their edges, so both sides of a seam
// sample one continuous field; whatever lies beyond the padding is filled
// by pull-push.
#pragma once

#include <meshtex/core.h>
#include <meshtex/solid.h>

#include <string>
#include <vector>

namespace meshtex::bake {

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
inline constexpr NamedValue<Gutter> kGutterNames[] = {{"extend", Gutter::Extend}, {"fold", Gutter::Fold}};
constexpr std::string_view name(Gutter value) { return name_in(kGutterNames, value); }
constexpr std::optional<Gutter> parse_gutter(std::string_view text) { return parse_in<Gutter>(kGutterNames, text); }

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
    // Progress of the bake, in image rows shaded. Does not change the result.
    ProgressSink progress{};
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
BakeResult bake_solid(const Mesh& mesh, const texture::SolidTexture& texture, const BakeOptions& options,
                      const std::string& mesh_name = "");

}  // namespace meshtex::bake
