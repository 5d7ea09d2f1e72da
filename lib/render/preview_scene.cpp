// The preview renderer's triangles and the index arrays over their
// attributes' values.
#include "preview_scene.h"

#include <utility>

namespace meshtex::render::detail {

namespace {

// The fan triangles' edge bits from per-polygon-edge flags: triangle k of a
// face of n corners has edge (k+1, k+2) opposite corner 0, edge (n-1, 0)
// opposite corner 1 when it is the last, edge (0, 1) opposite corner 2 when
// it is the first (`flag(e)` names polygon edge e, from corner e to e + 1).
template <class Flag>
void append_fan_bits(uint32_t n, Flag&& flag, std::vector<EdgeBits>& bits) {
    for (uint32_t k = 0; k + 2 < n; ++k)
        bits.push_back(EdgeBits((flag(k + 1) ? 1 : 0) | (k + 3 == n && flag(n - 1) ? 2 : 0) |
                                (k == 0 && flag(0) ? 4 : 0)));
}

// Per-corner indices of `mesh` fanned like triangulate(): corners
// (b, b + k, b + k + 1) of the face starting at corner b, k = 1 .. n - 2.
std::vector<uint32_t> fan(const Mesh& mesh, const std::vector<uint32_t>& per_corner, size_t triangles) {
    if (mesh.is_triangle_mesh()) return per_corner;
    std::vector<uint32_t> out(triangles * 3);
    uint32_t* o = out.data();
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t b = mesh.face_begin(f), n = mesh.face_size(f);
        for (uint32_t k = 1; k + 1 < n; ++k, o += 3) o[0] = per_corner[b], o[1] = per_corner[b + k], o[2] = per_corner[b + k + 1];
    }
    return out;
}

// A channel's per-corner indices as triangle corners, or empty when they are
// the position indices (no copy then: the shader reads them through those).
std::vector<uint32_t> channel_indices(const Mesh& mesh, const Channel& channel, size_t triangles) {
    if (channel.indices == mesh.face_vertices) return {};
    return fan(mesh, channel.indices, triangles);
}

std::vector<Vec3> vec3_values(const Channel& channel) {
    std::vector<Vec3> out(channel.value_count());
    for (size_t i = 0; i < out.size(); ++i) {
        const double* v = channel.value(i);
        out[i] = {v[0], v[1], v[2]};
    }
    return out;
}

// smooth_vertex_normals of the fan triangles (not of the polygons, whose
// Newell areas weight a quad's corners differently), through a triangle mesh
// that borrows the scene's indices instead of copying the mesh.
std::vector<Vec3> fan_smooth_normals(const std::vector<Vec3>& positions, std::vector<uint32_t>& indices) {
    Mesh triangles;
    triangles.face_vertices = std::move(indices);
    std::vector<uint32_t> offsets(triangles.face_vertices.size() / 3 + 1);
    for (size_t t = 0; t < offsets.size(); ++t) offsets[t] = uint32_t(t * 3);
    triangles.face_offsets = std::move(offsets);
    std::vector<Vec3> normals = smooth_vertex_normals(triangles, positions);
    indices = std::move(triangles.face_vertices);
    return normals;
}

}  // namespace

Scene build_scene(const Mesh& mesh, const Camera& camera, const SceneNeeds& needs) {
    Scene s;
    std::vector<uint8_t> seams;
    if (needs.seams) seams = uv_seam_edges(mesh);
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t n = mesh.face_size(f), begin = mesh.face_begin(f);
        append_fan_bits(n, [](uint32_t) { return true; }, s.polygon_edges);
        if (needs.seams) append_fan_bits(n, [&](uint32_t e) { return seams[begin + e] != 0; }, s.seam_edges);
    }
    const size_t triangles = s.polygon_edges.size();
    s.indices = fan(mesh, mesh.face_vertices, triangles);
    s.positions = mesh.positions;
    s.clip.resize(mesh.positions.size());
    parallel_for(mesh.positions.size(), 4096, [&](size_t begin, size_t end) {
        for (size_t v = begin; v < end; ++v) s.clip[v] = camera.clip(mesh.positions[v]);
    });
    if (mesh.normal.present()) {
        s.normal.values = vec3_values(mesh.normal);
        s.normal.indices = channel_indices(mesh, mesh.normal, triangles);
    } else {
        s.normal.values = fan_smooth_normals(mesh.positions, s.indices);
    }
    if (needs.uv || needs.seams) {
        s.uv.values.resize(mesh.uv.value_count());
        for (size_t i = 0; i < s.uv.values.size(); ++i) s.uv.values[i] = {mesh.uv.value(i)[0], mesh.uv.value(i)[1]};
        s.uv.indices = channel_indices(mesh, mesh.uv, triangles);
    }
    if (needs.tangents && mesh.tangent.present()) {
        s.tangent.values = vec3_values(mesh.tangent);
        s.tangent_sign.resize(mesh.tangent.value_count());
        for (size_t i = 0; i < s.tangent_sign.size(); ++i) s.tangent_sign[i] = mesh.tangent.value(i)[3] < 0 ? -1 : 1;
        s.tangent.indices = channel_indices(mesh, mesh.tangent, triangles);
    }
    return s;
}

}  // namespace meshtex::render::detail
