// Draco (.drc) reading and writing through the public read_mesh / write_mesh.
#include <meshtex/io.h>

#include "fixtures/meshes.h"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/point_cloud/point_cloud.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

namespace meshtex {
namespace {

using testing::rounded_to_float;
using testing::seamed_triangle_cube;

// An (n+1)^2 grid patch of a unit sphere with UVs and normals.
Mesh sphere_patch(int n) {
    Mesh mesh = testing::uv_grid(n, [n](int i, int j) {
        double theta = 0.3 + 2.5 * j / n, phi = 3.0 * i / n;
        return Vec3{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
    });
    mesh.normal.values = testing::flat(mesh.positions);
    mesh.normal.indices = mesh.face_vertices;
    testing::renumber_first_use(mesh);
    return mesh;
}

MeshWriteOptions lossless(bool preserve_order = false) {
    MeshWriteOptions options;
    options.draco = {0, 0, 0, 0, 7, preserve_order};
    return options;
}

std::string write_drc(const Mesh& mesh, const MeshWriteOptions& options) {
    Diagnostics diag;
    return write_mesh(mesh, MeshFormat::Drc, options, diag);
}

Mesh read_drc(const std::string& bytes, Diagnostics* diag_out = nullptr) {
    Diagnostics diag;
    Mesh mesh = testing::read_bytes(bytes, MeshFormat::Drc, diag);
    if (diag_out) *diag_out = diag;
    return mesh;
}

// (position, uv) of every corner, as a set: what a seam-preserving format
// must give back whatever its corner order.
std::set<std::tuple<double, double, double, double, double>> corner_uvs(const Mesh& mesh) {
    std::set<std::tuple<double, double, double, double, double>> out;
    for (size_t c = 0; c < mesh.corner_count(); ++c) {
        const Vec3& p = mesh.positions[mesh.face_vertices[c]];
        const double* uv = mesh.uv.value(mesh.uv.indices[c]);
        out.insert({p.x, p.y, p.z, uv[0], uv[1]});
    }
    return out;
}

ExitStatus status_of_read(const std::string& bytes) { return testing::read_status(bytes, MeshFormat::Drc); }

TEST(DrcTest, LosslessRoundTripIsExactToFloat) {
    const Mesh cube = seamed_triangle_cube();
    const Mesh back = read_drc(write_drc(cube, lossless()));
    EXPECT_EQ(back.vertex_count(), 8u);
    EXPECT_EQ(back.face_count(), 12u);
    EXPECT_EQ(back.uv.value_count(), 14u);
    EXPECT_EQ(back.normal.value_count(), 6u);
    EXPECT_EQ(back.tangent.value_count(), 6u);
    const MeshDifference d = compare_meshes(rounded_to_float(cube), back);
    EXPECT_EQ(d.max_position_error, 0.0);
    EXPECT_EQ(d.max_uv_error, 0.0);
    EXPECT_EQ(d.max_normal_error, 0.0);
}

TEST(DrcTest, SeamCubeKeepsItsPerCornerUvs) {
    const Mesh cube = seamed_triangle_cube();
    const Mesh back = read_drc(write_drc(cube, lossless()));
    EXPECT_EQ(corner_uvs(back), corner_uvs(rounded_to_float(cube)));
    EXPECT_EQ(corner_uvs(back).size(), 14u);  // each UV lies at one position
}

TEST(DrcTest, QuantizationErrorWithinTheoreticalBound) {
    const Mesh patch = sphere_patch(40);
    MeshWriteOptions options;
    options.draco.position_bits = 11;
    options.draco.uv_bits = 10;
    const Mesh back = read_drc(write_drc(patch, options));
    EXPECT_EQ(back.vertex_count(), patch.vertex_count());
    EXPECT_EQ(back.face_count(), patch.face_count());
    const Vec3 extent = bounding_box(patch.positions).size();
    const double position_range = std::max({extent.x, extent.y, extent.z});
    const MeshDifference d = compare_meshes(patch, back);
    EXPECT_FALSE(d.topology_matches);  // Edgebreaker reorders
    EXPECT_GT(d.max_position_error, 0.0);
    EXPECT_LE(d.max_position_error, position_range / (1 << 11));
    EXPECT_GT(d.max_uv_error, 0.0);
    EXPECT_LE(d.max_uv_error, 1.0 / (1 << 10));
}

TEST(DrcTest, PreserveOrderKeepsFacesAndCorners) {
    const Mesh patch = sphere_patch(12);
    const Mesh back = read_drc(write_drc(patch, lossless(true)));
    EXPECT_EQ(back.face_vertices, patch.face_vertices);
    const MeshDifference d = compare_meshes(rounded_to_float(patch), back);
    EXPECT_TRUE(d.topology_matches);
    EXPECT_EQ(d.max_position_error, 0.0);
    EXPECT_EQ(d.max_uv_error, 0.0);
}

TEST(DrcTest, TangentsRoundTripAsTaggedGenericAttribute) {
    const Mesh cube = seamed_triangle_cube();
    const std::string bytes = write_drc(cube, lossless(true));
    const Mesh back = read_drc(bytes);
    ASSERT_TRUE(back.tangent.present());
    const Mesh expected = rounded_to_float(cube);
    for (size_t c = 0; c < cube.corner_count(); ++c)
        for (int k = 0; k < 4; ++k)
            EXPECT_EQ(back.tangent.value(back.tangent.indices[c])[k],
                      expected.tangent.value(expected.tangent.indices[c])[k]);

    draco::DecoderBuffer buffer;
    buffer.Init(bytes.data(), bytes.size());
    auto decoded = draco::Decoder().DecodeMeshFromBuffer(&buffer);
    ASSERT_TRUE(decoded.ok());
    const int id = decoded.value()->GetNamedAttributeId(draco::GeometryAttribute::GENERIC);
    ASSERT_GE(id, 0);
    std::string name;
    ASSERT_NE(decoded.value()->GetAttributeMetadataByAttributeId(id), nullptr);
    decoded.value()->GetAttributeMetadataByAttributeId(id)->GetEntryString("name", &name);
    EXPECT_EQ(name, "TANGENT");
}

TEST(DrcTest, QuantizedTangentsStayClose) {
    MeshWriteOptions options;
    options.draco.tangent_bits = 8;
    const Mesh cube = seamed_triangle_cube();
    const Mesh back = read_drc(write_drc(cube, options));
    ASSERT_TRUE(back.tangent.present());
    // Match corners by (position, normal), unique on this cube.
    double worst = 0;
    for (size_t c = 0; c < back.corner_count(); ++c) {
        const double* n = back.normal.value(back.normal.indices[c]);
        const double* t = back.tangent.value(back.tangent.indices[c]);
        for (size_t r = 0; r < cube.corner_count(); ++r) {
            const double* rn = cube.normal.value(cube.normal.indices[r]);
            if (length(cube.positions[cube.face_vertices[r]] - back.positions[back.face_vertices[c]]) > 1e-3 ||
                length(Vec3{rn[0] - n[0], rn[1] - n[1], rn[2] - n[2]}) > 0.05)
                continue;
            const double* rt = cube.tangent.value(cube.tangent.indices[r]);
            for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(rt[k] - t[k]));
        }
    }
    EXPECT_LE(worst, 2.0 / (1 << 8));  // range [-1, 1]
}

TEST(DrcTest, UntaggedGenericAttributeIsNotReadAsTangents) {
    draco::Mesh mesh;
    mesh.set_num_points(3);
    draco::GeometryAttribute position, generic;
    position.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, 12, 0);
    generic.Init(draco::GeometryAttribute::GENERIC, nullptr, 4, draco::DT_FLOAT32, false, 16, 0);
    const int p = mesh.AddAttribute(position, true, 3), g = mesh.AddAttribute(generic, true, 3);
    const float xyz[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, w[4] = {1, 0, 0, 1};
    for (uint32_t i = 0; i < 3; ++i) {
        mesh.attribute(p)->SetAttributeValue(draco::AttributeValueIndex(i), xyz[i]);
        mesh.attribute(g)->SetAttributeValue(draco::AttributeValueIndex(i), w);
    }
    mesh.AddFace({draco::PointIndex(0), draco::PointIndex(1), draco::PointIndex(2)});
    draco::EncoderBuffer buffer;
    ASSERT_TRUE(draco::Encoder().EncodeMeshToBuffer(mesh, &buffer).ok());
    Diagnostics diag;
    const Mesh back = read_drc(std::string(buffer.data(), buffer.size()), &diag);
    EXPECT_FALSE(back.tangent.present());
    EXPECT_EQ(back.vertex_count(), 3u);
    ASSERT_EQ(diag.warnings.size(), 1u);
    EXPECT_NE(diag.warnings[0].find("GENERIC"), std::string::npos);
}

TEST(DrcTest, ReadAndWriteNoteFloat32Positions) {
    Diagnostics write_diag, read_diag;
    const std::string bytes = write_mesh(seamed_triangle_cube(), MeshFormat::Drc, {}, write_diag);
    read_drc(bytes, &read_diag);
    ASSERT_EQ(read_diag.notes.size(), 1u);
    EXPECT_NE(read_diag.notes[0].find("float32"), std::string::npos);
    EXPECT_EQ(write_diag.notes, read_diag.notes);
}

TEST(DrcTest, OutputIsDeterministic) {
    const Mesh patch = sphere_patch(20);
    EXPECT_EQ(write_drc(patch, {}), write_drc(patch, {}));
    EXPECT_EQ(write_drc(patch, lossless(true)), write_drc(patch, lossless(true)));
    EXPECT_NE(write_drc(patch, {}), write_drc(patch, lossless(true)));
}

TEST(DrcTest, CompressionLevelChangesTheEncoding) {
    const Mesh patch = sphere_patch(20);
    MeshWriteOptions fast, small;
    fast.draco.compression_level = 0;
    small.draco.compression_level = 10;
    const std::string a = write_drc(patch, fast), b = write_drc(patch, small);
    EXPECT_NE(a, b);
    EXPECT_LT(b.size(), a.size());
    EXPECT_EQ(read_drc(a).face_count(), patch.face_count());
    EXPECT_EQ(read_drc(b).face_count(), patch.face_count());
}

TEST(DrcTest, IsolatedVerticesAreDroppedWithAWarning) {
    Mesh cube = seamed_triangle_cube();
    cube.positions.push_back({5, 5, 5});
    Diagnostics diag;
    const Mesh back = read_drc(write_mesh(cube, MeshFormat::Drc, lossless(), diag));
    EXPECT_EQ(back.vertex_count(), 8u);
    ASSERT_EQ(diag.warnings.size(), 1u);
    EXPECT_NE(diag.warnings[0].find("1 isolated"), std::string::npos);
}

TEST(DrcTest, PolygonsAreTriangulatedByWriteMesh) {
    Mesh quad;
    quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    quad.add_face({0, 1, 2, 3});
    Diagnostics diag;
    const Mesh back = read_drc(write_mesh(quad, MeshFormat::Drc, lossless(true), diag));
    EXPECT_EQ(back.face_count(), 2u);
    EXPECT_EQ(back.vertex_count(), 4u);
}

TEST(DrcTest, InvalidOptionsAreUsageErrors) {
    for (auto set :
         {+[](DracoOptions& o) { o.position_bits = 31; }, +[](DracoOptions& o) { o.uv_bits = -1; },
          +[](DracoOptions& o) { o.normal_bits = 40; }, +[](DracoOptions& o) { o.tangent_bits = 31; },
          +[](DracoOptions& o) { o.compression_level = 11; }, +[](DracoOptions& o) { o.compression_level = -1; }}) {
        MeshWriteOptions options;
        set(options.draco);
        try {
            write_drc(seamed_triangle_cube(), options);
            ADD_FAILURE() << "accepted invalid Draco options";
        } catch (const Error& e) {
            EXPECT_EQ(e.status(), ExitStatus::Usage);
        }
    }
}

TEST(DrcTest, ValuesBeyondFloatRangeAreUnsupported) {
    Mesh cube = seamed_triangle_cube();
    cube.positions[0].x = 1e300;
    try {
        write_drc(cube, lossless());
        FAIL() << "wrote an out-of-range position";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::Unsupported);
    }
}

TEST(DrcTest, GarbageAndEmptyInputAreInvalid) {
    EXPECT_EQ(status_of_read(""), ExitStatus::InvalidInput);
    EXPECT_EQ(status_of_read("not a draco file at all"), ExitStatus::InvalidInput);
    EXPECT_EQ(status_of_read("DRACO"), ExitStatus::InvalidInput);
    try {
        read_drc("garbage garbage garbage");
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), "test.drc");
        EXPECT_EQ(std::string(e.what()).rfind("Draco: ", 0), 0u) << e.what();
    }
}

TEST(DrcTest, PointCloudIsInvalidInput) {
    draco::PointCloud cloud;
    cloud.set_num_points(2);
    draco::GeometryAttribute position;
    position.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, 12, 0);
    const int p = cloud.AddAttribute(position, true, 2);
    const float xyz[2][3] = {{0, 0, 0}, {1, 2, 3}};
    for (uint32_t i = 0; i < 2; ++i) cloud.attribute(p)->SetAttributeValue(draco::AttributeValueIndex(i), xyz[i]);
    draco::EncoderBuffer buffer;
    ASSERT_TRUE(draco::Encoder().EncodePointCloudToBuffer(cloud, &buffer).ok());
    EXPECT_EQ(status_of_read(std::string(buffer.data(), buffer.size())), ExitStatus::InvalidInput);
}

// Every prefix and a sweep of single-byte corruptions: a valid mesh or
// InvalidInput, never a crash or another exception. (Corruptions of
// attribute data that make libdraco take seconds are stopped by the decode
// budget, test_draco_decode.cpp, at 0.5 s of CPU time each.)
TEST(DrcTest, TruncatedAndCorruptedFilesNeverCrash) {
    for (bool preserve_order : {false, true}) {
        MeshWriteOptions options;
        options.draco.preserve_order = preserve_order;
        const std::string bytes = write_drc(sphere_patch(6), options);
        for (size_t n = 0; n < bytes.size(); ++n) {
            ExitStatus status = status_of_read(bytes.substr(0, n));
            EXPECT_TRUE(status == ExitStatus::InvalidInput || status == ExitStatus::Success) << "prefix " << n;
        }
        uint32_t seed = 12345;
        for (size_t i = 0; i < bytes.size(); ++i) {
            seed = seed * 1664525u + 1013904223u;
            std::string corrupt = bytes;
            corrupt[(seed >> 8) % bytes.size()] ^= char(1 + (seed >> 24) % 255);
            ExitStatus status = status_of_read(corrupt);
            EXPECT_TRUE(status == ExitStatus::InvalidInput || status == ExitStatus::Success) << "corruption " << i;
        }
    }
}

// Draco's encoder drops faces that repeat a position, and refuses when all
// do ("All triangles are degenerate", which read as a failed write): they
// are dropped before it with a warning, and a mesh of nothing else is
// invalid input.
TEST(DrcTest, FacesRepeatingAPositionAreDroppedWithAWarning) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    mesh.add_face({0, 0, 1});
    mesh.add_face({1, 3, 2});
    Diagnostics diag;
    const Mesh back = read_drc(write_mesh(mesh, MeshFormat::Drc, lossless(), diag));
    EXPECT_EQ(back.face_count(), 1u);
    ASSERT_FALSE(diag.warnings.empty());
    EXPECT_NE(diag.warnings[0].find("1 of 2 dropped"), std::string::npos) << diag.warnings[0];

    Mesh all;
    all.positions = mesh.positions;
    all.add_face({0, 0, 1});
    all.add_face({1, 2, 2});
    try {
        write_drc(all, lossless());
        ADD_FAILURE() << "wrote a mesh of degenerate faces";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
    }
}

}  // namespace
}  // namespace meshtex
