// meshtex::Mesh <-> OpenMesh PolyMesh, keeping face-varying data on halfedges.
#include <meshtex/adapters/openmesh.h>

#include "unique_values.h"

#include <fmt/format.h>

#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <array>
#include <bit>
#include <iostream>
#include <map>
#include <numeric>

namespace meshtex {

using VertexHandle = PolyMesh::VertexHandle;
using HalfedgeHandle = PolyMesh::HalfedgeHandle;
using FaceHandle = PolyMesh::FaceHandle;

static bool names_a_vertex_twice(std::vector<VertexHandle> handles) {
    std::sort(handles.begin(), handles.end());
    return std::adjacent_find(handles.begin(), handles.end()) != handles.end();
}

// The halfedge of `fh` pointing at `first`, where the face's corner 0 sits.
static HalfedgeHandle corner_halfedge(const PolyMesh& pm, FaceHandle fh, VertexHandle first) {
    HalfedgeHandle h = pm.halfedge_handle(fh);
    while (pm.to_vertex_handle(h) != first) h = pm.next_halfedge_handle(h);
    return h;
}

std::string openmesh_uv_set_property(size_t n) {
    std::string name = "meshtex:uv";
    name += std::to_string(n);
    return name;
}

// The handles of the halfedge properties of UV sets 1, 2, ...
using UvSetProperties = std::vector<OpenMesh::HPropHandleT<OpenMesh::Vec2d>>;

static UvSetProperties add_uv_set_properties(const Mesh& mesh, PolyMesh& pm) {
    UvSetProperties properties(mesh.extra_uvs.size());
    for (size_t n = 1; n <= properties.size(); ++n) pm.add_property(properties[n - 1], openmesh_uv_set_property(n));
    return properties;
}

static UvSetProperties find_uv_set_properties(const PolyMesh& pm) {
    UvSetProperties properties;
    for (OpenMesh::HPropHandleT<OpenMesh::Vec2d> handle;
         pm.get_property_handle(handle, openmesh_uv_set_property(properties.size() + 1));)
        properties.push_back(handle);
    return properties;
}

static void copy_corner_values(const Mesh& mesh, size_t f, HalfedgeHandle h, const UvSetProperties& uv_sets,
                               PolyMesh& pm) {
    for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c) {
        if (mesh.uv.present()) {
            const double* uv = mesh.uv.value(mesh.uv.indices[c]);
            pm.set_texcoord2D(h, {uv[0], uv[1]});
        }
        if (mesh.normal.present()) {
            const double* n = mesh.normal.value(mesh.normal.indices[c]);
            pm.set_normal(h, {n[0], n[1], n[2]});
        }
        for (size_t k = 0; k < uv_sets.size(); ++k) {
            const Channel& set = mesh.extra_uvs[k];
            const double* uv = set.value(set.indices[c]);
            pm.property(uv_sets[k], h) = {uv[0], uv[1]};
        }
        h = pm.next_halfedge_handle(h);
    }
}

// Boundary halfedges belong to no corner; their texcoords and normals
// would otherwise be uninitialised memory (VectorT's default constructor
// leaves them so), which OM output would then carry.
static void zero_boundary_values(PolyMesh& pm, const UvSetProperties& uv_sets) {
    for (auto h : pm.halfedges()) {
        if (!pm.is_boundary(h)) continue;
        if (pm.has_halfedge_texcoords2D()) pm.set_texcoord2D(h, {0, 0});
        if (pm.has_halfedge_normals()) pm.set_normal(h, {0, 0, 0});
        for (auto handle : uv_sets) pm.property(handle, h) = {0, 0};
    }
}

static void add_creases(const Mesh& mesh, PolyMesh& pm, Diagnostics& diag) {
    if (mesh.creases.empty()) return;
    OpenMesh::EPropHandleT<double> crease;
    pm.add_property(crease, kOpenMeshCreaseProperty);
    size_t dropped = 0;
    for (const EdgeCrease& c : mesh.creases) {
        HalfedgeHandle h = pm.find_halfedge(VertexHandle(int(c.v0)), VertexHandle(int(c.v1)));
        if (h.is_valid())
            pm.property(crease, pm.edge_handle(h)) = c.sharpness;
        else
            ++dropped;
    }
    if (dropped) diag.warn(fmt::format("{} creases are on no edge of the mesh: dropped", dropped));
}

// Corners apply to every copy of a vertex, so `source` maps each OpenMesh
// vertex to the meshtex vertex it came from.
static void add_corners(const Mesh& mesh, const std::vector<uint32_t>& source, PolyMesh& pm) {
    if (mesh.corners.empty()) return;
    std::vector<double> sharpness(mesh.vertex_count(), 0.0);
    for (const VertexCorner& c : mesh.corners) sharpness[c.vertex] = c.sharpness;
    OpenMesh::VPropHandleT<double> corner;
    pm.add_property(corner, kOpenMeshCornerProperty);
    for (size_t v = 0; v < source.size(); ++v) pm.property(corner, VertexHandle(int(v))) = sharpness[source[v]];
}

PolyMesh to_openmesh(const Mesh& mesh, Diagnostics& diag) {
    OpenMeshMessages quiet;   // add_face reports each complex edge on omerr
    PolyMesh pm;
    pm.reserve(mesh.vertex_count(), mesh.corner_count(), mesh.face_count());
    if (mesh.uv.present()) pm.request_halfedge_texcoords2D();
    if (mesh.normal.present()) pm.request_halfedge_normals();
    const UvSetProperties uv_sets = add_uv_set_properties(mesh, pm);
    for (const Vec3& p : mesh.positions) pm.add_vertex({p.x, p.y, p.z});
    std::vector<uint32_t> source(mesh.vertex_count());
    std::iota(source.begin(), source.end(), 0u);

    size_t duplicated = 0;
    std::vector<VertexHandle> handles;
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        handles.clear();
        for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c)
            handles.emplace_back(int(mesh.face_vertices[c]));
        FaceHandle fh = names_a_vertex_twice(handles) ? FaceHandle() : pm.add_face(handles);
        if (!fh.is_valid()) {
            for (VertexHandle& vh : handles) {
                source.push_back(uint32_t(vh.idx()));
                const PolyMesh::Point p = pm.point(vh);   // a reference would dangle as points grow
                vh = pm.add_vertex(p);
            }
            fh = pm.add_face(handles);
            ++duplicated;
        }
        copy_corner_values(mesh, f, corner_halfedge(pm, fh, handles[0]), uv_sets, pm);
    }
    zero_boundary_values(pm, uv_sets);
    if (duplicated)
        diag.warn(fmt::format("{} non-manifold faces added on duplicated vertices", duplicated));
    add_creases(mesh, pm, diag);
    add_corners(mesh, source, pm);
    return pm;
}

static std::array<double, 2> uv_of(const PolyMesh& pm, HalfedgeHandle h) {
    const auto& t = pm.has_halfedge_texcoords2D() ? pm.texcoord2D(h) : pm.texcoord2D(pm.to_vertex_handle(h));
    return {t[0], t[1]};
}

static std::array<double, 3> normal_of(const PolyMesh& pm, HalfedgeHandle h) {
    const auto& n = pm.has_halfedge_normals() ? pm.normal(h) : pm.normal(pm.to_vertex_handle(h));
    return {n[0], n[1], n[2]};
}

static void read_creases(const PolyMesh& pm, Mesh& mesh) {
    OpenMesh::EPropHandleT<double> crease;
    if (pm.get_property_handle(crease, kOpenMeshCreaseProperty))
        for (auto e : pm.edges()) {
            double s = pm.property(crease, e);
            if (s <= 0) continue;
            const uint32_t a = uint32_t(e.v0().idx()), b = uint32_t(e.v1().idx());
            mesh.creases.push_back({std::min(a, b), std::max(a, b), s});
        }
    OpenMesh::VPropHandleT<double> corner;
    if (pm.get_property_handle(corner, kOpenMeshCornerProperty))
        for (auto v : pm.vertices())
            if (double s = pm.property(corner, v); s > 0) mesh.corners.push_back({uint32_t(v.idx()), s});
}

Mesh from_openmesh(const PolyMesh& pm) {
    Mesh mesh;
    mesh.positions.reserve(pm.n_vertices());
    for (auto v : pm.vertices()) {
        const auto& p = pm.point(v);
        mesh.positions.push_back({p[0], p[1], p[2]});
    }
    const bool has_uv = pm.has_halfedge_texcoords2D() || pm.has_vertex_texcoords2D();
    const bool has_normal = pm.has_halfedge_normals() || pm.has_vertex_normals();
    ValueIndex<2> uv_index;
    ValueIndex<3> normal_index;
    const UvSetProperties uv_sets = has_uv ? find_uv_set_properties(pm) : UvSetProperties{};
    std::vector<ValueIndex<2>> uv_set_index(uv_sets.size());
    mesh.extra_uvs.assign(uv_sets.size(), Channel{2, {}, {}});
    mesh.face_offsets.reserve(pm.n_faces() + 1);
    mesh.face_vertices.reserve(pm.n_halfedges());
    for (auto f : pm.faces()) {
        HalfedgeHandle start = pm.halfedge_handle(f), h = start;
        do {
            mesh.face_vertices.push_back(uint32_t(pm.to_vertex_handle(h).idx()));
            if (has_uv) append_corner_value(mesh.uv, uv_index, uv_of(pm, h));
            if (has_normal) append_corner_value(mesh.normal, normal_index, normal_of(pm, h));
            for (size_t k = 0; k < uv_sets.size(); ++k) {
                const OpenMesh::Vec2d& uv = pm.property(uv_sets[k], h);
                append_corner_value(mesh.extra_uvs[k], uv_set_index[k], {uv[0], uv[1]});
            }
            h = pm.next_halfedge_handle(h);
        } while (h != start);
        mesh.face_offsets.push_back(uint32_t(mesh.face_vertices.size()));
    }
    read_creases(pm, mesh);
    return mesh;
}

OpenMeshMessages::OpenMeshMessages() {
    err_was_connected_ = ::omerr().disconnect(std::cerr);
    log_was_connected_ = ::omlog().disconnect(std::clog);
    ::omerr().connect(captured_);
    ::omlog().connect(captured_);
    saved_clog_ = std::clog.rdbuf(captured_.rdbuf());
}

OpenMeshMessages::~OpenMeshMessages() {
    ::omerr().flush();
    ::omlog().flush();
    std::clog.rdbuf(saved_clog_);
    ::omerr().disconnect(captured_);
    ::omlog().disconnect(captured_);
    if (err_was_connected_) ::omerr().connect(std::cerr);
    if (log_was_connected_) ::omlog().connect(std::clog);
}

std::string OpenMeshMessages::text() {
    ::omerr().flush();
    ::omlog().flush();
    std::string s = captured_.str();
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    std::string out;
    for (char c : s) {
        if (c == '\n')
            out += "; ";
        else
            out += c;
    }
    return out;
}

}  // namespace meshtex
