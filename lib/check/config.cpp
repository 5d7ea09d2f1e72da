// meshtex-check config files, JSON (nlohmann-json) or TOML (toml++). A TOML
// document is first turned into the equivalent JSON value, so one reader
// applies the keys of both, with the same errors.
#include <meshtex/check.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

namespace meshtex::check {

namespace {

using json = nlohmann::json;

json to_json(const toml::node& node) {
    if (const toml::table* table = node.as_table()) {
        json object = json::object();
        for (const auto& [key, value] : *table) object[std::string(key.str())] = to_json(value);
        return object;
    }
    if (const toml::array* array = node.as_array()) {
        json list = json::array();
        for (const toml::node& value : *array) list.push_back(to_json(value));
        return list;
    }
    if (auto v = node.value_exact<std::string>()) return *v;
    if (auto v = node.value_exact<bool>()) return *v;
    if (auto v = node.value_exact<int64_t>()) return *v;
    if (auto v = node.value_exact<double>()) return *v;
    return nullptr;   // dates and times: no key takes them
}

class ConfigReader {
public:
    ConfigReader(const std::string& name, Settings& settings) : name_(name), settings_(settings) {}

    void apply(const json& document) {
        object(document, "the document");
        for (const auto& [key, value] : document.items()) {
            if (key == "ignore") settings_.ignore = codes(value, key);
            else if (key == "only") settings_.only = codes(value, key);
            else if (key == "override") overrides(value);
            else if (key == "max-issues") settings_.max_issues = size_t(integer(value, key, 0, 1 << 30));
            else if (key == "fail-on") settings_.fail_on = severity(value, key);
            else if (key == "image-role") image_role(value);
            else if (key == "thresholds") thresholds(value);
            else fail(fmt::format("unknown key \"{}\"", key));
        }
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throw Error(ExitStatus::Usage, name_, what); }

    void object(const json& value, const std::string& key) const {
        if (!value.is_object()) fail(fmt::format("{} must be a table", key));
    }

    std::set<std::string> codes(const json& value, const std::string& key) const {
        if (!value.is_array()) fail(fmt::format("\"{}\" must be an array of rule codes", key));
        std::set<std::string> out;
        for (const json& code : value) out.insert(rule_code(code, key));
        return out;
    }

    std::string rule_code(const json& value, const std::string& key) const {
        if (!value.is_string()) fail(fmt::format("\"{}\" must hold rule codes (strings)", key));
        std::string code = value.get<std::string>();
        if (!find_rule(code)) fail(fmt::format("unknown rule {} in \"{}\" (see meshtex-check --list-rules)", code, key));
        return code;
    }

    Severity severity(const json& value, const std::string& key) const {
        std::optional<Severity> s = value.is_string() ? parse_severity(value.get<std::string>()) : std::nullopt;
        if (!s) fail(fmt::format("\"{}\" must be error, warning, info or hint", key));
        return *s;
    }

    void overrides(const json& value) {
        object(value, "\"override\"");
        for (const auto& [code, severity_name] : value.items())
            settings_.overrides[rule_code(code, "override")] = severity(severity_name, "override." + code);
    }

    void image_role(const json& value) {
        std::optional<ImageRole> role = value.is_string() ? parse_image_role(value.get<std::string>()) : std::nullopt;
        if (!role) fail("\"image-role\" must be auto, color, height, normal, data or unknown");
        settings_.image_role = *role;
    }

    double number(const json& value, const std::string& key) const {
        if (!value.is_number()) fail(fmt::format("\"thresholds.{}\" must be a number", key));
        return value.get<double>();
    }

    long long integer(const json& value, const std::string& key, long long lo, long long hi) const {
        if (!value.is_number_integer() || value.get<long long>() < lo || value.get<long long>() > hi)
            fail(fmt::format("\"{}\" must be an integer in [{}, {}]", key, lo, hi));
        return value.get<long long>();
    }

    bool boolean(const json& value, const std::string& key) const {
        if (!value.is_boolean()) fail(fmt::format("\"thresholds.{}\" must be true or false", key));
        return value.get<bool>();
    }

    void thresholds(const json& value) {
        object(value, "\"thresholds\"");
        for (const auto& [key, v] : value.items()) {
            const ThresholdSpec* spec = find_threshold(key);
            if (!spec) fail(fmt::format("unknown key \"thresholds.{}\"", key));
            std::visit([&](auto member) { set(*spec, member, v); }, spec->member);
        }
    }

    void set(const ThresholdSpec& spec, bool Thresholds::*member, const json& v) {
        settings_.thresholds.*member = boolean(v, spec.key);
    }
    void set(const ThresholdSpec& spec, int Thresholds::*member, const json& v) {
        settings_.thresholds.*member = int(integer(v, fmt::format("thresholds.{}", spec.key), (long long)spec.allowed.lo,
                                                   (long long)spec.allowed.hi));
    }
    void set(const ThresholdSpec& spec, double Thresholds::*member, const json& v) {
        settings_.thresholds.*member = number(v, spec.key);
    }
    void set(const ThresholdSpec& spec, ThresholdInterval member, const json& v) {
        if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
            fail(fmt::format("\"thresholds.{}\" must be [MIN, MAX]", spec.key));
        settings_.thresholds.*member.min = v[0].get<double>();
        settings_.thresholds.*member.max = v[1].get<double>();
    }

    const std::string& name_;
    Settings& settings_;
};

bool is_toml(const std::string& name) {
    const size_t dot = name.rfind('.');
    return dot != std::string::npos && name.substr(dot) == ".toml";
}

}  // namespace

void read_config(std::string_view text, const std::string& name, Settings& settings) {
    json document;
    if (is_toml(name)) {
        try {
            document = to_json(toml::parse(text, name));
        } catch (const toml::parse_error& e) {
            const auto& at = e.source().begin;
            throw Error(ExitStatus::InvalidInput, name, std::string(e.description()),
                        fmt::format("line {}, column {}", at.line, at.column));
        }
    } else {
        try {
            document = json::parse(text);
        } catch (const json::parse_error& e) {
            throw Error(ExitStatus::InvalidInput, name, "not valid JSON", fmt::format("byte {}", e.byte));
        }
    }
    ConfigReader(name, settings).apply(document);
    try {
        validate_settings(settings);
    } catch (const Error& e) {
        throw Error(ExitStatus::Usage, name, e.what()).naming(e.parameters());
    }
}

}  // namespace meshtex::check
