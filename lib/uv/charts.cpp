// UV-connected components by union-find over the edges of the edge map.
#include <meshtex/disjoint_sets.h>
#include <meshtex/uv.h>

#include <algorithm>

namespace meshtex::uv {

// The UV indices a side gives the edge's ends (v0, v1), packed so that equal
// keys mean a UV-continuous join.
static uint64_t uv_key(const Mesh& mesh, const Edge& edge, EdgeSide side) {
    uint32_t start = side.corner, end = side_end_corner(mesh, side);
    if (mesh.face_vertices[start] != edge.v0) std::swap(start, end);
    return uint64_t(mesh.uv.indices[start]) << 32 | mesh.uv.indices[end];
}

Charts find_charts(const Mesh& mesh) { return find_charts(mesh, build_edge_map(mesh)); }

Charts find_charts(const Mesh& mesh, const EdgeMap& map) {
    DisjointSets sets(mesh.face_count());
    std::vector<std::pair<uint64_t, uint32_t>> keyed;   // (key, face) of a non-manifold edge
    for (size_t e = 0; e < map.edge_count(); ++e) {
        const EdgeSide* sides = map.sides.data() + map.side_offsets[e];
        uint32_t uses = map.use_count(e);
        if (uses == 2) {
            if (uv_key(mesh, map.edges[e], sides[0]) == uv_key(mesh, map.edges[e], sides[1]))
                sets.join(sides[0].face, sides[1].face);
        } else if (uses > 2) {
            // Sorting by key keeps many faces on one edge near-linear.
            keyed.clear();
            for (uint32_t k = 0; k < uses; ++k) keyed.push_back({uv_key(mesh, map.edges[e], sides[k]), sides[k].face});
            std::sort(keyed.begin(), keyed.end());
            for (size_t k = 1; k < keyed.size(); ++k)
                if (keyed[k].first == keyed[k - 1].first) sets.join(keyed[k].second, keyed[k - 1].second);
        }
    }
    Charts charts;
    charts.chart_of_face.resize(mesh.face_count());
    for (uint32_t f = 0; f < mesh.face_count(); ++f) {
        uint32_t root = sets.find(f);
        // A root is its set's smallest face (DisjointSets), so it is numbered before its members.
        charts.chart_of_face[f] = root == f ? uint32_t(charts.count++) : charts.chart_of_face[root];
    }
    return charts;
}

}  // namespace meshtex::uv
