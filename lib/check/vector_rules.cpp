// The NORMAL_* and TANGENT_* rules: presence, unit length, direction against
// the face, the tangent's handedness sign and its orthogonality to the
// normal, and one handedness per UV chart.
#include "mesh_rules.h"

#include <cmath>

namespace meshtex::check {

namespace {

constexpr double kDegrees = 57.29577951308232;

Vec3 vec3(const double* v) { return {v[0], v[1], v[2]}; }

void normal_rules(const MeshContext& m, FindingSink& sink) {
    const Mesh& mesh = m.mesh;
    const int not_unit = sink.rule("NORMAL_NOT_UNIT"), against = sink.rule("NORMAL_AGAINST_FACE");
    const double tolerance = m.settings.thresholds.vector_tolerance;
    for (uint32_t i = 0; i < mesh.normal.value_count(); ++i) {
        const double l = length(vec3(mesh.normal.value(i)));
        if (std::abs(l - 1) > tolerance) sink.add(not_unit, Pointer::normal(i), fmt::arg("index", i), fmt::arg("length", l));
    }
    for (uint32_t f = 0; f < mesh.face_count(); ++f) {
        const Vec3 face = m.face_normal[f];
        if (face == Vec3{}) continue;
        for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c)
            if (dot(vec3(mesh.normal.value(mesh.normal.indices[c])), face) < 0)
                sink.add(against, Pointer::corner(f, c - mesh.face_begin(f)), fmt::arg("corner", c - mesh.face_begin(f)),
                         fmt::arg("face", f));
    }
}

void tangent_values(const MeshContext& m, FindingSink& sink) {
    const Mesh& mesh = m.mesh;
    const int not_unit = sink.rule("TANGENT_NOT_UNIT"), bad_sign = sink.rule("TANGENT_BAD_SIGN");
    const double tolerance = m.settings.thresholds.vector_tolerance;
    for (uint32_t i = 0; i < mesh.tangent.value_count(); ++i) {
        const double* t = mesh.tangent.value(i);
        const double l = length(vec3(t));
        if (std::abs(l - 1) > tolerance) sink.add(not_unit, Pointer::tangent(i), fmt::arg("index", i), fmt::arg("length", l));
        if (std::abs(std::abs(t[3]) - 1) > 1e-6) sink.add(bad_sign, Pointer::tangent(i), fmt::arg("index", i), fmt::arg("w", t[3]));
    }
}

void tangent_orthogonality(const MeshContext& m, FindingSink& sink) {
    const Mesh& mesh = m.mesh;
    const int rule = sink.rule("TANGENT_NOT_ORTHOGONAL");
    const double limit = m.settings.thresholds.orthogonality;
    for (uint32_t f = 0; f < mesh.face_count(); ++f)
        for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c) {
            const Vec3 n = vec3(mesh.normal.value(mesh.normal.indices[c]));
            const Vec3 t = vec3(mesh.tangent.value(mesh.tangent.indices[c]));
            const double ln = length(n), lt = length(t);
            if (ln == 0 || lt == 0) continue;
            const double cosine = dot(n, t) / (ln * lt);
            if (std::abs(cosine) > limit)
                sink.add(rule, Pointer::corner(f, c - mesh.face_begin(f)), fmt::arg("corner", c - mesh.face_begin(f)),
                         fmt::arg("face", f), fmt::arg("angle", std::acos(std::clamp(cosine, -1.0, 1.0)) * kDegrees));
        }
}

// A face's handedness is the sign of its first corner's tangent w; each
// chart's majority (by face count, +1 on ties) is what the rest must match.
void tangent_handedness(const MeshContext& m, FindingSink& sink) {
    const Mesh& mesh = m.mesh;
    const int rule = sink.rule("TANGENT_HANDEDNESS_MIXED");
    if (!sink.enabled(rule)) return;
    const uv::Charts& charts = m.charts();
    std::vector<long long> votes(charts.count, 0);
    auto sign = [&](uint32_t f) { return mesh.tangent.value(mesh.tangent.indices[mesh.face_begin(f)])[3] < 0 ? -1 : 1; };
    for (uint32_t f = 0; f < mesh.face_count(); ++f) votes[charts.chart_of_face[f]] += sign(f);
    for (uint32_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t chart = charts.chart_of_face[f];
        const int majority = votes[chart] < 0 ? -1 : 1;
        if (sign(f) != majority)
            sink.add(rule, Pointer::face(f), fmt::arg("face", f), fmt::arg("w", double(sign(f))), fmt::arg("chart", chart));
    }
}

}  // namespace

void check_vectors(const MeshContext& m, FindingSink& sink) {
    const Mesh& mesh = m.mesh;
    if (!mesh.normal.present()) sink.add(sink.rule("NORMAL_MISSING"), Pointer{});
    else normal_rules(m, sink);
    if (!mesh.tangent.present()) {
        if (mesh.uv.present() && mesh.normal.present()) sink.add(sink.rule("TANGENT_MISSING"), Pointer{});
        return;
    }
    tangent_values(m, sink);
    if (mesh.normal.present()) tangent_orthogonality(m, sink);
    if (mesh.uv.present()) tangent_handedness(m, sink);
}

}  // namespace meshtex::check
