// The JSON report of meshtex-check, shaped like the Khronos glTF-Validator's
// (schemas/check-report.schema.json): per file an "issues" object with counts
// per severity, a truncated flag and the messages, plus an "info" summary.
#include <meshtex/check.h>

#include <nlohmann/json.hpp>

namespace meshtex::check {

std::string json_report(const std::vector<FileReport>& files, const Settings& settings, const std::string& tool) {
    using json = nlohmann::ordered_json;
    json document;
    document["generator"] = tool;
    document["failOn"] = severity_name(settings.fail_on);
    size_t totals[4] = {0, 0, 0, 0};
    json list = json::array();
    for (const FileReport& r : files) {
        json file;
        file["uri"] = r.file;
        file["kind"] = r.kind;
        json issues;
        issues["numErrors"] = r.counts[0];
        issues["numWarnings"] = r.counts[1];
        issues["numInfos"] = r.counts[2];
        issues["numHints"] = r.counts[3];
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
        for (int s = 0; s < 4; ++s) totals[s] += r.counts[s];
    }
    document["numErrors"] = totals[0];
    document["numWarnings"] = totals[1];
    document["numInfos"] = totals[2];
    document["numHints"] = totals[3];
    document["files"] = std::move(list);
    return document.dump(2) + "\n";
}

}  // namespace meshtex::check
