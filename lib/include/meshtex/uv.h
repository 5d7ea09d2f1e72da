// meshtex uv: giving a mesh (u, v) coordinates. Surfaces of revolution from
// a profile curve, projections (sphere, cylinder, planar, box) with their
// seams and poles, and the distortion metrics that tell how good any UV
// layout is. Exact where the mathematics is exact, graceful where it is
// singular (docs/uv-mapping.md).
#pragma once

#include <meshtex/core.h>
#include <meshtex/edge_map.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace meshtex::uv {

// ---------------------------------------------------------------------------
// Frames. Every cylindrical quantity (revolution, sphere and cylinder
// projections) is measured in one right-handed frame: `axis` is the pole or
// revolution axis, `seam` the direction where u = 0, and
// `side` = cross(axis, seam), so the angle theta about the axis runs from seam
// toward side and a point at angle theta and radius r is
// r*cos(theta)*seam + r*sin(theta)*side. With u increasing in theta and v
// along the axis, faces wound counter-clockwise in UV face outward.

struct Frame {
    Vec3 axis{0, 1, 0};
    Vec3 seam{1, 0, 0};
    Vec3 side{0, 0, -1};
};

// The frame about `axis` (normalised; must be non-zero). Without `seam`, the
// world axis least aligned with `axis` (the first of x, y, z on a tie) made
// perpendicular to it; so y gives seam x, z gives seam x, x gives seam y.
// A given `seam` is made perpendicular to the axis. Throws Error(Usage) for
// a zero axis or a seam parallel to it.
Frame make_frame(Vec3 axis, std::optional<Vec3> seam = std::nullopt);

// ---------------------------------------------------------------------------
// Surfaces of revolution (meshtex-revolve).

enum class VMode { ArcLength, Index };
inline constexpr NamedValue<VMode> kVModeNames[] = {{"arc-length", VMode::ArcLength}, {"index", VMode::Index}};
constexpr std::string_view name(VMode value) { return name_in(kVModeNames, value); }
constexpr std::optional<VMode> parse_v_mode(std::string_view text) { return parse_in<VMode>(kVModeNames, text); }
enum class ProfileSmoothing { None, CatmullRom, BSpline };
inline constexpr NamedValue<ProfileSmoothing> kProfileSmoothingNames[] = {
    {"none", ProfileSmoothing::None}, {"catmull-rom", ProfileSmoothing::CatmullRom},
    {"bspline", ProfileSmoothing::BSpline}
};
constexpr std::string_view name(ProfileSmoothing value) { return name_in(kProfileSmoothingNames, value); }
constexpr std::optional<ProfileSmoothing> parse_profile_smoothing(std::string_view text) {
    return parse_in<ProfileSmoothing>(kProfileSmoothingNames, text);
}

struct RevolveOptions {
    Vec3 axis{0, 1, 0};
    int segments = 32;                 // N, at least 3 for a full turn (ignored when tolerance > 0)
    double sweep_degrees = 360;        // (0, 360]; 360 welds the seam, less leaves the mesh open
    VMode v_mode = VMode::ArcLength;
    bool triangulate = false;          // triangles instead of quads
    double crease_angle_degrees = 30;  // profile turns sharper than this split the normals
    bool creases = false;              // also emit infinitely sharp OpenSubdiv creases on those rings
    // > 0: pick N (and the sampling of a smooth profile) as the smallest
    // that keeps the mesh within this distance of the true surface.
    double tolerance = 0;
    ProfileSmoothing smoothing = ProfileSmoothing::None;
    int samples_per_span = 8;          // smooth profile without tolerance: points per control span
};

struct RevolveResult {
    Mesh mesh;
    int segments = 0;                  // N used
    size_t profile_points = 0;         // rings after merging and sampling
    size_t merged_points = 0;          // repeated input points merged
    size_t poles = 0;                  // profile points on the axis
    size_t sharp_rings = 0;            // rings with split normals
    // Largest distance from the output faces to the true surface of
    // revolution (of the polyline, or of the smooth curve with smoothing),
    // measured at sample points on the faces, not estimated.
    double max_distance = 0;
};

// Revolves `profile` (radius, height) pairs about options.axis. Throws
// Error(InvalidInput, profile_name, ...) for fewer than 2 distinct points,
// total length 0, a negative radius or a non-finite value (also when a
// smooth curve dips below the axis), and Error(Usage) for bad options.
// Repeated points are merged with a warning in `diag`.
// The profile comes from read_profile (io.h).
RevolveResult revolve(const std::vector<Vec2>& profile, const RevolveOptions& options,
                      const std::string& profile_name, Diagnostics& diag);

// Throws Error(Usage) for options revolve() would reject; lets a program
// check its flags before reading any input.
void check_revolve_options(const RevolveOptions& options);

// ---------------------------------------------------------------------------
// Projections (meshtex-uv).

enum class Projection { Sphere, Cylinder, Planar, Box };
inline constexpr NamedValue<Projection> kProjectionNames[] = {
    {"sphere", Projection::Sphere}, {"cylinder", Projection::Cylinder}, {"planar", Projection::Planar},
    {"box", Projection::Box}
};
constexpr std::string_view name(Projection value) { return name_in(kProjectionNames, value); }
constexpr std::optional<Projection> parse_projection(std::string_view text) {
    return parse_in<Projection>(kProjectionNames, text);
}

struct ProjectionOptions {
    Projection map = Projection::Sphere;
    std::optional<Vec3> center;        // default: bounding-box centre
    // Sphere: pole axis (default y). Cylinder: axis (default: principal axis
    // of the vertices). Planar: the projection direction (default: the
    // bounding box's thinnest axis). Box: unused.
    std::optional<Vec3> axis;
    std::optional<Vec3> seam;          // direction of u = 0 (sphere, cylinder); planar: the u direction
    std::optional<Vec2> height_range;  // cylinder: axis coordinates mapped to v = 0 and 1
    bool planar_caps = false;          // cylinder: faces facing along the axis get planar caps
    double cap_angle_degrees = 45;     // a face is a cap within this angle of the axis
    bool replace = false;              // overwrite existing UVs (otherwise Error(Usage))
};

struct ProjectionResult {
    Frame frame;                       // the frame used (sphere, cylinder)
    Vec3 center;
    size_t seam_faces = 0;             // faces unwrapped across u = 0/1
    size_t pole_corners = 0;           // corners on the axis given their face's u
    size_t pierced_faces = 0;          // faces the axis passes through, split at the pierce point
    size_t cap_faces = 0;              // cylinder faces given planar caps
};

// Replaces mesh.uv with the projection. All arithmetic is in double relative
// to the centre. Keeps every other attribute; may add vertices (and their
// faces) where the axis pierces a face. Throws Error(Usage) when the mesh
// already has UVs and !options.replace, Error(InvalidInput, name) for a mesh
// the projection cannot map (no faces, non-finite positions, zero extent).
ProjectionResult project(Mesh& mesh, const ProjectionOptions& options, const std::string& name);

// ---------------------------------------------------------------------------
// Distortion metrics (meshtex-info, every UV program's --report). Faces are
// measured as fan triangles. Following Sander et al. 2001: Gamma >= gamma
// are the singular values of the Jacobian of the map UV -> 3D per triangle.

struct DistortionOptions {
    int overlap_resolution = 1024;     // raster test grid over one UV tile; 0 skips it
};

struct DistortionMetrics {
    size_t triangles = 0;              // fan triangles measured
    size_t degenerate_uv = 0;          // zero UV area: left out of stretch figures
    size_t degenerate_3d = 0;          // zero surface area: left out too
    // sqrt(sum(0.5*(Gamma^2+gamma^2)*A3d) / sum(A3d)) * sqrt(sum(Auv)/sum(A3d)):
    // 1 is isometric up to a global scale.
    double l2_stretch = 0;
    double linf_stretch = 0;           // max Gamma, same normalisation
    double angle_distortion = 0;       // area-weighted mean Gamma/gamma (1 is conformal)
    double area_distortion = 0;        // area-weighted mean max(s, 1/s), s = normalised area ratio
    size_t charts = 0;                 // UV-connected components
    size_t flipped = 0;                // orientation against its chart's net orientation
    size_t spanning = 0;               // faces wider than half the texture in u or v
    size_t overlap_texels = 0;         // texel centres strictly inside >= 2 triangles (repeat-wrapped)
    double overlap_fraction = 0;       // overlap_texels / covered texels
    int overlap_resolution = 0;
    // Texel density per face, sqrt(Auv / A3d) in UV units per world unit
    // (multiply by a resolution for texels); spread = p95 / p5, area-weighted.
    double density_min = 0, density_max = 0, density_spread = 0;
};

// Throws Error(Usage) when the mesh has no UVs or overlap_resolution is
// outside [0, 16384].
DistortionMetrics measure_distortion(const Mesh& mesh, const DistortionOptions& options = {});

// ---------------------------------------------------------------------------
// UV charts: the faces of a mesh grouped into UV-connected components (the
// charts the distortion metrics and meshtex-check measure per chart).

struct Charts {
    std::vector<uint32_t> chart_of_face;   // chart index per face, numbered in order of first face
    size_t count = 0;
};

// Two faces are in one chart when they share an edge whose ends have the same
// UV index in both faces (a seam, where the UV indices differ, separates
// them); charts are the connected components of that relation. A face shares
// no edge with itself, so every face is in exactly one chart. The mesh must
// pass find_mesh_defect() and have UVs. Cost: one edge map (build_edge_map)
// plus near-linear union-find; independent of the thread count.
Charts find_charts(const Mesh& mesh);
// The same from an edge map the caller already built (build_edge_map).
Charts find_charts(const Mesh& mesh, const EdgeMap& map);

// ---------------------------------------------------------------------------
// Atlas (meshtex-atlas): charts, flattening and packing for a mesh without
// usable UVs. The mesh is first centred and scaled to unit diagonal in
// double, so the charts do not depend on its size or position.
//
// Segmentation grows charts greedily from the largest unassigned face over
// consistently oriented manifold edges while the face normal stays within
// `cone_degrees` of the chart's mean normal, accepting a face only when the
// chart stays a topological disk (so closed and annular charts never form).
// Each chart is flattened by CGAL's LSCM with two far-apart border vertices
// pinned, relaxed by `arap_iterations` as-rigid-as-possible steps (Liu et
// al. 2008; kept only where they lower the stretch without flipping), and
// checked (finite, no flipped or degenerate triangle, boundary not
// self-intersecting, vertex angle sums at most 2 pi); a chart that fails or
// whose L2 stretch exceeds `max_stretch` is split in two and retried, down
// to single faces, which are laid out isometrically. Then neighbouring
// charts are merged, cheapest first (normal spread of the merged chart plus
// the part of the smaller chart's boundary left open), in rounds of disjoint
// pairs, each merge kept when the merged chart is a disk that flattens
// validly within `merge_stretch` (xatlas' chart merging). Faces of zero area
// (or naming a vertex twice) get charts of their own with a small valid UV
// triangle. Charts are rotated to their minimal-area bounding rectangle and
// packed at one texel density into a `resolution` square with `padding`
// texels around every chart: on texel bitmaps (xatlas style), each chart's
// touched texels, dilated by the padding, at the lowest free place of the
// square in the quarter turn with the lowest top, largest first.

struct AtlasOptions {
    int resolution = 1024;             // atlas side in texels, [16, 16384]
    int padding = 4;                   // free texels around each chart (charts 2 * padding apart)
    double texel_density = 0;          // texels per world unit; 0: the largest that fits
    double max_stretch = 1.25;         // per-chart L2 stretch bound, >= 1
    double cone_degrees = 60;          // normal cone half-angle of a chart, (0, 90]
    // Neighbouring charts are merged while the merged chart's L2 stretch
    // stays within this bound (>= 1; 0: no merging). Off by default, as is
    // ARAP, until they stop costing bake accuracy: with merging at 1.02 and
    // 10 ARAP steps, spot's height round trip at 1024 (e2e
    // bake_transfer_accuracy) came out 2.2x less accurate (Hausdorff 0.00319
    // against 0.00143), and kitten's unwrap took 6x as long.
    double merge_stretch = 0;
    int arap_iterations = 0;           // ARAP steps after LSCM per chart, [0, 100]; 0: LSCM only
    bool replace = false;              // overwrite existing UVs (otherwise Error(Usage))
    // Progress of make_atlas, in faces weighted by stage (segmenting 1,
    // flattening 6, packing 2, validating 1). Does not change the result.
    ProgressSink progress{};
};

struct AtlasResult {
    size_t charts = 0;
    size_t failed_flattenings = 0;     // charts CGAL's result was rejected for, then split
    size_t stretch_splits = 0;         // charts split for exceeding max_stretch
    size_t degenerate_faces = 0;       // zero-area faces given charts of their own
    size_t merges = 0;                 // pairs of neighbouring charts merged into one
    double seam_texels = 0;            // UV length of chart-boundary sides on other charts' faces, both sides
    double texel_density = 0;          // texels per world unit used
    size_t covered_texels = 0;         // texel centres strictly inside a UV triangle
    double utilisation = 0;            // covered_texels / resolution^2
    double l2_stretch = 0, linf_stretch = 0;   // Sander et al., as measure_distortion
    // Validation of the written layout: all three must be 0 for a usable atlas.
    size_t flipped = 0;                // faces against their chart's orientation
    size_t overlapping_texels = 0;     // raster test at `resolution`
    size_t bad_angle_vertices = 0;     // chart-boundary vertices with UV angle sum over 2 pi
    std::vector<std::pair<std::string, double>> stage_seconds;   // wall time: segment, flatten, merge, pack, validate
    std::vector<std::pair<std::string, double>> stage_cpu_seconds;   // the same stages' process CPU time
    bool valid() const { return flipped == 0 && overlapping_texels == 0 && bad_angle_vertices == 0; }
};

// Replaces mesh.uv with a packed atlas: one UV value per (chart, vertex),
// face-varying. Every other attribute is kept. Throws Error(Usage) when the
// mesh has UVs and !options.replace, or for options out of range (also a
// texel_density whose charts do not fit the square);
// Error(InvalidInput, name) for a mesh that has no faces, a non-finite
// position or no face of non-zero area. A layout that fails validation is
// still written into `mesh`; the caller checks result.valid(). The result
// does not depend on the thread count. Cost: near-linear in the faces for
// segmentation; LSCM solves one sparse system (LDLT) per chart and retry,
// ARAP factors one more and back-substitutes twice per iteration; every
// merge tried flattens the merged chart again, and a round tries each chart
// at most once, so merging costs up to one flattening of the mesh per round
// (bunny: 3.5 times the CPU time without it, kitten 6 times); packing rasterizes every chart in 4 turns and, per chart, scans the rows
// of the square, every column of a row at once, with a few word operations
// per run of taken texels met, per trial scale and strategy (up to three
// orders, run in parallel), with 11 trial scales when the density is not
// given.
AtlasResult make_atlas(Mesh& mesh, const AtlasOptions& options, const std::string& name);

}  // namespace meshtex::uv
