// TANGENT_NOT_MIKKTSPACE: the stored tangents of normal-mapped faces against
// MikkTSpace frames recomputed from the mesh's own positions, normals and
// UVs. A baker and a renderer agree on a normal map only when both use the
// same frames (Mikkelsen 2008); tangents written by another method, or
// edited, bend the lighting on every face where they differ, which no
// validator checks.
#include "mesh_rules.h"

#include <meshtex/normalmap.h>

#include <cmath>

namespace meshtex::check {

namespace {

constexpr double kDegrees = 57.29577951308232;

// The faces whose material binds a normal map on UV set 0, the set the
// MikkTSpace frames are computed from; empty when none does.
std::vector<bool> normal_mapped_faces(const Mesh& mesh) {
    std::vector<bool> mapped;
    if (mesh.face_material.size() != mesh.face_count()) return mapped;
    bool any = false;
    mapped.assign(mesh.face_count(), false);
    for (uint32_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t m = mesh.face_material[f];
        const auto& texture = m < mesh.materials.size() ? mesh.materials[m].normal_texture : std::nullopt;
        mapped[f] = texture && texture->uv_set == 0;
        any = any || mapped[f];
    }
    if (!any) mapped.clear();
    return mapped;
}

// Degrees between two frames: 180 for opposite handedness (the bitangent
// flips), else the angle between the tangent directions.
double frame_angle(const double* stored, const double* reference) {
    if ((stored[3] < 0) != (reference[3] < 0)) return 180;
    const Vec3 s{stored[0], stored[1], stored[2]}, r{reference[0], reference[1], reference[2]};
    const double ls = length(s), lr = length(r);
    if (ls == 0 || lr == 0) return 0;   // TANGENT_NOT_UNIT's finding, not this one
    return std::acos(std::clamp(dot(s, r) / (ls * lr), -1.0, 1.0)) * kDegrees;
}

}  // namespace

void check_tangent_space(const MeshContext& m, FindingSink& sink) {
    const Mesh& mesh = m.mesh;
    const int rule = sink.rule("TANGENT_NOT_MIKKTSPACE");
    if (!sink.enabled(rule)) return;
    const std::vector<bool> mapped = normal_mapped_faces(mesh);
    if (mapped.empty()) return;
    Channel reference;
    try {
        reference = normalmap::mikktspace_tangents(mesh, "");
    } catch (const Error&) {
        return;   // not all triangles: MikkTSpace as engines run it needs a triangulation they choose
    }
    const double limit = m.settings.thresholds.tangent_angle;
    size_t count = 0;
    double worst = 0;
    uint32_t worst_face = 0;
    for (uint32_t f = 0; f < mesh.face_count(); ++f) {
        if (!mapped[f]) continue;
        for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c) {
            const double angle =
                frame_angle(mesh.tangent.value(mesh.tangent.indices[c]), reference.value(reference.indices[c]));
            if (angle <= limit) continue;
            ++count;
            if (angle > worst) worst = angle, worst_face = f;
        }
    }
    if (count)
        sink.add(rule, Pointer::face(worst_face), fmt::arg("count", count), fmt::arg("limit", limit),
                 fmt::arg("angle", worst), fmt::arg("face", worst_face));
}

}  // namespace meshtex::check
