// PLY reader and writer through the public io API: round trips value by
// value, hand-built files in every encoding and type, and malformed input.
#include <meshtex/io.h>

#include "fixtures/meshes.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <chrono>
#include <cstring>
#include <random>
#include <sstream>

namespace meshtex {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;
using namespace std::literals;

Mesh read_ply(std::string_view bytes, Diagnostics& diag) { return testing::read_bytes(bytes, MeshFormat::Ply, diag); }
Mesh read_ply(std::string_view bytes) { return testing::read_bytes(bytes, MeshFormat::Ply); }
std::string write_ply(const Mesh& mesh, bool ascii, Diagnostics& diag, bool face_uvs = false) {
    MeshWriteOptions options;
    options.ascii = ascii;
    options.ply_face_uvs = face_uvs;
    return write_mesh(mesh, MeshFormat::Ply, options, diag);
}
std::string write_ply_face_uvs(const Mesh& mesh, bool ascii) {
    Diagnostics diag;
    return write_ply(mesh, ascii, diag, true);
}
std::string write_ply(const Mesh& mesh, bool ascii) {
    Diagnostics diag;
    return write_ply(mesh, ascii, diag);
}

// The Error a read throws (fails the test if it does not throw).
Error read_error(std::string_view bytes) {
    Error e = testing::read_error(bytes, MeshFormat::Ply);
    if (e.status() == ExitStatus::Success) ADD_FAILURE() << "no error for:\n" << bytes.substr(0, 200);
    return e;
}

// A unit cube with awkward coordinates (not exact in float) and six quads.
Mesh cube() {
    Mesh mesh;
    for (int i = 0; i < 8; ++i)
        mesh.positions.push_back({(i & 1) ? 0.1 : -1.0 / 3, (i & 2) ? 1e-300 : 2.0 / 3, (i & 4) ? 123456.789 : -0.7});
    for (auto face : {std::initializer_list<uint32_t>{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3},
                      {0, 4, 6, 2}, {1, 3, 7, 5}})
        mesh.add_face(face);
    return mesh;
}

// The cube with 14 UVs: 24 corners share them so that some vertices carry
// several UVs (seams), as in a cross-shaped unwrap.
Mesh cube_with_seams() {
    Mesh mesh = cube();
    for (int i = 0; i < 14; ++i) mesh.uv.values.insert(mesh.uv.values.end(), {i / 13.0, (i * i % 7) / 7.0 + 0.01});
    for (size_t c = 0; c < mesh.corner_count(); ++c) mesh.uv.indices.push_back(uint32_t((c * 5) % 14));
    return mesh;
}

// One flat normal per face: every vertex sits on three normal seams.
Mesh cube_with_face_normals() {
    Mesh mesh = cube();
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        Vec3 n{};
        (f < 2 ? n.z : f < 4 ? n.y : n.x) = (f % 2) ? 1.0 : -1.0;
        mesh.normal.values.insert(mesh.normal.values.end(), {n.x, n.y, n.z});
        for (uint32_t k = 0; k < mesh.face_size(f); ++k) mesh.normal.indices.push_back(uint32_t(f));
    }
    return mesh;
}

void expect_same_bits(double a, double b) { EXPECT_EQ(std::bit_cast<uint64_t>(a), std::bit_cast<uint64_t>(b)) << a << " vs " << b; }

// Same faces, and every corner has bit-identical position, UV and normal.
void expect_same_corners(const Mesh& expected, const Mesh& actual) {
    ASSERT_EQ(expected.face_offsets, actual.face_offsets);
    ASSERT_EQ(expected.uv.present(), actual.uv.present());
    ASSERT_EQ(expected.normal.present(), actual.normal.present());
    for (size_t c = 0; c < expected.corner_count(); ++c) {
        const Vec3 &p = expected.positions[expected.face_vertices[c]], &q = actual.positions[actual.face_vertices[c]];
        expect_same_bits(p.x, q.x), expect_same_bits(p.y, q.y), expect_same_bits(p.z, q.z);
        for (auto [e, a] : {std::pair{&expected.uv, &actual.uv}, {&expected.normal, &actual.normal}})
            if (e->present())
                for (int k = 0; k < e->dimension; ++k)
                    expect_same_bits(e->value(e->indices[c])[k], a->value(a->indices[c])[k]);
    }
}

// Little- or big-endian bytes of scalars, for hand-built binary files.
struct Bytes {
    std::string data;
    bool big = false;
    template <class T>
    Bytes& put(T value) {
        char raw[sizeof(T)];
        std::memcpy(raw, &value, sizeof(T));
        if (big) std::reverse(raw, raw + sizeof(T));
        data.append(raw, sizeof(T));
        return *this;
    }
};

// ---------------------------------------------------------------------------
// Round trips.

TEST(PlyRoundTrip, BinaryPolygonsAreExact) {
    Mesh mesh = cube();
    Mesh back = read_ply(write_ply(mesh, false));
    EXPECT_EQ(back.face_vertices, mesh.face_vertices);
    EXPECT_EQ(back.vertex_count(), 8u);
    expect_same_corners(mesh, back);
}

TEST(PlyRoundTrip, AsciiPolygonsAreExact) {
    Mesh mesh = cube();
    std::string text = write_ply(mesh, true);
    EXPECT_THAT(text, HasSubstr("format ascii 1.0\n"));
    Mesh back = read_ply(text);
    EXPECT_EQ(back.face_vertices, mesh.face_vertices);
    expect_same_corners(mesh, back);
    EXPECT_EQ(write_ply(back, true), text);   // read-write-read is stable
}

TEST(PlyRoundTrip, AsciiLayoutIsExact) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, -0.0, 1e300}, {0.1, 0.2, 0.1 + 0.2}};
    mesh.add_face({0, 1, 2});
    EXPECT_EQ(write_ply(mesh, true),
              "ply\nformat ascii 1.0\ncomment generated by meshtex\nelement vertex 3\n"
              "property double x\nproperty double y\nproperty double z\nelement face 1\n"
              "property list uchar int vertex_indices\nend_header\n"
              "0 0 0\n1 -0 1e+300\n0.1 0.2 0.30000000000000004\n3 0 1 2\n");
}

TEST(PlyRoundTrip, BinaryLayoutIsLittleEndianDoubles) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0.5}};
    mesh.add_face({0, 1, 2});
    MeshWriteOptions options;
    options.generator = "unit test";
    Diagnostics diag;
    std::string bytes = write_mesh(mesh, MeshFormat::Ply, options, diag);
    std::string header =
        "ply\nformat binary_little_endian 1.0\ncomment generated by unit test\nelement vertex 3\n"
        "property double x\nproperty double y\nproperty double z\nelement face 1\n"
        "property list uchar int vertex_indices\nend_header\n";
    ASSERT_EQ(bytes.substr(0, header.size()), header);
    Bytes body;
    for (const Vec3& p : mesh.positions) body.put(p.x).put(p.y).put(p.z);
    body.put(uint8_t(3)).put(int32_t(0)).put(int32_t(1)).put(int32_t(2));
    EXPECT_EQ(bytes.substr(header.size()), body.data);
    EXPECT_TRUE(diag.warnings.empty());
}

TEST(PlyRoundTrip, OutputIsDeterministic) {
    Mesh mesh = cube_with_seams();
    EXPECT_EQ(write_ply(mesh, false), write_ply(mesh, false));
    EXPECT_EQ(write_ply(mesh, true), write_ply(mesh, true));
}

TEST(PlyRoundTrip, VertexUVsStayOnVertices) {
    Mesh mesh = cube();
    for (int v = 0; v < 8; ++v) mesh.uv.values.insert(mesh.uv.values.end(), {v * 0.1, 1.0 / (v + 3)});
    mesh.uv.indices = mesh.face_vertices;
    for (bool ascii : {false, true}) {
        std::string bytes = write_ply(mesh, ascii);
        EXPECT_THAT(bytes, HasSubstr("property double s\nproperty double t\nelement face"));
        EXPECT_THAT(bytes, Not(HasSubstr("texcoord")));
        EXPECT_THAT(bytes, Not(HasSubstr("meshtex_vertex")));   // nothing split
        Mesh back = read_ply(bytes);
        EXPECT_EQ(back.uv.value_count(), 8u);
        EXPECT_EQ(back.uv.indices, back.face_vertices);
        expect_same_corners(mesh, back);
    }
}

TEST(PlyRoundTrip, VertexNormalsAreExact) {
    Mesh mesh = cube();
    for (const Vec3& p : mesh.positions) {
        Vec3 n = p * (1 / length(p));
        mesh.normal.values.insert(mesh.normal.values.end(), {n.x, n.y, n.z});
    }
    mesh.normal.indices = mesh.face_vertices;
    Diagnostics diag;
    std::string bytes = write_ply(mesh, false, diag);
    EXPECT_THAT(bytes, HasSubstr("property double nx\nproperty double ny\nproperty double nz\n"));
    EXPECT_TRUE(diag.warnings.empty());
    Mesh back = read_ply(bytes);
    EXPECT_EQ(back.vertex_count(), 8u);
    EXPECT_EQ(back.normal.indices, back.face_vertices);
    expect_same_corners(mesh, back);
}

// The property values of an ASCII file's vertex records: column `k` of the
// first `n` lines after the header.
std::vector<std::string> vertex_column(const std::string& text, size_t n, size_t k) {
    std::vector<std::string> column;
    size_t pos = text.find("end_header\n") + 11;
    for (size_t v = 0; v < n; ++v) {
        size_t eol = text.find('\n', pos);
        std::istringstream line(text.substr(pos, eol - pos));
        std::string word;
        for (size_t i = 0; i <= k; ++i) line >> word;
        column.push_back(word);
        pos = eol + 1;
    }
    return column;
}

TEST(PlySplit, UVSeamsSplitVerticesInCornerOrder) {
    // The shared cube's 24 corners carry 14 distinct (vertex, UV) pairs:
    // vertices 0 and 3 have three UVs each, 1 and 2 two each.
    Mesh mesh = testing::seamed_quad_cube();
    mesh.normal = Channel{3, {}, {}};
    for (bool ascii : {false, true}) {
        Diagnostics diag;
        std::string bytes = write_ply(mesh, ascii, diag);
        EXPECT_THAT(bytes, HasSubstr("element vertex 14\nproperty double x\nproperty double y\nproperty double z\n"
                                     "property double s\nproperty double t\nproperty int meshtex_vertex\n"
                                     "element face 6\nproperty list uchar int vertex_indices\nend_header\n"));
        EXPECT_THAT(diag.warnings, ElementsAre("ply stores one UV per vertex: 4 vertices split at UV seams (14 written; "
                                               "meshtex welds them back on reading, other programs see the seams as cuts)"));
        if (ascii) {
            // Copies follow the mesh's vertices in the order their corners come.
            EXPECT_THAT(vertex_column(bytes, 14, 5),
                        ElementsAre("0", "1", "2", "3", "4", "5", "6", "7", "0", "1", "2", "3", "3", "0"));
            EXPECT_THAT(vertex_column(bytes, 14, 3),   // s of each vertex: the first UV its corners meet
                        ElementsAre("0", "0.1875", "0.125", "0.0625", "0.25", "0.3125", "0.375", "0.4375", "0.1875",
                                    "0.5", "0.5625", "0.625", "0.6875", "0.75"));
        }
        Mesh back = read_ply(bytes);
        EXPECT_EQ(back.vertex_count(), 8u);
        EXPECT_EQ(back.face_vertices, mesh.face_vertices);
        expect_same_corners(mesh, back);
    }
}

TEST(PlySplit, UVAndNormalSeamsGiveOneVertexPerCorner) {
    // One normal per face: the 24 corners of the cube are 24 distinct pairs.
    Mesh mesh = testing::seamed_quad_cube();
    for (bool ascii : {false, true}) {
        Diagnostics diag;
        std::string bytes = write_ply(mesh, ascii, diag);
        EXPECT_THAT(bytes, HasSubstr("element vertex 24\n"));
        EXPECT_THAT(bytes, HasSubstr("property double nx\nproperty double ny\nproperty double nz\n"
                                     "property double s\nproperty double t\nproperty int meshtex_vertex\n"));
        EXPECT_THAT(diag.warnings, ElementsAre(HasSubstr("one UV and normal per vertex: 8 vertices split at UV and "
                                                         "normal seams (24 written;")));
        Mesh back = read_ply(bytes);
        EXPECT_EQ(back.vertex_count(), 8u);
        EXPECT_EQ(back.face_vertices, mesh.face_vertices);
        expect_same_corners(mesh, back);
    }
}

TEST(PlySplit, RoundTripIsExactAndStable) {
    // Positions and values that need every bit, an isolated vertex, polygons.
    Mesh mesh = cube_with_face_normals();
    mesh.uv = cube_with_seams().uv;
    mesh.positions.push_back({1.0 / 7, -0.0, 1e-310});
    for (bool ascii : {false, true}) {
        std::string bytes = write_ply(mesh, ascii);
        Mesh back = read_ply(bytes);
        EXPECT_EQ(back.positions.size(), mesh.positions.size());
        for (size_t v = 0; v < mesh.vertex_count(); ++v)
            expect_same_bits(back.positions[v].x, mesh.positions[v].x), expect_same_bits(back.positions[v].y, mesh.positions[v].y),
                expect_same_bits(back.positions[v].z, mesh.positions[v].z);
        EXPECT_EQ(back.face_vertices, mesh.face_vertices);
        expect_same_corners(mesh, back);
        EXPECT_EQ(write_ply(back, ascii), bytes);   // write-read-write gives the same bytes
    }
}

TEST(PlySplit, BitwiseEqualValuesShareACopy) {
    // Two UV values with the same bits are one UV; -0 and 0 are two.
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    mesh.add_face({0, 1, 2});
    mesh.add_face({2, 1, 3});
    mesh.uv.values = {0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 1, 1, -0.0, 1};
    mesh.uv.indices = {0, 1, 2, 6, 3, 5};   // vertex 2: (-0, 1) then (0, 1); vertex 1: two indices, one value
    std::string text = write_ply(mesh, true);
    EXPECT_THAT(text, HasSubstr("element vertex 5\n"));
    EXPECT_THAT(vertex_column(text, 5, 5), ElementsAre("0", "1", "2", "3", "2"));
    expect_same_corners(mesh, read_ply(text));
}

TEST(PlySplit, NormalSeamsSplitVertices) {
    Mesh mesh = cube_with_face_normals();
    for (bool ascii : {false, true}) {
        Diagnostics diag;
        std::string bytes = write_ply(mesh, ascii, diag);
        EXPECT_THAT(diag.warnings, ElementsAre(HasSubstr("one normal per vertex: 8 vertices split at normal seams (24 written;")));
        EXPECT_THAT(bytes, HasSubstr("element vertex 24\n"));
        Mesh back = read_ply(bytes);
        EXPECT_EQ(back.vertex_count(), 8u);
        expect_same_corners(mesh, back);
    }
}

TEST(PlySplit, WithoutMeshtexVertexCopiesStaySplit) {
    // Another program's file (or ours with the property removed): vertices
    // at the same position are not welded, as they may be apart on purpose.
    std::string text = write_ply(testing::seamed_quad_cube(), true);
    std::string renamed = text;
    renamed.replace(renamed.find("property int meshtex_vertex"), 27, "property int other_property");
    Diagnostics diag;
    Mesh back = read_ply(renamed, diag);
    EXPECT_EQ(back.vertex_count(), 24u);
    expect_same_corners(testing::seamed_quad_cube(), back);
    EXPECT_THAT(diag.warnings, ElementsAre("ply: vertex property 'other_property' dropped"));
}

TEST(PlySplit, SourcesThatDoNotHoldKeepTheVerticesWithAWarning) {
    const std::string header =
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
        "property int meshtex_vertex\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";
    const std::string faces = "3 0 1 2\n3 3 2 1\n";
    // Vertex 3 copies vertex 0, but not its position; names vertex 9; names a copy.
    for (auto [vertices, bad] : {std::pair{"0 0 0 0\n1 0 0 1\n0 1 0 2\n1 1 0 0\n", 3},
                                 {"0 0 0 0\n1 0 0 1\n0 1 0 2\n1 1 0 9\n", 3},
                                 {"0 0 0 0\n0 0 0 0\n0 0 0 1\n1 1 0 3\n", 2},
                                 {"0 0 0 -1\n1 0 0 1\n0 1 0 2\n1 1 0 3\n", 0}}) {
        Diagnostics diag;
        Mesh mesh = read_ply(header + vertices + faces, diag);
        EXPECT_EQ(mesh.vertex_count(), 4u) << vertices;
        EXPECT_THAT(diag.warnings, ElementsAre(fmt::format("ply: meshtex_vertex of vertex {} names no vertex at its "
                                                           "position: vertices kept as the file has them",
                                                           bad)));
    }
    // Copies that hold are welded; a float meshtex_vertex is not ours and is dropped.
    Mesh mesh = read_ply(header + "0 0 0 0\n1 0 0 1\n0 1 0 2\n1 0 0 1\n" + faces);
    EXPECT_EQ(mesh.face_vertices, (std::vector<uint32_t>{0, 1, 2, 1, 2, 1}));
    std::string as_float = header;
    as_float.replace(as_float.find("int meshtex"), 3, "float");
    Diagnostics diag;
    mesh = read_ply(as_float + "0 0 0 0\n1 0 0 1\n0 1 0 2\n1 0 0 1\n" + faces, diag);
    EXPECT_EQ(mesh.vertex_count(), 4u);
    EXPECT_THAT(diag.warnings, ElementsAre("ply: vertex property 'meshtex_vertex' dropped"));
}

TEST(PlyFaceUVs, OptionWritesTexcoordListsAndReadsThemBack) {
    Mesh mesh = cube_with_seams();
    for (bool ascii : {false, true}) {
        std::string bytes = write_ply_face_uvs(mesh, ascii);
        EXPECT_THAT(bytes, HasSubstr("element vertex 8\nproperty double x\nproperty double y\nproperty double z\n"
                                     "element face 6\nproperty list uchar int vertex_indices\n"
                                     "property list uchar double texcoord\nend_header\n"));
        Mesh back = read_ply(bytes);
        EXPECT_EQ(back.vertex_count(), 8u);
        EXPECT_EQ(back.uv.value_count(), 24u);   // one per corner
        expect_same_corners(mesh, back);
    }
}

TEST(PlyFaceUVs, EvenWithoutSeamsAndWithNormalSplits) {
    // Per-vertex UVs still go into the lists; hard normals still split
    // vertices, which are welded back.
    Mesh mesh = cube_with_face_normals();
    for (int v = 0; v < 8; ++v) mesh.uv.values.insert(mesh.uv.values.end(), {v * 0.1, 1.0 / (v + 3)});
    mesh.uv.indices = mesh.face_vertices;
    for (bool ascii : {false, true}) {
        std::string bytes = write_ply_face_uvs(mesh, ascii);
        EXPECT_THAT(bytes, HasSubstr("element vertex 24\n"));
        EXPECT_THAT(bytes, HasSubstr("property double nz\nproperty int meshtex_vertex\nelement face 6\n"
                                     "property list uchar int vertex_indices\nproperty list uchar double texcoord\n"));
        EXPECT_THAT(bytes, Not(HasSubstr("property double s")));
        Mesh back = read_ply(bytes);
        EXPECT_EQ(back.vertex_count(), 8u);
        expect_same_corners(mesh, back);
    }
}

TEST(PlyRoundTrip, NormalAndUVSeamsTogether) {
    Mesh mesh = cube_with_face_normals();
    mesh.uv = cube_with_seams().uv;
    Mesh back = read_ply(write_ply(mesh, false));
    EXPECT_EQ(back.vertex_count(), 8u);
    expect_same_corners(mesh, back);
}

TEST(PlyRoundTrip, LargePolygonsUseIntCounts) {
    Mesh mesh;
    for (int i = 0; i < 300; ++i) mesh.positions.push_back({std::cos(i * 0.02), std::sin(i * 0.02), i * 1e-3});
    mesh.add_face({0, 1, 2});
    mesh.add_face({3, 4, 5, 6, 7});
    mesh.face_vertices.resize(8 + 300);
    for (uint32_t i = 0; i < 300; ++i) mesh.face_vertices[8 + i] = i;
    mesh.face_offsets.push_back(uint32_t(mesh.face_vertices.size()));
    for (bool ascii : {false, true}) {
        std::string bytes = write_ply(mesh, ascii);
        EXPECT_THAT(bytes, HasSubstr("property list int int vertex_indices\n"));
        Mesh back = read_ply(bytes);
        EXPECT_EQ(back.face_offsets, (std::vector<uint32_t>{0, 3, 8, 308}));
        expect_same_corners(mesh, back);
    }
}

// ---------------------------------------------------------------------------
// Reading hand-built files.

const char* kTypeNames[] = {"char",  "int8",  "uchar",   "uint8",   "short",  "int16",  "ushort", "uint16",
                            "int",   "int32", "uint",    "uint32",  "float",  "float32", "double", "float64"};

template <class T>
void put_as(Bytes& b, std::string_view type, T value) {
    if (type == "char" || type == "int8") b.put(int8_t(value));
    else if (type == "uchar" || type == "uint8") b.put(uint8_t(value));
    else if (type == "short" || type == "int16") b.put(int16_t(value));
    else if (type == "ushort" || type == "uint16") b.put(uint16_t(value));
    else if (type == "int" || type == "int32") b.put(int32_t(value));
    else if (type == "uint" || type == "uint32") b.put(uint32_t(value));
    else if (type == "float" || type == "float32") b.put(float(value));
    else b.put(double(value));
}

// A triangle whose coordinates and indices are all of type `type`, and a list
// property of that type to skip, in `format`.
bool is_integer_type(std::string_view type) { return type.find("float") == type.npos && type != "double"; }

std::string typed_triangle(std::string_view type, std::string_view format) {
    std::string_view count = is_integer_type(type) ? type : "uchar";
    std::string s = fmt::format(
        "ply\nformat {} 1.0\nelement vertex 3\nproperty {} x\nproperty {} y\nproperty {} z\n"
        "property list {} {} extra\nelement face 1\nproperty list {} {} vertex_indices\nend_header\n",
        format, type, type, type, count, type, count, type);
    const int coords[3][3] = {{0, 1, 2}, {3, 4, 5}, {6, 7, 100}};
    if (format == "ascii") {
        for (auto& p : coords) s += fmt::format("{} {} {} 2 9 8\n", p[0], p[1], p[2]);
        return s + "3 2 1 0\n";
    }
    Bytes b;
    b.big = format == "binary_big_endian";
    for (auto& p : coords) {
        for (int x : p) put_as(b, type, x);
        put_as(b, count, 2), put_as(b, type, 9), put_as(b, type, 8);
    }
    put_as(b, count, 3), put_as(b, type, 2), put_as(b, type, 1), put_as(b, type, 0);
    return s + b.data;
}

TEST(PlyRead, EveryScalarTypeInEveryFormat) {
    for (const char* type : kTypeNames)
        for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
            SCOPED_TRACE(fmt::format("{} {}", type, format));
            std::string bytes = typed_triangle(type, format);
            if (!is_integer_type(type)) {   // float indices are an error
                EXPECT_THAT(read_error(bytes).what(), HasSubstr("must be a list of integers"));
                continue;
            }
            Diagnostics diag;
            Mesh mesh = read_ply(bytes, diag);
            EXPECT_EQ(mesh.positions, (std::vector<Vec3>{{0, 1, 2}, {3, 4, 5}, {6, 7, 100}}));
            EXPECT_EQ(mesh.face_vertices, (std::vector<uint32_t>{2, 1, 0}));
            EXPECT_THAT(diag.warnings, ElementsAre("ply: vertex property 'extra' dropped"));
        }
}

TEST(PlyRead, FloatCoordinatesOfEveryWidthAndByteOrder) {
    for (bool big : {false, true}) {
        Bytes b;
        b.big = big;
        b.put(0.1f).put(-2.5).put(int8_t(-5));
        b.put(1e30f).put(1.0 / 3).put(int8_t(127));
        b.put(-0.0f).put(1e-300).put(int8_t(-128));
        b.put(uint8_t(3)).put(uint32_t(0)).put(uint32_t(1)).put(uint32_t(2));
        std::string bytes = fmt::format("ply\nformat {} 1.0\nelement vertex 3\nproperty float32 x\n"
                                        "property double y\nproperty char z\nelement face 1\n"
                                        "property list uchar uint vertex_index\nend_header\n",
                                        big ? "binary_big_endian" : "binary_little_endian") + b.data;
        Mesh mesh = read_ply(bytes);
        ASSERT_EQ(mesh.vertex_count(), 3u);
        EXPECT_EQ(mesh.positions[0], (Vec3{double(0.1f), -2.5, -5}));
        EXPECT_EQ(mesh.positions[1], (Vec3{double(1e30f), 1.0 / 3, 127}));
        EXPECT_EQ(mesh.positions[2], (Vec3{0.0, 1e-300, -128}));
        EXPECT_TRUE(std::signbit(mesh.positions[2].x));
    }
}

TEST(PlyRead, BigEndianMeshWithUVsNormalsAndTexcoords) {
    Bytes b;
    b.big = true;
    for (int v = 0; v < 4; ++v) b.put(float(v)).put(float(v * v)).put(0.5f).put(0.0f).put(0.0f).put(1.0f);
    for (uint32_t f = 0; f < 2; ++f) {
        b.put(uint8_t(3)).put(int32_t(0)).put(int32_t(f + 1)).put(int32_t(f + 2));
        b.put(uint8_t(6));
        for (int k = 0; k < 6; ++k) b.put(float(f * 6 + k) / 16);
    }
    std::string bytes =
        "ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
        "property float z\nproperty float nx\nproperty float ny\nproperty float nz\nelement face 2\n"
        "property list uchar int vertex_indices\nproperty list uchar float texcoord\nend_header\n" + b.data;
    Mesh mesh = read_ply(bytes);
    EXPECT_EQ(mesh.positions[3], (Vec3{3, 9, 0.5}));
    EXPECT_EQ(mesh.face_vertices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    ASSERT_EQ(mesh.uv.value_count(), 6u);
    EXPECT_EQ(mesh.uv.indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(mesh.uv.values[9], 9.0 / 16);
    EXPECT_EQ(mesh.normal.value_count(), 4u);
    EXPECT_EQ(mesh.normal.values[11], 1.0);
}

TEST(PlyRead, TextureCoordinateNames) {
    for (auto [u, v] : {std::pair{"u", "v"}, {"s", "t"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}}) {
        std::string bytes = fmt::format(
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            "property float {}\nproperty float {}\nelement face 1\nproperty list uchar int vertex_indices\n"
            "end_header\n0 0 0 0.25 0.5\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n",
            u, v);
        Diagnostics diag;
        Mesh mesh = read_ply(bytes, diag);
        EXPECT_EQ(mesh.uv.values, (std::vector<double>{0.25, 0.5, 1, 0, 0, 1})) << u;
        EXPECT_EQ(mesh.uv.indices, mesh.face_vertices);
        EXPECT_TRUE(diag.warnings.empty());
    }
}

TEST(PlyRead, SkipsOtherElementsAndPropertiesWithOneWarningEach) {
    Bytes b;
    for (int v = 0; v < 3; ++v) {
        b.put(float(v)).put(float(v + 1)).put(float(v + 2)).put(uint8_t(200));
        b.put(uint8_t(v));   // a list of v doubles
        for (int k = 0; k < v; ++k) b.put(double(k));
    }
    for (int e = 0; e < 2; ++e) b.put(int32_t(e)).put(int32_t(e + 1)).put(uint16_t(3)).put(int16_t(1)).put(int16_t(2)).put(int16_t(3));
    b.put(int32_t(77)).put(uint8_t(3)).put(int32_t(0)).put(int32_t(1)).put(int32_t(2)).put(uint8_t(2)).put(uint8_t(9)).put(uint8_t(9));
    for (int m = 0; m < 2; ++m) b.put(float(m));
    std::string bytes =
        "ply\nformat binary_little_endian 1.0\ncomment made by hand\nobj_info nothing\n"
        "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
        "property list uchar double weights\n"
        "element edge 2\nproperty int vertex1\nproperty int vertex2\nproperty list ushort short ids\n"
        "element face 1\nproperty int flags\nproperty list uchar int vertex_indices\nproperty list uchar uchar data\n"
        "element material 1\nproperty float ambient\nelement material 1\nproperty float ambient\nend_header\n" + b.data;
    Diagnostics diag;
    Mesh mesh = read_ply(bytes, diag);
    EXPECT_EQ(mesh.positions, (std::vector<Vec3>{{0, 1, 2}, {1, 2, 3}, {2, 3, 4}}));
    EXPECT_EQ(mesh.face_vertices, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_THAT(diag.warnings, ElementsAre("ply: vertex property 'red' dropped", "ply: vertex property 'weights' dropped",
                                           "ply: element 'edge' dropped", "ply: face property 'flags' dropped",
                                           "ply: face property 'data' dropped", "ply: element 'material' dropped"));
}

TEST(PlyRead, FacesBeforeVerticesAndCRLF) {
    std::string bytes =
        "ply\r\nformat ascii 1.0\r\nelement face 1\r\nproperty list uchar int vertex_indices\r\n"
        "element vertex 3\r\nproperty double x\r\nproperty double y\r\nproperty double z\r\nend_header\r\n"
        "3 2 1 0\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n";
    Mesh mesh = read_ply(bytes);
    EXPECT_EQ(mesh.face_vertices, (std::vector<uint32_t>{2, 1, 0}));
    EXPECT_EQ(mesh.positions[2], (Vec3{0, 1, 0}));
}

TEST(PlyRead, ShortFacesAreSkippedWithAWarning) {
    std::string bytes =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 4\nproperty list uchar int vertex_indices\nproperty list uchar float texcoord\nend_header\n"
        "0 0 0\n1 0 0\n0 1 0\n2 0 1 4 0 0 1 1\n3 0 1 2 6 0 0 1 0 0 1\n1 0 0\n0 0\n";
    Diagnostics diag;
    Mesh mesh = read_ply(bytes, diag);
    EXPECT_EQ(mesh.face_count(), 1u);
    EXPECT_EQ(mesh.uv.values, (std::vector<double>{0, 0, 1, 0, 0, 1}));
    EXPECT_THAT(diag.warnings, ElementsAre("ply: 3 faces with fewer than 3 corners skipped"));
}

TEST(PlyRead, FaceTexcoordsWinOverVertexUVs) {
    std::string bytes =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "property float u\nproperty float v\nelement face 1\nproperty list uchar int vertex_indices\n"
        "property list uchar float texcoord\nend_header\n"
        "0 0 0 9 9\n1 0 0 9 9\n0 1 0 9 9\n3 0 1 2 6 0 0 1 0 0 1\n";
    Diagnostics diag;
    Mesh mesh = read_ply(bytes, diag);
    EXPECT_EQ(mesh.uv.values, (std::vector<double>{0, 0, 1, 0, 0, 1}));
    EXPECT_THAT(diag.warnings, ElementsAre(HasSubstr("vertex UVs dropped")));
}

// ---------------------------------------------------------------------------
// Errors.

const std::string kAsciiHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";

void expect_error(std::string_view bytes, const std::string& what, const std::string& where = {},
                  ExitStatus status = ExitStatus::InvalidInput) {
    testing::expect_read_error(bytes, MeshFormat::Ply, what, where, status);
}

TEST(PlyErrors, Header) {
    expect_error("", "file is empty");
    expect_error("plyx\nformat ascii 1.0\nend_header\n", "not a PLY file", "line 1");
    expect_error("ply\nformat ascii 1.0\nelement vertex 3\nend_hea", "truncated or missing PLY header");
    expect_error("ply\nformat ascii 1.0\nelement vertex 3\nend_header", "truncated or missing PLY header");
    std::string comments = "ply\nformat ascii 1.0\n";
    while (comments.size() < 70000) comments += "comment a long header that never ends\n";
    expect_error(comments + "end_header\n", "truncated or missing PLY header");
    expect_error("ply\nelement vertex 1\nproperty float x\nend_header\n1\n", "no 'format' line", "line 4");
    expect_error("ply\nformat ascii 1.1\nend_header\n", "unsupported PLY version '1.1'", "line 2", ExitStatus::Unsupported);
    expect_error("ply\nformat binary 1.0\nend_header\n", "unknown PLY format 'binary'", "line 2");
    expect_error("ply\nformat ascii 1.0\nproperty float x\nend_header\n", "property before any element", "line 3");
    expect_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty real x\nend_header\n", "unknown PLY type 'real'", "line 4");
    expect_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty list float int x\nend_header\n",
                 "list count type must be an integer", "line 4");
    expect_error("ply\nformat ascii 1.0\nelement vertex -3\nend_header\n", "invalid count '-3'", "line 3");
    expect_error("ply\nformat ascii 1.0\nelement vertex 3x\nend_header\n", "invalid count '3x'", "line 3");
    expect_error("ply\nformat ascii 1.0\nvertex 3\nend_header\n", "unknown PLY header keyword 'vertex'", "line 3");
    expect_error("ply\nformat ascii 1.0\nelement vertex 0\nelement vertex 0\nend_header\n", "declared twice", "line 4");
}

TEST(PlyErrors, AbsurdCountsFailFast) {
    auto start = std::chrono::steady_clock::now();
    for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
        expect_error(fmt::format("ply\nformat {} 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
                                 "property float z\nend_header\n0 0 0\n", format),
                     "element 'vertex' claims 4000000000 records", "line 3");
        expect_error(fmt::format("ply\nformat {} 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
                                 "property float z\nelement face 18446744073709551615\n"
                                 "property list uchar int vertex_indices\nend_header\n3 0 1 2\n", format),
                     "element 'face' claims 18446744073709551615 records", "line 7");
        expect_error(fmt::format("ply\nformat {} 1.0\nelement vertex 99999999999999999999\nend_header\n", format),
                     "invalid count", "line 3");
    }
    // An element of no properties holds nothing whatever its count.
    Mesh mesh = read_ply("ply\nformat binary_little_endian 1.0\nelement nothing 18446744073709551615\n"
                         "element vertex 3\nproperty uchar x\nproperty uchar y\nproperty uchar z\nelement face 1\n"
                         "property list uchar uchar vertex_indices\nend_header\n\1\2\3\4\5\6\7\10\11\3\0\1\2"sv);
    EXPECT_EQ(mesh.positions[2], (Vec3{7, 8, 9}));
    mesh = read_ply("ply\nformat ascii 1.0\nelement nothing 18446744073709551615\n" + kAsciiHeader.substr(kAsciiHeader.find("element")) +
                    "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    EXPECT_EQ(mesh.face_count(), 1u);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(200));
}

TEST(PlyErrors, BinaryBody) {
    std::string header =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nproperty int flags\nend_header\n";
    Bytes vertices;
    for (int i = 0; i < 9; ++i) vertices.put(float(i));
    Bytes face = vertices;
    face.put(uint8_t(3)).put(int32_t(0)).put(int32_t(1)).put(int32_t(2));
    size_t end = header.size() + face.data.size();
    expect_error(header + face.data, "truncated PLY body in face 0", fmt::format("byte {}", end));
    expect_error(header + vertices.data + '\3' + std::string(8, '\0'),
                 "list of 3 items in face 0 runs past the end", fmt::format("byte {}", header.size() + 37));
    Bytes bad = vertices;
    bad.put(uint8_t(3)).put(int32_t(0)).put(int32_t(3)).put(int32_t(2)).put(int32_t(0));
    expect_error(header + bad.data, "vertex index 3 out of range (3 vertices)", "face 0");
    bad = vertices;
    bad.put(uint8_t(3)).put(int32_t(-1)).put(int32_t(1)).put(int32_t(2)).put(int32_t(0));
    expect_error(header + bad.data, "vertex index -1 out of range", "face 0");
    bad = Bytes{};
    for (int i = 0; i < 9; ++i) bad.put(i == 4 ? std::numeric_limits<float>::infinity() : float(i));
    bad.put(uint8_t(3)).put(int32_t(0)).put(int32_t(1)).put(int32_t(2)).put(int32_t(0));
    expect_error(header + bad.data, "non-finite value in vertex 1", "vertex 1");
}

TEST(PlyErrors, AsciiBody) {
    expect_error(kAsciiHeader + "0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n", "non-finite value in vertex 1", "vertex 1");
    expect_error(kAsciiHeader + "0 0 0\n1 0 inf\n0 1 0\n3 0 1 2\n", "non-finite value in vertex 1", "vertex 1");
    expect_error(kAsciiHeader + "0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n", "expected a number, found 'zero' in vertex 1", "line 11");
    expect_error(kAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2.5\n", "expected an integer, found '2.5' in face 0", "line 13");
    expect_error(kAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "vertex index 7 out of range (3 vertices)", "face 0");
    expect_error(kAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n256 0 1 2\n", "value 256 out of range for its type", "line 13");
    expect_error(kAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n200 0 1 2\n", "list of 200 items runs past the end", "line 13");
    expect_error(kAsciiHeader + "0.00000000 0.00000000 0.00000000\n1.00000000 0 0\n0.00000000 1.0",
                 "truncated PLY body in vertex 2", "line 12");
    expect_error(kAsciiHeader + "0.00000000 0.00000000 0.00000000\n1.00000000 0 0\n0 1 0\n3 0 1    ",
                 "truncated PLY body in face 0", "line 13");
}

TEST(PlyErrors, Elements) {
    expect_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n",
                 "vertex element has no x, y and z properties", "line 3");
    expect_error("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                 "element face 1\nproperty list uchar int corners\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                 "face element has no vertex_indices list", "line 7");
    expect_error("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                 "element face 1\nproperty list uchar int vertex_indices\nproperty list uchar float texcoord\n"
                 "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 4 0 0 1 0\n",
                 "texcoord list of 4 values for a face of 3 corners", "face 0");
}

// ---------------------------------------------------------------------------
// Bad input: every prefix of valid files, garbage and mutations either parse
// to a valid mesh or fail with InvalidInput, quickly.

std::vector<std::string> corpus() {
    return {write_ply(cube_with_seams(), true), write_ply(cube_with_seams(), false),
            write_ply(cube_with_face_normals(), false), write_ply(testing::seamed_quad_cube(), true),
            write_ply_face_uvs(cube_with_seams(), false), write_ply_face_uvs(cube_with_face_normals(), true),
            typed_triangle("ushort", "binary_big_endian"),
            typed_triangle("uint8", "ascii")};
}

// Reads `bytes`; returns false when it threw (with InvalidInput or, if
// allowed, Unsupported), true when it gave a valid mesh.
bool read_survives(std::string_view bytes, bool allow_unsupported = false) {
    return testing::read_valid_or_rejected(bytes, MeshFormat::Ply, allow_unsupported).has_value();
}

TEST(PlyBadInput, EveryTruncationFailsCleanly) {
    auto start = std::chrono::steady_clock::now();
    for (const std::string& file : corpus()) {
        size_t parsed = 0;
        for (size_t n = 0; n < file.size(); ++n) parsed += read_survives(std::string_view(file).substr(0, n));
        EXPECT_TRUE(read_survives(file));
        // An ASCII file cut after a last complete token may still parse; a binary one never.
        if (file.find("format ascii") == std::string::npos) {
            EXPECT_EQ(parsed, 0u);
        }
    }
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

TEST(PlyBadInput, CutInsideEndHeader) {
    std::string file = write_ply(cube(), false);
    size_t at = file.find("end_header\n");
    for (size_t n = at; n <= at + 10; ++n) {
        Error e = read_error(std::string_view(file).substr(0, n));
        EXPECT_THAT(e.what(), HasSubstr("truncated or missing PLY header")) << n;
    }
    Error e = read_error(std::string_view(file).substr(0, at + 11));   // header complete, body missing
    EXPECT_THAT(e.what(), HasSubstr("claims 8 records"));
}

TEST(PlyBadInput, GarbageAndMutations) {
    std::mt19937 random(12345);
    auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < 300; ++i) {
        std::string garbage(random() % 2000, '\0');
        for (char& c : garbage) c = char(random());
        read_survives(garbage);
        read_survives("ply\nformat binary_little_endian 1.0\n" + garbage);
        read_survives("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n" + garbage);
    }
    for (const std::string& file : corpus())
        for (int i = 0; i < 400; ++i) {
            std::string mutated = file;
            for (int k = 0; k < 3; ++k) mutated[random() % mutated.size()] = char(random());
            read_survives(mutated, true);
        }
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

// Binary records of one size, and faces whose one list is the indices, are
// decoded in parallel chunks (ply_reader.cpp). A grid of 100,000 vertices
// and 199,000 triangles spans several chunks: the mesh is the one the same
// file read as ASCII gives, for any thread count, and an error names the
// first bad record, even when a later chunk holds another.
struct BigPly {
    std::string header, vertices;
    std::vector<std::string> faces;   // one record each
    std::string file() const {
        std::string all = header + vertices;
        for (const std::string& f : faces) all += f;
        return all;
    }
};

BigPly big_binary_ply() {
    const int n = 316, rows = 316;   // 317 x 317 vertices
    BigPly ply;
    const size_t vertex_count = size_t(n + 1) * (rows + 1), face_count = size_t(2) * n * rows;
    ply.header = fmt::format("ply\nformat binary_little_endian 1.0\nelement vertex {}\nproperty float x\nproperty double y\n"
                             "property float z\nproperty uchar flags\nproperty float s\nproperty float t\n"
                             "element face {}\nproperty short tag\nproperty list uchar uint vertex_indices\nend_header\n",
                             vertex_count, face_count);
    Bytes v;
    for (int j = 0; j <= rows; ++j)
        for (int i = 0; i <= n; ++i)
            v.put(float(i) / 3).put(double(j) / 7).put(float(i * j % 11)).put(uint8_t(i)).put(float(i) / n).put(float(j) / rows);
    ply.vertices = v.data;
    auto id = [&](int i, int j) { return uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < n; ++i)
            for (auto tri : {std::array{id(i, j), id(i + 1, j), id(i + 1, j + 1)}, std::array{id(i, j), id(i + 1, j + 1), id(i, j + 1)}}) {
                Bytes f;
                f.put(int16_t(i)).put(uint8_t(3)).put(tri[0]).put(tri[1]).put(tri[2]);
                ply.faces.push_back(f.data);
            }
    return ply;
}

Mesh read_with_threads(const std::string& file, int threads) {
    set_thread_count(threads);
    Mesh mesh = read_ply(file);
    set_thread_count(0);
    return mesh;
}

TEST(PlyParallel, BinaryRecordsReadAsTheyDoOneByOne) {
    const BigPly ply = big_binary_ply();
    const std::string file = ply.file();
    const Mesh one = read_with_threads(file, 1);
    ASSERT_EQ(one.vertex_count(), 317u * 317u);
    ASSERT_EQ(one.face_count(), 2u * 316u * 316u);
    // The same mesh as ASCII goes through the record-by-record reader.
    const Mesh ascii = read_ply(write_ply(one, true));
    EXPECT_EQ(one.positions, ascii.positions);
    EXPECT_EQ(one.face_vertices, ascii.face_vertices);
    EXPECT_EQ(one.face_offsets, ascii.face_offsets);
    EXPECT_EQ(one.uv.values, ascii.uv.values);
    EXPECT_EQ(one.positions[318], (Vec3{double(1.0f / 3), 1.0 / 7, 1}));
    for (int threads : {2, 3}) {
        const Mesh other = read_with_threads(file, threads);
        EXPECT_EQ(other.positions, one.positions) << threads;
        EXPECT_EQ(other.face_vertices, one.face_vertices) << threads;
        EXPECT_EQ(other.face_offsets, one.face_offsets) << threads;
        EXPECT_EQ(other.uv.values, one.uv.values) << threads;
        EXPECT_EQ(other.uv.indices, one.uv.indices) << threads;
    }
}

TEST(PlyParallel, TheFirstBadRecordIsReported) {
    BigPly ply = big_binary_ply();
    const size_t vertex_size = 4 + 8 + 4 + 1 + 4 + 4;
    auto poison_vertex = [&](size_t v) {
        const float nan = std::numeric_limits<float>::quiet_NaN();
        std::memcpy(&ply.vertices[v * vertex_size + 16 + 1 + 4], &nan, 4);   // t
    };
    poison_vertex(90000);
    poison_vertex(40000);
    for (int threads : {1, 2, 3}) {
        set_thread_count(threads);
        expect_error(ply.file(), "non-finite value in vertex 40000", "vertex 40000");
    }
    set_thread_count(0);
    ply = big_binary_ply();
    auto bad_index = [&](size_t f, uint32_t index) { std::memcpy(&ply.faces[f][3 + 4], &index, 4); };
    bad_index(150000, 7u << 20);
    bad_index(70001, 100489);
    for (int threads : {1, 2, 3}) {
        set_thread_count(threads);
        expect_error(ply.file(), "vertex index 100489 out of range (100489 vertices)", "face 70001");
    }
    // A count too short for a face goes the record-by-record way, which
    // skips it with a warning; an index error before it is still first.
    ply = big_binary_ply();
    ply.faces[120000] = std::string("\0\0\2", 3) + std::string(8, '\0');
    Diagnostics diag;
    for (int threads : {1, 2}) {
        set_thread_count(threads);
        EXPECT_EQ(read_ply(ply.file(), diag).face_count(), 2u * 316u * 316u - 1) << threads;
        bad_index(5, 1u << 30);
        expect_error(ply.file(), "vertex index 1073741824 out of range", "face 5");
        ply.faces[5] = big_binary_ply().faces[5];
    }
    set_thread_count(0);
}

}  // namespace
}  // namespace meshtex
