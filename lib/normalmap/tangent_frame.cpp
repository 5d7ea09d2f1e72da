// The renderer's tangent frame at a point of a triangle, and its exact
// inverse: the one transform every tangent-space baker of meshtex writes
// with (the height-map bake in mesh mode, the transfer bake from a detailed
// mesh), so both agree with meshtex-render and MikkTSpace renderers.
#include <meshtex/normalmap.h>

#include <cmath>

namespace meshtex::normalmap {

TangentFrame tangent_frame(const Mesh& mesh, size_t face, const double b[3], Bitangent mode) {
    const size_t c = 3 * face;
    TangentFrame frame;
    double sign = 0;
    for (size_t i = 0; i < 3; ++i) {
        const double* t = mesh.tangent.value(mesh.tangent.indices[c + i]);
        const double* n = mesh.normal.value(mesh.normal.indices[c + i]);
        const Vec3 ti{t[0], t[1], t[2]}, ni{n[0], n[1], n[2]};
        frame.tangent = frame.tangent + ti * b[i];
        frame.normal = frame.normal + ni * b[i];
        sign += t[3] * b[i];
        if (mode == Bitangent::PerVertex) frame.bitangent = frame.bitangent + cross(ni, ti) * (t[3] * b[i]);
    }
    if (mode == Bitangent::PerPixel) frame.bitangent = cross(frame.normal, frame.tangent) * (sign < 0 ? -1.0 : 1.0);
    return frame;
}

Vec3 to_tangent_space(const TangentFrame& f, Vec3 direction, YAxis y) {
    const Vec3 r0 = cross(f.bitangent, f.normal), r1 = cross(f.normal, f.tangent), r2 = cross(f.tangent, f.bitangent);
    const double handedness = dot(f.tangent, r0) < 0 ? -1.0 : 1.0;
    const Vec3 local = Vec3{dot(direction, r0), dot(direction, r1), dot(direction, r2)} * handedness;
    const double l = length(local);
    if (!(l > 0) || !std::isfinite(l)) return {0, 0, 1};
    Vec3 out = local * (1 / l);
    if (y == YAxis::Down) out.y = -out.y;
    return out;
}

}  // namespace meshtex::normalmap
