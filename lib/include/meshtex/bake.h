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
#include <meshtex/normalmap.h>
#include <meshtex/solid.h>

#include <span>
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
    // region_width > 0: shade only the texels [region_x, region_x +
    // region_width) x [region_y, region_y + region_height) (a tile,
    // tiles.h); coverage, gutters and the probes are still the whole
    // image's, so every shaded texel is the whole bake's.
    int region_x = 0, region_y = 0, region_width = 0, region_height = 0;
    // false: texels beyond the padding (and outside the region) are left 0
    // and BakeResult::shaded says which were shaded, for a pull-push run by
    // the caller on the values the file stores (meshtex-bake does, so that
    // meshtex-assemble can run the same fill over joined tiles).
    bool fill = true;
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
    // With BakeOptions::fill false: 1 for every shaded texel, else 0;
    // width x height. Empty otherwise.
    std::vector<uint8_t> shaded;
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

// ===========================================================================
// Transfer from a detailed mesh (lib/bake/transfer_*.cpp): HIGH's detail
// baked into LOW's UV atlas by casting rays from LOW's surface (raycast.h),
// as xNormal, Substance and Blender's selected-to-active bakes do.

enum class TransferMap : uint8_t {
    Normal,         // HIGH's normal in LOW's MikkTSpace frame, encoded n / 2 + 1/2
    ObjectNormal,   // HIGH's normal in object space, encoded n / 2 + 1/2
    Height,         // signed distance from LOW to HIGH along LOW's normal (object units)
    Ao,             // ambient occlusion of HIGH: the unoccluded share of a cosine-weighted hemisphere
    Position,       // the hit point (object space)
    Curvature,      // mean curvature of HIGH at the hit (1 / object units; a sphere: +1/R)
    Thickness,      // mean distance through HIGH, inward, over a cosine-weighted hemisphere
    Texture,        // a texture of HIGH sampled through HIGH's UVs at the hit
};
inline constexpr NamedValue<TransferMap> kTransferMapNames[] = {
    {"normal", TransferMap::Normal},       {"object-normal", TransferMap::ObjectNormal},
    {"height", TransferMap::Height},       {"ao", TransferMap::Ao},
    {"position", TransferMap::Position},   {"curvature", TransferMap::Curvature},
    {"thickness", TransferMap::Thickness},
};
constexpr std::string_view name(TransferMap value) {
    return value == TransferMap::Texture ? "texture" : name_in(kTransferMapNames, value);
}
constexpr std::optional<TransferMap> parse_transfer_map(std::string_view text) {
    return parse_in<TransferMap>(kTransferMapNames, text);
}
// One map to bake. For TransferMap::Texture, `texture` (linear values;
// colour decoded from sRGB by the caller) is sampled bilinearly, repeating,
// at HIGH's UV set 0, and `name` names the map.
struct TransferRequest {
    TransferMap map = TransferMap::Normal;
    std::string name;
    const Image* texture = nullptr;
};

struct TransferOptions {
    int width = 1024, height = 1024;   // 1 .. 16384 each
    int samples = 1;                   // n: an n x n grid of rays per texel, 1 .. 16
    int padding = 16;                  // gutter texels shaded past every chart's edge, 0 .. 4096
    // How far rays reach from LOW's surface, both ways along its normal:
    // object units, or with max_distance_relative a fraction of LOW's
    // bounding-box diagonal. > 0.
    double max_distance = 0.05;
    bool max_distance_relative = true;
    // A mesh with LOW's topology: each ray starts at the cage's point with
    // the sample's barycentric coordinates and points at LOW's point, and
    // reaches max_distance past it; the nearest hit along it wins.
    const Mesh* cage = nullptr;
    int ao_rays = 64;                  // per sample, for Ao and Thickness; 1 .. 4096
    double ao_distance = 0;            // occluders beyond are ignored; 0: HIGH's bounding-box diagonal
    normalmap::YAxis y = normalmap::YAxis::Up;
    normalmap::Bitangent bitangent = normalmap::Bitangent::PerPixel;
    // Progress of the bake, in image rows. Does not change the result.
    ProgressSink progress{};
};

// Throws Error(Usage) naming the first option out of range.
void check_transfer_options(const TransferOptions& options);

struct TransferMapResult {
    TransferMap map = TransferMap::Normal;
    std::string name;                 // "normal", ..., or the texture's name
    Image image;                      // width x height; every texel set
    double min = 0, max = 0;          // range of the covered texels' values (channel 0 for 1-channel maps)
    // RMS over up to 4096 covered probe texels of the difference between
    // their n x n and 2n x 2n means: degrees between the two normals for
    // normal maps, the map's units otherwise (all channels).
    double error_estimate = 0;
};

struct TransferResult {
    std::vector<TransferMapResult> maps;   // in the order asked for
    // 1 where a covered texel's rays all missed (its value is pull-push
    // filled from its neighbours and counted below), else 0; width x height.
    std::vector<uint8_t> missed;
    int samples = 0;
    double max_distance = 0;           // in object units, as applied
    double ao_distance = 0;
    size_t covered_texels = 0, gutter_texels = 0, filled_texels = 0;
    size_t missed_texels = 0;          // covered texels without a hit
    size_t missed_samples = 0;         // samples of covered texels without a hit
    size_t overlapping_texels = 0, degenerate_uv_triangles = 0;
    size_t primary_rays = 0, secondary_rays = 0;   // from LOW, and for Ao and Thickness
    size_t probe_texels = 0;
    // Largest |Embree's float distance - the double refinement| of the hits
    // kept, and the scene's float spacing (raycast::Scene::float_spacing):
    // the numerical floor of the height map is the refined double's, some
    // 1e-16 of the model's size.
    double refinement = 0, float_spacing = 0;
};

// Bakes `maps` of `high` into `low`'s UV layout (UV set 0; both meshes'
// polygons triangulated as fans). Every texel of LOW's layout and its
// gutters (as bake_solid: texel coverage, the chart's plane extended past
// its edges, the nearest centre-covered triangle for gutter texels) takes
// n x n samples at (i + (a + 0.5) / n, j + (b + 0.5) / n); each sample is
// LOW's point P with its interpolated unit normal N, and a ray from P along
// N and one along -N, each reaching max_distance, of which the nearer hit
// on HIGH wins (or, with a cage, the one ray from the cage). A texel is
// the mean of its samples' values over those that hit (normals normalised
// after averaging). HIGH's normal is its normal channel, or smooth
// area-weighted normals where it has none, interpolated at the hit. Ao:
// `ao_rays` rays per hit over a cosine-weighted hemisphere about HIGH's
// normal, from a stratified sequence keyed by texel and sample (the same
// for any thread count), stopped by HIGH within ao_distance. Tangent
// space: LOW's MikkTSpace frames (normalmap::mikktspace_tangents), the
// exact inverse of the renderer's transform (normalmap::to_tangent_space).
// Texels past the padding, covered texels whose rays all missed, and the
// gutters of the maps that cast rays from the hit (ao, thickness, which
// vary slowly and cost ao_rays a sample) are filled by pull-push. Errors: Error(InvalidInput, low_name) for LOW
// without UVs or faces; Error(InvalidInput, high_name) for HIGH empty or
// not finite, or without UVs when a texture is asked for;
// Error(InvalidInput, cage_name) for a cage whose faces are not LOW's;
// Error(Usage) for a texture map without its texture, or no maps. Cost: about
// (covered + gutter texels) n^2 2 rays, plus covered texels n^2 ao_rays.
TransferResult bake_transfer(const Mesh& low, const Mesh& high, std::span<const TransferRequest> maps,
                             const TransferOptions& options,
                             const std::string& low_name = "", const std::string& high_name = "",
                             const std::string& cage_name = "");

}  // namespace meshtex::bake
