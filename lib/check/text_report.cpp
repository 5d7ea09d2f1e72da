// The human report of meshtex-check: per file a summary line, then one
// indented line per listed finding, "severity CODE pointer: message", a few
// of each code and a count of the rest (a mesh with 400 open edges is one
// problem, not 400 lines), and at the end the findings of every file by
// code and severity.
#include <meshtex/check.h>

#include <fmt/format.h>

#include <algorithm>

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

static size_t total_of(const FileReport& r, const std::string& code) {
    for (const CodeCount& c : r.code_counts)
        if (c.code == code) return c.count;
    return 0;
}

// The listed findings, sorted by rule, `per_code` of each (0: all), each
// code's unlisted rest as one line.
static std::string findings_text(const FileReport& r, size_t per_code) {
    std::string out;
    for (size_t i = 0; i < r.findings.size();) {
        const std::string& code = r.findings[i].code;
        size_t end = i;
        while (end < r.findings.size() && r.findings[end].code == code) ++end;
        const size_t shown = per_code ? std::min(end - i, per_code) : end - i;
        for (size_t k = i; k < i + shown; ++k) {
            const Finding& f = r.findings[k];
            out += fmt::format("  {} {}{}{}: {}\n", name(f.severity), f.code, f.pointer.empty() ? "" : " ", f.pointer,
                               f.message);
        }
        const size_t total = std::max(total_of(r, code), end - i);
        if (total > shown) out += fmt::format("  ... and {} more {}\n", total - shown, code);
        i = end;
    }
    // Codes whose findings all fell past max-issues.
    for (const CodeCount& c : r.code_counts)
        if (std::none_of(r.findings.begin(), r.findings.end(), [&](const Finding& f) { return f.code == c.code; }))
            out += fmt::format("  ... and {} more {} (past max-issues {})\n", c.count, c.code, r.findings.size());
    return out;
}

// "2 codes: MESH_BOUNDARY_EDGE error x6, UV_OVERLAP warning x1", over all files.
static std::string codes_summary(const std::vector<FileReport>& files) {
    std::vector<CodeCount> totals;
    for (const FileReport& r : files)
        for (const CodeCount& c : r.code_counts) {
            auto it = std::find_if(totals.begin(), totals.end(), [&](const CodeCount& t) { return t.code == c.code; });
            if (it == totals.end()) totals.push_back(c);
            else it->count += c.count;
        }
    if (totals.empty()) return "no findings\n";
    // The most severe first, then by count; ties keep rule order.
    std::stable_sort(totals.begin(), totals.end(), [](const CodeCount& a, const CodeCount& b) {
        return a.severity != b.severity ? a.severity < b.severity : a.count > b.count;
    });
    std::string out = fmt::format("{} code{}:", totals.size(), totals.size() == 1 ? "" : "s");
    for (size_t i = 0; i < totals.size(); ++i)
        out += fmt::format("{} {} {} x{}", i ? "," : "", totals[i].code, name(totals[i].severity), totals[i].count);
    return out + "\n";
}

std::string text_report(const std::vector<FileReport>& files, const Settings&, size_t per_code) {
    std::string out;
    for (const FileReport& r : files) {
        out += fmt::format("{}: {}\n", r.file, summary(r));
        out += findings_text(r, per_code);
    }
    return out + codes_summary(files);
}

}  // namespace meshtex::check
