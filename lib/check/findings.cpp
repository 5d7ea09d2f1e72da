// The finding sink (findings.h) and the settings checks that decide which
// rules run.
#include "findings.h"

#include <algorithm>
#include <cassert>

namespace meshtex::check {

std::string to_string(Pointer p) {
    switch (p.kind) {
        case Pointer::File: return "";
        case Pointer::Vertex: return fmt::format("/vertices/{}", p.a);
        case Pointer::Face: return fmt::format("/faces/{}", p.a);
        case Pointer::Corner: return fmt::format("/faces/{}/corners/{}", p.a, p.b);
        case Pointer::Edge: return fmt::format("/faces/{}/edges/{}", p.a, p.b);
        case Pointer::Uv: return fmt::format("/uv/{}", p.a);
        case Pointer::Normal: return fmt::format("/normals/{}", p.a);
        case Pointer::Tangent: return fmt::format("/tangents/{}", p.a);
        case Pointer::Texel: return fmt::format("/texels/{}/{}", p.a, p.b);
    }
    return "";
}

static size_t rule_index(std::string_view code) {
    const Rule* rule = find_rule(code);
    assert(rule);
    return size_t(rule - rules().data());
}

FindingSink::FindingSink(FileReport& report, const Settings& settings)
    : report_(report), settings_(settings), enabled_(rules().size()), severity_(rules().size()) {
    for (size_t i = 0; i < rules().size(); ++i) {
        const Rule& r = rules()[i];
        enabled_[i] = !settings.ignore.count(r.code) && (settings.only.empty() || settings.only.count(r.code));
        auto o = settings.overrides.find(r.code);
        severity_[i] = o == settings.overrides.end() ? r.severity : o->second;
    }
}

int FindingSink::rule(const char* code) const { return int(rule_index(code)); }

void FindingSink::add_message(int rule, std::string message, std::string pointer, std::vector<std::string> parameters) {
    if (!enabled_[rule]) return;
    ++report_.counts[int(severity_[rule])];
    if (listing_full()) {
        report_.truncated = true;
        return;
    }
    report_.findings.push_back(
        {rules()[rule].code, severity_[rule], std::move(message), std::move(pointer), std::move(parameters)});
}

void FindingSink::finish() {
    std::stable_sort(report_.findings.begin(), report_.findings.end(),
                     [](const Finding& a, const Finding& b) { return rule_index(a.code) < rule_index(b.code); });
}

void validate_settings(const Settings& settings) {
    // Each message names the field it is about (core.h, above Error).
    auto known = [](const std::string& code, const std::string& field) {
        const std::string parameter = "check::Settings::" + field;
        if (!find_rule(code))
            throw Error(ExitStatus::Usage, "",
                        fmt::format("unknown rule {} in {} (see check::rules())", code, parameter))
                .naming({parameter, "check::rules()"});
    };
    for (const std::string& code : settings.ignore) known(code, "ignore");
    for (const std::string& code : settings.only) known(code, "only");
    for (const auto& [code, severity] : settings.overrides) known(code, "overrides");
    const Thresholds& t = settings.thresholds;
    auto require = [](bool ok, const std::string& field, const char* what) {
        const std::string parameter = "check::Thresholds::" + field;
        if (!ok) throw Error(ExitStatus::Usage, "", parameter + " " + what).naming({parameter});
    };
    require(t.resolution >= 1 && t.resolution <= 16384, "resolution", "must be in [1, 16384]");
    require(t.tiny_component >= 0 && t.tiny_component < 1, "tiny_component", "must be in [0, 1)");
    require(t.max_stretch >= 1, "max_stretch", "must be at least 1");
    require(t.density_min >= 0 && t.density_max >= t.density_min, "{density_min,density_max}",
            "needs 0 <= MIN <= MAX");
    require(t.max_density_ratio >= 1, "max_density_ratio", "must be at least 1");
    require(t.vector_tolerance > 0 && t.vector_tolerance < 1, "vector_tolerance", "must be in (0, 1)");
    require(t.orthogonality > 0 && t.orthogonality < 1, "orthogonality", "must be in (0, 1)");
    require(t.max_image_size >= 1, "max_image_size", "must be positive");
    require(t.normal_map_tolerance > 0 && t.normal_map_tolerance < 1, "normal_map_tolerance", "must be in (0, 1)");
    require(t.padding >= 0 && t.padding <= 64, "padding", "must be in [0, 64]");
}

std::vector<const Rule*> active_rules(const std::string& kind, const Settings& settings) {
    std::vector<const Rule*> out;
    for (const Rule& r : rules()) {
        const bool image = r.subject == Subject::Image;
        if (image != (kind == "image")) continue;
        if (settings.ignore.count(r.code) || (!settings.only.empty() && !settings.only.count(r.code))) continue;
        const std::string_view code = r.code;
        if (code == "MESH_BOUNDARY_EDGE" && !settings.thresholds.closed) continue;
        if (code == "UV_OUT_OF_RANGE" && settings.thresholds.allow_tiling) continue;
        if (code == "UV_TEXEL_DENSITY_RANGE" && settings.thresholds.density_max == 0) continue;
        out.push_back(&r);
    }
    return out;
}

}  // namespace meshtex::check
