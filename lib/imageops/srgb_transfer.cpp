// The sRGB transfer functions, exactly as IEC 61966-2-1 defines them (not
// the gamma-2.2 approximation), so that mips and filtering in linear light
// round-trip 8-bit colour.
#include <meshtex/imageops.h>

#include <algorithm>
#include <cmath>

namespace meshtex::imageops {

float srgb_to_linear(float encoded) {
    double c = std::clamp(double(encoded), 0.0, 1.0);
    return float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

float linear_to_srgb(float linear) {
    double c = std::clamp(double(linear), 0.0, 1.0);
    return float(c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055);
}

}  // namespace meshtex::imageops
