// TANGENT_NOT_MIKKTSPACE: the stored tangents of normal-mapped faces against
// MikkTSpace frames recomputed from the mesh's own positions, normals and
// UVs. A baker and a renderer agree on a normal map only when both use the
// same frames (Mikkelsen 2008); tangents written by another method, or
// edited, bend the lighting on every face where they differ, which no
// validator checks.
#include "mesh_rules.h"

#include <meshtex/normalmap.h>

#include <algorithm>
#include <cmath>

namespace meshtex::check {

namespace {

constexpr double kDegrees = 57.29577951308232;

constexpr uint32_t kNotMapped = UINT32_MAX;

// For each face, the UV set its material's normal map samples (the set the
// MikkTSpace frames are computed over), or kNotMapped; empty when no face
// has a normal map on a set the mesh holds.
std::vector<uint32_t> normal_map_sets(const Mesh& mesh) {
    std::vector<uint32_t> sets;
    if (mesh.face_material.size() != mesh.face_count()) return sets;
    bool any = false;
    sets.assign(mesh.face_count(), kNotMapped);
    for (uint32_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t m = mesh.face_material[f];
        const auto& texture = m < mesh.materials.size() ? mesh.materials[m].normal_texture : std::nullopt;
        if (texture && texture->uv_set < uv_set_count(mesh)) sets[f] = texture->uv_set;
        any = any || sets[f] != kNotMapped;
    }
    if (!any) sets.clear();
    return sets;
}

// MikkTSpace tangents over UV set `set`.
Channel mikktspace_over(const Mesh& mesh, uint32_t set) {
    if (set == 0) return normalmap::mikktspace_tangents(mesh, "");
    Mesh swapped = mesh;
    swap_uv_sets(swapped, set);
    return normalmap::mikktspace_tangents(swapped, "");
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
    if (!sink.enabled(rule) || !mesh.tangent.present() || !mesh.normal.present() || !mesh.uv.present()) return;
    const std::vector<uint32_t> sets = normal_map_sets(mesh);
    if (sets.empty()) return;
    const double limit = m.settings.thresholds.tangent_angle;
    size_t count = 0;
    double worst = 0;
    uint32_t worst_face = 0;
    for (uint32_t set = 0; set < uv_set_count(mesh); ++set) {
        if (std::find(sets.begin(), sets.end(), set) == sets.end()) continue;
        Channel reference;
        try {
            reference = mikktspace_over(mesh, set);
        } catch (const Error&) {
            return;   // not all triangles: MikkTSpace as engines run it needs a triangulation they choose
        }
        for (uint32_t f = 0; f < mesh.face_count(); ++f) {
            if (sets[f] != set) continue;
            for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c) {
                const double angle =
                    frame_angle(mesh.tangent.value(mesh.tangent.indices[c]), reference.value(reference.indices[c]));
                if (angle <= limit) continue;
                ++count;
                if (angle > worst) worst = angle, worst_face = f;
            }
        }
    }
    if (count)
        sink.add(rule, Pointer::face(worst_face), fmt::arg("count", count), fmt::arg("limit", limit),
                 fmt::arg("angle", worst), fmt::arg("face", worst_face));
}

}  // namespace meshtex::check
