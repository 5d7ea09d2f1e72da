// meshtex check: validation of meshes and images for CI. Every problem the
// checker can find is a rule with a stable UPPER_SNAKE code, a default
// severity and a message template (rules()); a run applies Settings (rules
// ignored, kept, re-graded; thresholds; a cap on reported findings) to one
// asset and returns a FileReport, which the report writers turn into text,
// a glTF-Validator-shaped JSON document or JUnit XML.
//
// Pointers name the element a finding is about, as JSON pointers into the
// data model of core.h: /vertices/V, /faces/F, /faces/F/corners/K (the K-th
// corner of face F), /faces/F/edges/K (the side from corner K to the next),
// /uv/I, /normals/I, /tangents/I, /texels/X/Y (X from the left, Y from the
// top), /materials/M/normalTexture (a material's normal map, as glTF spells
// it); "" for the whole file. The glTF rules (Subject::Gltf), which use the
// Khronos glTF-Validator's codes, point as it does, into the file's JSON:
// /accessors/0/max/1, /meshes/0/primitives/0/material, /images/2.
#pragma once

#include <meshtex/core.h>
#include <meshtex/io.h>

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace meshtex::check {

// The glTF-Validator's severities, numbered as it numbers them.
enum class Severity : int { Error = 0, Warning = 1, Info = 2, Hint = 3 };
inline constexpr NamedValue<Severity> kSeverityNames[] = {
    {"error", Severity::Error}, {"warning", Severity::Warning}, {"info", Severity::Info}, {"hint", Severity::Hint}};
constexpr std::string_view name(Severity value) { return name_in(kSeverityNames, value); }
constexpr std::optional<Severity> parse_severity(std::string_view text) {
    return parse_in<Severity>(kSeverityNames, text);
}
// Every severity, most severe first.
inline constexpr Severity kSeverities[] = {Severity::Error, Severity::Warning, Severity::Info, Severity::Hint};

// Findings counted per severity.
class SeverityCounts {
public:
    size_t& operator[](Severity s) { return counts_[size_t(s)]; }
    size_t operator[](Severity s) const { return counts_[size_t(s)]; }
    size_t total() const {
        size_t n = 0;
        for (size_t c : counts_) n += c;
        return n;
    }
    SeverityCounts& operator+=(const SeverityCounts& other) {
        for (Severity s : kSeverities) (*this)[s] += other[s];
        return *this;
    }

private:
    std::array<size_t, std::size(kSeverities)> counts_{};
};

// Gltf: rules on a .gltf or .glb document itself, which run on those files
// only, beside the mesh rules.
enum class Subject { Mesh, Uv, Normal, Tangent, Image, Gltf };

struct Rule {
    const char* code;          // MESH_NON_MANIFOLD_EDGE
    Severity severity;         // the default
    Subject subject;
    // fmt-style named fields, e.g. "edge ({v0}, {v1}) is shared by {faces} faces".
    const char* message;
    // When the rule runs, and what it means, for --list-rules and the man page.
    // It is meshtex-check's documentation, so it names that program's flags
    // (not parameters, as errors do; core.h, above Error).
    const char* description;
};

// Every rule, in a fixed documented order. Codes never change meaning.
const std::vector<Rule>& rules();
// The rule with `code`, or nullptr.
const Rule* find_rule(std::string_view code);

// What an image holds, which decides the image rules that apply.
enum class ImageRole {
    Auto,     // from the file name: *normal*, *nrm*, *_n.* normal; *height*, *bump*, *disp* height;
              // *albedo*, *color*, *colour*, *diffuse*, *basecolor* colour; anything else: unknown
    Color,
    Height,
    Normal,
    Data,     // other data (roughness, masks): linear, never sRGB
    Unknown,  // only the rules every image has
};
inline constexpr NamedValue<ImageRole> kImageRoleNames[] = {
    {"auto", ImageRole::Auto}, {"color", ImageRole::Color}, {"height", ImageRole::Height},
    {"normal", ImageRole::Normal}, {"data", ImageRole::Data}, {"unknown", ImageRole::Unknown}};
constexpr std::string_view name(ImageRole value) { return name_in(kImageRoleNames, value); }
constexpr std::optional<ImageRole> parse_image_role(std::string_view text) {
    return parse_in<ImageRole>(kImageRoleNames, text);
}
// The role Auto stands for, from the file name.
ImageRole image_role_for(const std::string& path);

struct Thresholds {
    bool closed = false;              // MESH_BOUNDARY_EDGE: the mesh should be closed
    double tiny_component = 1e-3;     // MESH_TINY_COMPONENT: a component under this fraction of the surface area
    bool allow_tiling = false;        // UV_OUT_OF_RANGE off: UVs outside [0, 1] are meant to repeat
    int resolution = 1024;            // texture size for UV_OVERLAP's raster test and texel densities
    double max_stretch = 4;           // UV_STRETCH: per-face L2 stretch, 1 = the mesh's mean
    double density_min = 0, density_max = 0;   // UV_TEXEL_DENSITY_RANGE in texels per unit (0, 0: off)
    double max_density_ratio = 8;     // UV_TEXEL_DENSITY_VARIATION: factor from the area-weighted median
    double vector_tolerance = 1e-3;   // NORMAL_NOT_UNIT, TANGENT_NOT_UNIT: | |n| - 1 |
    double orthogonality = 1e-2;      // TANGENT_NOT_ORTHOGONAL: |cos| of the tangent-normal angle
    double tangent_angle = 1;         // TANGENT_NOT_MIKKTSPACE: degrees from the recomputed frame
    int max_image_size = 8192;        // IMAGE_TOO_LARGE: largest width or height
    double normal_map_tolerance = 0.1;   // IMAGE_NORMAL_NOT_UNIT: | |n| - 1 | of a decoded texel
    double green_correlation = 0.4;      // NORMAL_MAP_GREEN_FLIPPED: curl correlation towards green down
    int padding = 2;                  // IMAGE_UNPADDED: gutter texels around each chart that must be filled
};

// The values a threshold allows: from lo to hi, each end open or closed; hi
// infinite for no upper bound.
struct ThresholdRange {
    double lo, hi = HUGE_VAL;
    bool lo_open = false, hi_open = false;

    bool contains(double value) const;   // false for NaN
    // For messages: "in [0, 1)", "in (0, 1)", "at least 1", "positive".
    std::string text() const;
};

// A threshold set from two numbers, MIN:MAX on the command line and
// [MIN, MAX] in a config file.
struct ThresholdInterval {
    double Thresholds::*min;
    double Thresholds::*max;
};

// One threshold of Thresholds: its key (under [thresholds] in config files,
// and --KEY as a flag), the member(s) it sets, the values it allows and its
// --help text. Its default is the member's initial value in Thresholds.
struct ThresholdSpec {
    const char* key;     // "tiny-component": the config key (and, with dashes, the flag)
    const char* field;   // "tiny_component": the Thresholds member(s) its errors name
    // A switch (a flag; true or false in a config), an integer, a number, or
    // an interval whose ends must both lie in `allowed`, MIN <= MAX.
    std::variant<bool Thresholds::*, int Thresholds::*, double Thresholds::*, ThresholdInterval> member;
    ThresholdRange allowed;   // unused for switches
    const char* help;
};

// Every threshold, in the order of meshtex-check --help. The config reader,
// validate_settings and the program's flags all read this table.
std::span<const ThresholdSpec> threshold_specs();
// The parameter a threshold's errors name, as a library caller knows it
// (core.h, above Error): "check::Thresholds::tiny_component".
std::string threshold_parameter(const ThresholdSpec& spec);
// The threshold with `key`, or nullptr.
const ThresholdSpec* find_threshold(std::string_view key);
// Throws Error(Usage) for the first threshold, in table order, outside its
// allowed range, naming its threshold_parameter:
// "check::Thresholds::tiny_component must be in [0, 1)".
void validate_thresholds(const Thresholds& thresholds);

struct Settings {
    std::set<std::string> ignore;                 // rules never reported
    std::set<std::string> only;                   // if not empty: the only rules reported
    std::map<std::string, Severity> overrides;    // severities other than the default
    size_t max_issues = 1000;                     // findings listed per file (0: all); counts stay complete
    Severity fail_on = Severity::Error;           // findings this severe or more fail the run
    ImageRole image_role = ImageRole::Auto;
    Thresholds thresholds;
    uint32_t uv_set = 0;                          // the UV set the UV rules check (0: the first)
};

// Reads a config file into `settings` (keys it does not name keep their
// values): TOML when the name ends in .toml, JSON otherwise. Keys: ignore,
// only (arrays of codes), override (code = severity), max-issues, fail-on,
// image-role, and a thresholds table (meshtex-check(1), CONFIG). Throws
// Error(Usage, name) naming the key for unknown keys, unknown codes, wrong
// types and bad values; Error(InvalidInput, name) for a file that does not
// parse, with its line and column (TOML) or byte (JSON).
void read_config(std::string_view text, const std::string& name, Settings& settings);

// Throws Error(Usage) for unknown codes, then as validate_thresholds.
void validate_settings(const Settings& settings);

struct Finding {
    std::string code;
    Severity severity;
    std::string message;
    std::string pointer;
    // The parameters `message` names (as Error::parameters), for a program
    // to show its own names for them; reader errors can name one.
    std::vector<std::string> parameters{};
};

// How many findings one code has in a file, listed or not.
struct CodeCount {
    std::string code;
    Severity severity;
    size_t count = 0;
};

struct FileReport {
    std::string file;
    std::string kind;                   // "mesh", "image" or "" (unreadable, unknown)
    std::vector<Finding> findings;      // in rule order, then element order; at most max_issues
    SeverityCounts counts;              // every finding by severity, listed or not
    std::vector<CodeCount> code_counts; // every finding by code, listed or not, in rule order
    bool truncated = false;             // findings were left out of the list
    bool gltf = false;                  // a .gltf or .glb: the glTF rules ran on it
    // Nonzero when the file could not be checked: its ExitStatus (3 unreadable, 5 unsupported).
    int unreadable_status = 0;
    // A few figures for the report: vertices, faces, width, height, ...
    std::vector<std::pair<std::string, double>> info;

    size_t count(Severity s) const { return counts[s]; }
    bool fails(Severity fail_on) const;   // a finding at fail_on or more severe
};

// Checks a mesh file's bytes: read errors become MESH_UNREADABLE (or
// MESH_NON_FINITE for non-finite values, which no reader admits), faces the
// reader changed MESH_IMPORT_CHANGED, then every mesh, UV, normal and
// tangent rule. A .gltf or .glb is also parsed on its own, whether the mesh
// reader accepts it or not, for the glTF rules; their images are decoded
// (GLTF_IMAGE_UNDECODABLE) when image support loads, as are the normal maps
// bound to a mesh's faces (NORMAL_MAP_GREEN_FLIPPED, also in check_mesh):
// O(texels) each. Cost O(corners log corners) plus the overlap raster test,
// O(resolution^2 + covered texels). The rule groups run in parallel (and files
// too, in check_files); the report does not depend on the thread count.
// `load_resource` loads files the mesh refers to (glTF buffers), as in
// MeshReadOptions.
FileReport check_mesh_file(std::string_view bytes, const std::string& name, const Settings& settings,
                           const std::function<std::string(const std::string&)>& load_resource = {});
// The rules on a mesh already read (import warnings in `import`).
FileReport check_mesh(const Mesh& mesh, const Diagnostics& import, const std::string& name,
                      const Settings& settings);

// Checks an image already decoded by read_image, with `source` its stored
// format and colour space. `layout`, when given, is the mesh whose UV layout
// the image is mapped by (IMAGE_UNPADDED). Cost O(texels).
FileReport check_image(const Image& image, const ImageSourceFormat& source, const std::string& name,
                       const Settings& settings, const Mesh* layout = nullptr);

// A file that could not be read at all (missing, unreadable, not an image).
FileReport unreadable_file(const std::string& name, const Error& error, Subject subject,
                           const Settings& settings);

// The files a command line names, for check_files: each input in the order
// given, and for a directory (only with `recursive`, else Error(Usage)) the
// files under it with a mesh or image extension, in sorted order. "-" is
// standard input. Throws Error(InvalidInput) for a directory it cannot list.
std::vector<std::string> expand_assets(const std::vector<std::string>& inputs, bool recursive);

// Checks every file of `paths`: meshes with check_mesh_file, images (by
// their extension) decoded and checked with check_image against `layout`
// (may be null); a file that cannot be read becomes unreadable_file. Files
// run in parallel on thread_count() workers (set_thread_count, --threads);
// the reports are in the order of `paths` and do not depend on the thread
// count. `read_file` returns a file's bytes (a mesh's resources too) or
// throws Error; it is called under a lock, one call at a time, so it may
// record what was read. Loads image support first, on the calling thread,
// when a path names an image or a .gltf/.glb; a program calling this links
// meshtex_image. `progress` counts the files checked.
std::vector<FileReport> check_files(const std::vector<std::string>& paths, const Settings& settings,
                                    const Mesh* layout,
                                    const std::function<std::string(const std::string&)>& read_file,
                                    const ProgressSink& progress = {});

// The run's exit status: the first unreadable file's unreadable_status,
// else 1 (ExitStatus::ProblemsFound) when a file fails settings.fail_on, else 0.
int exit_status(const std::vector<FileReport>& reports, const Settings& settings);
// The findings of all reports, by severity.
SeverityCounts total_counts(const std::vector<FileReport>& reports);

// Report writers. Text: grouped by file, one line per finding. JSON: the
// glTF-Validator's issue object per file (schemas/check-report.schema.json).
// JUnit: one testsuite per file, one testcase per rule that ran.
// The text lists at most `per_code` findings of one code in one file (0: all),
// then "... and K more CODE", and ends with a summary by code and severity
// over all files: "2 codes: MESH_BOUNDARY_EDGE error x6, UV_OVERLAP warning x1".
std::string text_report(const std::vector<FileReport>& files, const Settings& settings, size_t per_code = 5);
std::string json_report(const std::vector<FileReport>& files, const Settings& settings, const std::string& tool);
std::string junit_report(const std::vector<FileReport>& files, const Settings& settings);

// The codes of the rules that apply to a file of `kind` ("mesh", "image")
// under `settings` (ignore/only applied; conditional rules only when enabled);
// with `gltf`, the glTF rules too.
std::vector<const Rule*> active_rules(const std::string& kind, const Settings& settings, bool gltf = false);

}  // namespace meshtex::check
