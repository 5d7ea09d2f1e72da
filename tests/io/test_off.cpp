// OFF reader and writer, through the public read_mesh / write_mesh.
#include <meshtex/io.h>

#include "fixtures/meshes.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <random>
#include <sstream>

namespace meshtex {
namespace {

using ::testing::ElementsAre;

using testing::flat;

Mesh read_off(std::string_view text, Diagnostics& diag) { return testing::read_bytes(text, MeshFormat::Off, diag); }
Mesh read_off(std::string_view text) { return testing::read_bytes(text, MeshFormat::Off); }
std::string write_off(const Mesh& mesh) { return testing::write_bytes(mesh, MeshFormat::Off); }

// The error read_off throws for `text`, as "status|what|where".
std::string off_error(std::string_view text) { return testing::read_error_text(text, MeshFormat::Off); }

void expect_round_trip(const Mesh& mesh) {
    std::string text = write_off(mesh);
    Mesh back = read_off(text);
    EXPECT_EQ(flat(back.positions), flat(mesh.positions));
    EXPECT_EQ(back.face_offsets, mesh.face_offsets);
    EXPECT_EQ(back.face_vertices, mesh.face_vertices);
    EXPECT_EQ(write_off(mesh), text) << "writer is not deterministic";
}

const char* const kSquare = "OFF\n4 2 5\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";

TEST(OffReader, ReadsVerticesAndFaces) {
    Mesh mesh = read_off(kSquare);
    EXPECT_EQ(flat(mesh.positions), (std::vector<double>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}));
    EXPECT_THAT(mesh.face_offsets, ElementsAre(0, 3, 6));
    EXPECT_THAT(mesh.face_vertices, ElementsAre(0, 1, 2, 0, 2, 3));
    EXPECT_FALSE(mesh.uv.present());
}

TEST(OffReader, AcceptsCommentsBlankLinesCrlfAndCountsOnTheKeywordLine) {
    Diagnostics diag;
    Mesh mesh = read_off(
        "# made by hand\r\nOFF 5 2 0\r\n\r\n# vertices\r\n0 0 0\r\n1 0 0 # x axis\r\n1 1 0\r\n 0 1 0\r\n"
        "0.5 2\r\n 0\r\n4 0 1 2 3\r\n3 3 2\r\n4\r\n",
        diag);
    EXPECT_EQ(mesh.vertex_count(), 5u);
    EXPECT_EQ(mesh.positions[4].y, 2);
    EXPECT_THAT(mesh.face_offsets, ElementsAre(0, 4, 7));
    EXPECT_THAT(mesh.face_vertices, ElementsAre(0, 1, 2, 3, 3, 2, 4));
    EXPECT_TRUE(diag.warnings.empty()) << diag.warnings.front();
}

TEST(OffReader, DropsWhatTheHeaderVariantsAddWithAWarning) {
    Diagnostics colour;
    Mesh mesh = read_off("COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0\n3 0 1 2 0.5 0.5 0.5\n", colour);
    EXPECT_EQ(flat(mesh.positions), (std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
    EXPECT_THAT(colour.warnings,
                ElementsAre("dropped per-vertex colours (2 vertices)", "dropped colours of 1 faces"));

    Diagnostics normal;
    read_off("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n", normal);
    EXPECT_THAT(normal.warnings, ElementsAre("dropped per-vertex normals (3 vertices)"));

    Diagnostics all;
    read_off("STCNOFF\n3 1 0\n0 0 0 0 0 1 1 1 1 1 0 0\n1 0 0 0 0 1 1 1 1 1 1 0\n0 1 0\n3 0 1 2\n", all);
    EXPECT_THAT(all.warnings, ElementsAre("dropped per-vertex normals, colours, texture coordinates (2 vertices)"));

    Diagnostics plain;
    read_off("OFF\n3 1 0\n0 0 0 7\n1 0 0\n0 1 0\n3 0 1 2\n", plain);
    EXPECT_THAT(plain.warnings, ElementsAre("dropped per-vertex values beyond xyz (1 vertices)"));
}

TEST(OffReader, SkipsFacesOfFewerThanThreeVertices) {
    Diagnostics diag;
    Mesh mesh = read_off("OFF\n3 4 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n3 0 1 2\n0\n1 2\n", diag);
    EXPECT_EQ(mesh.face_count(), 1u);
    EXPECT_THAT(mesh.face_vertices, ElementsAre(0, 1, 2));
    EXPECT_THAT(diag.warnings, ElementsAre("skipped 3 faces with fewer than 3 vertices"));
}

TEST(OffReader, WarnsAboutDataAfterTheLastFace) {
    Diagnostics diag;
    read_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n\n# end\n3 0 1 2\n", diag);
    EXPECT_THAT(diag.warnings, ElementsAre("ignored data after the last face (from line 9)"));
}

TEST(OffReader, ReportsEachErrorWithItsLine) {
    EXPECT_EQ(off_error("PLY\n3 1 0\n"), "3|not an OFF file (header 'PLY')|line 1");
    EXPECT_EQ(off_error("# only a comment\n"), "3|not an OFF file (no header)|line 2");
    EXPECT_EQ(off_error("OFF\n"), "3|file ends before the vertex and face counts|line 2");
    EXPECT_EQ(off_error("OFF\n3\n"), "3|missing face count|line 2");
    EXPECT_EQ(off_error("OFF\n3 x 0\n"), "3|malformed face count 'x'|line 2");
    EXPECT_EQ(off_error("OFF\n3 -1 0\n"), "3|malformed face count '-1'|line 2");
    EXPECT_EQ(off_error("OFF\n3 1 0 4\n"), "3|unexpected values after the vertex, face and edge counts|line 2");
    EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 # long enough comment\n"),
              "3|file ends after 1 of 3 vertices|line 5");
    EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 y\n0 1 0\n3 0 1 2\n"), "3|malformed number 'y'|line 4");
    EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 nan 0\n3 0 1 2\n"), "3|non-finite coordinate 'nan'|line 5");
    EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
              "3|vertex index 3 out of range (3 vertices)|line 6");
    EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"), "3|malformed vertex index '-1'|line 6");
    EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\nthree 0 1 2\n"), "3|malformed face size 'three'|line 6");
    EXPECT_EQ(off_error("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1\n"),
              "3|file ends after 1 of 2 faces|line 8");
    EXPECT_EQ(off_error("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "3|no faces (3 vertices)|");
    EXPECT_EQ(off_error(""), "3|file is empty|");
}

TEST(OffReader, RejectsBinaryAndHigherDimensionalOffAsUnsupported) {
    EXPECT_EQ(off_error("OFF BINARY\n\x00\x00\x00\x03"), "5|binary OFF is not supported|line 1");
    EXPECT_EQ(off_error("4OFF\n1 0 0\n0 0 0 0\n"), "5|4OFF (4D or n-dimensional OFF) is not supported|line 1");
    EXPECT_EQ(off_error("nOFF\n3\n1 0 0\n0 0 0\n"), "5|nOFF (4D or n-dimensional OFF) is not supported|line 1");
}

TEST(OffReader, FailsFastOnHugeClaimedCounts) {
    auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(off_error("OFF\n999999999 999999999 0\n"),
              "3|header claims 999999999 vertices and 999999999 faces, more than the 0 bytes left can hold|line 3");
    EXPECT_EQ(
        off_error("OFF\n18446744073709551615 1 0\n0 0 0\n"),
        "3|header claims 18446744073709551615 vertices and 1 faces, more than the 6 bytes left can hold|line 3");
    EXPECT_EQ(off_error("OFF\n2 4 0\n0 0 0\n1 1 1\n"),
              "3|header claims 2 vertices and 4 faces, more than the 12 bytes left can hold|line 3");
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

TEST(OffWriter, WritesHeaderCountsVerticesAndFaces) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1.5, 0, 0}, {1, 1, -0.25}, {0, 1, 0}, {0.5, 2, 0}};
    mesh.add_face({0, 1, 2, 3});
    mesh.add_face({3, 2, 4});
    EXPECT_EQ(write_off(mesh), "OFF\n5 2 0\n0 0 0\n1.5 0 0\n1 1 -0.25\n0 1 0\n0.5 2 0\n4 0 1 2 3\n3 3 2 4\n");
    expect_round_trip(mesh);
}

TEST(OffWriter, RoundTripsDoublesExactlyAndPolygons) {
    Mesh mesh;
    mesh.positions = {{0.1, 1e-300, 1.0 / 3},
                      {-0.0, 5e-324, 1.7976931348623157e308},
                      {123456789.123456789, -2.2250738585072014e-308, 2.0 / 3},
                      {3, 4, 5},
                      {6, 7, 8}};
    mesh.add_face({0, 1, 2, 3, 4});
    mesh.add_face({4, 3, 2});
    expect_round_trip(mesh);
    EXPECT_EQ(read_off(write_off(mesh)).positions[0].z, 1.0 / 3);
}

void expect_valid_or_invalid_input(std::string_view bytes) {
    if (std::optional<Mesh> mesh = testing::read_valid_or_rejected(bytes, MeshFormat::Off)) {
        EXPECT_GT(mesh->face_count(), 0u);
    }
}

TEST(OffReader, SurvivesTruncationAtEveryByteAndGarbage) {
    const std::string_view text =
        "COFF\r\n# comment\r\n5 3 0\r\n0 0 0 1 0 0 1\r\n1 0 0\r\n1 1 0\r\n0 1 0\r\n0.5 2 0\r\n"
        "4 0 1 2 3 0.1 0.2 0.3\r\n3 3 2 4\r\n2 0 1\r\n";
    for (size_t n = 0; n <= text.size(); ++n) expect_valid_or_invalid_input(text.substr(0, n));
    std::mt19937 random(2024);
    const std::string alphabet = "OF 0123456789.-#\n";
    for (int trial = 0; trial < 300; ++trial) {
        std::string bytes = trial % 3 ? "OFF\n" : "";
        for (size_t n = random() % 300; n > 0; --n)
            bytes += trial % 2 ? char(random()) : alphabet[random() % alphabet.size()];
        expect_valid_or_invalid_input(bytes);
    }
}

TEST(OffReader, ReadsEverySharedOffFile) {
    const std::filesystem::path dir = std::filesystem::path(MESHTEX_SHARED_DATA) / "degenerate";
    if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << dir << " does not exist";
    size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".off") continue;
        SCOPED_TRACE(entry.path().string());
        ++files;
        std::string text = testing::slurp(entry.path());
        // Independent count: the first line of numbers after the keyword.
        std::istringstream lines(text);
        std::string line;
        while (std::getline(lines, line) &&
               (line.empty() || line[0] == '#' || line.find("OFF") != std::string::npos)) {
        }
        size_t vertices = 0, faces = 0;
        std::istringstream(line) >> vertices >> faces;
        Mesh mesh = read_off(text);
        EXPECT_EQ(mesh.vertex_count(), vertices);
        EXPECT_EQ(mesh.face_count(), faces);
        expect_round_trip(mesh);
    }
    EXPECT_GT(files, 0u);
}

}   // namespace
}   // namespace meshtex
