// Environment reflection and refraction at a surface point, and the
// environment behind the mesh, with lookups filtered over the sample's
// footprint so that a curved mirror minifies its environment through the
// mip levels instead of aliasing.
#include "environment_shading.h"

#include <algorithm>
#include <cmath>

namespace meshtex::render::detail {

namespace {

Vec3 reflection(Vec3 eye, Vec3 p, Vec3 n) {
    const Vec3 v = normalized(eye - p, eye - p);
    return n * (2 * dot(n, v)) - v;
}

// Where the view ray goes on from the surface: refracted, or reflected
// under total internal reflection (where the light does go).
Vec3 transmission(Vec3 eye, Vec3 p, Vec3 n, double ior) {
    const Vec3 incident = normalized(p - eye, p - eye);
    if (const std::optional<Vec3> t = refract_direction(incident, n, ior)) return *t;
    return n * (-2 * dot(n, incident)) + incident;
}

// E(direction(p, n)) over the sample: the direction's change across it by
// central differences over half a sample either side. The analytic
// derivative of a refracted direction is unwieldy; two evaluations per axis
// are cheap beside the lookup they feed.
template <class Direction>
Vec3 filtered_lookup(const texture::Environment& environment, const SurfacePoint& s, Direction&& direction) {
    auto across = [&](Vec3 dp, Vec3 dn) {
        const Vec3 n1 = s.n + dn * 0.5, n0 = s.n - dn * 0.5;
        return direction(s.p + dp * 0.5, normalized(n1, n1)) - direction(s.p - dp * 0.5, normalized(n0, n0));
    };
    return environment.radiance(direction(s.p, s.n), across(s.dp_dx, s.dn_dx), across(s.dp_dy, s.dn_dy));
}

}  // namespace

Vec3 environment_term(const RenderOptions& options, const SurfacePoint& s, Vec3 eye, Vec3 lit) {
    const texture::Environment& environment = *options.environment;
    const double nv = std::max(0.0, dot(s.n, normalized(eye - s.p, eye - s.p)));
    auto reflected = [&] {
        return filtered_lookup(environment, s, [&](Vec3 p, Vec3 n) { return reflection(eye, p, n); });
    };
    switch (options.environment_surface) {
    case EnvironmentSurface::None:
        return lit;
    case EnvironmentSurface::Reflect: {
        const double f0 = options.reflectance, fresnel = f0 + (1 - f0) * std::pow(1 - nv, 5);
        return lit * (1 - fresnel) + reflected() * fresnel;
    }
    case EnvironmentSurface::Refract: {
        const double fresnel = dielectric_fresnel(nv, options.ior);
        const Vec3 r = fresnel > 0 ? reflected() : Vec3{};
        if (fresnel >= 1) return r;
        const Vec3 t = filtered_lookup(environment, s,
                                       [&](Vec3 p, Vec3 n) { return transmission(eye, p, n, options.ior); });
        return r * fresnel + t * (1 - fresnel);
    }
    }
    return lit;
}

void fill_environment_background(raster::Framebuffer& frame, const Camera& camera,
                                 const texture::Environment& environment) {
    const int w = frame.width(), h = frame.height();
    const Vec3 origin = camera.ray(0, 0, w, h);
    const Vec3 ddx = camera.ray(1, 0, w, h) - origin, ddy = camera.ray(0, 1, w, h) - origin;
    parallel_for(size_t(h), 8, [&](size_t begin, size_t end) {
        for (size_t y = begin; y < end; ++y)
            for (int x = 0; x < w; ++x) {
                const Vec3 e = environment.radiance(camera.ray(x + 0.5, y + 0.5, w, h), ddx, ddy);
                float* out = &frame.colour.pixels[(y * size_t(w) + size_t(x)) * 3];
                out[0] = float(e.x), out[1] = float(e.y), out[2] = float(e.z);
            }
    });
}

}  // namespace meshtex::render::detail
