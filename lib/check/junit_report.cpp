// The JUnit XML report of meshtex-check, the format CI systems (GitLab,
// Jenkins, GitHub's test reporters) display natively: one testsuite per
// file, one testcase per rule that ran on it. A rule with findings at the
// --fail-on severity or worse is a failure; milder findings are listed in
// the testcase's system-out. An unreadable file is a testcase with an error.
#include <meshtex/check.h>

#include <fmt/format.h>

#include <map>

namespace meshtex::check {

static std::string escape(std::string_view text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default:
                // XML 1.0 admits no other control characters.
                if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') out += ' ';
                else out += c;
        }
    }
    return out;
}

static std::string testcase(const FileReport& r, const Rule& rule, const std::vector<const Finding*>& findings,
                            Severity fail_on) {
    std::string body, failing;
    for (const Finding* f : findings) {
        std::string line = fmt::format("{} {} {}: {}\n", name(f->severity), f->code, f->pointer, f->message);
        (int(f->severity) <= int(fail_on) ? failing : body) += line;
    }
    std::string out = fmt::format("    <testcase classname=\"{}\" name=\"{}\">\n", escape(r.file), rule.code);
    if (!failing.empty())
        out += fmt::format("      <failure type=\"{}\" message=\"{}\">{}</failure>\n", rule.code,
                           escape(findings.front()->message), escape(failing));
    if (!body.empty()) out += fmt::format("      <system-out>{}</system-out>\n", escape(body));
    return out + "    </testcase>\n";
}

std::string junit_report(const std::vector<FileReport>& files, const Settings& settings) {
    std::string suites;
    size_t all_tests = 0, all_failures = 0, all_errors = 0;
    for (const FileReport& r : files) {
        std::map<std::string, std::vector<const Finding*>> by_code;
        for (const Finding& f : r.findings) by_code[f.code].push_back(&f);
        std::string cases;
        size_t tests = 0, failures = 0, errors = 0;
        if (r.unreadable_status) {
            const Finding& f = r.findings.front();
            cases = fmt::format("    <testcase classname=\"{}\" name=\"{}\">\n      <error type=\"{}\" message=\"{}\"/>\n"
                                "    </testcase>\n",
                                escape(r.file), f.code, f.code, escape(f.message));
            tests = errors = 1;
        }
        // The glTF rules run on a document the mesh reader refused, too.
        for (const Rule* rule : active_rules(r.kind, settings, r.gltf)) {
            if (r.unreadable_status && rule->subject != Subject::Gltf) continue;
            auto found = by_code.find(rule->code);
            static const std::vector<const Finding*> none;
            const auto& findings = found == by_code.end() ? none : found->second;
            ++tests;
            for (const Finding* f : findings)
                if (int(f->severity) <= int(settings.fail_on)) {
                    ++failures;
                    break;
                }
            cases += testcase(r, *rule, findings, settings.fail_on);
        }
        suites += fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"0\">\n{}"
                              "  </testsuite>\n",
                              escape(r.file), tests, failures, errors, cases);
        all_tests += tests, all_failures += failures, all_errors += errors;
    }
    return fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"meshtex-check\" tests=\"{}\" "
                       "failures=\"{}\" errors=\"{}\">\n{}</testsuites>\n",
                       all_tests, all_failures, all_errors, suites);
}

}  // namespace meshtex::check
