// The preview camera: GL's perspective projection, and cameras framed on a
// bounding sphere or on the projected bounds of the mesh's points.
#include <meshtex/render.h>

#include <cassert>
#include <cmath>
#include <limits>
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

namespace {

// right, up and back of a camera at `framing`'s azimuth and elevation.
void orient(Camera& camera, const Framing& framing) {
    const double deg = std::numbers::pi / 180;
    const double az = framing.azimuth * deg, el = framing.elevation * deg;
    camera.back = {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
    // cross(-back, +y) normalised, written out so that it stays defined at the poles.
    camera.right = {std::cos(az), 0, -std::sin(az)};
    camera.up = cross(camera.back, camera.right);
}

// The tightest eye position along one image axis: with a (the point's
// coordinate across the view) and z (towards the eye) relative to the
// centre, a point fits when |a - offset| <= (d - z) t. Both sides are linear
// in (offset, d): a + z t <= offset + d t and -a + z t <= -offset + d t, so
// with hi = max(a + z t) and lo = max(-a + z t) the least d is
// (hi + lo) / 2t at offset (hi - lo) / 2.
struct AxisFit {
    double hi = -std::numeric_limits<double>::infinity(), lo = hi;
    void add(double a, double z, double t) {
        hi = std::max(hi, a + z * t);
        lo = std::max(lo, -a + z * t);
    }
    double offset() const { return (hi - lo) / 2; }
    double distance(double t) const { return (hi + lo) / (2 * t); }
};

}  // namespace

Camera frame_points(const std::vector<Vec3>& points, const Framing& framing, int width, int height) {
    assert(!points.empty() && width > 0 && height > 0);
    const Box3 box = bounding_box(points);
    Camera camera = frame_camera(box, framing, width, height);
    const double deg = std::numbers::pi / 180;
    const double ty = std::tan(framing.fov_y * deg / 2) * (1 - kFramingMargin);
    const double tx = std::tan(framing.fov_y * deg / 2) * camera.aspect * (1 - kFramingMargin);
    const Vec3 centre = (box.min + box.max) * 0.5;
    AxisFit across, vertical;
    double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min;
    for (const Vec3& p : points) {
        const Vec3 d = p - centre;
        const double z = dot(d, camera.back);
        across.add(dot(d, camera.right), z, tx);
        vertical.add(dot(d, camera.up), z, ty);
        z_min = std::min(z_min, z), z_max = std::max(z_max, z);
    }
    const double fit = std::max(across.distance(tx), vertical.distance(ty));
    // Points of no extent: keep frame_camera's sphere, which has a fallback.
    const double sphere_distance = length(camera.eye - centre) / framing.distance;
    if (!(fit > 1e-9 * sphere_distance)) return camera;
    const double distance = fit * framing.distance;
    const Vec3 target = centre + camera.right * across.offset() + camera.up * vertical.offset();
    camera.eye = target + camera.back * distance;
    // Depths along the view: the points lie between distance - z_max and distance - z_min.
    const double nearest = distance - z_max, farthest = distance - z_min;
    camera.near = std::max(nearest > 0 ? 0.9 * nearest : distance * 1e-3, distance * 1e-3);
    camera.far = std::max(2 * farthest, camera.near * 2);
    return camera;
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

    orient(camera, framing);
    camera.eye = centre + camera.back * distance;
    camera.near = distance > radius ? 0.9 * (distance - radius) : distance * 1e-3;
    camera.near = std::max(camera.near, distance * 1e-3);
    camera.far = 2 * (distance + radius);
    return camera;
}

}  // namespace meshtex::render
