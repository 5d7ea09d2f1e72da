// JsonObject: a thin, insertion-ordered wrapper over nlohmann::json so the
// public header carries no JSON library.
#include <meshtex/cli.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace meshtex::cli {

struct JsonObject::Impl {
    nlohmann::ordered_json value = nlohmann::ordered_json::object();
};

JsonObject::JsonObject() : impl_(std::make_unique<Impl>()) {}
JsonObject::~JsonObject() = default;
JsonObject::JsonObject(JsonObject&&) noexcept = default;
JsonObject& JsonObject::operator=(JsonObject&&) noexcept = default;

static nlohmann::ordered_json::json_pointer pointer_of(const std::string& path) {
    return nlohmann::ordered_json::json_pointer(path);
}

void JsonObject::set(const std::string& p, double v) {
    // JSON has no NaN or infinity; null says "not measurable" honestly.
    if (std::isfinite(v))
        impl_->value[pointer_of(p)] = v;
    else
        impl_->value[pointer_of(p)] = nullptr;
}
void JsonObject::set(const std::string& p, long long v) { impl_->value[pointer_of(p)] = v; }
void JsonObject::set(const std::string& p, bool v) { impl_->value[pointer_of(p)] = v; }
void JsonObject::set(const std::string& p, const std::string& v) { impl_->value[pointer_of(p)] = v; }
void JsonObject::set(const std::string& p, const std::vector<std::string>& v) {
    impl_->value[pointer_of(p)] = v;
}
void JsonObject::set(const std::string& p, const std::vector<double>& v) {
    auto& array = impl_->value[pointer_of(p)] = nlohmann::ordered_json::array();
    for (double x : v) array.push_back(std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json());
}

void JsonObject::append(const std::string& p, const JsonObject& object) {
    auto& slot = impl_->value[pointer_of(p)];
    if (!slot.is_array()) slot = nlohmann::ordered_json::array();
    slot.push_back(object.impl_->value);
}

std::string JsonObject::dump() const { return impl_->value.dump(2) + "\n"; }

// Appends "key value" for every scalar leaf below `value`, keys joined by dots.
static void append_leaves(const nlohmann::ordered_json& value, const std::string& key, std::string& line) {
    auto add = [&](const std::string& text) {
        if (!line.empty()) line += ", ";
        line += key;
        line += ' ';
        line += text;
    };
    if (value.is_object()) {
        for (const auto& [k, v] : value.items()) append_leaves(v, key.empty() ? k : key + "." + k, line);
    } else if (value.is_array()) {
        std::string items;
        for (const auto& item : value) {
            if (!item.is_number()) return;   // lists of names or objects are for the report file
            if (!items.empty()) items += ',';
            items += item.is_number_float() ? fmt::format("{:.6g}", item.get<double>()) : item.dump();
        }
        add(items);
    } else if (value.is_string()) {
        add(value.get<std::string>());
    } else if (value.is_number_float()) {
        add(fmt::format("{:.6g}", value.get<double>()));
    } else {
        add(value.dump());
    }
}

std::vector<std::string> JsonObject::summary_lines() const {
    std::vector<std::string> lines;
    for (const auto& [name, member] : impl_->value.items()) {
        if (!member.is_object()) continue;
        std::string line;
        append_leaves(member, "", line);
        if (!line.empty()) lines.push_back(name + ": " + line);
    }
    return lines;
}

}  // namespace meshtex::cli
