// The JSON report of meshtex-check, shaped like the Khronos glTF-Validator's
// (schemas/check-report.schema.json): per file an "issues" object with counts
// per severity, a truncated flag and the messages, plus an "info" summary.
#include <meshtex/check.h>

#include <nlohmann/json.hpp>

namespace meshtex::check {

using json = nlohmann::ordered_json;

// The validator's names for the counts per severity.
static void add_counts(json& object, const SeverityCounts& counts) {
    object["numErrors"] = counts[Severity::Error];
    object["numWarnings"] = counts[Severity::Warning];
    object["numInfos"] = counts[Severity::Info];
    object["numHints"] = counts[Severity::Hint];
}

std::string json_report(const std::vector<FileReport>& files, const Settings& settings, const std::string& tool) {
    json document;
    document["generator"] = tool;
    document["failOn"] = std::string(name(settings.fail_on));
    json list = json::array();
    for (const FileReport& r : files) {
        json file;
        file["uri"] = r.file;
        file["kind"] = r.kind;
        json issues;
        add_counts(issues, r.counts);
        issues["truncated"] = r.truncated;
        json messages = json::array();
        for (const Finding& f : r.findings)
            messages.push_back({{"code", f.code}, {"message", f.message}, {"severity", int(f.severity)},
                                {"pointer", f.pointer}});
        issues["messages"] = std::move(messages);
        file["issues"] = std::move(issues);
        json info = json::object();
        for (const auto& [key, value] : r.info) info[key] = value;
        file["info"] = std::move(info);
        file["passed"] = !r.unreadable_status && !r.fails(settings.fail_on);
        list.push_back(std::move(file));
    }
    add_counts(document, total_counts(files));
    document["files"] = std::move(list);
    return document.dump(2) + "\n";
}

}  // namespace meshtex::check
