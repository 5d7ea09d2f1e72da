// NORMAL_MAP_GREEN_FLIPPED: a bound normal map whose green channel points
// down (DirectX) where the format says up (glTF, and meshtex's OBJ: OpenGL).
//
// A map baked from a height field h stores n ~ (-h_u, -h_v, 1), so the field
// g = (n.x / n.z, n.y / n.z) is a gradient and its curl dg_u/dv - dg_v/du
// vanishes; read with the other green convention, g_v changes sign and the
// curl becomes 2 h_uv. Per 2x2 block of texels, a = dg_u/dv and b = dg_v/du
// (differences centred on the block): a = b for the format's convention and
// a = -b for the other, where the curl energies are sum (a - b)^2 and
// sum (a + b)^2. Their correlation
//   c = sum ab / sqrt(sum a^2 sum b^2)
// is +1 for a map in the format's convention, -1 for a flipped one (the
// flipped reading is the integrable one), and near 0 where the map does not
// tell (flat, noise, h_uv = 0 everywhere, as for a sum f(u) + g(v));
// quantisation noise only pulls c towards 0. It is the correlation rather
// than 2 sum ab / sum (a^2 + b^2), the contrast of the two curl energies,
// so that a chart stretched in u (a and b in proportion, not equal) still
// counts as integrable. A finding needs c <= -green_correlation.
#include "mesh_rules.h"

#include <meshtex/io.h>

#include <cmath>

namespace meshtex::check {

namespace {

// The field g of texel (x, y), or false where the normal lies too close to
// the surface for n.x / n.z to mean a slope.
bool slope(const Image& map, int x, int y, double& gu, double& gv) {
    const double nx = map.at(x, y, 0) * 2.0 - 1, ny = map.at(x, y, 1) * 2.0 - 1, nz = map.at(x, y, 2) * 2.0 - 1;
    if (nz < 0.1) return false;
    gu = nx / nz, gv = ny / nz;
    return true;
}

}  // namespace

double green_curl_correlation(const Image& map) {
    if (map.channels < 3) return 0;
    double ab = 0, aa = 0, bb = 0;
    for (int y = 0; y + 1 < map.height; ++y)
        for (int x = 0; x + 1 < map.width; ++x) {
            double u00, v00, u10, v10, u01, v01, u11, v11;   // (x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1)
            if (!slope(map, x, y, u00, v00) || !slope(map, x + 1, y, u10, v10) || !slope(map, x, y + 1, u01, v01) ||
                !slope(map, x + 1, y + 1, u11, v11))
                continue;
            // Rows count down from the top; v points up.
            const double a = 0.5 * ((u00 + u10) - (u01 + u11)), b = 0.5 * ((v10 + v11) - (v00 + v01));
            ab += a * b;
            aa += a * a;
            bb += b * b;
        }
    return aa > 0 && bb > 0 ? ab / std::sqrt(aa * bb) : 0;
}

void check_normal_map_convention(const MeshContext& m, FindingSink& sink) {
    const Mesh& mesh = m.mesh;
    const int rule = sink.rule("NORMAL_MAP_GREEN_FLIPPED");
    if (!sink.enabled(rule) || mesh.face_material.size() != mesh.face_count()) return;
    std::vector<bool> used(mesh.materials.size(), false);
    for (uint32_t material : mesh.face_material)
        if (material < used.size()) used[material] = true;
    for (uint32_t i = 0; i < mesh.materials.size(); ++i) {
        const std::optional<TextureRef>& texture = mesh.materials[i].normal_texture;
        if (!used[i] || !texture || texture->image.bytes.empty()) continue;
        Image map;
        try {
            map = read_image(texture->image.bytes, texture->image.uri);
        } catch (const Error&) {
            continue;   // no image support, or an image that does not decode (GLTF_IMAGE_UNDECODABLE)
        }
        const double correlation = green_curl_correlation(map);
        if (correlation <= -m.settings.thresholds.green_correlation)
            sink.add(rule, Pointer::material_normal(i), fmt::arg("material", i), fmt::arg("correlation", correlation));
    }
}

}  // namespace meshtex::check
