// The PLY meshtex writes by default, read by an independent reader:
// OpenMesh 9's own PLY reader (not meshtex's OpenMesh view) keeps every face,
// and finds each corner's UV and normal on the vertex it names.
#include <meshtex/io.h>

#include "fixtures/meshes.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <gtest/gtest.h>

#include <sstream>

namespace meshtex {
namespace {

using OmMesh = OpenMesh::PolyMesh_ArrayKernelT<>;

// OpenMesh prints its complaints; the test checks counts instead.
class QuietOpenMesh {
public:
    QuietOpenMesh() { omerr().disable(), omlog().disable(); }
    ~QuietOpenMesh() { omerr().enable(), omlog().enable(); }
};

struct OmRead {
    OmMesh mesh;
    OpenMesh::IO::Options options;
    bool ok = false;
};

OmRead read_with_openmesh(const std::string& bytes) {
    OmRead r;
    r.mesh.request_vertex_texcoords2D();
    r.mesh.request_vertex_normals();
    r.options = OpenMesh::IO::Options::VertexTexCoord | OpenMesh::IO::Options::VertexNormal;
    if (bytes.find("format binary") != std::string::npos) r.options += OpenMesh::IO::Options::Binary;
    std::istringstream in(bytes);
    QuietOpenMesh quiet;
    r.ok = OpenMesh::IO::read_mesh(r.mesh, in, ".ply", r.options);
    return r;
}

// A seamed quad mesh of some size: a 12 x 12 grid of quads whose UVs are cut
// along the middle row of vertices, with one normal per face (hard edges).
Mesh seamed_grid() {
    Mesh mesh = testing::height_grid(12, [](int i, int j) { return 0.01 * i * j; });
    for (size_t f = 0; f < mesh.face_count(); ++f)
        for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c) {
            const Vec3& p = mesh.positions[mesh.face_vertices[c]];
            bool upper = mesh.positions[mesh.face_vertices[mesh.face_begin(f)]].y >= 6;
            mesh.uv.values.insert(mesh.uv.values.end(), {p.x / 12, p.y / 12 + (upper ? 0.125 : 0)});
            mesh.uv.indices.push_back(uint32_t(c));
            mesh.normal.values.insert(mesh.normal.values.end(), {0, double(f % 2), 1.0 - f % 2});
            mesh.normal.indices.push_back(uint32_t(c));
        }
    return mesh;
}

// Every face of `mesh` comes back from OpenMesh, in order, with each
// corner's position, UV and normal (as floats) on the vertex it names.
void expect_openmesh_reads(const Mesh& mesh, const std::string& bytes) {
    OmRead r = read_with_openmesh(bytes);
    ASSERT_TRUE(r.ok);
    ASSERT_EQ(r.mesh.n_faces(), mesh.face_count());
    EXPECT_TRUE(r.options.vertex_has_texcoord());
    EXPECT_TRUE(r.options.vertex_has_normal());
    size_t matched = 0;
    for (OmMesh::FaceHandle fh : r.mesh.faces()) {
        size_t f = size_t(fh.idx());
        for (OmMesh::VertexHandle vh : r.mesh.fv_range(fh)) {
            auto p = r.mesh.point(vh);
            for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c) {
                const Vec3& q = mesh.positions[mesh.face_vertices[c]];
                if (p[0] != float(q.x) || p[1] != float(q.y) || p[2] != float(q.z)) continue;
                const double* uv = mesh.uv.value(mesh.uv.indices[c]);
                const double* n = mesh.normal.value(mesh.normal.indices[c]);
                EXPECT_EQ(r.mesh.texcoord2D(vh)[0], float(uv[0])) << "face " << f;
                EXPECT_EQ(r.mesh.texcoord2D(vh)[1], float(uv[1])) << "face " << f;
                EXPECT_EQ(r.mesh.normal(vh)[1], float(n[1])) << "face " << f;
                ++matched;
            }
        }
    }
    EXPECT_EQ(matched, mesh.corner_count());
}

TEST(PlyOpenMesh, ReadsEveryFaceAndCornerOfTheDefaultForm) {
    for (const Mesh& mesh : {testing::seamed_quad_cube(), seamed_grid()})
        for (bool ascii : {false, true}) {
            SCOPED_TRACE(ascii ? "ascii" : "binary");
            MeshWriteOptions options;
            options.ascii = ascii;
            Diagnostics diag;
            expect_openmesh_reads(mesh, write_mesh(mesh, MeshFormat::Ply, options, diag));
        }
}

}  // namespace
}  // namespace meshtex
