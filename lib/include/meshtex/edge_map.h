// meshtex core: the edge table of a polygon mesh, every face side grouped by
// the unordered vertex pair it joins. What the statistics, the checks, UV
// charts, the atlas and the subdivision topology find boundaries, seams and
// non-manifold edges with.
#pragma once

#include <meshtex/core.h>

namespace meshtex {

// The side of `face` that runs from corner `corner` to the next corner of the
// face (the first corner after the last).
struct EdgeSide {
    uint32_t face, corner;
};

struct Edge {
    uint32_t v0, v1;   // v0 < v1
};

// The edges of a mesh and the sides that use each: one side is a boundary
// edge, two a manifold edge (consistently oriented when they run in opposite
// directions), more a non-manifold edge. Memory: 12 bytes per edge and 8 per
// side.
struct EdgeMap {
    std::vector<Edge> edges;              // sorted by (v0, v1)
    std::vector<uint32_t> side_offsets;   // edge e has sides[side_offsets[e] .. side_offsets[e+1])
    std::vector<EdgeSide> sides;          // sorted by (v0, v1, face, corner)

    size_t edge_count() const { return edges.size(); }
    uint32_t use_count(size_t e) const { return side_offsets[e + 1] - side_offsets[e]; }
};

// Builds the edge table of a mesh that passes find_mesh_defect(). A side
// whose two corners name the same vertex joins no pair and is left out.
// Sorting the (min vertex, max vertex, face, corner) tuples is done as a
// counting sort on the min vertex followed by a sort of each vertex's bucket,
// so the cost is O(corners + vertices) plus the sort of the largest buckets;
// the result does not depend on the thread count.
EdgeMap build_edge_map(const Mesh& mesh);

// The corner a side of `mesh` ends at (the face's next corner, wrapping
// round to its first).
inline uint32_t side_end_corner(const Mesh& mesh, EdgeSide side) {
    uint32_t next = side.corner + 1;
    return next < mesh.face_offsets[side.face + 1] ? next : mesh.face_offsets[side.face];
}

}  // namespace meshtex
