// weld_vertices (lib/io/vertex_weld.cpp): the values of each channel
// numbered in order of first use by the corners, as one pass over the
// corners with a map would number them, for any thread count. The arrays
// span many chunks and every shard of the parallel weld, with values
// repeated near and far apart, unused vertices and -0.0 beside 0.0.
#include "../../lib/io/draco_mesh.h"

#include <gtest/gtest.h>

#include <bit>
#include <map>
#include <random>

namespace meshtex {
namespace {

// One pass over the corners: each new bit pattern takes the next number.
void reference_weld(const std::vector<double>& per_vertex, int dim, const std::vector<uint32_t>& corners,
                    std::vector<double>& values, std::vector<uint32_t>& indices) {
    std::map<std::vector<uint64_t>, uint32_t> number;
    for (uint32_t v : corners) {
        std::vector<uint64_t> key(static_cast<size_t>(dim));
        for (int k = 0; k < dim; ++k) key[size_t(k)] = std::bit_cast<uint64_t>(per_vertex[size_t(v) * dim + k]);
        auto [it, added] = number.try_emplace(key, uint32_t(number.size()));
        if (added)
            for (int k = 0; k < dim; ++k) values.push_back(per_vertex[size_t(v) * dim + k]);
        indices.push_back(it->second);
    }
}

// 150,000 vertices drawing their values from small pools (so many repeat),
// used by 300,000 triangles in a random order; every 97th vertex unused.
io::VertexArrays random_arrays() {
    std::mt19937 random(5);
    const size_t vertices = 150000;
    io::VertexArrays a;
    auto pick = [&](size_t pool, int dim, std::vector<double>& out) {
        for (int k = 0; k < dim; ++k) {
            const uint32_t r = uint32_t(random() % pool);
            out.push_back(r == 0 && k == 0 ? -0.0 : double(r) / 7);
        }
    };
    for (size_t v = 0; v < vertices; ++v) {
        pick(60000, 3, a.positions);
        pick(500, 2, a.uvs);
        pick(50, 3, a.normals);
        pick(7, 4, a.tangents);
    }
    a.extra_uvs.emplace_back();
    for (size_t v = 0; v < vertices; ++v) pick(100000, 2, a.extra_uvs[0]);
    for (size_t c = 0; c < 900000; ++c) {
        uint32_t v = uint32_t(random() % vertices);
        if (v % 97 == 0) ++v;
        a.triangles.push_back(v);
    }
    return a;
}

void expect_channel(const Channel& channel, const std::vector<double>& per_vertex, int dim,
                    const std::vector<uint32_t>& corners) {
    std::vector<double> values;
    std::vector<uint32_t> indices;
    reference_weld(per_vertex, dim, corners, values, indices);
    EXPECT_EQ(channel.indices, indices);
    ASSERT_EQ(channel.values.size(), values.size());
    for (size_t i = 0; i < values.size(); ++i)
        ASSERT_EQ(std::bit_cast<uint64_t>(channel.values[i]), std::bit_cast<uint64_t>(values[i])) << i;
}

TEST(VertexWeld, NumbersValuesInOrderOfFirstUseForAnyThreadCount) {
    const io::VertexArrays arrays = random_arrays();
    for (int threads : {1, 2, 3}) {
        SCOPED_TRACE(threads);
        set_thread_count(threads);
        const Mesh mesh = io::weld_vertices(arrays);
        set_thread_count(0);
        std::vector<double> positions;
        for (const Vec3& p : mesh.positions) positions.insert(positions.end(), {p.x, p.y, p.z});
        expect_channel(Channel{3, positions, mesh.face_vertices}, arrays.positions, 3, arrays.triangles);
        expect_channel(mesh.uv, arrays.uvs, 2, arrays.triangles);
        expect_channel(mesh.normal, arrays.normals, 3, arrays.triangles);
        expect_channel(mesh.tangent, arrays.tangents, 4, arrays.triangles);
        ASSERT_EQ(mesh.extra_uvs.size(), 1u);
        expect_channel(mesh.extra_uvs[0], arrays.extra_uvs[0], 2, arrays.triangles);
        EXPECT_EQ(mesh.face_count(), arrays.triangles.size() / 3);
    }
}

}  // namespace
}  // namespace meshtex
