// meshtex::Mesh <-> CGAL Surface_mesh, keeping face-varying data on halfedges.
#include <meshtex/adapters/cgal.h>

#include "unique_values.h"

#include <fmt/format.h>

#include <array>
#include <bit>
#include <map>

namespace meshtex {

using Vertex_index = CgalMesh::Vertex_index;
using Halfedge_index = CgalMesh::Halfedge_index;
using Face_index = CgalMesh::Face_index;
using Point_2 = CgalKernel::Point_2;
using Vector_3 = CgalKernel::Vector_3;

using UvMap = CgalMesh::Property_map<Halfedge_index, Point_2>;
using NormalMap = CgalMesh::Property_map<Halfedge_index, Vector_3>;

// The halfedge of `f` pointing at `first`, where the face's corner 0 sits.
static Halfedge_index corner_halfedge(const CgalMesh& sm, Face_index f, Vertex_index first) {
    Halfedge_index h = sm.halfedge(f);
    while (sm.target(h) != first) h = sm.next(h);
    return h;
}

CgalMesh to_cgal(const Mesh& mesh, Diagnostics& diag) {
    CgalMesh sm;
    sm.reserve(CgalMesh::size_type(mesh.vertex_count()), CgalMesh::size_type(mesh.corner_count()),
               CgalMesh::size_type(mesh.face_count()));
    for (const Vec3& p : mesh.positions) sm.add_vertex({p.x, p.y, p.z});
    auto source = sm.add_property_map<Face_index, uint32_t>(kCgalSourceFaceMap, 0).first;
    UvMap uv;
    NormalMap normal;
    if (mesh.uv.present()) uv = sm.add_property_map<Halfedge_index, Point_2>(kCgalUvMap).first;
    if (mesh.normal.present()) normal = sm.add_property_map<Halfedge_index, Vector_3>(kCgalNormalMap).first;

    size_t rejected = 0;
    std::vector<Vertex_index> vertices;
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t begin = mesh.face_begin(f), end = mesh.face_offsets[f + 1];
        vertices.clear();
        for (uint32_t c = begin; c < end; ++c) vertices.emplace_back(mesh.face_vertices[c]);
        Face_index face = sm.add_face(vertices);
        if (face == CgalMesh::null_face()) {
            ++rejected;
            continue;
        }
        source[face] = uint32_t(f);
        Halfedge_index h = corner_halfedge(sm, face, vertices[0]);
        for (uint32_t c = begin; c < end; ++c, h = sm.next(h)) {
            if (mesh.uv.present()) {
                const double* t = mesh.uv.value(mesh.uv.indices[c]);
                uv[h] = {t[0], t[1]};
            }
            if (mesh.normal.present()) {
                const double* n = mesh.normal.value(mesh.normal.indices[c]);
                normal[h] = {n[0], n[1], n[2]};
            }
        }
    }
    if (rejected) diag.warn(fmt::format("{} non-manifold faces rejected by CGAL Surface_mesh: left out", rejected));
    return sm;
}

Mesh from_cgal(const CgalMesh& sm) {
    Mesh mesh;
    std::vector<uint32_t> renumber(sm.num_vertices(), 0);
    for (Vertex_index v : sm.vertices()) {
        renumber[v] = uint32_t(mesh.positions.size());
        const auto& p = sm.point(v);
        mesh.positions.push_back({p.x(), p.y(), p.z()});
    }
    auto [uv, has_uv] = sm.property_map<Halfedge_index, Point_2>(kCgalUvMap);
    auto [normal, has_normal] = sm.property_map<Halfedge_index, Vector_3>(kCgalNormalMap);
    ValueIndex<2> uv_index;
    ValueIndex<3> normal_index;
    for (Face_index f : sm.faces()) {
        for (Halfedge_index h : sm.halfedges_around_face(sm.halfedge(f))) {
            mesh.face_vertices.push_back(renumber[sm.target(h)]);
            if (has_uv) append_corner_value<2>(mesh.uv, uv_index, {uv[h].x(), uv[h].y()});
            if (has_normal) append_corner_value<3>(mesh.normal, normal_index, {normal[h].x(), normal[h].y(), normal[h].z()});
        }
        mesh.face_offsets.push_back(uint32_t(mesh.face_vertices.size()));
    }
    return mesh;
}

}  // namespace meshtex
