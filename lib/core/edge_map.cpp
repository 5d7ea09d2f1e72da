// Edge table: face sides bucketed by their smaller vertex (a counting sort),
// then each bucket sorted by (larger vertex, corner). Buckets are small for
// meshes of bounded valence, so the build is linear, and it writes every
// array once at its final size: on 2 million triangles, fresh memory is what
// costs.
#include <meshtex/edge_map.h>

#include <cassert>

namespace meshtex {

// Calls fn(face, corner, from, to) for every side of every face, in face order.
template <class Fn>
static void for_each_side(const Mesh& mesh, Fn fn) {
    const uint32_t* vertices = mesh.face_vertices.data();
    for (uint32_t f = 0; f < mesh.face_count(); ++f) {
        uint32_t begin = mesh.face_offsets[f], end = mesh.face_offsets[f + 1];
        for (uint32_t c = begin; c < end; ++c)
            fn(f, c, vertices[c], vertices[c + 1 < end ? c + 1 : begin]);
    }
}

// The larger vertex of a side, which orders the sides within a bucket.
static uint32_t far_vertex(const Mesh& mesh, EdgeSide side) {
    return std::max(mesh.face_vertices[side.corner], mesh.face_vertices[side_end_corner(mesh, side)]);
}

// Sorts the sides of buckets [first, last) by (far vertex, corner) and stores
// each bucket's number of distinct far vertices, its edge count.
static void sort_buckets(const Mesh& mesh, const std::vector<uint32_t>& bucket_begin, size_t first, size_t last,
                         std::vector<EdgeSide>& sides, std::vector<uint32_t>& edge_counts) {
    std::vector<std::pair<uint64_t, EdgeSide>> keyed;
    for (size_t v = first; v < last; ++v) {
        keyed.clear();
        for (uint32_t i = bucket_begin[v]; i < bucket_begin[v + 1]; ++i)
            keyed.push_back({uint64_t(far_vertex(mesh, sides[i])) << 32 | sides[i].corner, sides[i]});
        std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        uint32_t edges = 0;
        for (size_t k = 0; k < keyed.size(); ++k) {
            sides[bucket_begin[v] + k] = keyed[k].second;
            edges += k == 0 || keyed[k].first >> 32 != keyed[k - 1].first >> 32;
        }
        edge_counts[v] = edges;
    }
}

// Writes the edges of buckets [first, last), edge_begin[v] being the first
// edge of bucket v.
static void emit_edges(const Mesh& mesh, const std::vector<uint32_t>& bucket_begin,
                       const std::vector<uint32_t>& edge_begin, size_t first, size_t last, EdgeMap& map) {
    for (size_t v = first; v < last; ++v) {
        uint32_t e = edge_begin[v], previous = UINT32_MAX;
        for (uint32_t i = bucket_begin[v]; i < bucket_begin[v + 1]; ++i) {
            uint32_t far = far_vertex(mesh, map.sides[i]);
            if (far == previous) continue;
            map.edges[e] = {uint32_t(v), far};
            map.side_offsets[e++] = i;
            previous = far;
        }
    }
}

EdgeMap build_edge_map(const Mesh& mesh) {
    const size_t vertex_count = mesh.vertex_count();
    EdgeMap map;

    // Counting sort on the smaller vertex: bucket_begin[v] .. bucket_begin[v+1].
    std::vector<uint32_t> bucket_begin(vertex_count + 1, 0);
    for_each_side(mesh, [&](uint32_t, uint32_t, uint32_t a, uint32_t b) {
        assert(a < vertex_count && b < vertex_count);
        if (a != b) ++bucket_begin[std::min(a, b)];
    });
    for (size_t v = 1; v <= vertex_count; ++v) bucket_begin[v] += bucket_begin[v - 1];
    map.sides.resize(bucket_begin[vertex_count]);
    // Filling each bucket from its end leaves bucket_begin at the bucket
    // starts (and bucket_begin[vertex_count] at the total).
    for_each_side(mesh, [&](uint32_t f, uint32_t c, uint32_t a, uint32_t b) {
        if (a != b) map.sides[--bucket_begin[std::min(a, b)]] = {f, c};
    });

    const size_t grain = 1 << 14;
    std::vector<uint32_t> edge_begin(vertex_count + 1, 0);
    parallel_for(vertex_count, grain, [&](size_t first, size_t last) {
        sort_buckets(mesh, bucket_begin, first, last, map.sides, edge_begin);
    });
    uint32_t edges = 0;
    for (size_t v = 0; v <= vertex_count; ++v) edges += std::exchange(edge_begin[v], edges);

    map.edges.resize(edges);
    map.side_offsets.resize(size_t(edges) + 1);
    map.side_offsets[edges] = uint32_t(map.sides.size());
    parallel_for(vertex_count, grain, [&](size_t first, size_t last) {
        emit_edges(mesh, bucket_begin, edge_begin, first, last, map);
    });
    return map;
}

}  // namespace meshtex
