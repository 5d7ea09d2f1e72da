// The thresholds table of meshtex-check: each threshold's key, member,
// allowed values and help text, written once for the config reader, the
// settings check and the program's flags. The defaults are the members'
// initial values in Thresholds (check.h).
#include <meshtex/check.h>

#include <fmt/format.h>

#include <cmath>

namespace meshtex::check {

namespace {

using T = Thresholds;

const ThresholdSpec kThresholds[] = {
    {"closed", "closed", &T::closed, {}, "Meshes should be closed: report boundary edges (MESH_BOUNDARY_EDGE)"},
    {"allow-tiling", "allow_tiling", &T::allow_tiling, {}, "UVs outside [0, 1] are meant to repeat (no UV_OUT_OF_RANGE)"},
    {"tiny-component", "tiny_component", &T::tiny_component, {0, 1, false, true}, "MESH_TINY_COMPONENT below this fraction of the area"},
    {"resolution", "resolution", &T::resolution, {1, 16384}, "Texture size for UV_OVERLAP and texel densities"},
    {"max-stretch", "max_stretch", &T::max_stretch, {1}, "UV_STRETCH above this per-face L2 stretch"},
    {"texel-density", "{density_min,density_max}", ThresholdInterval{&T::density_min, &T::density_max}, {0},
     "UV_TEXEL_DENSITY_RANGE: MIN:MAX texels per unit at --resolution"},
    {"max-density-ratio", "max_density_ratio", &T::max_density_ratio, {1}, "UV_TEXEL_DENSITY_VARIATION beyond this factor"},
    {"vector-tolerance", "vector_tolerance", &T::vector_tolerance, {0, 1, true, true}, "NORMAL_NOT_UNIT, TANGENT_NOT_UNIT: allowed | |v| - 1 |"},
    {"orthogonality", "orthogonality", &T::orthogonality, {0, 1, true, true}, "TANGENT_NOT_ORTHOGONAL above this |cos|"},
    {"tangent-angle", "tangent_angle", &T::tangent_angle, {0, 180, true, false}, "TANGENT_NOT_MIKKTSPACE beyond this angle in degrees"},
    {"max-image-size", "max_image_size", &T::max_image_size, {1, 1 << 20}, "IMAGE_TOO_LARGE above this width or height"},
    {"normal-map-tolerance", "normal_map_tolerance", &T::normal_map_tolerance, {0, 1, true, true}, "IMAGE_NORMAL_NOT_UNIT: allowed | |n| - 1 |"},
    {"green-correlation", "green_correlation", &T::green_correlation, {0, 1, true, false}, "NORMAL_MAP_GREEN_FLIPPED at this curl correlation towards green down"},
    {"padding", "padding", &T::padding, {0, 64}, "IMAGE_UNPADDED: gutter texels that must be filled"},
};

// Bounds are whole numbers: written as integers ("16384", not "16384.0").
std::string bound(double value) {
    return value == std::floor(value) ? fmt::format("{}", (long long)value) : fmt::format("{}", value);
}

void check_value(const ThresholdSpec& spec, double value) {
    if (!spec.allowed.contains(value))
        throw Error(ExitStatus::Usage, "", fmt::format("{} must be {}", threshold_parameter(spec), spec.allowed.text()))
            .naming({threshold_parameter(spec)});
}

void check_threshold(const ThresholdSpec&, bool T::*, const Thresholds&) {}
void check_threshold(const ThresholdSpec& spec, int T::*member, const Thresholds& t) { check_value(spec, t.*member); }
void check_threshold(const ThresholdSpec& spec, double T::*member, const Thresholds& t) {
    check_value(spec, t.*member);
}
void check_threshold(const ThresholdSpec& spec, ThresholdInterval member, const Thresholds& t) {
    const double min = t.*member.min, max = t.*member.max;
    if (!spec.allowed.contains(min) || !spec.allowed.contains(max) || !(min <= max))
        throw Error(ExitStatus::Usage, "",
                    fmt::format("{} needs {} <= MIN <= MAX", threshold_parameter(spec), bound(spec.allowed.lo)))
            .naming({threshold_parameter(spec)});
}

}  // namespace

bool ThresholdRange::contains(double value) const {
    return (lo_open ? value > lo : value >= lo) && (hi_open ? value < hi : value <= hi);
}

std::string ThresholdRange::text() const {
    if (std::isinf(hi))
        return lo_open ? (lo == 0 ? "positive" : "greater than " + bound(lo)) : "at least " + bound(lo);
    return fmt::format("in {}{}, {}{}", lo_open ? '(' : '[', bound(lo), bound(hi), hi_open ? ')' : ']');
}

std::span<const ThresholdSpec> threshold_specs() { return kThresholds; }

std::string threshold_parameter(const ThresholdSpec& spec) { return std::string("check::Thresholds::") + spec.field; }

const ThresholdSpec* find_threshold(std::string_view key) {
    for (const ThresholdSpec& spec : kThresholds)
        if (key == spec.key) return &spec;
    return nullptr;
}

void validate_thresholds(const Thresholds& t) {
    for (const ThresholdSpec& spec : kThresholds)
        std::visit([&](auto member) { check_threshold(spec, member, t); }, spec.member);
}

}  // namespace meshtex::check
