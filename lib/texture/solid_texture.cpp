// A solid texture as meshtex-bake and meshtex-render --solid see it: an
// expression (built-ins are named expressions, so both forms filter alike),
// the map from mesh coordinates into the texture's domain, and a ramp.
#include <meshtex/solid.h>

#include <fmt/format.h>

#include <cmath>

namespace meshtex::texture {

namespace {

constexpr std::string_view kBuiltins[][2] = {
    {"stripes", "stripes(x)"}, {"marble", "marble(p)"},       {"wood", "wood(p)"},
    {"granite", "granite(p)"}, {"checker-3d", "checker(p)"}, {"checker", "checker(p)"},
};

SolidExpression compile(std::string_view text) {
    const std::string expression = texture_expression(text);
    try {
        return SolidExpression(expression);
    } catch (const Error& e) {
        throw Error(ExitStatus::Usage, "", fmt::format("texture::SolidTexture(texture) '{}': {}", expression, e.what()))
            .naming({"texture::SolidTexture(texture)"})
            .naming(e.parameters());
    }
}

}  // namespace

std::string texture_expression(std::string_view text) {
    for (const auto& builtin : kBuiltins)
        if (text == builtin[0]) return std::string(builtin[1]);
    return std::string(text);
}

void check_solid_texture(std::string_view texture) { compile(texture); }

SolidTexture::SolidTexture(std::string_view texture, Ramp ramp, Space space, const Box3& bounds)
    : expression_(compile(texture)), ramp_(std::move(ramp)) {
    if (space != Space::Normalised) return;
    const Vec3 size = bounds.size();
    const double longest = std::max({size.x, size.y, size.z});
    if (bounds.empty() || !std::isfinite(longest))
        throw Error(ExitStatus::InvalidInput, "", "texture::Space::Normalised needs a finite, non-empty bounding box")
            .naming({"texture::Space::Normalised"});
    origin_ = bounds.min;
    // A flat or point-like mesh keeps unit scale rather than dividing by 0.
    scale_ = longest > 0 ? 1 / longest : 1;
}

double SolidTexture::value(Vec3 p, double footprint) const {
    return expression_.evaluate((p - origin_) * scale_, footprint * scale_);
}

Vec3 SolidTexture::colour(Vec3 p, double footprint) const {
    const double v = value(p, footprint);
    return ramp_.empty() ? Vec3{v, v, v} : ramp_.at(v);
}

}  // namespace meshtex::texture
