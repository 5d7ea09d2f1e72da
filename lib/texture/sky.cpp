// A procedural sky for previews without an environment file: an analytic
// horizon-to-zenith gradient over a ground colour, and a sun disc with a
// soft edge.
#include <meshtex/texture.h>

#include <cassert>
#include <cmath>

namespace meshtex::texture {

static double smoothstep(double edge0, double edge1, double x) {
    double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

static Vec3 lerp(Vec3 a, Vec3 b, double t) { return a + (b - a) * t; }

SkyEnvironment::SkyEnvironment(SkyOptions options) : options_(options) {
    double n = length(options.sun_direction);
    assert(n > 0 && options.sun_radius > 0 && options.horizon_blend > 0);
    sun_unit_ = options.sun_direction * (1 / n);
}

Vec3 SkyEnvironment::radiance(Vec3 direction) const { return radiance(direction, {}, {}); }

Vec3 SkyEnvironment::radiance(Vec3 direction, Vec3 ddir_dx, Vec3 ddir_dy) const {
    double n = length(direction);
    assert(n > 0 && std::isfinite(n));
    Vec3 r = direction * (1 / n);
    const SkyOptions& o = options_;
    // 1 - (1 - y)^2 rises from 0 at the horizon to 1, flat, at the zenith;
    // just below the horizon it extrapolates smoothly into the blend band.
    double y = r.y, weight = 1 - (1 - y) * (1 - y);
    Vec3 sky = lerp(o.horizon, o.zenith, weight);
    Vec3 c = lerp(o.ground, sky, smoothstep(-o.horizon_blend, 0, y));
    // Angle to the sun, by atan2 (acos loses precision near the disc's centre),
    // and the angular size of the footprint: the part of the derivatives
    // across the unit direction.
    double angle = std::atan2(length(cross(r, sun_unit_)), dot(r, sun_unit_));
    auto across = [&](Vec3 d) { return length(d - r * dot(r, d)) / n; };
    double edge = std::max(0.1 * o.sun_radius, std::max(across(ddir_dx), across(ddir_dy)));
    double disc = 1 - smoothstep(o.sun_radius - edge / 2, o.sun_radius + edge / 2, angle);
    c = c + o.sun * disc;
    return {std::max(c.x, 0.0), std::max(c.y, 0.0), std::max(c.z, 0.0)};
}

}  // namespace meshtex::texture
