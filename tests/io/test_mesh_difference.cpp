// compare_meshes: corner-by-corner when the topology matches, nearest
// position matching when faces and vertices were reordered.
#include <meshtex/io.h>

#include "fixtures/meshes.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

namespace meshtex {
namespace {

// An n x n grid of unit squares over [0, 1]^2, two triangles each, with
// per-vertex UVs equal to (x, y) and normals +z.
Mesh grid(int n) {
    Mesh mesh = testing::uv_grid(n, [n](int i, int j) { return Vec3{double(i) / n, double(j) / n, 0}; });
    mesh.normal.values = {0, 0, 1};
    mesh.normal.indices.assign(mesh.corner_count(), 0);
    return mesh;
}

// The same surface with faces in reverse order, each face's corners rotated
// and vertices renumbered backwards: what an encoder that reorders gives.
Mesh reordered(const Mesh& mesh) {
    Mesh out;
    const uint32_t n = uint32_t(mesh.vertex_count());
    out.positions.assign(mesh.positions.rbegin(), mesh.positions.rend());
    out.uv = mesh.uv;
    out.normal = mesh.normal;
    out.uv.indices.clear();
    out.normal.indices.clear();
    for (size_t f = mesh.face_count(); f-- > 0;) {
        const uint32_t b = mesh.face_begin(f);
        for (uint32_t k : {1u, 2u, 0u}) {
            out.face_vertices.push_back(n - 1 - mesh.face_vertices[b + k]);
            if (mesh.uv.present()) out.uv.indices.push_back(mesh.uv.indices[b + k]);
            if (mesh.normal.present()) out.normal.indices.push_back(mesh.normal.indices[b + k]);
        }
        out.face_offsets.push_back(uint32_t(out.face_vertices.size()));
    }
    return out;
}

TEST(MeshDifferenceTest, IdenticalMeshesHaveNoError) {
    const Mesh mesh = grid(4);
    const MeshDifference d = compare_meshes(mesh, mesh);
    EXPECT_TRUE(d.topology_matches);
    EXPECT_EQ(d.max_position_error, 0.0);
    EXPECT_EQ(d.max_uv_error, 0.0);
    EXPECT_EQ(d.max_normal_error, 0.0);
}

TEST(MeshDifferenceTest, SameTopologyComparesCornerByCorner) {
    const Mesh mesh = grid(4);
    Mesh other = mesh;
    other.positions[7] = other.positions[7] + Vec3{0, 3e-3, 4e-3};
    other.uv.values[2 * 5] += 0.01;
    other.normal.values = {0, 0.6, 0.8};
    const MeshDifference d = compare_meshes(mesh, other);
    EXPECT_TRUE(d.topology_matches);
    EXPECT_NEAR(d.max_position_error, 5e-3, 1e-15);
    EXPECT_NEAR(d.max_uv_error, 0.01, 1e-15);
    EXPECT_NEAR(d.max_normal_error, std::sqrt(0.36 + 0.04), 1e-15);
}

TEST(MeshDifferenceTest, ReorderedMeshIsMatchedByNearestPosition) {
    const Mesh mesh = grid(8);
    Mesh other = reordered(mesh);
    for (Vec3& p : other.positions) p = p + Vec3{3e-4, -4e-4, 0};
    other.uv.values[2 * 10 + 1] += 2e-3;
    const MeshDifference d = compare_meshes(mesh, other);
    EXPECT_FALSE(d.topology_matches);
    EXPECT_NEAR(d.max_position_error, 5e-4, 1e-12);
    EXPECT_NEAR(d.max_uv_error, 2e-3, 1e-12);
    EXPECT_EQ(d.max_normal_error, 0.0);
}

TEST(MeshDifferenceTest, SeamsAreNotErrors) {
    // Two triangles sharing an edge, each with its own UVs on it: the shared
    // positions have two UVs each, and either one is a match.
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    mesh.add_face({0, 1, 2});
    mesh.add_face({1, 3, 2});
    mesh.uv.values = {0, 0, 0.4, 0, 0, 0.4, 0.6, 0.6, 1, 0.6, 0.6, 1};
    mesh.uv.indices = {0, 1, 2, 3, 4, 5};
    const Mesh other = reordered(mesh);
    const MeshDifference d = compare_meshes(mesh, other);
    EXPECT_FALSE(d.topology_matches);
    EXPECT_EQ(d.max_position_error, 0.0);
    EXPECT_EQ(d.max_uv_error, 0.0);
}

TEST(MeshDifferenceTest, MissingGeometryCountsBothWays) {
    Mesh mesh = grid(2), half = grid(2);
    half.face_offsets.resize(half.face_offsets.size() - 4);  // drop the top row of squares
    half.face_vertices.resize(half.face_offsets.back());
    half.uv.indices.resize(half.face_vertices.size());
    half.normal.indices.resize(half.face_vertices.size());
    // The top row's vertices are referenced only by the dropped faces, 0.5 from the rest.
    EXPECT_NEAR(compare_meshes(mesh, half).max_position_error, 0.5, 1e-15);
    EXPECT_NEAR(compare_meshes(half, mesh).max_position_error, 0.5, 1e-15);
}

TEST(MeshDifferenceTest, ChannelInOneMeshOnlyIsInfinite) {
    const Mesh mesh = grid(2);
    Mesh bare = mesh;
    bare.uv = Channel{2, {}, {}};
    const MeshDifference d = compare_meshes(mesh, bare);
    EXPECT_TRUE(d.topology_matches);
    EXPECT_EQ(d.max_uv_error, HUGE_VAL);
    EXPECT_EQ(d.max_normal_error, 0.0);
    EXPECT_EQ(compare_meshes(reordered(bare), mesh).max_uv_error, HUGE_VAL);
}

TEST(MeshDifferenceTest, LargeReorderedMeshIsFastAndExact) {
    const Mesh mesh = grid(400);  // 320,000 triangles
    Mesh other = reordered(mesh);
    for (Vec3& p : other.positions) p.z += 1e-5;
    const auto start = std::chrono::steady_clock::now();
    const MeshDifference d = compare_meshes(mesh, other);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_NEAR(d.max_position_error, 1e-5, 1e-12);
    EXPECT_EQ(d.max_uv_error, 0.0);
    EXPECT_LT(seconds, 20.0);  // generous: O(n log n) takes well under a second
}

}  // namespace
}  // namespace meshtex
