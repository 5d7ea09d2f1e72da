// Every mesh rule of meshtex-check on a fixture that triggers it and one
// that does not, with the exact code, severity and pointer asserted. The
// meshes are built here; the shared degeneracy cases add real-world ones.
#include <meshtex/check.h>

#include "fixtures/meshes.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace meshtex;
using namespace meshtex::testing;
using check::Severity;

namespace {

check::Settings closed_settings() {
    check::Settings s;
    s.thresholds.closed = true;
    s.max_issues = 0;
    return s;
}

check::FileReport run(const Mesh& mesh, check::Settings settings = closed_settings()) {
    EXPECT_EQ(find_mesh_defect(mesh), "");
    return check::check_mesh(mesh, {}, "test.obj", settings);
}

std::vector<check::Finding> with_code(const check::FileReport& r, const std::string& code) {
    std::vector<check::Finding> out;
    for (const check::Finding& f : r.findings)
        if (f.code == code) out.push_back(f);
    return out;
}

std::string codes(const check::FileReport& r) {
    std::string out;
    for (const check::Finding& f : r.findings) out += f.code + " " + f.pointer + "; ";
    return out;
}

// Expects exactly the pointers given for `code`, at the rule's severity.
void expect_findings(const check::FileReport& r, const std::string& code, std::vector<std::string> pointers) {
    std::vector<std::string> got;
    for (const check::Finding& f : with_code(r, code)) {
        got.push_back(f.pointer);
        EXPECT_EQ(f.severity, check::find_rule(code)->severity) << code;
        EXPECT_FALSE(f.message.empty());
    }
    EXPECT_EQ(got, pointers) << code << " in: " << codes(r);
}

// The seamed cube of the fixtures with one handedness throughout: closed,
// consistently wound, UVs in one cross, unit normals and tangents. No rule
// fires on it, which every trigger case below relies on.
Mesh clean_cube() {
    Mesh mesh = seamed_triangle_cube();
    for (size_t i = 0; i < mesh.tangent.value_count(); ++i) mesh.tangent.values[4 * i + 3] = 1;
    return mesh;
}

// Appends a triangle over new positions (with UVs, normals and tangents if
// the mesh has them, all copied from corner 0's values).
uint32_t add_triangle(Mesh& mesh, Vec3 a, Vec3 b, Vec3 c) {
    const uint32_t v = uint32_t(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), {a, b, c});
    mesh.add_face({v, v + 1, v + 2});
    for (Channel* ch : {&mesh.uv, &mesh.normal, &mesh.tangent})
        if (ch->present())
            for (int k = 0; k < 3; ++k) ch->indices.push_back(ch->indices[k]);
    return uint32_t(mesh.face_count() - 1);
}

}  // namespace

TEST(CheckMesh, CleanCubeHasNoFindings) {
    const check::FileReport r = run(clean_cube());
    EXPECT_TRUE(r.findings.empty()) << codes(r);
    EXPECT_FALSE(r.fails(Severity::Hint));
    EXPECT_EQ(r.kind, "mesh");
}

TEST(CheckMesh, Empty) {
    expect_findings(run(Mesh{}), "MESH_EMPTY", {""});
    EXPECT_TRUE(run(Mesh{}).fails(Severity::Error));
}

TEST(CheckMesh, DegenerateFace) {
    Mesh mesh = clean_cube();
    // Collinear corners on an existing edge's line: zero area.
    const uint32_t f = add_triangle(mesh, {0, 0, 0}, {1, 0, 0}, {2, 0, 0});
    const check::FileReport r = run(mesh);
    expect_findings(r, "MESH_DEGENERATE_FACE", {fmt::format("/faces/{}", f)});
    expect_findings(run(clean_cube()), "MESH_DEGENERATE_FACE", {});
}

TEST(CheckMesh, DuplicateFaceInEitherWinding) {
    Mesh mesh = clean_cube();
    const uint32_t f = uint32_t(mesh.face_count());
    mesh.add_face({mesh.face_vertices[11], mesh.face_vertices[10], mesh.face_vertices[9]});   // face 3 reversed
    for (Channel* ch : {&mesh.uv, &mesh.normal, &mesh.tangent})
        for (int k : {11, 10, 9}) ch->indices.push_back(ch->indices[k]);
    const check::FileReport r = run(mesh);
    expect_findings(r, "MESH_DUPLICATE_FACE", {fmt::format("/faces/{}", f)});
    EXPECT_NE(with_code(r, "MESH_DUPLICATE_FACE")[0].message.find("face 3"), std::string::npos);
}

TEST(CheckMesh, NonManifoldEdgeAndBowTie) {
    Mesh fan;
    fan.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
    fan.add_face({0, 1, 2});
    fan.add_face({1, 0, 3});
    fan.add_face({0, 1, 4});
    check::Settings open = closed_settings();
    open.thresholds.closed = false;
    const check::FileReport r = run(fan, open);
    expect_findings(r, "MESH_NON_MANIFOLD_EDGE", {"/faces/0/edges/0"});
    EXPECT_NE(with_code(r, "MESH_NON_MANIFOLD_EDGE")[0].message.find("3 faces"), std::string::npos);

    Mesh bow_tie;   // two triangles meeting at vertex 0 only
    bow_tie.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
    bow_tie.add_face({0, 1, 2});
    bow_tie.add_face({0, 3, 4});
    expect_findings(run(bow_tie, open), "MESH_NON_MANIFOLD_VERTEX", {"/vertices/0"});
    expect_findings(run(bow_tie, open), "MESH_NON_MANIFOLD_EDGE", {});
    expect_findings(run(clean_cube()), "MESH_NON_MANIFOLD_VERTEX", {});
}

TEST(CheckMesh, InconsistentOrientation) {
    Mesh mesh = octahedron();
    std::swap(mesh.face_vertices[1], mesh.face_vertices[2]);   // face 0 wound the other way
    const check::FileReport r = run(mesh);
    // Face 0's three edges each meet a correctly wound neighbour; the edge
    // is reported at the later face of each pair.
    EXPECT_EQ(with_code(r, "MESH_INCONSISTENT_ORIENTATION").size(), 3u) << codes(r);
    for (const check::Finding& f : with_code(r, "MESH_INCONSISTENT_ORIENTATION"))
        EXPECT_NE(f.message.find("faces 0 and"), std::string::npos) << f.message;
    expect_findings(run(octahedron()), "MESH_INCONSISTENT_ORIENTATION", {});
}

TEST(CheckMesh, BoundaryEdgesOnlyWhenClosedIsAsked) {
    Mesh square = uv_grid(1, [](int i, int j) { return Vec3{double(i), double(j), 0}; });
    const check::FileReport r = run(square);
    EXPECT_EQ(with_code(r, "MESH_BOUNDARY_EDGE").size(), 4u);
    EXPECT_EQ(with_code(r, "MESH_BOUNDARY_EDGE")[0].severity, Severity::Error);
    check::Settings open = closed_settings();
    open.thresholds.closed = false;
    expect_findings(run(square, open), "MESH_BOUNDARY_EDGE", {});
    expect_findings(run(clean_cube()), "MESH_BOUNDARY_EDGE", {});
}

TEST(CheckMesh, IsolatedVertex) {
    Mesh mesh = clean_cube();
    mesh.positions.push_back({5, 5, 5});
    expect_findings(run(mesh), "MESH_ISOLATED_VERTEX", {fmt::format("/vertices/{}", mesh.positions.size() - 1)});
}

TEST(CheckMesh, TinyComponent) {
    Mesh mesh = octahedron();
    const uint32_t f = add_triangle(mesh, {5, 5, 5}, {5.001, 5, 5}, {5, 5.001, 5});
    check::Settings open = closed_settings();
    open.thresholds.closed = false;
    expect_findings(run(mesh, open), "MESH_TINY_COMPONENT", {fmt::format("/faces/{}", f)});
    // Two octahedra of equal size: neither is tiny.
    Mesh two = octahedron();
    for (Vec3 p : octahedron().positions) two.positions.push_back(p + Vec3{3, 0, 0});
    for (size_t c = 0; c < 24; ++c) two.face_vertices.push_back(two.face_vertices[c] + 6);
    for (int k = 1; k <= 8; ++k) two.face_offsets.push_back(24 + 3 * k);
    expect_findings(run(two), "MESH_TINY_COMPONENT", {});
}

TEST(CheckMesh, ReaderErrorsAndImportChanges) {
    check::Settings s = closed_settings();
    check::FileReport garbage = check::check_mesh_file("v 1 2\nf 1 2 x\n", "bad.obj", s);
    expect_findings(garbage, "MESH_UNREADABLE", {""});
    EXPECT_EQ(garbage.unreadable_status, 3);
    EXPECT_TRUE(garbage.fails(Severity::Error));

    // Every text format refuses a non-finite value, which is its own rule.
    for (auto [name, text] : {std::pair<const char*, const char*>{"nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"},
                              {"nan.off", "OFF\n3 1 0\ninf 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
                              {"nan.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                          "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                          "end_header\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
                              {"nan.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex nan 0 0\nvertex 1 0 0\n"
                                          "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n"}}) {
        check::FileReport r = check::check_mesh_file(text, name, s);
        expect_findings(r, "MESH_NON_FINITE", {""});
        EXPECT_EQ(r.unreadable_status, 3) << name;
    }

    // A face of two corners is dropped (a change); an object name is data
    // meshtex does not model.
    check::FileReport changed = check::check_mesh_file("o thing\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2\n", "c.obj", s);
    EXPECT_EQ(with_code(changed, "MESH_IMPORT_CHANGED").size(), 1u) << codes(changed);
    EXPECT_EQ(with_code(changed, "MESH_IMPORT_UNMODELLED").size(), 1u) << codes(changed);
    EXPECT_EQ(with_code(changed, "MESH_IMPORT_UNMODELLED")[0].severity, Severity::Info);
    check::FileReport plain = check::check_mesh_file("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "p.obj", s);
    expect_findings(plain, "MESH_IMPORT_CHANGED", {});
    expect_findings(plain, "MESH_IMPORT_UNMODELLED", {});
}

// The CGAL and OpenSubdiv cases in ../shared/data, with the findings their
// construction guarantees.
TEST(CheckMesh, SharedDegeneracyCases) {
    const std::filesystem::path data = MESHTEX_SHARED_DATA;
    if (!std::filesystem::exists(data / "degenerate")) GTEST_SKIP() << "no shared data at " << data;
    auto check_file = [&](const std::string& relative) {
        std::ifstream in(data / relative, std::ios::binary);
        std::stringstream bytes;
        bytes << in.rdbuf();
        return check::check_mesh_file(bytes.str(), relative, closed_settings());
    };
    EXPECT_FALSE(with_code(check_file("degenerate/triple_vierbein.obj"), "MESH_NON_MANIFOLD_EDGE").empty());
    EXPECT_FALSE(with_code(check_file("degenerate/zero_area_face.obj"), "MESH_DEGENERATE_FACE").empty());
    EXPECT_FALSE(with_code(check_file("degenerate/inverted_triangles.obj"), "MESH_INCONSISTENT_ORIENTATION").empty());
    EXPECT_FALSE(with_code(check_file("degenerate/small_ccs.off"), "MESH_TINY_COMPONENT").empty());
    EXPECT_TRUE(with_code(check_file("osd-shapes/catmark_cube.obj"), "MESH_NON_MANIFOLD_EDGE").empty());
}
