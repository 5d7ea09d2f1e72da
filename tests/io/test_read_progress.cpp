// MeshReadOptions::progress and compare_meshes' progress: the sink's
// contract (one total, never backwards, ending at the total) with steps in
// between for a mesh large enough to need them, and results that do not
// depend on whether anyone listens.
#include <meshtex/io.h>

#include "fixtures/meshes.h"
#include "fixtures/progress_log.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace meshtex {
namespace {

using testing::ProgressLog;

// 300 x 300 quads as triangles: 90,601 vertices and 180,000 faces, so the
// per-record loops pass their report interval (65,536 records) a few times
// and an OM file spans several 1 MiB windows.
Mesh big_grid() {
    return testing::uv_grid(300, [](int i, int j) { return Vec3{i * 0.01, j * 0.01, 0.001 * ((i * j) % 7)}; });
}

void expect_same_mesh(const Mesh& a, const Mesh& b, const std::string& what) {
    EXPECT_EQ(a.positions.size(), b.positions.size()) << what;
    EXPECT_TRUE(a.positions == b.positions) << what;
    EXPECT_EQ(a.face_vertices, b.face_vertices) << what;
    EXPECT_EQ(a.uv.values, b.uv.values) << what;
}

TEST(ReadProgress, CountsTheBytesOfPlyOmAndObj) {
    const Mesh mesh = big_grid();
    for (MeshFormat format : {MeshFormat::Ply, MeshFormat::Om, MeshFormat::Obj}) {
        const std::string name = mesh_format_name(format);
        Diagnostics diag;
        const std::string bytes = write_mesh(mesh, format, {}, diag);
        ProgressLog log;
        MeshReadOptions read;
        read.name = "big." + name;
        read.progress = log.sink();
        const Mesh listened = read_mesh(bytes, format, read, diag);
        read.progress = {};
        const Mesh plain = read_mesh(bytes, format, read, diag);
        expect_same_mesh(listened, plain, name);
        ASSERT_FALSE(log.calls.empty()) << name;
        const size_t total = log.calls.front().second;
        EXPECT_GT(total, bytes.size() / 2) << name << ": the total is (most of) the file";
        EXPECT_LE(total, bytes.size()) << name;
        EXPECT_GE(log.steps(total, name), 2u) << name;
    }
}

TEST(ReadProgress, CompareMeshesCountsBothSides) {
    Mesh mesh = big_grid();
    mesh.uv = {};
    // The same surface with its vertices numbered backwards and its faces in
    // reverse order: the matched comparison, the slow one.
    Mesh other;
    const uint32_t n = uint32_t(mesh.vertex_count());
    other.positions.assign(mesh.positions.rbegin(), mesh.positions.rend());
    for (size_t f = mesh.face_count(); f-- > 0;) {
        for (uint32_t c = mesh.face_begin(f); c < mesh.face_begin(f + 1); ++c)
            other.face_vertices.push_back(n - 1 - mesh.face_vertices[c]);
        other.face_offsets.push_back(uint32_t(other.face_vertices.size()));
    }
    ProgressLog log;
    const MeshDifference listened = compare_meshes(mesh, other, log.sink());
    const MeshDifference plain = compare_meshes(mesh, other);
    EXPECT_FALSE(plain.topology_matches);
    EXPECT_EQ(plain.max_position_error, 0.0);
    EXPECT_EQ(listened.max_position_error, plain.max_position_error);
    const size_t total = 2 * (mesh.corner_count() + mesh.vertex_count());
    EXPECT_GE(log.steps(total, "compare"), 5u);
}

}  // namespace
}  // namespace meshtex
