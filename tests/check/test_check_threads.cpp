// The mesh rules run in three groups at once (check_mesh.cpp) and sort
// with parallel_sort: the report, including which findings a max_issues
// limit lists, must not depend on the thread count.
#include <meshtex/check.h>

#include "../../lib/check/parallel_sort.h"
#include "fixtures/meshes.h"

#include <gtest/gtest.h>

#include <random>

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

TEST(ParallelSort, SortedAndIndependentOfThreadCount) {
    std::mt19937 random(7);
    std::vector<std::pair<uint32_t, uint32_t>> values(300001);
    for (size_t i = 0; i < values.size(); ++i) values[i] = {random() % 1000, uint32_t(i)};
    // Compare by key only, so the order of equal keys is the sort's own.
    auto by_key = [](const auto& a, const auto& b) { return a.first < b.first; };
    std::vector<std::pair<uint32_t, uint32_t>> reference = values;
    std::stable_sort(reference.begin(), reference.end(), by_key);
    std::vector<std::pair<uint32_t, uint32_t>> first;
    for (int threads : {1, 2, 5}) {
        for (size_t grain : {size_t(1000), size_t(1) << 16, size_t(1) << 20}) {
            std::vector<std::pair<uint32_t, uint32_t>> sorted = values;
            set_thread_count(threads);
            check::parallel_sort(sorted, by_key, grain);
            set_thread_count(0);
            ASSERT_EQ(sorted.size(), reference.size());
            for (size_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i].first, reference[i].first) << i;
            if (grain == 1000) {
                if (first.empty()) first = sorted;
                else EXPECT_EQ(sorted, first) << threads << " threads";
            }
        }
    }
}
