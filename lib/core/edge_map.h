// Internal edge table of a polygon mesh: every face side grouped by the
// unordered vertex pair it joins. Used by the statistics and validation code;
// not part of the public API.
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

// The corner a side ends at.
inline uint32_t side_end_corner(const Mesh& mesh, EdgeSide side) {
    uint32_t next = side.corner + 1;
    return next < mesh.face_offsets[side.face + 1] ? next : mesh.face_offsets[side.face];
}

}  // namespace meshtex
