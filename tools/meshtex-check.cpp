// meshtex-check: validates meshes and images for CI against the rules of the
// check module, and reports as text, glTF-Validator-style JSON or JUnit XML.
// Exit 0 when nothing fails, 1 when a finding is at --fail-on or worse, 3
// (5 unsupported) when an input could not be read at all.
#include "choice_flag.h"

#include <meshtex/check.h>
#include <meshtex/cli.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <mutex>

using namespace meshtex;
namespace fs = std::filesystem;

namespace {

// Flags that override the config file when given.
struct Overrides {
    std::vector<std::string> ignore, only, severity;
    size_t max_issues = 1000;
    check::Severity fail_on = check::Severity::Error;
    check::ImageRole image_role = check::ImageRole::Auto;
    std::string texel_density;
    check::Thresholds t;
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

void apply_flags(const CLI::App& app, const Overrides& o, check::Settings& s) {
    auto given = [&](const char* flag) { return app.count(flag) > 0; };
    if (given("--ignore")) for (auto& c : split_codes(o.ignore)) s.ignore.insert(c);
    if (given("--only")) for (auto& c : split_codes(o.only)) s.only.insert(c);
    for (const std::string& pair : o.severity) {
        const size_t eq = pair.find('=');
        auto severity = eq == std::string::npos ? std::nullopt : check::severity_from_name(pair.substr(eq + 1));
        if (!severity)
            throw Error(ExitStatus::Usage, "", fmt::format("--severity {}: expected CODE=error|warning|info|hint", pair));
        s.overrides[pair.substr(0, eq)] = *severity;
    }
    if (given("--max-issues")) s.max_issues = o.max_issues;
    if (given("--fail-on")) s.fail_on = o.fail_on;
    if (given("--image-role")) s.image_role = o.image_role;
    check::Thresholds& t = s.thresholds;
    if (given("--closed")) t.closed = true;
    if (given("--allow-tiling")) t.allow_tiling = true;
    if (given("--tiny-component")) t.tiny_component = o.t.tiny_component;
    if (given("--resolution")) t.resolution = o.t.resolution;
    if (given("--max-stretch")) t.max_stretch = o.t.max_stretch;
    if (given("--max-density-ratio")) t.max_density_ratio = o.t.max_density_ratio;
    if (given("--vector-tolerance")) t.vector_tolerance = o.t.vector_tolerance;
    if (given("--orthogonality")) t.orthogonality = o.t.orthogonality;
    if (given("--max-image-size")) t.max_image_size = o.t.max_image_size;
    if (given("--normal-map-tolerance")) t.normal_map_tolerance = o.t.normal_map_tolerance;
    if (given("--padding")) t.padding = o.t.padding;
    if (given("--texel-density")) {
        double lo = 0, hi = 0;
        char extra;
        if (std::sscanf(o.texel_density.c_str(), "%lf:%lf%c", &lo, &hi, &extra) != 2)
            throw Error(ExitStatus::Usage, "", fmt::format("--texel-density {}: expected MIN:MAX", o.texel_density));
        t.density_min = lo, t.density_max = hi;
    }
}

bool checkable(const fs::path& path) {
    const std::string name = path.string();
    return is_image_path(name) || mesh_format_from_path(name).has_value();
}

// The files to check, in the order given; a directory's files (with
// --recursive) in sorted order, those with a mesh or image extension only.
std::vector<std::string> expand_inputs(const std::vector<std::string>& inputs, bool recursive) {
    std::vector<std::string> files;
    for (const std::string& input : inputs) {
        std::error_code ec;
        if (input == "-" || !fs::is_directory(input, ec)) {
            files.push_back(input);
            continue;
        }
        if (!recursive) throw Error(ExitStatus::Usage, input, "is a directory (add --recursive to check its files)");
        std::vector<std::string> found;
        for (auto it = fs::recursive_directory_iterator(input, ec); !ec && it != fs::recursive_directory_iterator();
             it.increment(ec))
            if (it->is_regular_file(ec) && checkable(it->path())) found.push_back(it->path().string());
        if (ec) throw Error(ExitStatus::InvalidInput, input, fmt::format("cannot list the directory: {}", ec.message()));
        std::sort(found.begin(), found.end());
        files.insert(files.end(), found.begin(), found.end());
    }
    return files;
}

void list_rules(const std::string& format) {
    if (format == "json") {
        cli::JsonObject list;
        for (const check::Rule& r : check::rules()) {
            cli::JsonObject rule;
            rule.set("/code", r.code);
            rule.set("/severity", check::severity_name(r.severity));
            rule.set("/message", r.message);
            rule.set("/description", r.description);
            list.append("/rules", rule);
        }
        std::fputs(list.dump().c_str(), stdout);
        return;
    }
    for (const check::Rule& r : check::rules())
        std::printf("%-30s %-8s %s\n%-39s %s\n", r.code, check::severity_name(r.severity), r.message, "",
                    r.description);
}

}  // namespace

int main(int argc, char** argv) {
    cli::enable_huge_pages(argv);
    cli::Program program("meshtex-check", "Validate meshes and images for CI: rules with codes and severities.");
    CLI::App& app = program.app();
    std::vector<std::string> inputs;
    std::string config_path, format = "text", output = "-", layout_path;
    bool recursive = false, rules_only = false, closed = false, tiling = false;
    Overrides o;
    app.add_option("ASSET", inputs, "Meshes and images to check; directories with --recursive");
    app.add_flag("--list-rules", rules_only, "Print every rule: code, default severity, message, description");
    app.add_option("--config", config_path, "Settings from a JSON or TOML (.toml) file; flags given override it");
    app.add_option("--ignore", o.ignore, "Rules not to report (codes, comma-separated or repeated)")
        ->allow_extra_args(false);
    app.add_option("--only", o.only, "Report only these rules (codes, comma-separated or repeated)")
        ->allow_extra_args(false);
    app.add_option("--severity", o.severity, "Override a rule's severity: CODE=error|warning|info|hint (repeatable)")
        ->allow_extra_args(false);
    app.add_option("--max-issues", o.max_issues, "Findings listed per file, 0 for all (counts stay complete)")
        ->capture_default_str();
    add_choice(app, "--fail-on", o.fail_on,
               {{"error", check::Severity::Error}, {"warning", check::Severity::Warning},
                {"info", check::Severity::Info}, {"hint", check::Severity::Hint}},
               "Exit 1 when a finding is this severe or worse");
    add_choice(app, "--format", format, {{"text", "text"}, {"json", "json"}, {"junit", "junit"}}, "Report format");
    app.add_option("-o,--output", output, "Write the report here instead of standard output");
    app.add_flag("-r,--recursive", recursive, "Check the mesh and image files under directories");
    app.add_option("--mesh", layout_path, "Images: the mesh whose UV layout they map by (IMAGE_UNPADDED)");
    std::map<std::string, check::ImageRole> roles;
    for (auto role : {check::ImageRole::Auto, check::ImageRole::Color, check::ImageRole::Height, check::ImageRole::Normal,
                      check::ImageRole::Data, check::ImageRole::Unknown})
        roles[check::image_role_name(role)] = role;
    add_choice(app, "--image-role", o.image_role, roles, "What the images hold (auto: from their names)");
    app.add_flag("--closed", closed, "Meshes should be closed: report boundary edges (MESH_BOUNDARY_EDGE)");
    app.add_flag("--allow-tiling", tiling, "UVs outside [0, 1] are meant to repeat (no UV_OUT_OF_RANGE)");
    app.add_option("--tiny-component", o.t.tiny_component, "MESH_TINY_COMPONENT below this fraction of the area")
        ->capture_default_str();
    app.add_option("--resolution", o.t.resolution, "Texture size for UV_OVERLAP and texel densities")
        ->capture_default_str();
    app.add_option("--max-stretch", o.t.max_stretch, "UV_STRETCH above this per-face L2 stretch")
        ->capture_default_str();
    app.add_option("--texel-density", o.texel_density, "UV_TEXEL_DENSITY_RANGE: MIN:MAX texels per unit at --resolution");
    app.add_option("--max-density-ratio", o.t.max_density_ratio, "UV_TEXEL_DENSITY_VARIATION beyond this factor")
        ->capture_default_str();
    app.add_option("--vector-tolerance", o.t.vector_tolerance, "NORMAL_NOT_UNIT, TANGENT_NOT_UNIT: allowed | |v| - 1 |")
        ->capture_default_str();
    app.add_option("--orthogonality", o.t.orthogonality, "TANGENT_NOT_ORTHOGONAL above this |cos|")
        ->capture_default_str();
    app.add_option("--max-image-size", o.t.max_image_size, "IMAGE_TOO_LARGE above this width or height")
        ->capture_default_str();
    app.add_option("--normal-map-tolerance", o.t.normal_map_tolerance, "IMAGE_NORMAL_NOT_UNIT: allowed | |n| - 1 |")
        ->capture_default_str();
    app.add_option("--padding", o.t.padding, "IMAGE_UNPADDED: gutter texels that must be filled")
        ->capture_default_str();
    // validate_settings checks the flags and the config file alike: its
    // messages name a setting as the flag and the config key both spell it.
    program.bind_parameters({{"check::rules()", "--list-rules"},
                             {"check::Settings::ignore", "ignore"},
                             {"check::Settings::only", "only"},
                             {"check::Settings::overrides", "override"},
                             {"check::Thresholds::resolution", "resolution"},
                             {"check::Thresholds::tiny_component", "tiny-component"},
                             {"check::Thresholds::max_stretch", "max-stretch"},
                             {"check::Thresholds::{density_min,density_max}", "texel-density"},
                             {"check::Thresholds::max_density_ratio", "max-density-ratio"},
                             {"check::Thresholds::vector_tolerance", "vector-tolerance"},
                             {"check::Thresholds::orthogonality", "orthogonality"},
                             {"check::Thresholds::max_image_size", "max-image-size"},
                             {"check::Thresholds::normal_map_tolerance", "normal-map-tolerance"},
                             {"check::Thresholds::padding", "padding"}});

    return program.run(argc, argv, [&]() -> int {
        if (rules_only) {
            list_rules(format);
            return 0;
        }
        if (inputs.empty()) throw Error(ExitStatus::Usage, "", "no ASSET given (see --help)");
        check::Settings settings;
        if (!config_path.empty()) check::read_config(program.read_file(config_path), config_path, settings);
        apply_flags(app, o, settings);
        check::validate_settings(settings);

        std::optional<Mesh> layout;
        if (!layout_path.empty()) layout = program.read_mesh(layout_path);
        const std::vector<std::string> files = expand_inputs(inputs, recursive);
        if (std::any_of(files.begin(), files.end(), [](const std::string& f) { return is_image_path(f); })) {
            try {
                load_image_support();   // on this thread, before the parallel loop
            } catch (const Error&) {
                // Each image then reports IMAGE_UNREADABLE with the reason.
            }
        }
        std::vector<check::FileReport> reports(files.size());
        std::mutex reading;   // Program records every input for --report and --depfile
        auto read = [&](const std::string& path) {
            std::lock_guard<std::mutex> lock(reading);
            return program.read_file(path);
        };
        {
            cli::Stage stage(program, "check");
            parallel_for(files.size(), 1, [&](size_t begin, size_t end) {
                for (size_t i = begin; i < end; ++i) {
                    const std::string& path = files[i];
                    const bool image = is_image_path(path);
                    try {
                        std::string bytes = read(path);
                        if (image) {
                            ImageSourceFormat source;
                            Image pixels = read_image(bytes, path, &source);
                            reports[i] = check::check_image(pixels, source, path, settings, layout ? &*layout : nullptr);
                        } else {
                            const fs::path dir = fs::path(path).parent_path();
                            reports[i] = check::check_mesh_file(bytes, path, settings, [&](const std::string& uri) {
                                return read((dir / uri).string());
                            });
                        }
                    } catch (const Error& e) {
                        reports[i] = check::unreadable_file(path, e, image ? check::Subject::Image : check::Subject::Mesh,
                                                            settings);
                    }
                }
            });
        }
        for (check::FileReport& r : reports)
            for (check::Finding& f : r.findings) f.message = program.user_message(f.message, f.parameters);
        std::string text = format == "json"    ? check::json_report(reports, settings, cli::version_string("meshtex-check"))
                           : format == "junit" ? check::junit_report(reports, settings)
                                               : check::text_report(reports, settings);
        program.write_file(output, std::move(text));

        int status = 0;
        size_t counts[4] = {0, 0, 0, 0};
        for (const check::FileReport& r : reports) {
            for (int s = 0; s < 4; ++s) counts[s] += r.counts[s];
            if (r.unreadable_status && !status) status = r.unreadable_status;
        }
        for (const check::FileReport& r : reports)
            if (!status && r.fails(settings.fail_on)) status = int(ExitStatus::ProblemsFound);
        auto& report = program.report();
        report.set("/counts/files", files.size());
        report.set("/counts/errors", counts[0]);
        report.set("/counts/warnings", counts[1]);
        report.set("/counts/infos", counts[2]);
        report.set("/counts/hints", counts[3]);
        return status;
    });
}
