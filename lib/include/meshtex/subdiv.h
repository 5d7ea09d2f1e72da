// meshtex subdiv: subdivision surfaces through OpenSubdiv (Far), with every
// scheme option set explicitly, because OpenSubdiv's own defaults (no
// boundary interpolation, UVs interpolated linearly everywhere) are not what
// users expect (Sdc::Options: VTX_BOUNDARY_NONE, FVAR_LINEAR_ALL).
#pragma once

#include <meshtex/core.h>

#include <functional>
#include <string>

namespace meshtex::subdiv {

enum class Scheme { CatmullClark, Loop, Bilinear };
inline constexpr NamedValue<Scheme> kSchemeNames[] = {
    {"catmull-clark", Scheme::CatmullClark}, {"loop", Scheme::Loop}, {"bilinear", Scheme::Bilinear}
};
constexpr std::string_view name(Scheme value) { return name_in(kSchemeNames, value); }
constexpr std::optional<Scheme> parse_scheme(std::string_view text) { return parse_in<Scheme>(kSchemeNames, text); }

// How the vertex boundary is interpolated (Sdc::Options::VtxBoundaryInterpolation).
enum class Boundary { None, Edge, EdgeAndCorner };
inline constexpr NamedValue<Boundary> kBoundaryNames[] = {
    {"none", Boundary::None}, {"edge", Boundary::Edge}, {"edge-and-corner", Boundary::EdgeAndCorner}
};
constexpr std::string_view name(Boundary value) { return name_in(kBoundaryNames, value); }
constexpr std::optional<Boundary> parse_boundary(std::string_view text) {
    return parse_in<Boundary>(kBoundaryNames, text);
}

// How face-varying data (UVs, normals) is interpolated, from smooth
// everywhere (Smooth, OpenSubdiv's FVAR_LINEAR_NONE) to linear everywhere
// (All). The names follow OpenSubdiv's FVarLinearInterpolation.
enum class UvInterpolation { Smooth, CornersOnly, CornersPlus1, CornersPlus2, Boundaries, All };
// Smooth is "none": no linear interpolation, as OpenSubdiv's FVAR_LINEAR_NONE.
inline constexpr NamedValue<UvInterpolation> kUvInterpolationNames[] = {
    {"none", UvInterpolation::Smooth}, {"corners-only", UvInterpolation::CornersOnly},
    {"corners-plus1", UvInterpolation::CornersPlus1}, {"corners-plus2", UvInterpolation::CornersPlus2},
    {"boundaries", UvInterpolation::Boundaries}, {"all", UvInterpolation::All}
};
constexpr std::string_view name(UvInterpolation value) { return name_in(kUvInterpolationNames, value); }
constexpr std::optional<UvInterpolation> parse_uv_interpolation(std::string_view text) {
    return parse_in<UvInterpolation>(kUvInterpolationNames, text);
}

// Catmull-Clark's rule for triangles: the scheme's own, or the smoother
// weights of Sdc::Options::TRI_SUB_SMOOTH.
enum class TriangleRule { CatmullClark, Smooth };
inline constexpr NamedValue<TriangleRule> kTriangleRuleNames[] = {
    {"catmull-clark", TriangleRule::CatmullClark}, {"smooth", TriangleRule::Smooth}
};
constexpr std::string_view name(TriangleRule value) { return name_in(kTriangleRuleNames, value); }
constexpr std::optional<TriangleRule> parse_triangle_rule(std::string_view text) {
    return parse_in<TriangleRule>(kTriangleRuleNames, text);
}

struct SubdivideOptions {
    Scheme scheme = Scheme::CatmullClark;
    int levels = 1;                               // uniform refinement levels, 0..10
    bool limit = false;                           // move the output vertices onto the limit surface
    bool limit_normals = false;                   // with limit: write the limit surface's normals
    Boundary boundary = Boundary::EdgeAndCorner;
    // Keeps UV seams and chart corners where users expect them (Maya's and
    // RenderMan's "edge and corner"; Blender's "Keep Corners, Junctions").
    UvInterpolation uv_interpolation = UvInterpolation::CornersPlus1;
    TriangleRule triangle_rule = TriangleRule::CatmullClark;
    // > 0: edges whose dihedral angle exceeds this many degrees become
    // infinitely sharp creases (in addition to the mesh's own creases).
    double crease_angle_degrees = 0;
    // > 0: instead of uniform levels, tessellate the limit surface, each face
    // only as finely as it needs for every output facet to lie within this
    // distance of the limit (see subdivide()). Object units, or with
    // tolerance_relative a fraction of the bounding-box diagonal.
    double tolerance = 0;
    bool tolerance_relative = false;
    // With a tolerance: the most output faces. When meeting the tolerance
    // would take more, the output is the finest tessellation within this
    // budget, and the result says the tolerance was not met.
    size_t max_faces = 50'000'000;
    // Progress of subdivide(): uniformly, in refinement steps (the topology,
    // then each channel's values); with a tolerance, in base faces measured
    // and tessellated. Does not change the result.
    ProgressSink progress{};
};

struct SubdivideResult {
    Mesh mesh;
    int levels = 0;                    // uniform levels in the output
    int limit_levels = 0;              // levels refined to evaluate the limit (>= levels)
    size_t angle_creases = 0;          // edges made sharp by crease_angle_degrees
    double max_sharpness = 0;          // largest finite semi-sharp crease or corner value

    // With a tolerance:
    double tolerance = 0;              // the absolute tolerance applied
    double max_distance = 0;           // measured: the largest facet error of the output
    bool tolerance_met = true;         // false: a limit stopped the refinement (the two below)
    bool budget_exceeded = false;      // max_faces stopped it: the output meets a larger tolerance
    bool rate_capped = false;          // a face's finest cells (2^-20 of it) still missed the tolerance
    int max_rate = 0;                  // most segments any base edge was cut into
    size_t split_faces = 0;            // base faces cut into cells (squares, triangles) near extraordinary vertices
    size_t faces_without_limit = 0;    // left out: holes, boundary faces under Boundary::None
    // The coarsest uniform level whose limit tessellation could meet the
    // tolerance (at the level below, some face measurably fails) and its faces.
    int uniform_levels = 0;
    size_t uniform_faces = 0;
};

// Throws Error(Usage) for options subdivide() would reject; lets a program
// check its flags before reading any input.
void check_subdivide_options(const SubdivideOptions& options);

// Refines `mesh` uniformly, or with a tolerance adaptively.
//
// Uniform: UVs and normals are carried as face-varying data,
// so seams stay seams; tangents are dropped (they no longer fit the surface;
// a warning in diag). Creases and corners of the refined mesh are kept with
// their decayed sharpness, so the output can be refined again.
// With a tolerance: the output is a tessellation of the limit surface
// (OpenSubdiv's Bfr), its vertices on the limit. Each base face (each
// quadrant of a non-quad face under Catmull-Clark and bilinear, which are
// refined once first) gets the fewest segments per edge at which every
// facet's linear interpolation lies within the tolerance of the limit at the
// facet's edge midpoints and centre; each edge takes the larger rate of its
// two faces so the output is watertight. A quad face that no rate up to 128
// brings within the tolerance (next to an extraordinary vertex) has its
// parameter domain cut into squares, each split until it meets the
// tolerance, their sides matched so there are no cracks or T-junctions. The
// measured maximum is reported, not estimated; when max_faces (or Loop's
// 128-segment cap on triangles) stops the refinement, the output is the
// finest within it, a warning in diag gives the distance reached, and
// tolerance_met is false. UVs are evaluated on their own limit (split where the base
// UVs are); limit normals are written when the input had normals or
// limit_normals is set; creases are not carried (the output is not a control
// mesh). Cost: about 10 limit evaluations per output facet.
//
// Throws Error(InvalidInput, name, ...) for a mesh OpenSubdiv rejects or a
// non-triangle face under Loop (naming the face) or a max_faces below the
// faces of the coarsest tessellation, Error(Usage) for bad options.
SubdivideResult subdivide(const Mesh& mesh, const SubdivideOptions& options, const std::string& name,
                          Diagnostics& diag);

// ---------------------------------------------------------------------------
// Adaptive tessellation of the limit surface, the mechanism under
// subdivide()'s tolerance, open to other error measures (displace's).

// A point of the limit surface.
struct LimitPoint {
    Vec3 position;
    Vec3 normal;      // unit; zero where the surface has no tangent plane
    double uv[2] = {0, 0};
};

// What an error measure sees of one output facet: its corners on the limit
// surface, and how far its linear interpolation strays from the limit at its
// edge midpoints and centre (for a quad, against the midpoints of both
// diagonals, so the bound holds however a renderer splits it).
struct FacetSamples {
    const LimitPoint* corners[4] = {};
    int corner_count = 0;
    double position_error = 0;   // max |interpolated position - limit position|
    double normal_error = 0;     // max |interpolated unit normal - limit unit normal|
};

// The error of one facet; the facet is fine when it is at most the tolerance.
using FacetError = std::function<double(const FacetSamples&)>;

struct TessellationResult {
    Mesh mesh;                     // positions on the limit, UVs if the input had them, normals if asked
    double max_error = 0;          // largest facet error of the output
    bool met = true;               // false: some face stayed above the tolerance (the limits below)
    bool budget_exceeded = false;  // SubdivideOptions::max_faces stopped the refinement
    int max_rate = 0;              // most segments any base edge was cut into
    size_t split_faces = 0;        // base faces whose domain was cut into cells
    size_t faces_without_limit = 0;   // base faces left out: holes, boundary faces under Boundary::None
    size_t angle_creases = 0;      // edges made sharp by options.crease_angle_degrees
    // The coarsest uniform level whose limit tessellation could meet the
    // tolerance (at the level below, some face measurably fails) and its faces.
    int uniform_levels = 0;
    size_t uniform_faces = 0;
};

// Tessellates the limit surface of `mesh` under `options` (levels, limit and
// tolerance ignored) so that every facet's `error` is at most `tolerance`,
// as subdivide() describes for its tolerance. `normals`: write the limit
// normals. Throws as subdivide().
TessellationResult tessellate_to_tolerance(const Mesh& mesh, const SubdivideOptions& options, double tolerance,
                                           const FacetError& error, bool normals, const std::string& name);

}  // namespace meshtex::subdiv
