// The human report of meshtex-check: per file a summary line, then one
// indented line per listed finding, "severity CODE pointer: message".
#include <meshtex/check.h>

#include <fmt/format.h>

namespace meshtex::check {

static std::string summary(const FileReport& r) {
    std::string out;
    for (Severity s : kSeverities) {
        const size_t n = r.count(s);
        if (!n) continue;
        if (!out.empty()) out += ", ";
        out += fmt::format("{} {}{}", n, name(s), n == 1 ? "" : "s");
    }
    return out.empty() ? "ok" : out;
}

std::string text_report(const std::vector<FileReport>& files, const Settings&) {
    std::string out;
    for (const FileReport& r : files) {
        out += fmt::format("{}: {}\n", r.file, summary(r));
        for (const Finding& f : r.findings)
            out += fmt::format("  {} {}{}{}: {}\n", name(f.severity), f.code, f.pointer.empty() ? "" : " ",
                               f.pointer, f.message);
        if (r.truncated) {
            out += fmt::format("  ... {} more not listed (max-issues {})\n", r.counts.total() - r.findings.size(),
                               r.findings.size());
        }
    }
    return out;
}

}  // namespace meshtex::check
