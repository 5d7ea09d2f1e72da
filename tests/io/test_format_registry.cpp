// The mesh format registry: every entry's writer, reader and sniffer agree
// with each other and with the capabilities the entry claims, so a new
// format is tested as soon as it has an entry.
#include <meshtex/io.h>

#include "fixtures/meshes.h"

#include <gtest/gtest.h>

#include <set>

using namespace meshtex;
using namespace meshtex::testing;

namespace meshtex {
// GoogleTest names a failing parameter by this, not by its bytes.
void PrintTo(const MeshFormatInfo& info, std::ostream* os) { *os << info.name; }
}  // namespace meshtex

namespace {

// The seamed quad cube, moved off float-exact coordinates, with a tangent
// per face, a crease, a corner and one vertex no face uses: something for
// every capability to keep or lose.
Mesh everything_mesh() {
    Mesh m = seamed_quad_cube();
    for (Vec3& p : m.positions) p = p * 0.1 + Vec3{1.0 / 3, 1.0 / 3, 1.0 / 3};
    m.positions.push_back({0.7, 0.7, 0.7});
    const double tangents[6][4] = {{1, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}};
    for (size_t f = 0; f < m.face_count(); ++f) {
        m.tangent.values.insert(m.tangent.values.end(), tangents[f], tangents[f] + 4);
        for (uint32_t c = m.face_begin(f); c < m.face_offsets[f + 1]; ++c) m.tangent.indices.push_back(uint32_t(f));
    }
    m.creases.push_back({0, 1, 2.0});
    m.corners.push_back({6, 3.0});
    return m;
}

bool has_position(const Mesh& mesh, Vec3 p) {
    return std::any_of(mesh.positions.begin(), mesh.positions.end(),
                       [&](Vec3 q) { return std::abs(q.x - p.x) + std::abs(q.y - p.y) + std::abs(q.z - p.z) < 1e-6; });
}

class FormatRegistry : public ::testing::TestWithParam<MeshFormatInfo> {};

}  // namespace

TEST(FormatRegistryTable, OneEntryPerFormatInEnumOrderWithUniqueExtensions) {
    std::set<std::string_view> extensions;
    size_t index = 0;
    for (const MeshFormatInfo& info : mesh_formats()) {
        EXPECT_EQ(size_t(info.format), index++) << info.name;
        EXPECT_STREQ(mesh_format_info(info.format).name, info.name);
        ASSERT_FALSE(info.extensions.empty()) << info.name;
        EXPECT_EQ(info.extensions[0], info.name);
        for (std::string_view extension : info.extensions) {
            EXPECT_TRUE(extensions.insert(extension).second) << extension << " names two formats";
            EXPECT_EQ(mesh_format_from_name(extension), info.format);
        }
    }
    EXPECT_EQ(mesh_formats().size(), size_t(MeshFormat::Glb) + 1);
}

TEST_P(FormatRegistry, RoundTripKeepsWhatTheEntryClaimsAndTheSnifferKnowsIt) {
    const MeshFormatInfo& info = GetParam();
    const FormatCapabilities& holds = info.holds;
    const Mesh mesh = everything_mesh();
    for (bool ascii : {false, true}) {
        SCOPED_TRACE(std::string(info.name) + (ascii ? " ascii" : " binary"));
        MeshWriteOptions options;
        options.ascii = ascii;
        Diagnostics write_diag;
        const std::string bytes = write_mesh(mesh, info.format, options, write_diag);
        EXPECT_EQ(sniff_mesh_format(bytes), info.format);
        EXPECT_EQ(detect_mesh_format(bytes, "-", std::nullopt), info.format);

        Diagnostics read_diag;
        const Mesh back = read_mesh(bytes, info.format, {test_file_name(info.format), {}}, read_diag);
        EXPECT_EQ(back.face_count(), holds.polygons ? mesh.face_count() : 2 * mesh.face_count());
        EXPECT_EQ(back.uv.present(), holds.uv);
        EXPECT_EQ(back.normal.present(), holds.normals);
        EXPECT_EQ(back.tangent.present(), holds.tangents);
        EXPECT_EQ(!back.creases.empty() && !back.corners.empty(), holds.creases);
        EXPECT_EQ(has_position(back, mesh.positions.back()), holds.isolated_vertices);

        // What the format holds comes back at every corner: exactly when it
        // stores doubles, within its quantization or float32 rounding else.
        Mesh reference = mesh;
        if (!holds.polygons) triangulate(reference);
        if (!holds.uv) reference.uv = Channel{2, {}, {}};
        if (!holds.normals) reference.normal = Channel{3, {}, {}};
        const MeshDifference d = compare_meshes(reference, back);
        if (holds.float64) {
            EXPECT_EQ(d.max_position_error, 0);
            EXPECT_EQ(d.max_uv_error, 0);
            EXPECT_EQ(d.max_normal_error, 0);
        } else {
            EXPECT_GT(d.max_position_error, 0);   // thirds are not float-exact
            EXPECT_LT(d.max_position_error, 1e-3);
            EXPECT_LT(d.max_uv_error, 2e-3);
            EXPECT_LT(d.max_normal_error, 0.05);
        }
        EXPECT_EQ(info.lossy(), !holds.float64);
    }
}

INSTANTIATE_TEST_SUITE_P(EveryFormat, FormatRegistry, ::testing::ValuesIn(mesh_formats().begin(), mesh_formats().end()),
                         [](const ::testing::TestParamInfo<MeshFormatInfo>& p) { return std::string(p.param.name); });
