// Internal: the preview renderer's fragment shader (the shading model is
// documented at raster::render).
#pragma once

#include "preview_scene.h"
#include "shadow_map.h"

namespace meshtex::raster::detail {

struct Shading {
    const RenderOptions& options;
    const Scene& scene;
    Vec3 eye, light;              // world space, light unit length
    double sample_scale;          // pixels per sample (1 / supersampling factor)
    const ShadowMap* shadow;      // null without shadows

    // The shader draw() calls: writes the fragment's linear RGB.
    void operator()(const Fragment& f, float* out) const;

private:
    void sample_map(const texture::MipMap& map, const Fragment& f, size_t c, float* texel) const;
    Vec3 albedo(const Fragment& f, size_t c) const;
    Vec3 solid_albedo(const Fragment& f, size_t c) const;
    bool surface_derivatives(size_t c, Vec3& pu, Vec3& pv) const;
    Vec3 normal_mapped(const Fragment& f, size_t c, Vec3 n) const;
    Vec3 bumped(const Fragment& f, size_t c, Vec3 n) const;
    Vec3 lit(const Fragment& f, size_t c, Vec3 p, Vec3 n, Vec3 geometric_n, Vec3 albedo) const;
    Vec3 edge_lines(const Fragment& f, EdgeBits edges, Vec3 colour, Vec3 ink) const;
};

}  // namespace meshtex::raster::detail
