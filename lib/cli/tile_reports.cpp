// The whole image's report from its tiles' reports: stage times summed,
// every other figure by the merge rule its tiles declare (tiles.h).
#include <meshtex/tiles.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace meshtex::tiles {

namespace {

using Json = nlohmann::ordered_json;

struct Parsed {
    const std::string& name;
    Json flat;         // pointer -> value, the report's leaves
    double texels;     // /tile/texels
};

bool is_stage_time(const std::string& pointer) {
    if (pointer.rfind("/stages/", 0) != 0) return false;
    return pointer.ends_with("/wall_seconds") || pointer.ends_with("/cpu_seconds");
}

// "/outputs/3" -> "/outputs": the arrays merged as lists.
std::string list_of(const std::string& pointer) {
    for (const std::string list : {"/outputs", "/warnings", "/inputs"})
        if (pointer == list || pointer.rfind(list + "/", 0) == 0) return list;
    return "";
}

double number(const Parsed& p, const std::string& pointer) {
    const auto it = p.flat.find(pointer);
    if (it == p.flat.end() || !it->is_number())
        throw Error(ExitStatus::InvalidInput, p.name, fmt::format("report has no number at {}", pointer));
    return it->get<double>();
}

// One merged number by `rule` ("sum", "max", "min", "mean[:WEIGHT]",
// "rms[:WEIGHT]", WEIGHT a pointer, default /tile/texels).
Json merge_number(const std::vector<Parsed>& tiles, const std::string& pointer, const std::string& rule) {
    const size_t colon = rule.find(':');
    const std::string kind = rule.substr(0, colon);
    const std::string weight = colon == std::string::npos ? "/tile/texels" : rule.substr(colon + 1);
    bool integer = true, unmeasured = false;
    for (const Parsed& t : tiles) {
        const auto it = t.flat.find(pointer);
        if (it != t.flat.end() && it->is_null()) unmeasured = true;
        else integer = std::isfinite(number(t, pointer)) && integer && t.flat[pointer].is_number_integer();
    }
    if (unmeasured) return nullptr;   // not measurable in a tile: not in the whole either
    if (kind == "sum") {
        double sum = 0;
        long long count = 0;
        for (const Parsed& t : tiles) sum += number(t, pointer), count += integer ? t.flat[pointer].get<long long>() : 0;
        return integer ? Json(count) : Json(sum);
    }
    if (kind == "max" || kind == "min") {
        Json best = tiles[0].flat[pointer];
        for (const Parsed& t : tiles) {
            const double v = number(t, pointer), b = best.get<double>();
            if (kind == "max" ? v > b : v < b) best = t.flat[pointer];
        }
        return best;
    }
    if (kind == "mean" || kind == "rms") {
        // Sums in double, in tile order: the same tiles give the same bytes.
        double total = 0, sum = 0;
        for (const Parsed& t : tiles) {
            const double w = number(t, weight), v = number(t, pointer);
            total += w;
            sum += kind == "mean" ? w * v : w * v * v;
        }
        if (total <= 0) return 0.0;
        return kind == "mean" ? sum / total : std::sqrt(sum / total);
    }
    throw Error(ExitStatus::InvalidInput, tiles[0].name, fmt::format("unknown merge rule '{}' for {}", rule, pointer));
}

// Writes the merged document's leaves into `out` under `prefix`, arrays of
// strings or numbers whole.
void emit(const Json& value, const std::string& pointer, cli::JsonObject& out) {
    if (value.is_object()) {
        for (const auto& [k, v] : value.items()) {
            std::string escaped;
            for (char c : k) escaped += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
            emit(v, pointer + "/" + escaped, out);
        }
    } else if (value.is_array()) {
        const bool strings = std::all_of(value.begin(), value.end(), [](const Json& e) { return e.is_string(); });
        if (strings) {
            out.set(pointer, value.get<std::vector<std::string>>());
        } else {
            std::vector<double> numbers;
            for (const Json& e : value) numbers.push_back(e.is_number() ? e.get<double>() : NAN);
            out.set(pointer, numbers);
        }
    } else if (value.is_boolean()) {
        out.set(pointer, value.get<bool>());
    } else if (value.is_number_integer()) {
        out.set(pointer, value.get<long long>());
    } else if (value.is_number()) {
        out.set(pointer, value.get<double>());
    } else if (value.is_string()) {
        out.set(pointer, value.get<std::string>());
    } else {
        out.set(pointer, NAN);   // null: written as null
    }
}

}  // namespace

void merge_reports(std::span<const std::string> texts, std::span<const std::string> names, cli::JsonObject& out,
                   const std::string& prefix) {
    if (texts.empty()) return;
    std::vector<Parsed> tiles;
    for (size_t i = 0; i < texts.size(); ++i) {
        const Json doc = Json::parse(texts[i], nullptr, false);
        if (doc.is_discarded() || !doc.is_object())
            throw Error(ExitStatus::InvalidInput, names[i], "not a JSON report");
        if (!doc.contains("tile") || !doc["tile"].contains("texels"))
            throw Error(ExitStatus::InvalidInput, names[i], "not the report of a tile: no /tile/texels");
        tiles.push_back({names[i], doc.flatten(), doc["tile"]["texels"].get<double>()});
    }
    Json rules = Json::object();   // pointer -> rule, from the first tile
    for (const auto& [pointer, rule] : tiles[0].flat.items())
        if (pointer.rfind("/tile/merge/", 0) == 0) rules[Json::json_pointer(pointer).back()] = rule;

    Json merged = Json::object();   // flat
    std::vector<std::string> pointers;
    for (const Parsed& t : tiles)
        for (const auto& [pointer, value] : t.flat.items())
            if (!merged.contains(pointer)) merged[pointer] = nullptr, pointers.push_back(pointer);
    merged = Json::object();
    Json lists = Json::object();
    for (const std::string& pointer : pointers) {
        if (pointer.rfind("/tile/", 0) == 0) continue;
        if (const std::string list = list_of(pointer); !list.empty()) {
            if (lists.contains(list)) continue;
            lists[list] = Json::array();
            for (const Parsed& t : tiles)
                for (const auto& [p, v] : t.flat.items())
                    if (list_of(p) == list && !v.is_null()) lists[list].push_back(v);   // [] flattens to null
            continue;
        }
        if (is_stage_time(pointer)) {
            double sum = 0;
            for (const Parsed& t : tiles)
                if (t.flat.contains(pointer)) sum += number(t, pointer);
            merged[pointer] = sum;
        } else if (pointer == "/threads" || pointer == "/exit_status") {
            merged[pointer] = merge_number(tiles, pointer, "max");
        } else if (rules.contains(pointer)) {
            merged[pointer] = merge_number(tiles, pointer, rules[pointer].get<std::string>());
        } else {
            for (const Parsed& t : tiles)
                if (!t.flat.contains(pointer) || t.flat[pointer] != tiles[0].flat[pointer])
                    throw Error(ExitStatus::InvalidInput, t.name,
                                fmt::format("{} is {} here but {} in {}: not tiles of one run", pointer,
                                            t.flat.contains(pointer) ? t.flat[pointer].dump() : "absent",
                                            tiles[0].flat.contains(pointer) ? tiles[0].flat[pointer].dump() : "absent",
                                            tiles[0].name));
            merged[pointer] = tiles[0].flat[pointer];
        }
    }
    // The inputs are the same files in every tile: kept once.
    if (lists.contains("/inputs")) {
        Json unique = Json::array();
        for (const Json& v : lists["/inputs"])
            if (std::find(unique.begin(), unique.end(), v) == unique.end()) unique.push_back(v);
        lists["/inputs"] = unique;
    }
    double texels = 0;
    for (const Parsed& t : tiles) {
        texels += t.texels;
        if (t.flat.value("/tile/digest", Json()) != tiles[0].flat.value("/tile/digest", Json()))
            throw Error(ExitStatus::InvalidInput, t.name,
                        fmt::format("report of a tile of another run (digest {}, {} in {})",
                                    t.flat.value("/tile/digest", Json()).dump(),
                                    tiles[0].flat.value("/tile/digest", Json()).dump(), tiles[0].name));
    }
    const double full = number(tiles[0], "/tile/full_width") * number(tiles[0], "/tile/full_height");
    if (texels != full)
        throw Error(ExitStatus::InvalidInput, "",
                    fmt::format("the tile reports cover {} of the image's {} texels: one report per tile",
                                (long long)texels, (long long)full));
    Json doc = merged.unflatten();
    for (const auto& [list, values] : lists.items()) doc[Json::json_pointer(list)] = values;
    doc["tile"] = {{"tiles", tiles.size()},
                   {"full_width", tiles[0].flat["/tile/full_width"]},
                   {"full_height", tiles[0].flat["/tile/full_height"]},
                   {"texels", (long long)texels},
                   {"digest", tiles[0].flat["/tile/digest"]}};
    emit(doc, prefix, out);
}

}  // namespace meshtex::tiles
