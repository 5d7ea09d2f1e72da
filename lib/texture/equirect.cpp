// Equirectangular (latitude-longitude) maps with +y up, in the convention of
// OpenImageIO's environment() with oiio:updirection = "y":
// u = 0.5 + atan2(-x, z) / (2 pi), v = 0.5 + latitude / pi.
#include <meshtex/texture.h>

#include <cassert>
#include <cmath>
#include <numbers>

namespace meshtex::texture {

Vec2 equirect_uv(Vec3 r) {
    assert(std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.z));
    assert(r.x != 0 || r.y != 0 || r.z != 0);
    using std::numbers::pi;
    return {0.5 + std::atan2(-r.x, r.z) / (2 * pi), 0.5 + std::atan2(r.y, std::hypot(r.x, r.z)) / pi};
}

// The change of equirect_uv for a change d of r: with phi = atan2(-x, z),
// dphi = (x dz - z dx) / h^2, and with lat = atan2(y, h), h = hypot(x, z),
// dlat = (h dy - y dh) / (h^2 + y^2), dh = (x dx + z dz) / h. Near a pole u
// changes without bound; more than a full turn is clamped to one.
static Vec2 equirect_derivative(Vec3 r, Vec3 d) {
    using std::numbers::pi;
    double h2 = r.x * r.x + r.z * r.z, r2 = h2 + r.y * r.y;
    h2 = std::max(h2, 1e-24 * r2);
    double h = std::sqrt(h2);
    double du = (r.x * d.z - r.z * d.x) / h2 / (2 * pi);
    double dh = (r.x * d.x + r.z * d.z) / h;
    double dv = (h * d.y - r.y * dh) / r2 / pi;
    return {std::clamp(du, -1.0, 1.0), dv};
}

void sample_equirect(const MipMap& map, Vec3 direction, Vec3 ddir_dx, Vec3 ddir_dy, const SampleOptions& options,
                     float* out) {
    SampleOptions o = options;
    o.wrap_u = Wrap::Repeat;
    o.wrap_v = Wrap::Clamp;
    sample(map, equirect_uv(direction), equirect_derivative(direction, ddir_dx),
           equirect_derivative(direction, ddir_dy), o, out);
}

}  // namespace meshtex::texture
