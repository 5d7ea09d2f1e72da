// meshtex-check: validates meshes and images for CI against the rules of the
// check module, and reports as text, glTF-Validator-style JSON or JUnit XML.
// Exit 0 when nothing fails, 1 when a finding is at --fail-on or worse, 3
// (5 unsupported) when an input could not be read at all.
#include <meshtex/check.h>
#include <meshtex/cli.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <map>

using namespace meshtex;

namespace {

// Flags that override the config file when given.
struct Overrides {
    std::vector<std::string> ignore, only, severity;
    size_t max_issues = 1000;
    check::Severity fail_on = check::Severity::Error;
    check::ImageRole image_role = check::ImageRole::Auto;
    uint32_t uv_set = 0;
    check::Thresholds t;
    std::map<std::string, std::string> intervals;   // MIN:MAX as given, by threshold key
};

std::vector<std::string> split_codes(const std::vector<std::string>& values) {
    std::vector<std::string> codes;
    for (const std::string& value : values)
        for (size_t begin = 0; begin <= value.size();) {
            size_t end = std::min(value.find(',', begin), value.size());
            if (end > begin) codes.push_back(value.substr(begin, end - begin));
            begin = end + 1;
        }
    return codes;
}

void apply_selection_flags(const CLI::App& app, const Overrides& o, check::Settings& s) {
    auto given = [&](const char* flag) { return app.count(flag) > 0; };
    if (given("--ignore")) for (auto& c : split_codes(o.ignore)) s.ignore.insert(c);
    if (given("--only")) for (auto& c : split_codes(o.only)) s.only.insert(c);
    for (const std::string& pair : o.severity) {
        const size_t eq = pair.find('=');
        auto severity = eq == std::string::npos ? std::nullopt : check::parse_severity(std::string_view(pair).substr(eq + 1));
        if (!severity)
            throw Error(ExitStatus::Usage, "", fmt::format("--severity {}: expected CODE=error|warning|info|hint", pair));
        s.overrides[pair.substr(0, eq)] = *severity;
    }
    if (given("--max-issues")) s.max_issues = o.max_issues;
    if (given("--fail-on")) s.fail_on = o.fail_on;
    if (given("--image-role")) s.image_role = o.image_role;
    if (given("--uv-set")) s.uv_set = o.uv_set;
}

// A threshold's flag value from `o` into `t`: switches, integers and
// numbers as parsed, intervals from MIN:MAX.
void apply_threshold(const check::ThresholdSpec& spec, const Overrides& o, check::Thresholds& t) {
    std::visit(
        [&](auto member) {
            if constexpr (std::is_same_v<decltype(member), check::ThresholdInterval>) {
                const std::string& text = o.intervals.at(spec.key);
                double lo = 0, hi = 0;
                char extra;
                if (std::sscanf(text.c_str(), "%lf:%lf%c", &lo, &hi, &extra) != 2)
                    throw Error(ExitStatus::Usage, "", fmt::format("--{} {}: expected MIN:MAX", spec.key, text));
                t.*member.min = lo, t.*member.max = hi;
            } else {
                t.*member = o.t.*member;
            }
        },
        spec.member);
}

void apply_flags(const CLI::App& app, const Overrides& o, check::Settings& s) {
    apply_selection_flags(app, o, s);
    for (const check::ThresholdSpec& spec : check::threshold_specs())
        if (app.count(std::string("--") + spec.key)) apply_threshold(spec, o, s.thresholds);
}

// One flag per threshold of the check module's table, bound to `o`.
void add_threshold_flags(CLI::App& app, Overrides& o) {
    for (const check::ThresholdSpec& spec : check::threshold_specs()) {
        const std::string flag = std::string("--") + spec.key;
        std::visit(
            [&](auto member) {
                if constexpr (std::is_same_v<decltype(member), check::ThresholdInterval>)
                    app.add_option(flag, o.intervals[spec.key], spec.help);
                else if constexpr (std::is_same_v<decltype(member), bool check::Thresholds::*>)
                    app.add_flag(flag, o.t.*member, spec.help);
                else
                    app.add_option(flag, o.t.*member, spec.help)->capture_default_str();
            },
            spec.member);
    }
}

void list_rules(const std::string& format) {
    if (format == "json") {
        cli::JsonObject list;
        for (const check::Rule& r : check::rules()) {
            cli::JsonObject rule;
            rule.set("/code", r.code);
            rule.set("/severity", check::name(r.severity));
            rule.set("/message", r.message);
            rule.set("/description", r.description);
            list.append("/rules", rule);
        }
        std::fputs(list.dump().c_str(), stdout);
        return;
    }
    for (const check::Rule& r : check::rules())
        fmt::print("{:<30} {:<8} {}\n{:<39} {}\n", r.code, check::name(r.severity), r.message, "", r.description);
}

// Every flag of the command line, and what it sets.
struct Flags {
    std::vector<std::string> inputs;
    std::string config_path, format = "text", output = "-", layout_path;
    bool recursive = false, rules_only = false;
    Overrides o;
};

// --ignore .. --fail-on: which rules report, at which severity, and what fails.
void add_selection_flags(CLI::App& app, Overrides& o) {
    app.add_option("--ignore", o.ignore, "Rules not to report (codes, comma-separated or repeated)")
        ->allow_extra_args(false);
    app.add_option("--only", o.only, "Report only these rules (codes, comma-separated or repeated)")
        ->allow_extra_args(false);
    app.add_option("--severity", o.severity, "Override a rule's severity: CODE=error|warning|info|hint (repeatable)")
        ->allow_extra_args(false);
    app.add_option("--max-issues", o.max_issues, "Findings listed per file, 0 for all (counts stay complete)")
        ->capture_default_str();
    cli::add_choice(app, "--fail-on", o.fail_on, check::kSeverityNames, "Exit 1 when a finding is this severe or worse");
}

void add_flags(CLI::App& app, Flags& f) {
    app.add_option("ASSET", f.inputs, "Meshes and images to check; directories with --recursive");
    app.add_flag("--list-rules", f.rules_only, "Print every rule: code, default severity, message, description");
    app.add_option("--config", f.config_path, "Settings from a JSON or TOML (.toml) file; flags given override it");
    add_selection_flags(app, f.o);
    static const NamedValue<std::string> kFormats[] = {{"text", "text"}, {"json", "json"}, {"junit", "junit"}};
    cli::add_choice(app, "--format", f.format, kFormats, "Report format");
    app.add_option("-o,--output", f.output, "Write the report here instead of standard output");
    app.add_flag("-r,--recursive", f.recursive, "Check the mesh and image files under directories");
    app.add_option("--mesh", f.layout_path, "Images: the mesh whose UV layout they map by (IMAGE_UNPADDED)");
    cli::add_choice(app, "--image-role", f.o.image_role, check::kImageRoleNames,
                    "What the images hold (auto: from their names)");
    cli::add_uv_set_flag(app, f.o.uv_set, cli::UvSetUse::Read)
        ->description("Meshes: the UV set the UV rules check (0: the first); a mesh without it is UV_MISSING");
    add_threshold_flags(app, f.o);
}

// The config file's settings, then the flags given over them.
check::Settings settings_from(cli::Program& program, const Flags& f) {
    check::Settings settings;
    if (!f.config_path.empty()) check::read_config(program.read_file(f.config_path), f.config_path, settings);
    apply_flags(program.app(), f.o, settings);
    check::validate_settings(settings);
    return settings;
}

// The text lists five findings of a code per file, -v all of them.
std::string report_text(const std::string& format, const std::vector<check::FileReport>& reports,
                        const check::Settings& settings, cli::Verbosity verbosity) {
    if (format == "json") return check::json_report(reports, settings, cli::version_string("meshtex-check"));
    if (format == "junit") return check::junit_report(reports, settings);
    return check::text_report(reports, settings, verbosity >= cli::Verbosity::Verbose ? 0 : 5);
}

void add_counts(cli::JsonObject& report, const std::vector<check::FileReport>& reports) {
    const check::SeverityCounts total = check::total_counts(reports);
    report.set("/counts/files", reports.size());
    for (check::Severity s : check::kSeverities)
        report.set(fmt::format("/counts/{}s", check::name(s)), total[s]);
}

// The settings' errors name them as the flags and the config keys both
// spell them (without dashes), as they always have.
void bind_setting_names(cli::Program& program) {
    program.bind_parameters({{"check::rules()", "--list-rules"},
                             {"check::Settings::ignore", "ignore"},
                             {"check::Settings::only", "only"},
                             {"check::Settings::overrides", "override"}});
    for (const check::ThresholdSpec& spec : check::threshold_specs()) {
        const std::string parameter = check::threshold_parameter(spec);
        program.bind_parameters({{parameter, spec.key}});
    }
}

}  // namespace

int main(int argc, char** argv) {
    cli::enable_huge_pages(argv);
    cli::Program program("meshtex-check", "Validate meshes and images for CI: rules with codes and severities.");
    Flags f;
    add_flags(program.app(), f);
    bind_setting_names(program);
    return program.run(argc, argv, [&]() -> int {
        if (f.rules_only) {
            list_rules(f.format);
            return 0;
        }
        if (f.inputs.empty()) throw Error(ExitStatus::Usage, "", "no ASSET given (see --help)");
        const check::Settings settings = settings_from(program, f);
        std::optional<Mesh> layout;
        if (!f.layout_path.empty()) layout = program.read_mesh(f.layout_path);
        const std::vector<std::string> files = check::expand_assets(f.inputs, f.recursive);
        std::vector<check::FileReport> reports;
        {
            cli::Stage stage(program, "check");
            cli::Progress progress(program, "check");
            reports = check::check_files(files, settings, layout ? &*layout : nullptr,
                                         [&](const std::string& path) { return program.read_file(path); },
                                         progress.sink());
        }
        program.write_file(f.output, report_text(f.format, reports, settings, program.verbosity()));
        add_counts(program.report(), reports);
        return check::exit_status(reports, settings);
    });
}
