// The mesh rules run in groups at once (check_mesh.cpp), and the duplicate
// faces and the edge map are found in parallel chunks and shards: the
// report, including which findings a max_issues limit lists, must not
// depend on the thread count.
#include <meshtex/check.h>

#include "fixtures/meshes.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>


using namespace meshtex;
using namespace meshtex::testing;

namespace {

// A 300 x 300 UV grid (180,000 faces: several chunks of every parallel
// loop) with findings in each group: duplicate faces and open boundaries
// (topology), UVs out of range and flipped (UV rules), normals of the
// wrong length (vector rules).
Mesh defective_grid() {
    Mesh mesh = uv_grid(300, [](int i, int j) { return Vec3{double(i), double(j), 0.01 * ((i * j) % 7)}; });
    for (uint32_t f = 0; f < 2000; f += 7) {
        const uint32_t b = mesh.face_begin(f);
        mesh.add_face({mesh.face_vertices[b + 2], mesh.face_vertices[b + 1], mesh.face_vertices[b]});
        for (int k = 2; k >= 0; --k) mesh.uv.indices.push_back(mesh.uv.indices[b + uint32_t(k)]);
    }
    for (size_t i = 0; i < mesh.uv.values.size(); i += 1001) mesh.uv.values[i] = 1.5;
    mesh.normal.values.resize(mesh.positions.size() * 3);
    for (size_t v = 0; v < mesh.positions.size(); ++v) mesh.normal.values[3 * v + 2] = v % 13 ? 1.0 : 2.0;
    mesh.normal.indices = mesh.face_vertices;
    return mesh;
}

check::FileReport check_with_threads(const Mesh& mesh, int threads, size_t max_issues) {
    check::Settings settings;
    settings.thresholds.closed = true;
    settings.max_issues = max_issues;
    set_thread_count(threads);
    check::FileReport report = check::check_mesh(mesh, {}, "grid.obj", settings);
    set_thread_count(0);
    return report;
}

void expect_same(const check::FileReport& a, const check::FileReport& b) {
    ASSERT_EQ(a.findings.size(), b.findings.size());
    for (size_t i = 0; i < a.findings.size(); ++i) {
        EXPECT_EQ(a.findings[i].code, b.findings[i].code) << i;
        EXPECT_EQ(a.findings[i].pointer, b.findings[i].pointer) << i;
        EXPECT_EQ(a.findings[i].message, b.findings[i].message) << i;
    }
    EXPECT_EQ(a.truncated, b.truncated);
    for (check::Severity s : check::kSeverities) EXPECT_EQ(a.count(s), b.count(s));
    ASSERT_EQ(a.code_counts.size(), b.code_counts.size());
    for (size_t i = 0; i < a.code_counts.size(); ++i) {
        EXPECT_EQ(a.code_counts[i].code, b.code_counts[i].code);
        EXPECT_EQ(a.code_counts[i].count, b.code_counts[i].count);
    }
}

bool has_code(const check::FileReport& r, const std::string& code) {
    for (const check::CodeCount& c : r.code_counts)
        if (c.code == code) return true;
    return false;
}

}  // namespace

TEST(CheckThreads, ReportIndependentOfThreadCount) {
    const Mesh mesh = defective_grid();
    const check::FileReport one = check_with_threads(mesh, 1, 0);
    for (const char* code : {"MESH_DUPLICATE_FACE", "MESH_BOUNDARY_EDGE", "UV_OUT_OF_RANGE", "NORMAL_NOT_UNIT"})
        EXPECT_TRUE(has_code(one, code)) << code;
    EXPECT_FALSE(one.truncated);
    for (int threads : {2, 3, 8}) expect_same(one, check_with_threads(mesh, threads, 0));
}

TEST(CheckThreads, MaxIssuesListsTheSameFindings) {
    const Mesh mesh = defective_grid();
    const check::FileReport all = check_with_threads(mesh, 1, 0);
    for (size_t max_issues : {size_t(1), size_t(50), size_t(400)}) {
        const check::FileReport one = check_with_threads(mesh, 1, max_issues);
        EXPECT_TRUE(one.truncated);
        EXPECT_EQ(one.findings.size(), max_issues);
        EXPECT_EQ(one.count(check::Severity::Error), all.count(check::Severity::Error));
        expect_same(one, check_with_threads(mesh, 2, max_issues));
    }
}

// MESH_DUPLICATE_FACE, found in hash shards at once (mesh_rules.cpp), names
// the same pairs as a map of every face's sorted vertices does, for any
// thread count: duplicates near and far from the face they repeat, both
// windings, and a face repeated three times.
TEST(CheckThreads, DuplicateFacesAreThoseOfAMapOfVertexSets) {
    Mesh mesh = uv_grid(250, [](int i, int j) { return Vec3{double(i), double(j), 0}; });
    const uint32_t grid_faces = uint32_t(mesh.face_count());
    for (uint32_t f = 0; f < grid_faces; f += 211) {
        const uint32_t b = mesh.face_begin(f);
        const uint32_t v0 = mesh.face_vertices[b], v1 = mesh.face_vertices[b + 1], v2 = mesh.face_vertices[b + 2];
        if (f % 2) mesh.add_face({v2, v1, v0});
        else mesh.add_face({v1, v2, v0});
        if (f % 5 == 0) mesh.add_face({v0, v1, v2});
    }
    mesh.uv = Channel{2, {}, {}};
    std::map<std::vector<uint32_t>, uint32_t> first;
    std::vector<std::string> expected;
    for (uint32_t f = 0; f < mesh.face_count(); ++f) {
        std::vector<uint32_t> key(mesh.face_vertices.begin() + mesh.face_begin(f),
                                  mesh.face_vertices.begin() + mesh.face_offsets[f + 1]);
        std::sort(key.begin(), key.end());
        auto [it, added] = first.try_emplace(key, f);
        if (!added) expected.push_back(fmt::format("/faces/{} face {} uses the same vertices as face {}", f, f, it->second));
    }
    ASSERT_GT(expected.size(), 500u);
    for (int threads : {1, 2, 3}) {
        check::Settings settings;
        settings.only = {"MESH_DUPLICATE_FACE"};
        settings.max_issues = 0;
        set_thread_count(threads);
        const check::FileReport report = check::check_mesh(mesh, {}, "grid.obj", settings);
        set_thread_count(0);
        std::vector<std::string> found;
        for (const check::Finding& finding : report.findings)
            found.push_back(finding.pointer + " " + finding.message);
        EXPECT_EQ(found, expected) << threads << " threads";
    }
}
