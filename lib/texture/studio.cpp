// The default environment of previews: a studio of a graded sky, two soft
// light boxes and a checkered floor (texture.h, StudioOptions).
#include <meshtex/texture.h>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace meshtex::texture {

namespace {

double smoothstep(double edge0, double edge1, double x) {
    const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

Vec3 lerp(Vec3 a, Vec3 b, double t) { return a + (b - a) * t; }

Vec3 unit(Vec3 v) { return v * (1 / length(v)); }

// A round light box: 1 inside `radius` of `centre`, 0 outside, with an edge
// a fifth of the radius wide (at least the footprint), so it looks soft.
double light_box(Vec3 r, Vec3 centre, double radius, double footprint) {
    const double angle = std::atan2(length(cross(r, centre)), dot(r, centre));
    const double edge = std::max(0.2 * radius, footprint);
    return 1 - smoothstep(radius - edge / 2, radius + edge / 2, angle);
}

// The square wave +1 on [0, 1), -1 on [1, 2) (period 2) averaged over a box
// of width w centred on x: exactly the difference of its integral, the
// triangle wave S, over the box. The average fades to 0 as the box widens
// past a period, so the checker greys out instead of aliasing.
double filtered_square_wave(double x, double w) {
    auto triangle = [](double t) {
        const double p = t - 2 * std::floor(t / 2);   // [0, 2)
        return p < 1 ? p : 2 - p;
    };
    if (w <= 1e-9) return x - 2 * std::floor(x / 2) < 1 ? 1.0 : -1.0;   // a point sample
    return (triangle(x + w / 2) - triangle(x - w / 2)) / w;
}

}  // namespace

StudioEnvironment::StudioEnvironment(StudioOptions options) : options_(options) {
    assert(options.key_radius > 0 && options.fill_radius > 0 && options.checker_size > 0 && options.horizon_blend > 0);
    key_unit_ = unit(options.key_direction);
    fill_unit_ = unit(options.fill_direction);
}

Vec3 StudioEnvironment::radiance(Vec3 direction) const { return radiance(direction, {}, {}); }

// The floor y = -1 under the origin: direction d meets it at (d.x, d.z) /
// -d.y, a checker of squares of checker_size there. The footprint is the
// change of that point across the direction's derivatives, per floor axis,
// so the filter is as wide as the pixel's footprint on the floor: 1 / sin
// magnified across the view, 1 / sin^2 along it.
Vec3 StudioEnvironment::floor(Vec3 d, Vec3 ddir_dx, Vec3 ddir_dy) const {
    const StudioOptions& o = options_;
    auto on_floor = [&](Vec3 v) {
        const double down = std::max(-v.y, 1e-6 * length(v));
        return Vec2{v.x / down / o.checker_size, v.z / down / o.checker_size};
    };
    const Vec2 g = on_floor(d), gx = on_floor(d + ddir_dx) - g, gy = on_floor(d + ddir_dy) - g;
    const double wx = std::max(std::abs(gx.x), std::abs(gy.x)), wz = std::max(std::abs(gx.y), std::abs(gy.y));
    const double wave = filtered_square_wave(g.x, wx) * filtered_square_wave(g.y, wz);   // +1 light square, -1 dark
    return o.ground * (1 - o.checker_contrast * 0.5 * (1 - wave));
}

Vec3 StudioEnvironment::radiance(Vec3 direction, Vec3 ddir_dx, Vec3 ddir_dy) const {
    const double n = length(direction);
    assert(n > 0 && std::isfinite(n));
    const Vec3 r = direction * (1 / n);
    const StudioOptions& o = options_;
    auto across = [&](Vec3 d) { return length(d - r * dot(r, d)) / n; };
    const double footprint = std::max(across(ddir_dx), across(ddir_dy));

    const double y = r.y, weight = 1 - (1 - y) * (1 - y);
    Vec3 sky = lerp(o.horizon, o.zenith, std::max(weight, 0.0));
    sky = sky + o.key * light_box(r, key_unit_, o.key_radius, footprint) +
          o.fill * light_box(r, fill_unit_, o.fill_radius, footprint);
    // The floor darkens from the haze at the horizon to its own colour a
    // tenth of the way down.
    const Vec3 haze = o.horizon * o.horizon_haze;
    const Vec3 ground = lerp(haze, floor(direction, ddir_dx, ddir_dy), smoothstep(0, 0.1, -y));
    const Vec3 c = lerp(ground, sky, smoothstep(-o.horizon_blend, 0, y));
    return {std::max(c.x, 0.0), std::max(c.y, 0.0), std::max(c.z, 0.0)};
}

}  // namespace meshtex::texture
