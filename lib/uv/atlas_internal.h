// Atlas internals (uv.h, "Atlas"): the normalised surface, charts and the
// steps make_atlas chains. Internal to the uv module.
#pragma once

#include <meshtex/core.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace meshtex::uv {

// Every choice the atlas makes (seed, growth order, cone, split, pins,
// stretch bound, pack order, alignment) compares keys rounded to 2^-20 of
// the quantity's range, ties going to the lower face, vertex or chart
// index. A moved, scaled or quarter-turned copy of a mesh has a normalised
// input that differs in its last bits (about 1e-10 at 1e6 from the origin):
// unrounded, every near tie of a symmetric mesh is a coin toss on those
// bits; rounded, a choice changes only when a value falls within them of a
// grid line, about once in 10^4 choices for that offset (issue 21).
constexpr int kDecisionBits = 20;
inline int64_t decision_key(double value, double range = 1) {
    return std::llround(value / range * double(int64_t(1) << kDecisionBits));
}

// The mesh's faces over positions centred on the bounding box (rounded to a
// grid, see atlas_surface.cpp) and scaled to unit diagonal, with what
// charting needs per face. A copy of the mesh moved by whole grid steps or
// scaled by a power of two has the very same normalised positions.
struct AtlasSurface {
    const Mesh* mesh = nullptr;
    std::vector<Vec3> positions;        // normalised
    double scale = 1;                   // world length = normalised length * scale
    std::vector<Vec3> normal;           // unit Newell normal per face (0 for degenerate faces)
    std::vector<double> area;           // per face, normalised units
    std::vector<bool> degenerate;       // zero area (relative) or a vertex named twice
    // Per corner: the face across the side from this corner to the next, when
    // that side is a manifold edge of two faces traversing it in opposite
    // directions (so the pair is consistently oriented); else kNoFace.
    std::vector<uint32_t> across;
};

constexpr uint32_t kNoFace = UINT32_MAX;

// Throws Error(InvalidInput, name) for a mesh without faces, with a
// non-finite position, zero extent, or no face of usable area.
AtlasSurface make_atlas_surface(const Mesh& mesh, const std::string& name);

// A chart: faces (ascending) and, once flattened, a UV per corner of those
// faces (concatenated in face order, corners in face order).
struct AtlasChart {
    std::vector<uint32_t> faces;
    std::vector<Vec2> uv;
    bool degenerate = false;   // a zero-area face: packed into one texel whatever the scale
};

// Region growing (atlas_segment.cpp). Every non-degenerate face of `faces`
// (ascending) ends up in exactly one returned chart, each a topological disk
// grown over AtlasSurface::across; with cone_cos > -1, a face joins only
// while its normal is within the cone of the chart's mean normal. Seeds are
// the largest unassigned faces (ties by index). max_area > 0 stops a chart
// once it reaches that area (used to split a chart in two).
std::vector<AtlasChart> grow_charts(const AtlasSurface& surface, const std::vector<uint32_t>& faces,
                                    double cone_cos, double max_area = 0);

// Splits a chart of two or more faces into at least two disks, the first
// grown from the face farthest from the chart's centroid up to half its area.
std::vector<AtlasChart> split_chart(const AtlasSurface& surface, const AtlasChart& chart);

// A chart as an indexed triangle list over chart-local vertices, for the
// solver: local vertex i is mesh vertex `vertex[i]`; corner_vertex maps each
// corner of chart.faces (in order) to its local vertex.
struct ChartMesh {
    std::vector<uint32_t> vertex;
    std::vector<Vec3> position;
    std::vector<uint32_t> corner_vertex;
    std::vector<std::array<uint32_t, 3>> triangles;   // fan triangles of the faces, local vertices
};
ChartMesh make_chart_mesh(const AtlasSurface& surface, const AtlasChart& chart);

// Whether the chart mesh is one topological disk (Euler characteristic 1, a
// manifold with one boundary loop and no pinched vertex).
bool is_disk(const ChartMesh& chart);

// LSCM by CGAL (atlas_flatten_lscm.cpp, the one CGAL translation unit of
// the atlas) with two border vertices far apart pinned. One UV per local
// vertex, or nullopt when CGAL reports an error or the mesh is not a disk.
std::optional<std::vector<Vec2>> flatten_lscm(const ChartMesh& chart);

// As-rigid-as-possible relaxation (Liu et al. 2008; atlas_flatten_arap.cpp)
// of `uv`, one UV per local vertex of a layout without flipped triangles:
// `iterations` local/global steps over one factorisation, each step
// shortened until no triangle flips. Returns false, `uv` untouched, when
// nothing moved (no iterations, a flipped start, a failed factorisation).
// Overlaps of distant parts are not prevented: the caller checks the chart.
bool relax_arap(const ChartMesh& chart, std::vector<Vec2>& uv, int iterations);

// Lays a single face out true to size, its fan triangles unfolded about corner 0.
std::vector<Vec2> flatten_face(const AtlasSurface& surface, uint32_t face);

// Checks of a flattened chart (atlas_chart_check.cpp), on its corner UVs.
struct ChartCheck {
    bool finite = true;
    size_t flipped = 0;               // against the chart's net orientation
    size_t degenerate = 0;            // UV triangles of (relative) zero area
    size_t bad_angle_vertices = 0;    // boundary sum > 2 pi + eps, interior not 2 pi
    bool boundary_crosses = false;    // two boundary edges intersect
    double l2 = 1, linf = 1;          // Sander stretch of the chart
    double area_3d = 0, area_uv = 0;  // signed UV area (> 0: counter-clockwise)
    // UV area over the area of the UVs' convex hull: a long curved band or a
    // ragged chart fills little of the space it takes in the packing.
    double fill = 1;
    bool valid() const { return finite && !flipped && !degenerate && !bad_angle_vertices && !boundary_crosses; }
};
// `cm` is make_chart_mesh(surface, chart).
ChartCheck check_chart(const AtlasSurface& surface, const AtlasChart& chart, const ChartMesh& cm);

// Chart merging (atlas_merge.cpp): joins neighbouring charts, cheapest
// first, while the joined chart is a disk and `flatten` accepts it (returns
// it flattened; nullopt rejects). `charts` are flattened; the result is
// sorted by first face; `merges` counts the joins. Calls `flatten` on
// several threads at once; the result does not depend on their number.
std::vector<AtlasChart> merge_charts(const AtlasSurface& surface, std::vector<AtlasChart> charts,
                                     const std::function<std::optional<AtlasChart>(AtlasChart)>& flatten,
                                     size_t& merges);

// The UV length, in texels of a `resolution` square, of every chart-boundary
// side whose mesh edge a face of another chart also has; both sides of a
// seam count (atlas_seam_length.cpp). Charts are packed (UVs in [0, 1]).
double seam_texels(const Mesh& mesh, const std::vector<AtlasChart>& charts, int resolution);

// Packing (atlas_pack.cpp): rotates each chart to its minimal-area bounding
// rectangle, scales all by one factor (texels per normalised unit; 0: the
// largest that fits) and places their padded texel footprints on an
// occupancy bitmap of the resolution square (atlas_bitmap.h).
// Rewrites chart.uv in [0, 1]^2. Returns the texels per normalised unit
// used; throws Error(Usage) when a given density does not fit. The scale
// search (texels_per_unit 0) is a bisection of 12 halvings below the bound
// at which the charts' area fills the square; PackSearch::FromGuess (the
// default) starts it at 3/4 of the bound, PackSearch::Plain at 1/2 (kept
// for tests that compare the two). `trials`, when given, receives the work
// done: the trial scales (each rasterises every chart in 4 turns) and the
// strategy layouts tried.
enum class PackSearch { FromGuess, Plain };
struct PackTrials {
    size_t scales = 0, placements = 0;
};
double pack_charts(std::vector<AtlasChart>& charts, const Mesh& mesh, int resolution, int padding,
                   double texels_per_unit, PackSearch search = PackSearch::FromGuess, PackTrials* trials = nullptr);

}  // namespace meshtex::uv
