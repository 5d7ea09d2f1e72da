// The shadow-catching ground plane under a preview's mesh.
#include "ground_plane.h"

namespace meshtex::render::detail {

GroundPlane::GroundPlane(const Box3& box, const Camera& camera) {
    const Vec3 centre = (box.min + box.max) * 0.5;
    const double half = 20 * length(box.size()) + 1e-6 * (std::abs(centre.x) + std::abs(centre.z) + 1);
    const double y = box.min.y;
    corners = {Vec3{centre.x - half, y, centre.z - half}, Vec3{centre.x - half, y, centre.z + half},
               Vec3{centre.x + half, y, centre.z + half}, Vec3{centre.x + half, y, centre.z - half}};
    for (size_t k = 0; k < 4; ++k) clip[k] = camera.clip(corners[k]);
}

void GroundShading::operator()(const raster::Fragment& f, float* out) const {
    const uint32_t* i = &GroundPlane::kIndices[size_t(f.triangle) * 3];
    const Vec3 p = raster::interpolate(f, plane.corners[i[0]], plane.corners[i[1]], plane.corners[i[2]]);
    const double darkening = strength * (1 - shadow.lit(p, Vec3{0, 1, 0}));
    for (int c = 0; c < 3; ++c) out[c] = float(out[c] * (1 - darkening));
}

}  // namespace meshtex::render::detail
