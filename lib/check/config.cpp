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
        std::optional<Severity> s = value.is_string() ? severity_from_name(value.get<std::string>()) : std::nullopt;
        if (!s) fail(fmt::format("\"{}\" must be error, warning, info or hint", key));
        return *s;
    }

    void overrides(const json& value) {
        object(value, "\"override\"");
        for (const auto& [code, severity_name] : value.items())
            settings_.overrides[rule_code(code, "override")] = severity(severity_name, "override." + code);
    }

    void image_role(const json& value) {
        std::optional<ImageRole> role = value.is_string() ? image_role_from_name(value.get<std::string>()) : std::nullopt;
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
        Thresholds& t = settings_.thresholds;
        for (const auto& [key, v] : value.items()) {
            if (key == "closed") t.closed = boolean(v, key);
            else if (key == "allow-tiling") t.allow_tiling = boolean(v, key);
            else if (key == "tiny-component") t.tiny_component = number(v, key);
            else if (key == "resolution") t.resolution = int(integer(v, "thresholds.resolution", 1, 16384));
            else if (key == "max-stretch") t.max_stretch = number(v, key);
            else if (key == "texel-density") texel_density(v);
            else if (key == "max-density-ratio") t.max_density_ratio = number(v, key);
            else if (key == "vector-tolerance") t.vector_tolerance = number(v, key);
            else if (key == "orthogonality") t.orthogonality = number(v, key);
            else if (key == "max-image-size") t.max_image_size = int(integer(v, "thresholds.max-image-size", 1, 1 << 20));
            else if (key == "normal-map-tolerance") t.normal_map_tolerance = number(v, key);
            else if (key == "padding") t.padding = int(integer(v, "thresholds.padding", 0, 64));
            else fail(fmt::format("unknown key \"thresholds.{}\"", key));
        }
    }

    void texel_density(const json& v) {
        if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
            fail("\"thresholds.texel-density\" must be [MIN, MAX]");
        settings_.thresholds.density_min = v[0].get<double>();
        settings_.thresholds.density_max = v[1].get<double>();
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
