// weld_vertices (draco_mesh.h): vertex arrays back into an indexed mesh,
// each channel's bit-identical values numbered in order of first use by the
// corners. The numbering is inherently a pass in corner order; here it is
// split so that the hashing, which is what costs (a million random probes
// into tables of tens of megabytes), runs in parallel:
//   1. the used vertices are listed once in order of first use (shared by
//      every channel);
//   2. per channel, each listed vertex's value is hashed, and the list is
//      partitioned into kShards by the hash's top bits, order kept, so equal
//      values fall in one shard;
//   3. each shard, in parallel, finds for each of its vertices the first
//      listed vertex with the same value (a table of a shard fits in cache);
//   4. a pass in list order numbers the vertices that are their value's
//      first, and every other one takes its first's number.
// Shards and chunks do not depend on the thread count, and step 4 numbers
// exactly as one pass over the corners would, so the mesh is the same
// bytes for any thread count.
#include "draco_mesh.h"
#include "flat_index.h"

#include <cstring>

namespace meshtex::io {

namespace {

constexpr uint32_t kNone = UINT32_MAX;
constexpr int kShardBits = 6;
constexpr size_t kShards = size_t(1) << kShardBits;
constexpr size_t kGrain = size_t(1) << 15;

using Key = FlatIndex<uint64_t, 4>::Key;

// The vertices the corners use, each once, in order of first use.
std::vector<uint32_t> first_use_order(const std::vector<uint32_t>& corners, size_t vertex_count) {
    std::vector<uint8_t> seen(vertex_count, 0);
    std::vector<uint32_t> order;
    order.reserve(vertex_count);
    for (uint32_t v : corners)
        if (!seen[v]) seen[v] = 1, order.push_back(v);
    return order;
}

Key key_of(const double* value, int dim) {
    Key key{};
    std::memcpy(key.data(), value, sizeof(double) * size_t(dim));
    return key;
}

// Positions in `order` grouped by shard (each group ascending), and where
// each shard's group begins (kShards + 1 entries).
struct Shards {
    std::vector<uint32_t> members, begin;
};

Shards shard_by_hash(const std::vector<double>& per_vertex, int dim, const std::vector<uint32_t>& order) {
    std::vector<uint8_t> shard(order.size());
    parallel_for(order.size(), kGrain, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i)
            shard[i] = uint8_t(FlatIndex<uint64_t, 4>::hash(key_of(&per_vertex[size_t(order[i]) * dim], dim)) >>
                               (64 - kShardBits));
    });
    Shards s;
    s.begin.assign(kShards + 1, 0);
    for (uint8_t k : shard) ++s.begin[k + 1];
    for (size_t k = 0; k < kShards; ++k) s.begin[k + 1] += s.begin[k];
    std::vector<uint32_t> next(s.begin.begin(), s.begin.end() - 1);
    s.members.resize(order.size());
    for (size_t i = 0; i < order.size(); ++i) s.members[next[shard[i]]++] = uint32_t(i);
    return s;
}

// For each position in `order`, the first position whose vertex has a
// bit-identical value (itself for a value's first).
std::vector<uint32_t> first_of_value(const std::vector<double>& per_vertex, int dim, const std::vector<uint32_t>& order) {
    const Shards shards = shard_by_hash(per_vertex, dim, order);
    std::vector<uint32_t> first(order.size());
    parallel_for(kShards, 1, [&](size_t b, size_t e) {
        for (size_t k = b; k < e; ++k) {
            const uint32_t* member = shards.members.data() + shards.begin[k];
            const size_t count = shards.begin[k + 1] - shards.begin[k];
            FlatIndex<uint64_t, 4> values(count);
            std::vector<uint32_t> first_of_index;   // the first position of each distinct value
            first_of_index.reserve(count);
            for (size_t m = 0; m < count; ++m) {
                const uint32_t i = member[m];
                auto [index, added] = values.insert(key_of(&per_vertex[size_t(order[i]) * dim], dim));
                if (added) first_of_index.push_back(i);
                first[i] = first_of_index[index];
            }
        }
    });
    return first;
}

// Numbers the bit-identical values of a per-vertex array in order of first
// use by the corners; fills `values` and one index per corner.
void weld_channel(const std::vector<double>& per_vertex, int dim, const std::vector<uint32_t>& corners,
                  const std::vector<uint32_t>& order, std::vector<double>& values, std::vector<uint32_t>& indices) {
    const std::vector<uint32_t> first = first_of_value(per_vertex, dim, order);
    std::vector<uint32_t> number(order.size());
    uint32_t count = 0;
    for (size_t i = 0; i < order.size(); ++i) number[i] = first[i] == i ? count++ : number[first[i]];
    values.resize(size_t(count) * dim);
    std::vector<uint32_t> value_of_vertex(per_vertex.size() / dim, kNone);
    parallel_for(order.size(), kGrain, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            value_of_vertex[order[i]] = number[i];
            if (first[i] == i)
                std::memcpy(&values[size_t(number[i]) * dim], &per_vertex[size_t(order[i]) * dim], sizeof(double) * dim);
        }
    });
    indices.resize(corners.size());
    parallel_for(corners.size(), kGrain, [&](size_t b, size_t e) {
        for (size_t c = b; c < e; ++c) indices[c] = value_of_vertex[corners[c]];
    });
}

}  // namespace

Mesh weld_vertices(const VertexArrays& arrays) {
    Mesh mesh;
    const std::vector<uint32_t> order = first_use_order(arrays.triangles, arrays.vertex_count());
    std::vector<double> positions;
    weld_channel(arrays.positions, 3, arrays.triangles, order, positions, mesh.face_vertices);
    mesh.positions.resize(positions.size() / 3);
    for (size_t i = 0; i < mesh.positions.size(); ++i)
        mesh.positions[i] = {positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]};
    size_t faces = arrays.triangles.size() / 3;
    mesh.face_offsets.resize(faces + 1);
    for (size_t f = 0; f <= faces; ++f) mesh.face_offsets[f] = uint32_t(3 * f);
    auto weld = [&](const std::vector<double>& per_vertex, int dim, Channel& channel) {
        weld_channel(per_vertex, dim, arrays.triangles, order, channel.values, channel.indices);
    };
    if (!arrays.uvs.empty()) weld(arrays.uvs, 2, mesh.uv);
    if (!arrays.normals.empty()) weld(arrays.normals, 3, mesh.normal);
    if (!arrays.tangents.empty()) weld(arrays.tangents, 4, mesh.tangent);
    if (!arrays.uvs.empty())
        for (const std::vector<double>& set : arrays.extra_uvs) weld(set, 2, mesh.extra_uvs.emplace_back(Channel{2, {}, {}}));
    return mesh;
}

}  // namespace meshtex::io
