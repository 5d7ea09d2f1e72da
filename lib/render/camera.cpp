// The preview camera: GL's perspective projection, and a camera framed on a
// bounding sphere.
#include <meshtex/render.h>

#include <cassert>
#include <cmath>
#include <numbers>

namespace meshtex::render {

raster::ClipPosition Camera::clip(Vec3 world) const {
    const Vec3 d = world - eye;
    const double x = dot(d, right), y = dot(d, up), z = dot(d, back);   // eye space, looking down -z
    const double f = 1 / std::tan(fov_y * std::numbers::pi / 360);
    // gluPerspective: z_clip = (far + near) / (near - far) z + 2 far near / (near - far), w = -z.
    const double a = (far + near) / (near - far), b = 2 * far * near / (near - far);
    return {f / aspect * x, f * y, a * z + b, -z};
}

Vec3 Camera::ray(double x, double y, int width, int height) const {
    const double t = std::tan(fov_y * std::numbers::pi / 360);
    return back * -1 + right * ((2 * x / width - 1) * t * aspect) + up * ((1 - 2 * y / height) * t);
}

Camera frame_camera(const Box3& box, const Framing& framing, int width, int height) {
    assert(!box.empty() && width > 0 && height > 0);
    assert(framing.fov_y > 0 && framing.fov_y < 180 && framing.distance > 0);
    const double deg = std::numbers::pi / 180;
    const Vec3 centre = (box.min + box.max) * 0.5;
    double radius = length(box.size()) * 0.5;
    if (!(radius > 0)) {
        const double scale = std::max({std::abs(centre.x), std::abs(centre.y), std::abs(centre.z)});
        radius = scale > 0 ? scale * 1e-3 : 1;
    }
    Camera camera;
    camera.fov_y = framing.fov_y;
    camera.aspect = double(width) / height;
    const double half_y = framing.fov_y * deg / 2;
    const double half_x = std::atan(std::tan(half_y) * camera.aspect);
    // The sphere touches the frustum's closest side planes at d = r / sin(half angle).
    const double fit = radius / std::sin(std::min(half_x, half_y));
    const double distance = fit * framing.distance;

    const double az = framing.azimuth * deg, el = framing.elevation * deg;
    camera.back = {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
    // cross(-back, +y) normalised, written out so that it stays defined at the poles.
    camera.right = {std::cos(az), 0, -std::sin(az)};
    camera.up = cross(camera.back, camera.right);
    camera.eye = centre + camera.back * distance;
    camera.near = distance > radius ? 0.9 * (distance - radius) : distance * 1e-3;
    camera.near = std::max(camera.near, distance * 1e-3);
    camera.far = 2 * (distance + radius);
    return camera;
}

}  // namespace meshtex::render
