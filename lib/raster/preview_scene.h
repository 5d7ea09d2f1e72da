// The mesh as the preview renderer's shader reads it: triangles with their
// per-corner attributes laid out contiguously. Internal to lib/raster.
#pragma once

#include <meshtex/raster.h>

#include <cstdint>
#include <vector>

namespace meshtex::raster::detail {

// Edge bits of a triangle: bit k set names the edge opposite corner k.
using EdgeBits = uint8_t;

// The mesh as triangles, with every attribute the shader reads per corner
// (three per triangle), so a fragment reads its triangle's data contiguously.
struct Scene {
    std::vector<ClipPosition> clip;   // per vertex
    std::vector<uint32_t> indices;    // three per triangle
    std::vector<Vec3> position;       // per corner
    std::vector<Vec3> normal;         // per corner
    std::vector<Vec2> uv;             // per corner, or empty
    std::vector<Vec3> tangent;        // per corner, or empty (the mesh has none, or no map needs them)
    std::vector<double> tangent_sign; // per corner, the MikkTSpace w
    // Per triangle: the edges that are edges of the input polygon, not
    // diagonals of its fan.
    std::vector<EdgeBits> polygon_edges;
    // Per triangle, when asked: the polygon edges that are UV seams
    // (uv_seam_edges); else empty.
    std::vector<EdgeBits> seam_edges;
};

struct SceneNeeds {
    bool uv = false;
    bool tangents = false;
    bool seams = false;
};

// Triangulates `input` as fans (face of n corners: n - 2 consecutive
// triangles (v0, vk+1, vk+2)) and gathers the corners' attributes; clip
// positions through `camera`. Preconditions: the mesh is valid, has UVs when
// needs.uv or needs.seams. Cost: O(corners), a copy only of polygon meshes.
Scene build_scene(const Mesh& input, const Camera& camera, const SceneNeeds& needs);

// Per corner c of `mesh` (before triangulation): whether the polygon edge
// from corner c to the next corner of its face is a UV seam: an edge of one
// face only (a UV boundary), of more than two (non-manifold), or whose two
// faces give either of its ends different UV indices. Edges are matched by
// their position indices; sorted, so deterministic. Precondition: the mesh
// has UVs. Cost: O(corners log corners).
std::vector<uint8_t> uv_seam_edges(const Mesh& mesh);

}  // namespace meshtex::raster::detail
