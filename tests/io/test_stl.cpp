// STL reader and writer through the public io API: binary and ASCII round
// trips, welding, facet normals, exact binary layout and malformed input.
#include <meshtex/io.h>

#include "fixtures/meshes.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <random>

namespace meshtex {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing::rounded_to_float;

Mesh read_stl(std::string_view bytes, Diagnostics& diag) { return testing::read_bytes(bytes, MeshFormat::Stl, diag); }
Mesh read_stl(std::string_view bytes) { return testing::read_bytes(bytes, MeshFormat::Stl); }
std::string write_stl(const Mesh& mesh, bool ascii, Diagnostics& diag) {
    MeshWriteOptions options;
    options.ascii = ascii;
    return write_mesh(mesh, MeshFormat::Stl, options, diag);
}
std::string write_stl(const Mesh& mesh, bool ascii) {
    Diagnostics diag;
    return write_stl(mesh, ascii, diag);
}

void expect_error(std::string_view bytes, const std::string& what, const std::string& where = {}) {
    testing::expect_read_error(bytes, MeshFormat::Stl, what, where);
}

// A cube of quads with coordinates that are not exact in float.
Mesh cube() {
    Mesh mesh;
    for (int i = 0; i < 8; ++i)
        mesh.positions.push_back({(i & 1) ? 0.1 : -1.0 / 3, (i & 2) ? 2.5 : 2.0 / 3, (i & 4) ? 1234.567 : -0.7});
    for (auto face : {std::initializer_list<uint32_t>{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3},
                      {0, 4, 6, 2}, {1, 3, 7, 5}})
        mesh.add_face(face);
    return mesh;
}

// The triangulated cube, corner by corner, at float precision. Binary STL
// holds floats, so they come back exactly; ASCII holds the shortest text of
// the float, which reads back as a double that rounds to the same float.
void expect_float_cube(const Mesh& back, bool binary) {
    Mesh expected = cube();
    triangulate(expected);
    ASSERT_EQ(back.face_offsets, expected.face_offsets);
    EXPECT_EQ(back.vertex_count(), 8u);   // welded
    for (size_t c = 0; c < expected.corner_count(); ++c) {
        Vec3 p = back.positions[back.face_vertices[c]];
        Vec3 q = rounded_to_float(expected.positions[expected.face_vertices[c]]);
        EXPECT_EQ(binary ? p : rounded_to_float(p), q) << c;
    }
}

struct Bytes {
    std::string data;
    template <class T>
    Bytes& put(T value) {
        data.append(reinterpret_cast<const char*>(&value), sizeof value);
        return *this;
    }
    Bytes& triangle(std::initializer_list<float> normal_and_vertices, uint16_t attribute = 0) {
        for (float x : normal_and_vertices) put(x);
        return put(attribute);
    }
};

// An 84-byte binary header with the given text.
Bytes binary_header(std::string text, uint32_t count) {
    text.resize(80, ' ');
    Bytes b{text};
    return b.put(count);
}

// ---------------------------------------------------------------------------

TEST(StlRoundTrip, BinaryWeldsTheCube) {
    Diagnostics diag;
    std::string bytes = write_stl(cube(), false, diag);
    EXPECT_EQ(bytes.size(), 84u + 50 * 12);
    EXPECT_EQ(bytes.substr(0, 80), "meshtex" + std::string(73, ' '));
    EXPECT_THAT(diag.warnings, ElementsAre("stl holds triangles only: 6 polygons triangulated"));
    EXPECT_THAT(diag.notes, ElementsAre("stl: positions stored as 32-bit floats"));
    Diagnostics read_diag;
    expect_float_cube(read_stl(bytes, read_diag), true);
    EXPECT_THAT(read_diag.notes, ElementsAre(HasSubstr("36 corners welded into 8 vertices; facet normals dropped")));
    EXPECT_EQ(write_stl(read_stl(bytes), false), bytes);
}

TEST(StlRoundTrip, AsciiWeldsTheCube) {
    std::string text = write_stl(cube(), true);
    EXPECT_EQ(text.rfind("solid meshtex\nfacet normal ", 0), 0u);
    EXPECT_EQ(text.substr(text.size() - 17), "endsolid meshtex\n");
    expect_float_cube(read_stl(text), false);
    EXPECT_EQ(write_stl(read_stl(text), true), text);
}

TEST(StlRoundTrip, UVsAndNormalsAreDroppedWithWarnings) {
    Mesh mesh = cube();
    triangulate(mesh);
    mesh.uv.values = {0, 0};
    mesh.uv.indices.assign(mesh.corner_count(), 0);
    Diagnostics diag;
    write_stl(mesh, false, diag);
    EXPECT_THAT(diag.warnings, ElementsAre("stl cannot hold UVs: dropped"));
}

TEST(StlWrite, ExactBinaryLayoutWithUnitAndDegenerateNormals) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {4, 0, 0}};
    mesh.add_face({0, 1, 2});
    mesh.add_face({0, 1, 3});   // collinear: zero normal
    MeshWriteOptions options;
    Diagnostics diag;
    std::string bytes = write_mesh(mesh, MeshFormat::Stl, options, diag);
    Bytes expected = binary_header("meshtex", 2);
    expected.triangle({0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 3, 0});
    expected.triangle({0, 0, 0, 0, 0, 0, 2, 0, 0, 4, 0, 0});
    EXPECT_EQ(bytes, expected.data);
}

TEST(StlWrite, HeaderNeverStartsWithSolid) {
    MeshWriteOptions options;
    options.generator = "solid state exporter";
    Diagnostics diag;
    std::string bytes = write_mesh(cube(), MeshFormat::Stl, options, diag);
    EXPECT_EQ(bytes.substr(0, 8), "meshtex ");
    options.generator = "my tool 1.2";
    bytes = write_mesh(cube(), MeshFormat::Stl, options, diag);
    EXPECT_EQ(bytes.substr(0, 12), "my tool 1.2 ");
}

TEST(StlWrite, AsciiUsesShortestFloatText) {
    Mesh mesh;
    mesh.positions = {{0.1, 0, 0}, {1.1, 0, 0}, {0.1, 2.5e-7, 0}};
    mesh.add_face({0, 1, 2});
    MeshWriteOptions options;
    options.ascii = true;
    options.generator = "t";
    Diagnostics diag;
    EXPECT_EQ(write_mesh(mesh, MeshFormat::Stl, options, diag),
              "solid t\nfacet normal 0 0 1\n  outer loop\n    vertex 0.1 0 0\n    vertex 1.1 0 0\n"
              "    vertex 0.1 2.5e-07 0\n  endloop\nendfacet\nendsolid t\n");
}

TEST(StlRead, BinaryHeaderStartingWithSolid) {
    Bytes b = binary_header("solid exported by a CAD tool", 1);
    b.triangle({9, 9, 9, 0, 0, 0, 1, 0, 0, 0, 1, 0}, 0x7fff);
    Mesh mesh = read_stl(b.data);
    EXPECT_EQ(mesh.positions, (std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
    EXPECT_EQ(mesh.face_vertices, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_FALSE(mesh.normal.present());
}

TEST(StlRead, NegativeZeroWeldsWithZero) {
    Bytes b = binary_header("", 2);
    b.triangle({0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0});
    b.triangle({0, 0, 0, -0.0f, 0, -0.0f, 0, 1, 0, 1, 1, 0});
    Mesh mesh = read_stl(b.data);
    EXPECT_EQ(mesh.vertex_count(), 4u);
    EXPECT_EQ(mesh.face_vertices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    EXPECT_FALSE(std::signbit(mesh.positions[0].x));
}

TEST(StlRead, AsciiVariants) {
    // Upper-case keywords, CRLF, tabs, names with spaces, and two solids.
    std::string text =
        "  SOLID my part\r\n facet normal 0 0 1\r\n\touter loop\r\n vertex 0 0 0\r\n vertex 1.5 0 0\r\n"
        " vertex 0 1e3 0\r\n endloop\r\n endfacet\r\nENDSOLID my part\r\nsolid second\n"
        "facet normal nan nan nan outer loop vertex 0 0 0 vertex 0 1e3 0 vertex -1 0 0 endloop endfacet\n"
        "endsolid\n";
    Mesh mesh = read_stl(text);
    EXPECT_EQ(mesh.positions, (std::vector<Vec3>{{0, 0, 0}, {1.5, 0, 0}, {0, 1000, 0}, {-1, 0, 0}}));
    EXPECT_EQ(mesh.face_vertices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST(StlErrors, Binary) {
    expect_error("", "file is empty");
    expect_error("binary junk", "too short for a binary STL (11 bytes; the header alone is 84)");
    Bytes b = binary_header("x", 2);
    b.triangle({0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0});
    expect_error(b.data, "binary STL size mismatch: 2 triangles need 184 bytes, the file has 134");
    b = binary_header("x", 4000000000u);
    expect_error(b.data, "binary STL size mismatch: 4000000000 triangles need 200000000084 bytes, the file has 84");
    b = binary_header("solid but binary", 2);
    b.triangle({0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0});
    expect_error(b.data, "binary STL size mismatch");
    b = binary_header("x", 1);
    b.triangle({0, 0, 0, 0, 0, 0, 1, 0, 0, 0, std::numeric_limits<float>::quiet_NaN(), 0});
    expect_error(b.data, "non-finite vertex in triangle 0", "byte 120");
    expect_error(binary_header("x", 0).data, "no faces (0 vertices)");
}

TEST(StlErrors, Ascii) {
    const std::string facet = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";
    expect_error("solid x\n" + facet, "expected 'facet' or 'endsolid', found end of file", "line 9");
    expect_error("solid x\n" + facet + "endsolid x\nfacet", "expected 'solid' or the end of the file, found 'facet'", "line 10");
    expect_error("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0\nvertex 0 1 0\n",
                 "expected a number, found 'vertex'", "line 6");
    expect_error("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\n",
                 "expected 'endloop', found 'vertex'", "line 7");
    expect_error("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 inf 0\nvertex 0 1 0\n",
                 "non-finite vertex coordinate", "line 5");
    expect_error("solid x\nfacet 0 0 1\n", "expected 'normal', found '0'", "line 2");
    expect_error("solid x\nfacets\n", "expected 'facet' or 'endsolid', found 'facets'", "line 2");
    expect_error("solid x\nendsolid x\n", "no faces (0 vertices)");
}

// ---------------------------------------------------------------------------

bool read_survives(std::string_view bytes) {
    return testing::read_valid_or_rejected(bytes, MeshFormat::Stl).has_value();
}

TEST(StlBadInput, EveryTruncationFailsCleanly) {
    auto start = std::chrono::steady_clock::now();
    for (bool ascii : {false, true}) {
        std::string file = write_stl(cube(), ascii);
        size_t parsed = 0;
        for (size_t n = 0; n < file.size(); ++n) parsed += read_survives(std::string_view(file).substr(0, n));
        // Binary: the header's count never matches a shorter file. ASCII: a
        // cut inside the last line, "endsolid meshtex\n", after "endsolid"
        // only shortens the solid's name (9 prefixes).
        EXPECT_EQ(parsed, ascii ? 9u : 0u);
    }
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

TEST(StlBadInput, GarbageAndMutations) {
    std::mt19937 random(777);
    auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < 300; ++i) {
        std::string garbage(random() % 3000, '\0');
        for (char& c : garbage) c = char(random());
        read_survives(garbage);
        read_survives("solid " + garbage);
    }
    for (bool ascii : {false, true}) {
        std::string file = write_stl(cube(), ascii);
        for (int i = 0; i < 500; ++i) {
            std::string mutated = file;
            for (int k = 0; k < 3; ++k) mutated[random() % mutated.size()] = char(random());
            read_survives(mutated);
        }
    }
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

}  // namespace
}  // namespace meshtex
