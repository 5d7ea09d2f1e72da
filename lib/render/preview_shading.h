// Internal: the preview renderer's fragment shader (the shading model is
// documented at render::render).
#pragma once

#include "preview_scene.h"
#include "shadow_map.h"

namespace meshtex::render::detail {

// The shader speaks the screen-space rasterizer's fragment vocabulary.
using raster::Fragment;
using raster::interpolate;
using raster::interpolate_dx;
using raster::interpolate_dy;

// A fragment's triangle as the shader reads it: its corners' values, loaded
// once per fragment from the scene's index arrays.
struct ShadedTriangle {
    size_t index;
    Corners<Vec3> p, n;
    Corners<Vec2> uv;   // zero without UVs
};

struct Shading {
    const RenderOptions& options;
    const Scene& scene;
    Vec3 eye, light;              // world space, light unit length
    double sample_scale;          // pixels per sample (1 / supersampling factor)
    const ShadowMap* shadow;      // null without shadows

    // The shader draw() calls: writes the fragment's linear RGB.
    void operator()(const Fragment& f, float* out) const;

private:
    using Tri = ShadedTriangle;
    void sample_map(const texture::MipMap& map, const Fragment& f, const Tri& t, float* texel) const;
    Vec3 albedo(const Fragment& f, const Tri& t) const;
    Vec3 solid_albedo(const Fragment& f, const Tri& t) const;
    bool surface_derivatives(const Tri& t, Vec3& pu, Vec3& pv) const;
    Vec3 normal_mapped(const Fragment& f, const Tri& t, Vec3 n) const;
    Vec3 bumped(const Fragment& f, const Tri& t, Vec3 n) const;
    Vec3 lit(const Fragment& f, const Tri& t, Vec3 p, Vec3 n, Vec3 geometric_n, Vec3 albedo) const;
    Vec3 edge_lines(const Fragment& f, EdgeBits edges, Vec3 colour, Vec3 ink) const;
};

}  // namespace meshtex::render::detail
