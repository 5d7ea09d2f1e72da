// The preview renderer's triangles and their per-corner attributes.
#include "preview_scene.h"

namespace meshtex::raster::detail {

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

void gather_corners(const Mesh& mesh, const SceneNeeds& needs, Scene& s) {
    const size_t corners = mesh.corner_count();
    s.position.resize(corners);
    s.normal.resize(corners);
    std::vector<Vec3> smooth;
    if (!mesh.normal.present()) smooth = smooth_vertex_normals(mesh, mesh.positions);
    if (needs.uv) s.uv.resize(corners);
    const bool tangents = needs.tangents && mesh.tangent.present();
    if (tangents) s.tangent.resize(corners), s.tangent_sign.resize(corners);
    parallel_for(corners, 4096, [&](size_t begin, size_t end) {
        for (size_t c = begin; c < end; ++c) {
            s.position[c] = mesh.positions[mesh.face_vertices[c]];
            if (mesh.normal.present()) {
                const double* n = mesh.normal.value(mesh.normal.indices[c]);
                s.normal[c] = {n[0], n[1], n[2]};
            } else {
                s.normal[c] = smooth[mesh.face_vertices[c]];
            }
            if (needs.uv) {
                const double* t = mesh.uv.value(mesh.uv.indices[c]);
                s.uv[c] = {t[0], t[1]};
            }
            if (tangents) {
                const double* t = mesh.tangent.value(mesh.tangent.indices[c]);
                s.tangent[c] = {t[0], t[1], t[2]};
                s.tangent_sign[c] = t[3] < 0 ? -1 : 1;
            }
        }
    });
}

}  // namespace

Scene build_scene(const Mesh& input, const Camera& camera, const SceneNeeds& needs) {
    Scene s;
    std::vector<uint8_t> seams;
    if (needs.seams) seams = uv_seam_edges(input);
    for (size_t f = 0; f < input.face_count(); ++f) {
        const uint32_t n = input.face_size(f), begin = input.face_begin(f);
        append_fan_bits(n, [](uint32_t) { return true; }, s.polygon_edges);
        if (needs.seams) append_fan_bits(n, [&](uint32_t e) { return seams[begin + e] != 0; }, s.seam_edges);
    }
    // Triangle meshes are used as they are: no copy of a large mesh.
    Mesh triangulated;
    if (!input.is_triangle_mesh()) {
        triangulated = input;
        triangulate(triangulated);
    }
    const Mesh& mesh = input.is_triangle_mesh() ? input : triangulated;
    s.indices = mesh.face_vertices;
    s.clip.resize(mesh.positions.size());
    parallel_for(mesh.positions.size(), 4096, [&](size_t begin, size_t end) {
        for (size_t v = begin; v < end; ++v) s.clip[v] = camera.clip(mesh.positions[v]);
    });
    gather_corners(mesh, {.uv = needs.uv || needs.seams, .tangents = needs.tangents}, s);
    return s;
}

}  // namespace meshtex::raster::detail
