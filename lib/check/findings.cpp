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
        case Pointer::MaterialNormal: return fmt::format("/materials/{}/normalTexture", p.a);
    }
    return "";
}

static size_t rule_index(std::string_view code) {
    const Rule* rule = find_rule(code);
    assert(rule);
    return size_t(rule - rules().data());
}

FindingSink::FindingSink(FileReport& report, const Settings& settings)
    : report_(report), settings_(settings), enabled_(rules().size()), severity_(rules().size()),
      by_rule_(rules().size()) {
    for (size_t i = 0; i < rules().size(); ++i) {
        const Rule& r = rules()[i];
        enabled_[i] = !settings.ignore.count(r.code) && (settings.only.empty() || settings.only.count(r.code));
        auto o = settings.overrides.find(r.code);
        severity_[i] = o == settings.overrides.end() ? r.severity : o->second;
    }
}

FindingSink::~FindingSink() {
    // Several sinks may fill one report (the mesh rules, then the glTF rules).
    std::vector<CodeCount>& counts = report_.code_counts;
    for (size_t i = 0; i < by_rule_.size(); ++i) {
        if (!by_rule_[i]) continue;
        auto it = std::find_if(counts.begin(), counts.end(), [&](const CodeCount& c) { return c.code == rules()[i].code; });
        if (it == counts.end()) counts.push_back({rules()[i].code, severity_[i], by_rule_[i]});
        else it->count += by_rule_[i];
    }
    std::stable_sort(counts.begin(), counts.end(),
                     [](const CodeCount& a, const CodeCount& b) { return rule_index(a.code) < rule_index(b.code); });
}

int FindingSink::rule(const char* code) const { return int(rule_index(code)); }

void FindingSink::add_message(int rule, std::string message, std::string pointer, std::vector<std::string> parameters) {
    if (!enabled_[rule]) return;
    ++report_.counts[severity_[rule]];
    ++by_rule_[rule];
    if (listing_full()) {
        report_.truncated = true;
        return;
    }
    report_.findings.push_back(
        {rules()[rule].code, severity_[rule], std::move(message), std::move(pointer), std::move(parameters)});
}

void FindingSink::merge(FileReport&& part) {
    report_.counts += part.counts;
    for (const CodeCount& c : part.code_counts) by_rule_[rule_index(c.code)] += c.count;
    for (Finding& finding : part.findings) {
        if (listing_full()) {
            report_.truncated = true;
            break;
        }
        report_.findings.push_back(std::move(finding));
    }
    report_.truncated = report_.truncated || part.truncated;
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
    validate_thresholds(settings.thresholds);
}

std::vector<const Rule*> active_rules(const std::string& kind, const Settings& settings, bool gltf) {
    std::vector<const Rule*> out;
    for (const Rule& r : rules()) {
        const bool image = r.subject == Subject::Image;
        if (image != (kind == "image")) continue;
        if (r.subject == Subject::Gltf && !gltf) continue;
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
