// The OM format: round trips value by value (seams, polygons, normals,
// creases), deterministic bytes, and hostile files rejected without crashes.
#include <meshtex/adapters/openmesh.h>
#include <meshtex/io.h>

#include "fixtures/meshes.h"

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <random>
#include <sstream>

namespace meshtex {
namespace {

using testing::corner_values;
using testing::sorted_creases;

// The shared seamed cube with UVs and one position that need every bit of a
// double, two creases and a corner.
Mesh seamed_cube() {
    Mesh m = testing::seamed_quad_cube();
    m.uv.values.clear();
    for (int u = 0; u < 13; ++u) m.uv.values.insert(m.uv.values.end(), {u * 0.0625 + 1e-17, 1 - u / 3.0});
    m.positions[6] = {1.0000000000000002, 0.1 + 0.2, 1e-300};
    m.creases = {{0, 1, 2.5}, {7, 6, 10}};
    m.corners = {{4, 3}};
    return m;
}

// A pentagon with a triangle and a quad around it: polygons of 3, 4 and 5.
Mesh mixed_polygons() {
    Mesh m;
    for (int i = 0; i < 5; ++i) m.positions.push_back({std::cos(i * 1.25), std::sin(i * 1.25), 0});
    m.positions.push_back({2, 0, 0});
    m.positions.push_back({2, 2, 0});
    m.add_face({0, 1, 2, 3, 4});
    m.add_face({1, 0, 5});
    m.add_face({2, 1, 5, 6});
    return m;
}

std::string write_om(const Mesh& m) { return testing::write_bytes(m, MeshFormat::Om); }
Mesh read_om(const std::string& bytes, Diagnostics& diag) { return testing::read_bytes(bytes, MeshFormat::Om, diag); }
Mesh read_om(const std::string& bytes) { return testing::read_bytes(bytes, MeshFormat::Om); }
ExitStatus read_status(const std::string& bytes) { return testing::read_status(bytes, MeshFormat::Om); }

void put_u32(std::string& bytes, size_t at, uint32_t v) { std::memcpy(bytes.data() + at, &v, 4); }

TEST(OmFormat, CubeRoundTripsSeamsNormalsAndCreasesValueByValue) {
    const Mesh cube = seamed_cube();
    Diagnostics diag;
    Mesh back = read_om(write_om(cube), diag);
    EXPECT_TRUE(diag.warnings.empty()) << diag.warnings[0];
    testing::expect_same_seams(cube, back);
    EXPECT_EQ(back.uv.value_count(), 13u);
    EXPECT_EQ(sorted_creases(back), sorted_creases(cube));
    ASSERT_EQ(back.corners.size(), 1u);
    EXPECT_EQ(back.corners[0].vertex, 4u);
    EXPECT_EQ(back.corners[0].sharpness, 3.0);
}

TEST(OmFormat, PolygonsKeepTheirSizeAndCornerOrder) {
    const Mesh m = mixed_polygons();
    std::string bytes = write_om(m);
    EXPECT_EQ(bytes.substr(0, 4), std::string("OMP\x42"));   // polygon mesh, version 2.2
    Mesh back = read_om(bytes);
    EXPECT_EQ(back.positions, m.positions);
    EXPECT_EQ(back.face_offsets, m.face_offsets);
    EXPECT_EQ(back.face_vertices, m.face_vertices);
    EXPECT_FALSE(back.uv.present());
    EXPECT_FALSE(back.normal.present());
    EXPECT_TRUE(back.creases.empty());
    EXPECT_TRUE(back.corners.empty());
}

TEST(OmFormat, BytesAreDeterministic) {
    const Mesh cube = seamed_cube();
    const std::string first = write_om(cube);
    EXPECT_EQ(write_om(cube), first);
    EXPECT_EQ(write_om(read_om(first)), first);
}

TEST(OmFormat, NonManifoldFacesSurviveOnDuplicatedVertices) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
    m.add_face({0, 1, 2});
    m.add_face({1, 0, 3});
    m.add_face({0, 1, 4});   // a third face on edge 0-1
    Diagnostics diag;
    std::string bytes = write_mesh(m, MeshFormat::Om, {}, diag);
    ASSERT_EQ(diag.warnings.size(), 1u);
    EXPECT_NE(diag.warnings[0].find("1 non-manifold faces"), std::string::npos);
    Mesh back = read_om(bytes);
    ASSERT_EQ(back.face_count(), 3u);
    EXPECT_EQ(back.vertex_count(), 8u);
    for (size_t c = 0; c < m.corner_count(); ++c)
        EXPECT_EQ(back.positions[back.face_vertices[c]], m.positions[m.face_vertices[c]]);
}

TEST(OmFormat, PlainOpenMeshFilesGiveVertexUvs) {
    // Float positions and per-vertex float texcoords, as other OpenMesh
    // programs write them.
    OpenMesh::PolyMesh_ArrayKernelT<> pm;
    pm.request_vertex_texcoords2D();
    std::vector<OpenMesh::PolyMesh_ArrayKernelT<>::VertexHandle> v;
    for (int i = 0; i < 4; ++i) {
        v.push_back(pm.add_vertex({float(i & 1), float(i >> 1), 0.5f}));
        pm.set_texcoord2D(v.back(), {0.25f * i, 0.5f});
    }
    pm.add_face({v[0], v[1], v[3], v[2]});
    std::ostringstream out;
    {
        OpenMeshMessages quiet;
        ASSERT_TRUE(OpenMesh::IO::write_mesh(pm, out, ".om",
                                             OpenMesh::IO::Options::Binary | OpenMesh::IO::Options::VertexTexCoord));
    }
    Mesh back = read_om(out.str());
    ASSERT_EQ(back.vertex_count(), 4u);
    EXPECT_EQ(back.positions[3], (Vec3{1, 1, 0.5}));
    EXPECT_EQ(back.face_vertices, (std::vector<uint32_t>{0, 1, 3, 2}));
    EXPECT_EQ(corner_values(back, back.uv), (std::vector<double>{0, 0.5, 0.25, 0.5, 0.75, 0.5, 0.5, 0.5}));
    EXPECT_FALSE(back.normal.present());
}

TEST(OmFormat, EmptyAndTruncatedFilesAreInvalidInput) {
    EXPECT_EQ(read_status(""), ExitStatus::InvalidInput);
    const std::string bytes = write_om(seamed_cube());
    auto start = std::chrono::steady_clock::now();
    for (size_t n = 1; n < bytes.size(); ++n)
        EXPECT_EQ(read_status(bytes.substr(0, n)), ExitStatus::InvalidInput) << "truncated to " << n;
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

TEST(OmFormat, GarbageAfterTheMagicIsInvalidInput) {
    std::mt19937 random(7);
    for (int trial = 0; trial < 300; ++trial) {
        std::string bytes = "OMPB";
        size_t n = 12 + random() % 400;
        for (size_t i = 0; i < n; ++i) bytes.push_back(char(random()));
        EXPECT_EQ(read_status(bytes), ExitStatus::InvalidInput) << "trial " << trial;
    }
}

TEST(OmFormat, AbsurdCountsFailFast) {
    const std::string bytes = write_om(seamed_cube());
    for (size_t field : {4, 8, 12}) {
        std::string bad = bytes;
        put_u32(bad, field, 0xFFFFFFFFu);
        auto start = std::chrono::steady_clock::now();
        EXPECT_EQ(read_status(bad), ExitStatus::InvalidInput) << "count at byte " << field;
        EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(100));
        put_u32(bad, field, 7);   // plausible but wrong
        EXPECT_EQ(read_status(bad), ExitStatus::InvalidInput) << "count at byte " << field;
    }
}

// Found by fuzz.om (tests/fuzz): an edge status chunk of two values per
// edge passed the validator, and OpenMesh's OMReader asserted (aborting
// the program) on it. Built here as a status chunk inserted before the end
// chunk; the validator now refuses it before OpenMesh sees it.
TEST(OmFormat, AStatusChunkOfTwoValuesPerElementIsInvalidInput) {
    std::string bytes = write_om(seamed_cube());
    const uint16_t end_chunk = 7 << 2;
    ASSERT_GE(bytes.size(), 18u);
    ASSERT_EQ(uint8_t(bytes[bytes.size() - 2]) | uint8_t(bytes[bytes.size() - 1]) << 8, end_chunk);
    uint32_t edges = 0;
    std::memcpy(&edges, bytes.data() + 12, 4);
    for (unsigned entity : {4u, 0u, 2u}) {   // edge, vertex, face
        const unsigned dim = 1, bits = 2;    // two values of 32 bits
        const uint16_t header = uint16_t(entity << 2 | 3u << 5 | dim << 11 | bits << 14);
        const size_t count = entity == 4 ? edges : entity == 0 ? 8 : 6;
        std::string chunk{char(header & 0xff), char(header >> 8)};
        chunk += std::string(count * 8, '\0');
        std::string bad = bytes;
        bad.insert(bad.size() - 2, chunk);
        SCOPED_TRACE("entity " + std::to_string(entity));
        testing::expect_read_error(bad, MeshFormat::Om, "status chunk of more than one value per element",
                                   "byte " + std::to_string(bytes.size() - 2));
    }
}

// Found by fuzz.om with libFuzzer: a vertex texcoord chunk whose header
// says 1 or 3 values per vertex; OMReader asserted on it.
TEST(OmFormat, ATexcoordChunkOfOtherThanTwoValuesIsInvalidInput) {
    const std::string bytes = write_om(seamed_cube());
    for (unsigned dim : {0u, 2u}) {   // 1 and 3 values
        const uint16_t header = uint16_t(0u << 2 | 2u << 5 | dim << 11);
        std::string bad = bytes;
        bad.insert(bad.size() - 2, std::string{char(header & 0xff), char(header >> 8)} + std::string(8 * 8, '\0'));
        SCOPED_TRACE("dim field " + std::to_string(dim));
        testing::expect_read_error(bad, MeshFormat::Om, "texcoord chunk that is not 2 values per vertex",
                                   "byte " + std::to_string(bytes.size() - 2));
    }
}

// Found by fuzz.om with libFuzzer: a face colour chunk of other than 3
// values per face; OMReader asserted on it (vertex colours alike).
TEST(OmFormat, AColourChunkOfOtherThanThreeValuesIsInvalidInput) {
    const std::string bytes = write_om(seamed_cube());
    for (unsigned entity : {2u, 0u})   // face, vertex
        for (unsigned dim : {0u, 3u}) {   // 1 and 4 values
            const uint16_t header = uint16_t(entity << 2 | 4u << 5 | dim << 11);
            std::string bad = bytes;
            bad.insert(bad.size() - 2, std::string{char(header & 0xff), char(header >> 8)} + std::string(8 * 4, '\0'));
            SCOPED_TRACE("entity " + std::to_string(entity) + ", dim field " + std::to_string(dim));
            testing::expect_read_error(bad, MeshFormat::Om, "colour chunk that is not 3 values per element",
                                       "byte " + std::to_string(bytes.size() - 2));
        }
}

TEST(OmFormat, VersionsOutsideTwoPointXAreRejected) {
    std::string bytes = write_om(seamed_cube());
    bytes[3] = char(2 << 5 | 3);   // 2.3: newer than OpenMesh 9.0 reads
    EXPECT_EQ(read_status(bytes), ExitStatus::InvalidInput);
    bytes[3] = char(1 << 5 | 2);   // 1.2: face vertex lists
    EXPECT_EQ(read_status(bytes), ExitStatus::Unsupported);
}

TEST(OmFormat, EveryCorruptedByteGivesAMeshOrAnError) {
    // Flipping any byte (topology indices, chunk headers, counts, property
    // sizes) must end in a valid mesh or an Error, never a crash or a hang.
    const std::string bytes = write_om(seamed_cube());
    auto start = std::chrono::steady_clock::now();
    size_t rejected = 0, accepted = 0;
    for (size_t i = 0; i < bytes.size(); ++i)
        for (uint8_t mask : {0x01, 0x80, 0xFF}) {
            std::string bad = bytes;
            bad[i] = char(bad[i] ^ mask);
            try {
                Diagnostics diag;
                Mesh m = read_om(bad, diag);
                EXPECT_EQ(find_mesh_defect(m), "");
                ++accepted;   // a flipped coordinate bit is still a mesh
            } catch (const Error& e) {
                EXPECT_TRUE(e.status() == ExitStatus::InvalidInput || e.status() == ExitStatus::Unsupported);
                ++rejected;
            }
        }
    EXPECT_GT(rejected, 0u);
    EXPECT_GT(accepted, 0u);
    // A guard against a reader that loops or goes quadratic on bad counts,
    // not a speed test: generous for sanitizer builds on a loaded machine.
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
}

TEST(OmFormat, BytesAfterTheEndChunkAreAWarning) {
    Diagnostics diag;
    Mesh back = read_om(write_om(mixed_polygons()) + "tail", diag);
    EXPECT_EQ(back.face_count(), 3u);
    ASSERT_EQ(diag.warnings.size(), 1u);
    EXPECT_NE(diag.warnings[0].find("4 bytes after the end chunk"), std::string::npos);
}

TEST(OmFormat, ErrorsNameTheFileAndAByte) {
    std::string bytes = write_om(mixed_polygons());
    try {
        read_om(bytes.substr(0, 30));
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), "test.om");
        EXPECT_EQ(e.where().rfind("byte ", 0), 0u) << e.where();
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
}

}  // namespace
}  // namespace meshtex
