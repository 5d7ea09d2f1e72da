// OBJ reader and writer, through the public read_mesh / write_mesh.
#include <meshtex/io.h>

#include "fixtures/meshes.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <random>
#include <sstream>

namespace meshtex {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

using testing::flat;

Mesh read_obj(std::string_view text, Diagnostics& diag) { return testing::read_bytes(text, MeshFormat::Obj, diag); }
Mesh read_obj(std::string_view text) { return testing::read_bytes(text, MeshFormat::Obj); }

std::string write_obj(const Mesh& mesh) {
    Diagnostics diag;
    std::string out = write_mesh(mesh, MeshFormat::Obj, MeshWriteOptions{}, diag);
    EXPECT_TRUE(diag.warnings.empty());
    return out;
}

// The error read_obj throws for `text`, as "status|what|where".
std::string obj_error(std::string_view text) { return testing::read_error_text(text, MeshFormat::Obj); }

void expect_same_mesh(const Mesh& a, const Mesh& b) {
    testing::expect_same_arrays(b, a);
    ASSERT_EQ(a.creases.size(), b.creases.size());
    for (size_t i = 0; i < a.creases.size(); ++i) {
        EXPECT_EQ(a.creases[i].v0, b.creases[i].v0);
        EXPECT_EQ(a.creases[i].v1, b.creases[i].v1);
        EXPECT_EQ(a.creases[i].sharpness, b.creases[i].sharpness);
    }
    ASSERT_EQ(a.corners.size(), b.corners.size());
    for (size_t i = 0; i < a.corners.size(); ++i) {
        EXPECT_EQ(a.corners[i].vertex, b.corners[i].vertex);
        EXPECT_EQ(a.corners[i].sharpness, b.corners[i].sharpness);
    }
}

void expect_round_trip(const Mesh& mesh) {
    std::string text = write_obj(mesh);
    expect_same_mesh(read_obj(text), mesh);
    EXPECT_EQ(write_obj(mesh), text) << "writer is not deterministic";
}

// OpenSubdiv's cube: 8 positions, 14 UVs, seams along the unfolded cross.
const char* const kCube =
    "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv -0.5 0.5 0.5\nv 0.5 0.5 0.5\n"
    "v -0.5 0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\n"
    "vt 0.375 0\nvt 0.625 0\nvt 0.375 0.25\nvt 0.625 0.25\nvt 0.375 0.5\nvt 0.625 0.5\n"
    "vt 0.375 0.75\nvt 0.625 0.75\nvt 0.375 1\nvt 0.625 1\nvt 0.875 0\nvt 0.875 0.25\n"
    "vt 0.125 0\nvt 0.125 0.25\n"
    "f 1/1 2/2 4/4 3/3\nf 3/3 4/4 6/6 5/5\nf 5/5 6/6 8/8 7/7\nf 7/7 8/8 2/10 1/9\n"
    "f 2/2 8/11 6/12 4/4\nf 7/13 1/1 3/3 5/14\n";

TEST(ObjReader, CubeKeepsFourteenUvValuesAndSeams) {
    Mesh mesh = read_obj(kCube);
    EXPECT_EQ(mesh.vertex_count(), 8u);
    EXPECT_EQ(mesh.face_count(), 6u);
    EXPECT_EQ(mesh.uv.value_count(), 14u);
    EXPECT_THAT(mesh.uv.indices,
                ElementsAre(0, 1, 3, 2, 2, 3, 5, 4, 4, 5, 7, 6, 6, 7, 9, 8, 1, 10, 11, 3, 12, 0, 2, 13));
    EXPECT_EQ(mesh.uv.value(12)[0], 0.125);
    EXPECT_FALSE(mesh.normal.present());
    expect_round_trip(mesh);
}

TEST(ObjReader, ReadsPolygonsOfAnySize) {
    Mesh mesh = read_obj(
        "v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nv -1 1 0\n"
        "f 1 2 3 4 5\nf 1 2 3 4 5 6\nf 6 5 4\n");
    EXPECT_THAT(mesh.face_offsets, ElementsAre(0, 5, 11, 14));
    EXPECT_THAT(mesh.face_vertices, ElementsAre(0, 1, 2, 3, 4, 0, 1, 2, 3, 4, 5, 5, 4, 3));
    expect_round_trip(mesh);
}

TEST(ObjReader, ResolvesNegativeIndicesAgainstElementsSoFar) {
    Mesh mesh = read_obj(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
        "f -3/-3/-1 -2/-2/-1 -1/-1/-1\n"
        "v 1 1 0\nvt 1 1\nf 2/2/1 -1/-1/1 3/3/1\n");
    EXPECT_THAT(mesh.face_vertices, ElementsAre(0, 1, 2, 1, 3, 2));
    EXPECT_THAT(mesh.uv.indices, ElementsAre(0, 1, 2, 1, 3, 2));
    EXPECT_THAT(mesh.normal.indices, ElementsAre(0, 0, 0, 0, 0, 0));
    expect_round_trip(mesh);
}

TEST(ObjReader, AcceptsPositiveIndicesToLaterVertices) {
    Mesh mesh = read_obj("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
    EXPECT_EQ(mesh.face_count(), 1u);
    EXPECT_THAT(mesh.face_vertices, ElementsAre(0, 1, 2));
}

TEST(ObjReader, ReadsEveryCornerForm) {
    Mesh normals_only = read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 -1\nf 1//2 2//1 3//2\n");
    EXPECT_FALSE(normals_only.uv.present());
    EXPECT_THAT(normals_only.normal.indices, ElementsAre(1, 0, 1));
    EXPECT_THAT(normals_only.normal.values, ElementsAre(0, 0, 1, 0, 0, -1));
    expect_round_trip(normals_only);

    Mesh both = read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.5 0.25\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\n");
    EXPECT_THAT(both.uv.values, ElementsAre(0.5, 0.25));
    EXPECT_THAT(both.uv.indices, ElementsAre(0, 0, 0));
    EXPECT_THAT(both.normal.indices, ElementsAre(0, 0, 0));
    expect_round_trip(both);
}

TEST(ObjReader, IgnoresWeightsAndDefaultsMissingV) {
    Mesh mesh = read_obj("v 0 0 0 1\nv 1 0 0 0.5\nv 0 1 0 1\nvt 0.25\nvt 0.5 0.5 0\nf 1/1 2/2 3/2\n");
    EXPECT_EQ(flat(mesh.positions), (std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
    EXPECT_THAT(mesh.uv.values, ElementsAre(0.25, 0, 0.5, 0.5));
}

TEST(ObjReader, HandlesCrlfContinuationsCommentsAndBom) {
    Diagnostics diag;
    Mesh mesh = read_obj(
        "\xEF\xBB\xBF# exported\r\nv 0 0 0\r\nv 1 \\\r\n 0 0\r\n\r\n  \tv 0 1 0 # trailing\r\n"
        "f 1 2 \\\n3\r\n# C:\\path\\\nf 3 2 1",
        diag);
    EXPECT_EQ(flat(mesh.positions), (std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
    EXPECT_THAT(mesh.face_vertices, ElementsAre(0, 1, 2, 2, 1, 0));
    EXPECT_TRUE(diag.warnings.empty()) << diag.warnings.front();
}

TEST(ObjReader, ReadsCreaseAndCornerTagsWithZeroBasedVertices) {
    Mesh mesh = read_obj(
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"
        "t crease 2/1/0 0 1 2.5\n"
        "t crease 4/1/0 1 2 2 3 10\n"
        "t crease 4/2/0 3 0 0 2 1 0.5\n"
        "t corner 1/1/0 2 0.7\n"
        "t corner 2/2/0 0 3 4 -1\n");
    ASSERT_EQ(mesh.creases.size(), 5u);
    EXPECT_EQ(mesh.creases[0].v0, 0u);
    EXPECT_EQ(mesh.creases[0].v1, 1u);
    EXPECT_EQ(mesh.creases[0].sharpness, 2.5);
    EXPECT_EQ(mesh.creases[2].v0, 2u);
    EXPECT_EQ(mesh.creases[2].v1, 3u);
    EXPECT_EQ(mesh.creases[2].sharpness, 10);
    EXPECT_EQ(mesh.creases[3].sharpness, 1);
    EXPECT_EQ(mesh.creases[4].v0, 0u);
    EXPECT_EQ(mesh.creases[4].v1, 2u);
    EXPECT_EQ(mesh.creases[4].sharpness, 0.5);
    ASSERT_EQ(mesh.corners.size(), 3u);
    EXPECT_EQ(mesh.corners[0].vertex, 2u);
    EXPECT_EQ(mesh.corners[0].sharpness, 0.7);
    EXPECT_EQ(mesh.corners[2].vertex, 3u);
    EXPECT_EQ(mesh.corners[2].sharpness, 0) << "negative sharpness is smooth, as in OpenSubdiv";
    expect_round_trip(mesh);
}

TEST(ObjReader, WarnsOncePerSkippedKeywordWithItsCount) {
    Diagnostics diag;
    Mesh mesh = read_obj(
        "mtllib a.mtl\no thing\ng a\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\ns 1\nusemtl blue\n"
        "f 1 2 3\ng b\nusemtl red\nl 1 2\nvp 0.5\n",
        diag);
    EXPECT_EQ(mesh.face_count(), 1u);
    // mtllib and usemtl are read (test_mtl.cpp); without load_resource the
    // library cannot be, and the materials keep their names.
    EXPECT_THAT(diag.warnings,
                ElementsAre("material library 'a.mtl' cannot be loaded here: materials keep their names only",
                            "skipped 2 'g' statements", "skipped 1 'l' statement", "skipped 1 'o' statement",
                            "skipped 1 's' statement", "skipped 1 'vp' statement"));
    ASSERT_EQ(mesh.materials.size(), 2u);
    EXPECT_EQ(mesh.materials[1].name, "blue");
    EXPECT_THAT(mesh.face_material, ElementsAre(1));
}

TEST(ObjReader, WarnsOncePerSkippedTagName) {
    Diagnostics diag;
    read_obj(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nt interpolateboundary 1/0/0 2\n"
        "t hole 1/0/0 0\nt interpolateboundary 1/0/0 1\n",
        diag);
    EXPECT_THAT(diag.warnings, ElementsAre("skipped 1 't hole' tag", "skipped 2 't interpolateboundary' tags"));
}

TEST(ObjReader, WarnsOnceAboutVertexColours) {
    Diagnostics diag;
    Mesh mesh = read_obj("v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0\nf 1 2 3\n", diag);
    EXPECT_EQ(flat(mesh.positions), (std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
    EXPECT_THAT(diag.warnings, ElementsAre("vertex colours dropped (2 vertices)"));
}

TEST(ObjReader, GivesCornersWithoutUvOneAddedZeroValue) {
    Diagnostics diag;
    Mesh mesh = read_obj(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0.5 0.5\nvt 1 1\n"
        "f 1 2 3\nf 2/1 4/2 3/1\n",
        diag);
    EXPECT_THAT(mesh.uv.values, ElementsAre(0.5, 0.5, 1, 1, 0, 0));
    EXPECT_THAT(mesh.uv.indices, ElementsAre(2, 2, 2, 0, 1, 0));
    EXPECT_THAT(diag.warnings, ElementsAre("3 face corners without texture coordinates given UV (0,0)"));
    expect_round_trip(mesh);
}

TEST(ObjReader, DropsNormalsUnlessEveryCornerHasOne) {
    Diagnostics diag;
    Mesh mesh = read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 3 2 1\n", diag);
    EXPECT_FALSE(mesh.normal.present());
    EXPECT_TRUE(mesh.normal.values.empty());
    EXPECT_THAT(diag.warnings, ElementsAre("3 of 6 face corners have no normal: normals dropped"));
}

TEST(ObjReader, WarnsAboutUnusedTextureCoordinatesAndNormals) {
    Diagnostics diag;
    Mesh mesh = read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nvn 0 1 0\nf 1 2 3\n", diag);
    EXPECT_FALSE(mesh.uv.present());
    EXPECT_TRUE(mesh.uv.values.empty());
    EXPECT_THAT(diag.warnings, ElementsAre("1 texture coordinates not used by any face: dropped",
                                           "2 normals not used by any face: dropped"));
}

TEST(ObjReader, SkipsFacesOfFewerThanThreeVertices) {
    Diagnostics diag;
    Mesh mesh = read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1\nf 1/1 2/1 3/1\nf 3\nf\n", diag);
    EXPECT_EQ(mesh.face_count(), 1u);
    EXPECT_THAT(mesh.uv.indices, ElementsAre(0, 0, 0));
    EXPECT_THAT(diag.warnings, ElementsAre("skipped 3 faces with fewer than 3 vertices"));
}

TEST(ObjReader, ReportsEachErrorWithItsLine) {
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    EXPECT_EQ(obj_error(tri + "v 1 x 3\nf 1 2 3\n"), "3|malformed number 'x'|line 4");
    EXPECT_EQ(obj_error(tri + "v 1 2\nf 1 2 3\n"), "3|vertex has too few values|line 4");
    EXPECT_EQ(obj_error(tri + "v nan 0 0\nf 1 2 3\n"), "3|non-finite vertex value 'nan'|line 4");
    EXPECT_EQ(obj_error(tri + "v 0 inf 0\nf 1 2 3\n"), "3|non-finite vertex value 'inf'|line 4");
    EXPECT_EQ(obj_error(tri + "vt 0 1e999\nf 1 2 3\n"), "3|malformed number '1e999'|line 4");
    EXPECT_EQ(obj_error(tri + "vn 0 0 1 0\nf 1 2 3\n"), "3|normal has more than 3 values|line 4");
    EXPECT_EQ(obj_error(tri + "vt 0 0 0 0\nf 1 2 3\n"), "3|texture coordinate has more than 3 values|line 4");
    EXPECT_EQ(obj_error(tri + "f 1 0 3\n"), "3|vertex index 0 (OBJ indices start at 1)|line 4");
    EXPECT_EQ(obj_error(tri + "f 1 2 x\n"), "3|malformed vertex index 'x'|line 4");
    EXPECT_EQ(obj_error(tri + "f 1 2 3/1/1/1\n"), "3|malformed face corner '3/1/1/1'|line 4");
    EXPECT_EQ(obj_error(tri + "f 1 2 -4\n"), "3|relative vertex index -4 reaches before the first of 3|line 4");
    EXPECT_EQ(obj_error(tri + "f 1 2 9\nf 1 2 5\nv 1 1 1\n"), "3|vertex index 9 out of range (4 in the file)|line 4");
    EXPECT_EQ(obj_error(tri + "vt 0 0\nf 1/1 2/2 3/1\n"),
              "3|texture coordinate index 2 out of range (1 in the file)|line 5");
    EXPECT_EQ(obj_error(tri + "f 1//1 2//1 3//1\n"), "3|normal index 1 out of range (0 in the file)|line 4");
    EXPECT_EQ(obj_error(tri + "f 1 2 99999999999\n"), "3|vertex index 99999999999 out of range|line 4");
    EXPECT_EQ(obj_error(tri + "\x01\x7f\x80 3\nf 1 2 3\n"), "3|not an OBJ file|line 4");
    EXPECT_EQ(obj_error(tri + "9v 3\nf 1 2 3\n"), "3|not an OBJ file|line 4");
    EXPECT_EQ(obj_error(tri), "3|no faces (3 vertices)|");
}

TEST(ObjReader, ReportsMalformedTags) {
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    EXPECT_EQ(obj_error(tri + "t\n"), "3|tag without a name|line 5");
    EXPECT_EQ(obj_error(tri + "t crease 2-1-0 0 1 2\n"), "3|malformed 'crease' tag argument counts '2-1-0'|line 5");
    EXPECT_EQ(obj_error(tri + "t crease 3/1/0 0 1 2 2\n"),
              "3|'crease' tag needs vertex pairs and has 3 integers|line 5");
    EXPECT_EQ(obj_error(tri + "t crease 4/3/0 0 1 1 2 1 2 3\n"),
              "3|'crease' tag has 3 sharpness values for 2 edges|line 5");
    EXPECT_EQ(obj_error(tri + "t crease 2/1/0 0 1\n"),
              "3|'crease' tag has fewer arguments than its counts say|line 5");
    EXPECT_EQ(obj_error(tri + "t corner 1/1/0 0 1 2\n"),
              "3|'corner' tag has more arguments than its counts say|line 5");
    EXPECT_EQ(obj_error(tri + "t corner 1/1/0 -1 1\n"), "3|malformed tag vertex index '-1'|line 5");
    EXPECT_EQ(obj_error(tri + "t corner 1/1/0 0 nan\n"), "3|non-finite sharpness value 'nan'|line 5");
    EXPECT_EQ(obj_error(tri + "t corner 1/1/0 3 1\nt corner 1/1/0 1 1\n"),
              "3|tag vertex 3 out of range (3 vertices)|line 5");
    EXPECT_EQ(obj_error(tri + "t corner 0/1/0 1\n"), "3|'corner' tag needs vertices and has 0 integers|line 5");
}

TEST(ObjReader, RejectsTheEmptyFile) { EXPECT_EQ(obj_error(""), "3|file is empty|"); }

TEST(ObjWriter, WritesOneStatementPerElementInValueOrder) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1.5, 0}, {1, 1, -2}};
    mesh.add_face({0, 1, 2});
    mesh.add_face({1, 3, 2});
    mesh.uv.values = {0, 0, 1, 0.25};
    mesh.uv.indices = {0, 1, 0, 1, 1, 0};
    mesh.normal.values = {0, 0, 1};
    mesh.normal.indices = {0, 0, 0, 0, 0, 0};
    mesh.creases = {{0, 1, 2.5}};
    mesh.corners = {{3, 10}};
    EXPECT_EQ(write_obj(mesh),
              "# generated by meshtex\nv 0 0 0\nv 1 0 0\nv 0 1.5 0\nv 1 1 -2\nvt 0 0\nvt 1 0.25\nvn 0 0 1\n"
              "f 1/1/1 2/2/1 3/1/1\nf 2/2/1 4/2/1 3/1/1\nt crease 2/1/0 0 1 2.5\nt corner 1/1/0 3 10\n");
    mesh.uv = Channel{2, {}, {}};
    MeshWriteOptions options;
    options.generator = "tool 1.0\nsecond line";
    Diagnostics diag;
    EXPECT_EQ(write_mesh(mesh, MeshFormat::Obj, options, diag),
              "# generated by tool 1.0 second line\nv 0 0 0\nv 1 0 0\nv 0 1.5 0\nv 1 1 -2\nvn 0 0 1\n"
              "f 1//1 2//1 3//1\nf 2//1 4//1 3//1\nt crease 2/1/0 0 1 2.5\nt corner 1/1/0 3 10\n");
}

TEST(ObjWriter, RoundTripsDoublesExactly) {
    Mesh mesh;
    mesh.positions = {{0.1, 1e-300, 1.0 / 3},
                      {-0.0, 5e-324, 1.7976931348623157e308},
                      {123456789.123456789, -2.2250738585072014e-308, 2.0 / 3}};
    mesh.add_face({0, 1, 2});
    mesh.uv.values = {0.1, 1.0 / 3, 1e-17, 0.7};
    mesh.uv.indices = {0, 1, 0};
    mesh.creases = {{0, 2, 1.0 / 7}};
    expect_round_trip(mesh);
    Mesh back = read_obj(write_obj(mesh));
    EXPECT_EQ(back.positions[0].z, 1.0 / 3);
    EXPECT_EQ(back.positions[1].y, 5e-324);
    EXPECT_TRUE(std::signbit(back.positions[1].x));
}

// A file that uses every statement the reader knows, to be cut short.
const char* const kRich =
    "# header\r\nmtllib x.mtl\r\nv 0 0 0\r\nv 1.5 0 0 1\r\nv 0 1e-3 0\r\nv 1 1 0 0.2 0.3 0.4\r\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\ng group\nusemtl m\n"
    "f 1/1/1 2/2/1 3/3/1\nf -3/-3/-1 -2/-2/-1 \\\n -1/-1/-1\nf 1 2 4 3\n"
    "t crease 2/1/0 0 1 3\nt corner 1/1/0 2 10\nt interpolateboundary 1/0/0 2\n";

void expect_valid_or_invalid_input(std::string_view bytes) {
    if (std::optional<Mesh> mesh = testing::read_valid_or_rejected(bytes, MeshFormat::Obj)) {
        EXPECT_GT(mesh->face_count(), 0u);
    }
}

TEST(ObjReader, SurvivesTruncationAtEveryByte) {
    const std::string_view rich = kRich;
    for (size_t n = 0; n <= rich.size(); ++n) expect_valid_or_invalid_input(rich.substr(0, n));
    const std::string_view cube = kCube;
    for (size_t n = 0; n <= cube.size(); ++n) expect_valid_or_invalid_input(cube.substr(0, n));
}

TEST(ObjReader, SurvivesRandomGarbage) {
    std::mt19937 random(12345);
    const std::string alphabet = "vtnf/ -0123456789.e#\\\r\n";
    for (int trial = 0; trial < 300; ++trial) {
        std::string bytes(size_t(random() % 400), '\0');
        for (char& c : bytes) c = trial % 2 ? char(random()) : alphabet[random() % alphabet.size()];
        expect_valid_or_invalid_input(bytes);
    }
    // Single-byte corruptions of a valid file.
    for (size_t i = 0; i < std::string_view(kRich).size(); ++i) {
        std::string bytes = kRich;
        bytes[i] = char(random());
        expect_valid_or_invalid_input(bytes);
    }
}

// Counts `v` and `f` statements line by line, independently of the reader.
struct StatementCounts {
    size_t v = 0, f = 0;
};
StatementCounts count_statements(const std::string& text) {
    StatementCounts counts;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        if (line.size() < 2 || (line[1] != ' ' && line[1] != '\t')) continue;
        counts.v += line[0] == 'v';
        counts.f += line[0] == 'f';
    }
    return counts;
}

void check_shared_folder(const char* folder) {
    const std::filesystem::path dir = std::filesystem::path(MESHTEX_SHARED_DATA) / folder;
    if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << dir << " does not exist";
    size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".obj") continue;
        SCOPED_TRACE(entry.path().string());
        ++files;
        std::string text = testing::slurp(entry.path());
        Mesh mesh = read_obj(text);
        StatementCounts counts = count_statements(text);
        EXPECT_EQ(mesh.vertex_count(), counts.v);
        EXPECT_EQ(mesh.face_count(), counts.f);
        expect_round_trip(mesh);
    }
    EXPECT_GT(files, 0u);
}

TEST(ObjReader, ReadsEveryOpenSubdivShape) { check_shared_folder("osd-shapes"); }
TEST(ObjReader, ReadsEverySharedMesh) { check_shared_folder("meshes"); }

}   // namespace
}   // namespace meshtex
