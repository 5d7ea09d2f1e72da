// Internal: the detailed mesh a transfer bake casts its rays at, with what
// the maps read at a hit: the interpolated shading normal, the facet
// normal, UVs, mean curvature and the ray-casting scene.
#pragma once

#include <meshtex/raycast.h>

#include <string>
#include <vector>

namespace meshtex::bake {

class TransferSource {
public:
    struct Needs {
        bool uv = false, curvature = false;
    };
    // `high` is triangulated as fans; without normals it gets smooth
    // area-weighted ones. Errors: as raycast::Scene, and
    // Error(InvalidInput, name) without UVs when needs.uv.
    TransferSource(const Mesh& high, Needs needs, const std::string& name);

    const raycast::Scene& scene() const { return scene_; }
    double diagonal() const { return diagonal_; }
    // How far secondary rays start off the surface so they do not hit the
    // triangle they leave: well above Embree's float error, far below any
    // detail a texel can hold.
    double offset() const { return offset_; }

    Vec3 point(uint32_t triangle, double b1, double b2) const;
    Vec3 normal(const raycast::Hit& hit) const;            // interpolated, unit
    Vec3 facet_normal(uint32_t triangle) const { return facet_normals_[triangle]; }   // unit, or 0
    Vec2 uv(const raycast::Hit& hit) const;
    double curvature(const raycast::Hit& hit) const;

private:
    Mesh mesh_;
    std::vector<Vec3> facet_normals_;
    std::vector<double> curvature_;
    raycast::Scene scene_;
    double diagonal_ = 0, offset_ = 0;
};

}  // namespace meshtex::bake
