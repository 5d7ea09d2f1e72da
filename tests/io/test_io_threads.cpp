// Thread independence of the io paths that run in parallel: writing glTF
// and GLB (corner points, attributes and their bounds, indices), reading a
// GLB back (welding) and compare_meshes give the same bytes and values for
// 1, 2 and 3 threads, on a mesh large enough for several vertex tasks (2^17
// vertices each) and many chunks of corners. The corner points the writer
// finds are checked against a plain serial numbering in order of first use.
#include <meshtex/io.h>

#include "fixtures/gltf_builder.h"
#include "fixtures/meshes.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <functional>
#include <initializer_list>
#include <map>

namespace meshtex {
namespace {

using json = nlohmann::json;
using testing::split_glb;

// A 420 x 420 grid (177241 vertices, 352800 triangles) with what stresses
// the writer: UV seams (every 7th column's vertices take another UV in the
// faces to their right), normals of length 2 on every 5th row (normalised
// on write), tangents of which some have w = 0.5 (made +1), two materials
// alternating by rows, and -0.0 beside 0.0 in the positions (the bounds
// keep the first met).
Mesh stress_grid() {
    constexpr int n = 420;
    Mesh mesh = testing::uv_grid(n, [](int i, int j) {
        return Vec3{i == 0 && j % 2 ? -0.0 : double(i) / n, double(j) / n, std::sin(0.1 * i) * 0.01};
    });
    const size_t vertices = mesh.vertex_count();
    for (size_t v = 0; v < vertices; ++v) {
        mesh.uv.values.insert(mesh.uv.values.end(), {0.5, double(v) / double(vertices)});
        mesh.normal.values.insert(mesh.normal.values.end(), {0, 0, v / (n + 1) % 5 == 0 ? 2.0 : 1.0});
        mesh.tangent.values.insert(mesh.tangent.values.end(), {1, 0, 0, v % 11 == 0 ? 0.5 : -1.0});
    }
    mesh.normal.indices = mesh.tangent.indices = mesh.face_vertices;
    mesh.materials.resize(2);
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const size_t row = f / (2 * n), column = f % (2 * n) / 2;
        for (uint32_t c = mesh.face_begin(f); c < mesh.face_begin(f + 1); ++c)
            if (mesh.face_vertices[c] % (n + 1) == column && column % 7 == 0)
                mesh.uv.indices[c] = uint32_t(vertices + mesh.face_vertices[c]);
        mesh.face_material.push_back(uint32_t(row % 2));
    }
    return mesh;
}

const Mesh& mesh() {
    static const Mesh m = stress_grid();
    return m;
}

// Runs `f` with `threads` threads, then restores the default.
template <class F>
auto with_threads(int threads, F f) {
    set_thread_count(threads);
    auto result = f();
    set_thread_count(0);
    return result;
}

std::string write_as(MeshFormat format, int threads) {
    return with_threads(threads, [&] { return testing::write_bytes(mesh(), format); });
}


}  // namespace

TEST(IoThreads, GltfAndGlbBytesAreTheSameForAnyThreadCount) {
    for (MeshFormat format : {MeshFormat::Glb, MeshFormat::Gltf}) {
        const std::string one = write_as(format, 1);
        EXPECT_EQ(write_as(format, 2), one) << mesh_format_name(format);
        EXPECT_EQ(write_as(format, 3), one) << mesh_format_name(format);
    }
}

// Each distinct (vertex, uv, normal, tangent) of a corner is one glTF
// vertex, numbered in order of first use: the indices of both primitives
// (materials 0 and 1) are the serial numbering's.
TEST(IoThreads, GlbVerticesAreTheCornerTuplesInOrderOfFirstUse) {
    const Mesh& m = mesh();
    std::map<std::array<uint32_t, 4>, uint32_t> number;
    std::vector<uint32_t> point_of_corner;
    for (size_t c = 0; c < m.corner_count(); ++c) {
        const std::array<uint32_t, 4> tuple{m.face_vertices[c], m.uv.indices[c], m.normal.indices[c],
                                            m.tangent.indices[c]};
        point_of_corner.push_back(number.try_emplace(tuple, uint32_t(number.size())).first->second);
    }
    const auto [doc, bin] = split_glb(write_as(MeshFormat::Glb, 2));
    EXPECT_EQ(doc["accessors"][0]["count"], number.size());
    const json& primitives = doc["meshes"][0]["primitives"];
    ASSERT_EQ(primitives.size(), 2u);
    for (uint32_t material = 0; material < 2; ++material) {
        std::vector<uint32_t> expected;
        for (size_t f = 0; f < m.face_count(); ++f)
            if (m.face_material[f] == material)
                expected.insert(expected.end(), point_of_corner.begin() + ptrdiff_t(3 * f),
                                point_of_corner.begin() + ptrdiff_t(3 * f + 3));
        const json& accessor = doc["accessors"][primitives[material]["indices"].get<size_t>()];
        const json& view = doc["bufferViews"][accessor["bufferView"].get<size_t>()];
        ASSERT_EQ(accessor["componentType"], 5125);
        std::vector<uint32_t> indices(accessor["count"].get<size_t>());
        std::memcpy(indices.data(), bin.data() + view["byteOffset"].get<size_t>(), indices.size() * 4);
        EXPECT_EQ(indices, expected) << "material " << material;
    }
}

TEST(IoThreads, GlbReadsBackTheSameMeshForAnyThreadCount) {
    const std::string glb = write_as(MeshFormat::Glb, 1);
    auto read = [&](int threads) {
        return with_threads(threads, [&] { return testing::read_bytes(glb, MeshFormat::Glb); });
    };
    const Mesh one = read(1);
    for (int threads : {2, 3}) testing::expect_same_arrays(one, read(threads));
}

TEST(IoThreads, CompareMeshesGivesTheSameFiguresForAnyThreadCount) {
    const Mesh back = testing::read_bytes(write_as(MeshFormat::Glb, 1), MeshFormat::Glb);   // renumbered
    Mesh moved = mesh();   // same topology: compared corner by corner
    moved.positions[12345] = moved.positions[12345] + Vec3{1e-3, 0, 0};
    for (const Mesh* other : std::initializer_list<const Mesh*>{&back, &moved}) {
        auto compare = [&](int threads) {
            return with_threads(threads, [&] { return compare_meshes(mesh(), *other); });
        };
        const MeshDifference one = compare(1);
        for (int threads : {2, 3}) {
            const MeshDifference d = compare(threads);
            EXPECT_EQ(d.topology_matches, one.topology_matches);
            EXPECT_EQ(d.max_position_error, one.max_position_error);
            EXPECT_EQ(d.max_uv_error, one.max_uv_error);
            EXPECT_EQ(d.max_normal_error, one.max_normal_error);
        }
    }
}

}  // namespace meshtex
