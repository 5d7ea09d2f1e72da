// The closed-form models of the preview's shading: the shininess map's
// exponent, Snell's refraction and the dielectric Fresnel reflectance.
#include <meshtex/render.h>

#include <algorithm>
#include <cmath>

namespace meshtex::render {

double map_shininess(double t) { return 2 * std::pow(kMaxShininess / 2, std::clamp(t, 0.0, 1.0)); }

double dielectric_fresnel(double cos_incidence, double ior) {
    const double cos_i = std::clamp(cos_incidence, 0.0, 1.0);
    const double sin_t2 = (1 - cos_i * cos_i) / (ior * ior);
    if (sin_t2 >= 1) return 1;   // total internal reflection
    const double cos_t = std::sqrt(1 - sin_t2);
    const double rs = (cos_i - ior * cos_t) / (cos_i + ior * cos_t);
    const double rp = (ior * cos_i - cos_t) / (ior * cos_i + cos_t);
    return 0.5 * (rs * rs + rp * rp);
}

std::optional<Vec3> refract_direction(Vec3 incident, Vec3 normal, double ior) {
    const double eta = 1 / ior, cos_i = std::clamp(-dot(incident, normal), 0.0, 1.0);
    const double sin_t2 = eta * eta * (1 - cos_i * cos_i);
    if (sin_t2 >= 1) return std::nullopt;
    const Vec3 t = incident * eta + normal * (eta * cos_i - std::sqrt(1 - sin_t2));
    return t * (1 / length(t));
}

}  // namespace meshtex::render
