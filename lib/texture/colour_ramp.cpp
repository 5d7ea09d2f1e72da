// Colour ramps for scalar solid textures: named palettes and user stops in
// sRGB hex, interpolated in linear light (so a ramp from black to white
// passes linear 0.5, not sRGB 0.5, at its middle).
#include <meshtex/imageops.h>
#include <meshtex/solid.h>
#include <meshtex/texture.h>

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace meshtex::texture {

namespace {

// Palettes after the classic shaders: marble's white stone with blue-grey
// veins (Ebert's blue_marble), wood's early and late wood, granite's greys.
constexpr std::string_view kNamedRamps[][2] = {
    {"grey", "0:000000,1:ffffff"},
    {"marble", "0:2b3645,0.35:8d99a8,0.7:e4e6ea,1:f7f7f5"},
    {"wood", "0:e2b57a,0.6:c08a4e,0.85:8a5a2e,1:6b4020"},
    {"granite", "0:1e1e20,0.3:5a5858,0.6:a09c98,1:e8e4e0"},
};

[[noreturn]] void fail(std::string_view text, const std::string& why) {
    throw Error(ExitStatus::Usage, "", fmt::format("texture::parse_ramp(text) '{}': {}", text, why))
        .naming({"texture::parse_ramp(text)"});
}

RampStop parse_stop(std::string_view ramp, std::string_view stop) {
    const size_t colon = stop.find(':');
    if (colon == std::string_view::npos) fail(ramp, fmt::format("stop '{}' is not POS:RRGGBB", stop));
    RampStop out;
    std::string_view pos = stop.substr(0, colon), hex = stop.substr(colon + 1);
    auto [end, ec] = std::from_chars(pos.data(), pos.data() + pos.size(), out.position);
    if (ec != std::errc() || end != pos.data() + pos.size() || !std::isfinite(out.position))
        fail(ramp, fmt::format("stop '{}': '{}' is not a number", stop, pos));
    if (hex.size() == 7 && hex[0] == '#') hex.remove_prefix(1);
    unsigned rgb = 0;
    auto [hex_end, hex_ec] = std::from_chars(hex.data(), hex.data() + hex.size(), rgb, 16);
    if (hex.size() != 6 || hex_ec != std::errc() || hex_end != hex.data() + hex.size())
        fail(ramp, fmt::format("stop '{}': '{}' is not an RRGGBB colour", stop, hex));
    auto channel = [&](int shift) { return double(imageops::srgb_to_linear(float((rgb >> shift) & 255) / 255.0f)); };
    out.linear = {channel(16), channel(8), channel(0)};
    return out;
}

}  // namespace

Vec3 Ramp::at(double t) const {
    if (!(t > stops.front().position)) return stops.front().linear;   // NaN too
    if (t >= stops.back().position) return stops.back().linear;
    size_t k = 1;
    while (stops[k].position <= t) ++k;
    const RampStop &a = stops[k - 1], &b = stops[k];
    const double s = (t - a.position) / (b.position - a.position);
    return a.linear + (b.linear - a.linear) * s;
}

Ramp parse_ramp(std::string_view text) {
    std::string_view spec = text;
    for (const auto& named : kNamedRamps)
        if (text == named[0]) spec = named[1];
    if (spec.empty()) fail(text, "empty; give a name (grey, marble, wood, granite) or stops POS:RRGGBB,...");
    Ramp ramp;
    while (!spec.empty()) {
        const size_t comma = spec.find(',');
        ramp.stops.push_back(parse_stop(text, spec.substr(0, comma)));
        if (ramp.stops.size() > 1 && !(ramp.stops.back().position > ramp.stops[ramp.stops.size() - 2].position))
            fail(text, "stop positions must ascend strictly");
        spec = comma == std::string_view::npos ? std::string_view{} : spec.substr(comma + 1);
    }
    return ramp;
}

}  // namespace meshtex::texture
