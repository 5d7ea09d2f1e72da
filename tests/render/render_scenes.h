// Meshes for the preview renderer tests, built in code.
#pragma once

#include <meshtex/render.h>
#include <meshtex/texture.h>

#include <cmath>
#include <numbers>

namespace render_test {

// A quad in the plane z = 0 over [x0, x1] x [y0, y1], counter-clockwise seen
// from +z, UVs (0, 0) at (x0, y0) to (1, 1) at (x1, y1), one normal (0, 0, 1).
inline meshtex::Mesh quad(double x0, double y0, double x1, double y1) {
    meshtex::Mesh m;
    m.positions = {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}};
    m.add_face({0, 1, 2, 3});
    m.uv.values = {0, 0, 1, 0, 1, 1, 0, 1};
    m.uv.indices = {0, 1, 2, 3};
    m.normal.values = {0, 0, 1};
    m.normal.indices = {0, 0, 0, 0};
    return m;
}

// A camera on the +z axis at distance `d` from the origin looking at it with
// a vertical field of view of 90 degrees: the square [-d, d]^2 of the plane
// z = 0 fills a square image exactly.
inline meshtex::render::Camera front_camera(double d, double aspect = 1) {
    meshtex::render::Camera c;
    c.eye = {0, 0, d};
    c.fov_y = 90;
    c.aspect = aspect;
    c.near = d / 10;
    c.far = 10 * d;
    return c;
}

// Radiance that names the direction: (x + 1, y + 1, z + 1) of the unit
// vector, the same for any footprint.
struct DirectionEnvironment final : meshtex::texture::Environment {
    meshtex::Vec3 radiance(meshtex::Vec3 d) const override {
        d = d * (1 / length(d));
        return {d.x + 1, d.y + 1, d.z + 1};
    }
    meshtex::Vec3 radiance(meshtex::Vec3 d, meshtex::Vec3, meshtex::Vec3) const override { return radiance(d); }
};

// The point of the plane z = 0 that pixel (x, y) of a width x height image
// from front_camera(d, width / height) sees at its centre.
inline meshtex::Vec3 plane_point(int x, int y, int width, int height, double d) {
    const double half_x = d * width / height;
    return {(x + 0.5) / width * 2 * half_x - half_x, d - (y + 0.5) / height * 2 * d, 0};
}

inline meshtex::Vec3 pixel(const meshtex::Image& image, int x, int y) {
    return {image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)};
}

}  // namespace render_test
