// The mesh as the preview renderer's shader reads it: fan triangles indexing
// each attribute's values. Internal to lib/render.
#pragma once

#include <meshtex/render.h>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace meshtex::render::detail {

// Edge bits of a triangle: bit k set names the edge opposite corner k.
using EdgeBits = uint8_t;

// One attribute: its values and, per triangle corner, which value it reads.
// Values stay per value (per vertex for smooth normals) instead of being
// gathered per corner: a mesh of 1.5M triangles would otherwise allocate and
// fault in ~290 MB per frame, most of the set-up's cost.
template <class T>
struct Attribute {
    std::vector<T> values;
    // Three per triangle, or empty when the attribute is indexed like the
    // positions (Scene::indices): smooth normals, per-vertex UVs.
    std::vector<uint32_t> indices;
};

// The three values of triangle t's corners.
template <class T>
using Corners = std::array<T, 3>;

struct Scene {
    std::vector<raster::ClipPosition> clip;   // per vertex
    std::vector<uint32_t> indices;    // three position indices per triangle
    std::span<const Vec3> positions;  // the input mesh's: the Scene must not outlive it
    Attribute<Vec3> normal;
    Attribute<Vec2> uv;               // no values: not needed
    Attribute<Vec3> tangent;          // no values: the mesh has none, or no map needs them
    std::vector<double> tangent_sign; // per tangent value, the MikkTSpace w
    // Per triangle: the edges that are edges of the input polygon, not
    // diagonals of its fan.
    std::vector<EdgeBits> polygon_edges;
    // Per triangle, when asked: the polygon edges that are UV seams
    // (uv_seam_edges); else empty.
    std::vector<EdgeBits> seam_edges;

    const uint32_t* corner_indices(size_t t, const std::vector<uint32_t>& own) const {
        return (own.empty() ? indices : own).data() + t * 3;
    }
    Corners<Vec3> triangle_positions(size_t t) const {
        const uint32_t* i = indices.data() + t * 3;
        return {positions[i[0]], positions[i[1]], positions[i[2]]};
    }
    template <class T>
    Corners<T> corners(const Attribute<T>& a, size_t t) const {
        const uint32_t* i = corner_indices(t, a.indices);
        return {a.values[i[0]], a.values[i[1]], a.values[i[2]]};
    }
};

struct SceneNeeds {
    bool uv = false;
    bool tangents = false;
    bool seams = false;
};

// Triangulates `input` as fans (face of n corners: n - 2 consecutive
// triangles (v0, vk+1, vk+2)) into index arrays over the mesh's values; clip
// positions through `camera`. Without a normal channel, the normals are
// smooth_vertex_normals of the fan triangles. Preconditions: the mesh is
// valid, has UVs when needs.uv or needs.seams; it outlives the Scene.
// Cost: O(corners); 4 bytes per triangle corner and channel whose indices
// differ from the positions', plus a copy of the channels' values.
Scene build_scene(const Mesh& input, const Camera& camera, const SceneNeeds& needs);

// Per corner c of `mesh` (before triangulation): whether the polygon edge
// from corner c to the next corner of its face is a UV seam: an edge of one
// face only (a UV boundary), of more than two (non-manifold), or whose two
// faces give either of its ends different UV indices. Edges are matched by
// their position indices; sorted, so deterministic. Precondition: the mesh
// has UVs. Cost: O(corners log corners).
std::vector<uint8_t> uv_seam_edges(const Mesh& mesh);

}  // namespace meshtex::render::detail
