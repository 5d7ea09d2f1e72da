// The UV, normal and tangent rules of meshtex-check, each on a mesh that
// triggers it and one that does not, against figures worked out by hand.
#include <meshtex/check.h>

#include "fixtures/meshes.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

using namespace meshtex;
using namespace meshtex::testing;
using check::Severity;

namespace {

check::FileReport run(const Mesh& mesh, check::Settings settings = {}) {
    settings.max_issues = 0;
    EXPECT_EQ(find_mesh_defect(mesh), "");
    return check::check_mesh(mesh, {}, "test.obj", settings);
}

std::vector<std::string> pointers(const check::FileReport& r, const std::string& code) {
    std::vector<std::string> out;
    for (const check::Finding& f : r.findings)
        if (f.code == code) {
            out.push_back(f.pointer);
            EXPECT_EQ(f.severity, check::find_rule(code)->severity);
        }
    return out;
}

using Pointers = std::vector<std::string>;

// Triangles over their own corners, with face-varying UVs as given.
Mesh triangles(const std::vector<std::array<Vec3, 3>>& positions, const std::vector<std::array<Vec2, 3>>& uvs) {
    Mesh mesh;
    for (size_t f = 0; f < positions.size(); ++f) {
        const uint32_t v = uint32_t(mesh.positions.size());
        for (int k = 0; k < 3; ++k) {
            mesh.positions.push_back(positions[f][k]);
            mesh.uv.values.insert(mesh.uv.values.end(), {uvs[f][k].x, uvs[f][k].y});
            mesh.uv.indices.push_back(v + k);
        }
        mesh.add_face({v, v + 1, v + 2});
    }
    return mesh;
}

const std::array<Vec3, 3> kRight{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}};   // legs of length 1

Mesh unit_grid(int n) { return uv_grid(n, [](int i, int j) { return Vec3{double(i), double(j), 0}; }); }

}  // namespace

TEST(CheckUv, Missing) {
    EXPECT_EQ(pointers(run(octahedron()), "UV_MISSING"), Pointers{""});
    EXPECT_EQ(pointers(run(unit_grid(2)), "UV_MISSING"), Pointers{});
}

TEST(CheckUv, OutOfRangeUnlessTiling) {
    Mesh mesh = unit_grid(2);
    mesh.uv.values[2 * 8] = 1.5;   // uv 8, the far corner
    EXPECT_EQ(pointers(run(mesh), "UV_OUT_OF_RANGE"), Pointers{"/uv/8"});
    check::Settings tiling;
    tiling.thresholds.allow_tiling = true;
    EXPECT_EQ(pointers(run(mesh, tiling), "UV_OUT_OF_RANGE"), Pointers{});
    EXPECT_EQ(pointers(run(unit_grid(2)), "UV_OUT_OF_RANGE"), Pointers{});
}

TEST(CheckUv, ZeroAreaAndFlippedFaces) {
    Mesh zero = triangles({kRight, kRight}, {{{{0, 0}, {0.5, 0}, {0, 0.5}}}, {{{0.6, 0.6}, {0.7, 0.7}, {0.8, 0.8}}}});
    EXPECT_EQ(pointers(run(zero), "UV_ZERO_AREA_FACE"), Pointers{"/faces/1"});
    // Face 1 shares face 0's UV edge (UV-connected: one chart) and folds
    // back over it: mirrored against the chart.
    Mesh folded;
    folded.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    folded.uv.values = {0, 0, 0.5, 0, 0, 0.5, 0.1, 0.1};
    folded.add_face({0, 1, 2});
    folded.add_face({1, 3, 2});
    folded.uv.indices = {0, 1, 2, 1, 3, 2};
    EXPECT_EQ(pointers(run(folded), "UV_FLIPPED_FACE"), Pointers{"/faces/1"});
    EXPECT_EQ(pointers(run(unit_grid(3)), "UV_FLIPPED_FACE"), Pointers{});
    EXPECT_EQ(pointers(run(unit_grid(3)), "UV_ZERO_AREA_FACE"), Pointers{});
}

TEST(CheckUv, FaceSpanningHalfTheTexture) {
    Mesh mesh = triangles({kRight, kRight}, {{{{0.05, 0.5}, {0.95, 0.5}, {0.5, 0.6}}}, {{{0, 0}, {0.4, 0}, {0, 0.4}}}});
    EXPECT_EQ(pointers(run(mesh), "UV_SPANS_HALF_TEXTURE"), Pointers{"/faces/0"});
}

TEST(CheckUv, OverlapNamesTheLaterFaceAndCountsTexels) {
    // Two faces on the same UV triangle: 1024^2 * 0.125 centres, about.
    Mesh mesh = triangles({kRight, kRight}, {{{{0, 0}, {0.5, 0}, {0, 0.5}}}, {{{0, 0}, {0.5, 0}, {0, 0.5}}}});
    const check::FileReport r = run(mesh);
    ASSERT_EQ(pointers(r, "UV_OVERLAP"), Pointers{"/faces/1"});
    // Centres strictly inside the triangle x + y < 511, x, y > -0.5 (texel
    // coordinates, centre i at x = i): i + j <= 510 over i, j >= 0.
    const size_t inside = 511 * 512 / 2;
    for (const check::Finding& f : r.findings)
        if (f.code == "UV_OVERLAP") {
            EXPECT_NE(f.message.find(fmt::format("({} texels", inside)), std::string::npos) << f.message;
        }
    // Side by side, and the grid's shared edges, overlap nowhere.
    Mesh apart = triangles({kRight, kRight}, {{{{0, 0}, {0.5, 0}, {0, 0.5}}}, {{{0.5, 0.5}, {1, 0.5}, {0.5, 1}}}});
    EXPECT_EQ(pointers(run(apart), "UV_OVERLAP"), Pointers{});
    EXPECT_EQ(pointers(run(unit_grid(16)), "UV_OVERLAP"), Pointers{});
}

TEST(CheckUv, StretchAndDensityVariation) {
    // Equal surface triangles; face 1's UVs squashed 20x in v. Unnormalised
    // L2 stretch: face 0 10, face 1 sqrt((10^2 + 200^2) / 2); the mean
    // density scale sqrt((0.005 + 0.00025) / 1) brings them to 0.725 and 10.3.
    Mesh mesh = triangles({kRight, kRight}, {{{{0, 0}, {0.1, 0}, {0, 0.1}}}, {{{0.5, 0.5}, {0.6, 0.5}, {0.5, 0.505}}}});
    const check::FileReport r = run(mesh);
    EXPECT_EQ(pointers(r, "UV_STRETCH"), Pointers{"/faces/1"});
    for (const check::Finding& f : r.findings)
        if (f.code == "UV_STRETCH") {
            EXPECT_NE(f.message.find("stretch 10.3"), std::string::npos) << f.message;
        }
    check::Settings loose;
    loose.thresholds.max_stretch = 11;
    EXPECT_EQ(pointers(run(mesh, loose), "UV_STRETCH"), Pointers{});
    // Densities 1024 sqrt(0.005 / 0.5) = 102.4 and 1024 sqrt(0.00025 / 0.5)
    // = 22.9; the weighted median of two equal weights is the lower, so
    // face 0 is 4.47 times it.
    check::Settings ratio;
    ratio.thresholds.max_density_ratio = 4;
    EXPECT_EQ(pointers(run(mesh, ratio), "UV_TEXEL_DENSITY_VARIATION"), Pointers{"/faces/0"});
    ratio.thresholds.max_density_ratio = 4.5;
    EXPECT_EQ(pointers(run(mesh, ratio), "UV_TEXEL_DENSITY_VARIATION"), Pointers{});
}

TEST(CheckUv, TexelDensityRange) {
    // Cells of 1 unit mapped to 1/4 of the texture: 256 texels per unit at 1024.
    const Mesh grid = unit_grid(4);
    EXPECT_EQ(pointers(run(grid), "UV_TEXEL_DENSITY_RANGE"), Pointers{});   // off without a range
    check::Settings s;
    s.thresholds.density_min = 200, s.thresholds.density_max = 300;
    EXPECT_EQ(pointers(run(grid, s), "UV_TEXEL_DENSITY_RANGE"), Pointers{});
    s.thresholds.density_min = 100, s.thresholds.density_max = 200;
    EXPECT_EQ(pointers(run(grid, s), "UV_TEXEL_DENSITY_RANGE").size(), grid.face_count());
    s.thresholds.resolution = 512;   // 128 texels per unit
    EXPECT_EQ(pointers(run(grid, s), "UV_TEXEL_DENSITY_RANGE"), Pointers{});
}

// Normals and tangents, on the fixture cube with one handedness.
namespace {
Mesh framed_cube() {
    Mesh mesh = seamed_triangle_cube();
    for (size_t i = 0; i < mesh.tangent.value_count(); ++i) mesh.tangent.values[4 * i + 3] = 1;
    return mesh;
}
}  // namespace

TEST(CheckVectors, CleanCube) {
    const check::FileReport r = run(framed_cube());
    for (const char* code : {"NORMAL_MISSING", "NORMAL_NOT_UNIT", "NORMAL_AGAINST_FACE", "TANGENT_MISSING",
                             "TANGENT_NOT_UNIT", "TANGENT_BAD_SIGN", "TANGENT_NOT_ORTHOGONAL", "TANGENT_HANDEDNESS_MIXED"})
        EXPECT_EQ(pointers(r, code), Pointers{}) << code;
}

TEST(CheckVectors, MissingNormalsAndTangents) {
    EXPECT_EQ(pointers(run(unit_grid(1)), "NORMAL_MISSING"), Pointers{""});
    Mesh no_tangents = framed_cube();
    no_tangents.tangent = Channel{4, {}, {}};
    EXPECT_EQ(pointers(run(no_tangents), "TANGENT_MISSING"), Pointers{""});
    EXPECT_EQ(pointers(run(unit_grid(1)), "TANGENT_MISSING"), Pointers{});   // no normals: nothing to ask
}

TEST(CheckVectors, NormalLengthAndDirection) {
    Mesh mesh = framed_cube();
    for (int k = 0; k < 3; ++k) mesh.normal.values[k] *= 1.01;   // normal 0
    EXPECT_EQ(pointers(run(mesh), "NORMAL_NOT_UNIT"), Pointers{"/normals/0"});
    check::Settings loose;
    loose.thresholds.vector_tolerance = 0.02;
    EXPECT_EQ(pointers(run(mesh, loose), "NORMAL_NOT_UNIT"), Pointers{});

    Mesh against = framed_cube();
    for (int k = 0; k < 3; ++k) against.normal.values[k] = -against.normal.values[k];
    Pointers expected;
    for (uint32_t f = 0; f < against.face_count(); ++f)
        for (uint32_t k = 0; k < 3; ++k)
            if (against.normal.indices[against.face_begin(f) + k] == 0) expected.push_back(fmt::format("/faces/{}/corners/{}", f, k));
    ASSERT_EQ(expected.size(), 6u);   // the two triangles of side 0
    EXPECT_EQ(pointers(run(against), "NORMAL_AGAINST_FACE"), expected);
    // Just past perpendicular (cos = -0.1) is against the face too; just
    // before it (cos = +0.1) is not.
    for (double c : {-0.1, 0.1}) {
        Mesh tilted = framed_cube();
        const Vec3 n{tilted.normal.values[0], tilted.normal.values[1], tilted.normal.values[2]};
        const Vec3 t{tilted.tangent.values[0], tilted.tangent.values[1], tilted.tangent.values[2]};   // unit, orthogonal
        const Vec3 m = n * c + t * std::sqrt(1 - c * c);
        tilted.normal.values[0] = m.x, tilted.normal.values[1] = m.y, tilted.normal.values[2] = m.z;
        EXPECT_EQ(pointers(run(tilted), "NORMAL_AGAINST_FACE"), c < 0 ? expected : Pointers{}) << c;
    }
}

TEST(CheckVectors, TangentLengthSignOrthogonalityAndHandedness) {
    Mesh mesh = framed_cube();
    mesh.tangent.values[4 * 1 + 3] = 0.5;   // tangent 1
    for (int k = 0; k < 3; ++k) mesh.tangent.values[4 * 2 + k] *= 0.9;   // tangent 2
    const check::FileReport r = run(mesh);
    EXPECT_EQ(pointers(r, "TANGENT_BAD_SIGN"), Pointers{"/tangents/1"});
    EXPECT_EQ(pointers(r, "TANGENT_NOT_UNIT"), Pointers{"/tangents/2"});

    // Tangent 0 tilted 10 degrees towards its normal.
    Mesh tilted = framed_cube();
    const double* n = tilted.normal.value(0);
    double* t = tilted.tangent.values.data();
    const double c = std::cos(10 * M_PI / 180), s = std::sin(10 * M_PI / 180);
    for (int k = 0; k < 3; ++k) t[k] = c * t[k] + s * n[k];
    EXPECT_EQ(pointers(run(tilted), "TANGENT_NOT_ORTHOGONAL").size(), 6u);

    // The fixture's own alternating handedness: mixed inside the one chart.
    const check::FileReport mixed = run(seamed_triangle_cube());
    EXPECT_FALSE(pointers(mixed, "TANGENT_HANDEDNESS_MIXED").empty());
    EXPECT_LT(pointers(mixed, "TANGENT_HANDEDNESS_MIXED").size(), 12u);
}
