// Internal: the preview's shadow map of its directional light
// (RenderOptions::shadows documents the model).
#pragma once

#include <meshtex/render.h>

#include <span>
#include <vector>

namespace meshtex::render::detail {

class ShadowMap {
public:
    // Draws the depth of the triangles (`indices` into `positions`, world
    // space) seen from the unit direction `light` (pointing at the light)
    // into size x size texels, orthographic over the bounding sphere of
    // `positions`. Preconditions: positions finite, not empty; light unit;
    // size >= 1. Cost: one depth-only draw(), 8 bytes per texel.
    ShadowMap(const std::vector<Vec3>& positions, std::span<const uint32_t> indices, Vec3 light, int size);

    // The fraction of the light reaching world point p of a surface whose
    // unit normal is n, in [0, 1], by percentage-closer filtering. Thread-safe.
    double lit(Vec3 p, Vec3 n) const;

private:
    Vec3 centre_, right_, up_, light_;
    double radius_ = 1;
    int size_ = 0;
    std::vector<float> depth_;   // row-major, y down; z = dot(centre - p, light) / radius, +inf where empty

    float depth_at(int x, int y) const;
};

}  // namespace meshtex::render::detail
