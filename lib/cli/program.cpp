// Program: flag parsing, exit statuses, diagnostics and the run lifecycle.
#include <meshtex/cli.h>
#include <meshtex/version.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <unistd.h>

#include <cstdio>
#include <new>

namespace meshtex::cli {

Program::Program(std::string name, std::string summary)
    : name_(std::move(name)), summary_(std::move(summary)), app_(std::make_unique<CLI::App>(summary_, name_)) {
    CLI::App& app = *app_;
    app.option_defaults()->always_capture_default();
    app.get_formatter()->column_width(34);
    app.set_version_flag("--version", version_string(name_), "Print the version and the libraries' versions");
    app.add_flag_function("-q,--quiet", [this](int64_t) { verbosity_ = Verbosity::Quiet; },
                          "Print errors only");
    app.add_flag_function("-v,--verbose", [this](int64_t n) { verbosity_ = n > 1 ? Verbosity::Debug : Verbosity::Verbose; },
                          "Print notes too (-vv: also each stage's wall and CPU time)");
    // A flag, so the value can only follow '=' and `--progress FILE` keeps FILE.
    app.add_flag("--progress", progress_flag_,
                 "Show a progress bar on long stages even when standard error is not a terminal; "
                 "--progress=json: one JSON object per update and line instead (meshtex(7))")
        ->check(CLI::Validator(
            [](const std::string& value) {
                return value == "true" || value == "bar" || value == "json" ? std::string()
                                                                            : "must be --progress, =bar or =json";
            },
            "[=bar|=json]"));
    app.add_option("--threads", threads_, "Worker threads (0: all cores); results do not depend on it")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--report", report_path_, "Write a JSON report of counts, timings and measured errors");
    app.add_option("--depfile", depfile_path_, "Write a Make rule naming every file read");
    app.add_option("--depfile-target", depfile_target_,
                   "The target the --depfile rule names (needed when the output is standard output)");
    // read_mesh passes --input-format as this argument (programs without the
    // flag have always named it too).
    bind_parameters({{"detect_mesh_format(declared)", "--input-format"}});
}

Program::~Program() { discard_outputs(); }

CLI::App& Program::app() { return *app_; }

// The names --input-format / --output-format take, from the io module's table.
static std::string format_names() {
    std::string names;
    for (const MeshFormatInfo& format : mesh_formats())
        names += std::string(names.empty() ? "" : ", ") + format.name;
    return names;
}

static std::optional<MeshFormat> parse_format(const std::string& name) {
    if (name.empty()) return std::nullopt;
    auto format = mesh_format_from_name(name);
    if (!format) throw Error(ExitStatus::Usage, "", fmt::format("unknown mesh format '{}' (known: {})", name, format_names()));
    return format;
}

void Program::add_mesh_format_flags(bool input, bool output) {
    if (input)
        app_->add_option("--input-format", input_format_name_,
                         "Input mesh format when it cannot be told from content or name (" + format_names() + ")");
    if (output) {
        app_->add_option("--output-format", output_format_name_,
                         "Output mesh format, needed for standard output (" + format_names() + ")");
        app_->add_flag("--ply-face-uvs", ply_face_uvs_,
                       "PLY: UVs in per-face texcoord lists (MeshLab's form) instead of vertices split at UV seams");
    }
}

std::optional<MeshFormat> Program::input_format() const { return parse_format(input_format_name_); }
std::optional<MeshFormat> Program::output_format() const { return parse_format(output_format_name_); }

// ---------------------------------------------------------------------------
// Diagnostics

static std::string diagnostic_line(const std::string& program, const char* kind, const std::string& file,
                                   const std::string& message, const std::string& where = {}) {
    std::string line = fmt::format("{}: {}: ", program, kind);
    if (!file.empty()) line += (file == "-" ? std::string("<stdin>") : file) + ": ";
    line += message;
    if (!where.empty()) line += " (" + where + ")";
    return line;
}

void Program::warning(const std::string& file, const std::string& message) {
    std::string line = diagnostic_line(name_, "warning", file, message);
    warnings_.push_back(line.substr(name_.size() + 2));
    if (verbosity_ >= Verbosity::Normal) print_line(line);
}

void Program::note(const std::string& file, const std::string& message) {
    if (verbosity_ >= Verbosity::Verbose) print_line(diagnostic_line(name_, "note", file, message));
}

void Program::print(const Diagnostics& diag, const std::string& file) {
    for (const auto& w : diag.warnings) warning(file, user_message(w, diag.parameters));
    for (const auto& n : diag.notes) note(file, user_message(n, diag.parameters));
}

// ---------------------------------------------------------------------------
// Meshes

// Inside a handler for `e`: rethrows it, naming `file` when the library
// named none, so every error line names its file.
[[noreturn]] static void rethrow_naming(const Error& e, const std::string& file) {
    if (!e.file().empty()) throw;
    throw Error(e.status(), file, e.what(), e.where()).naming(e.parameters());
}

Mesh Program::read_mesh(const std::string& path) {
    std::string bytes = read_file(path);
    // Before detection, which would call an empty input an unknown format.
    if (bytes.empty())
        throw Error(ExitStatus::InvalidInput, path,
                    path == "-" ? "standard input is empty (pipe a mesh in, or give MESH as a file)" : "file is empty");
    MeshFormat format = detect_mesh_format(bytes, path, input_format());
    MeshReadOptions options;
    options.name = path;
    options.load_resource = [this, path](const std::string& uri) {
        if (path == "-")
            throw Error(ExitStatus::Unsupported, path, fmt::format("cannot resolve '{}' relative to standard input", uri));
        size_t slash = path.find_last_of('/');
        std::string base = slash == std::string::npos ? "" : path.substr(0, slash + 1);
        return read_file(uri.starts_with('/') ? uri : base + uri);
    };
    Diagnostics diag;
    Mesh mesh;
    try {
        Progress progress(*this, "parse", bytes.size(), path == "-" ? "<stdin>" : path);
        options.progress = progress.sink();
        mesh = meshtex::read_mesh(bytes, format, options, diag);
    } catch (const Error& e) {
        rethrow_naming(e, path);
    }
    print(diag, path);
    report_.set("/input_format", mesh_format_name(format));
    return mesh;
}

// How diagnostics name an output: "-" is standard output here, where for an
// input it is standard input.
static std::string output_name(const std::string& path) { return path == "-" ? "<stdout>" : path; }

MeshFormat Program::output_format_for(const std::string& path) const {
    if (auto declared = output_format()) return *declared;
    if (path != "-")
        if (auto by_name = mesh_format_from_path(path)) return *by_name;
    if (path == "-") throw Error(ExitStatus::Usage, "", "writing to standard output needs --output-format");
    throw Error(ExitStatus::Usage, path, "unknown output format (use a known extension or --output-format)");
}

std::string_view Program::write_mesh(const std::string& path, const Mesh& mesh, const MeshWriteOptions& options) {
    MeshFormat format = output_format_for(path);
    MeshWriteOptions with_generator = options;
    with_generator.generator = fmt::format("{} {}", name_, MESHTEX_VERSION_STRING);
    // Standard output has nothing beside it: the writer puts everything in
    // the one file or drops it with a warning.
    const size_t slash = path.find_last_of('/');
    with_generator.file_name = path == "-" ? "" : path.substr(slash == std::string::npos ? 0 : slash + 1);
    const std::string directory = slash == std::string::npos ? "" : path.substr(0, slash + 1);
    with_generator.ply_face_uvs |= ply_face_uvs_;
    Diagnostics diag;
    MeshFiles files;
    try {
        Progress progress(*this, "encode", 0, output_name(path));
        with_generator.progress = progress.sink();
        files = meshtex::write_mesh_files(mesh, format, with_generator, diag);
    } catch (const Error& e) {
        rethrow_naming(e, output_name(path));
    }
    print(diag, output_name(path));
    for (SideFile& side : files.side_files) write_file(directory + side.name, std::move(side.bytes));
    write_file(path, std::move(files.bytes));
    report_.set("/output_format", mesh_format_name(format));
    return outputs_.back().bytes;
}

// ---------------------------------------------------------------------------
// Images

Image Program::read_image(const std::string& path, ImageSourceFormat* source) {
    const std::string bytes = read_file(path);
    Progress progress(*this, "decode", 0, path == "-" ? "<stdin>" : path);
    return meshtex::read_image(bytes, path, source, progress.sink());
}

// Encodes `pixels` (an Image or ImageRows) for `path`, showing the stage
// "encode"; errors name `path` where the library named only the format.
template <class Pixels>
static std::string encode_image(Program& program, const std::string& path, const Pixels& pixels,
                                const std::string& format, ImageWriteOptions options) {
    try {
        Progress progress(program, "encode", 0, output_name(path));
        options.progress = progress.sink();
        return meshtex::write_image(pixels, "image." + format, options);
    } catch (const Error& e) {
        throw Error(e.status(), output_name(path), e.what(), e.where()).naming(e.parameters());
    }
}

void Program::write_image(const std::string& path, const Image& image, const std::string& format,
                          ImageWriteOptions options) {
    write_file(path, encode_image(*this, path, image, format, std::move(options)));
}

void Program::write_image(const std::string& path, const ImageRows& rows, const std::string& format,
                          ImageWriteOptions options) {
    write_file(path, encode_image(*this, path, rows, format, std::move(options)));
}

// ---------------------------------------------------------------------------
// The run

static int status_code(ExitStatus s) { return static_cast<int>(s); }

int Program::run(int argc, char** argv, const std::function<int()>& body) {
    const std::vector<std::string> arguments = rewrite_deprecated(argc, argv);
    std::vector<const char*> pointers;
    for (const std::string& a : arguments) pointers.push_back(a.c_str());
    try {
        app_->parse(int(pointers.size()), pointers.data());
    } catch (const CLI::CallForHelp&) {
        std::fputs(app_->help().c_str(), stdout);
        return 0;
    } catch (const CLI::CallForAllHelp&) {
        std::fputs(app_->help("", CLI::AppFormatMode::All).c_str(), stdout);
        return 0;
    } catch (const CLI::CallForVersion&) {
        std::printf("%s\n", version_string(name_).c_str());
        return 0;
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "%s: error: %s (see --help)\n", name_.c_str(), e.what());
        return status_code(ExitStatus::Usage);
    }
    progress_mode_ = progress_flag_ == "json"                          ? ProgressMode::Json
                     : !progress_flag_.empty() || ::isatty(STDERR_FILENO) ? ProgressMode::Bar
                                                                          : ProgressMode::Off;
    for (const std::string& w : deprecation_warnings_) warning("", w);
    set_thread_count(threads_);
    report_.set("/tool", name_);
    report_.set("/version", std::string(MESHTEX_VERSION_STRING));
    report_.set("/threads", thread_count());

    int status = 0;
    std::string error;
    try {
        status = body();
        if (!depfile_path_.empty() && depfile_targets().empty()) throw Error(ExitStatus::Usage, "", kDepfileNeedsTarget);
        commit_outputs();
        if (!depfile_path_.empty()) write_depfile();
        if (verbosity_ >= Verbosity::Verbose)   // the figures the report holds, for a reader of the terminal
            for (const std::string& line : report_.summary_lines()) note(inputs_.empty() ? "" : inputs_.front(), line);
    } catch (const Error& e) {
        error = diagnostic_line(name_, "error", e.file(), user_message(e.what(), e.parameters()), e.where());
        status = status_code(e.status());
    } catch (const std::bad_alloc&) {
        error = diagnostic_line(name_, "error", "", "out of memory");
        status = status_code(ExitStatus::Internal);
    } catch (const std::exception& e) {
        error = diagnostic_line(name_, "error", "", fmt::format("internal error: {}", e.what()));
        status = status_code(ExitStatus::Internal);
    }
    if (!error.empty()) {
        discard_outputs();
        print_line(error);
    }
    if (!report_path_.empty()) write_report(status, error);
    return status;
}

void Program::write_report(int status, const std::string& error) {
    report_.set("/inputs", inputs_);
    std::vector<std::string> outputs;
    for (const auto& staged : outputs_) outputs.push_back(staged.path);
    report_.set("/outputs", outputs);
    report_.set("/warnings", warnings_);
    report_.set("/exit_status", status);
    if (!error.empty()) report_.set("/error", error.substr(name_.size() + 2));
    std::string text = report_.dump();
    try {
        if (report_path_ == "-") {
            std::fputs(text.c_str(), stdout);
            return;
        }
        write_file(report_path_, std::move(text));
        commit_outputs();
    } catch (const Error& e) {
        print_line(diagnostic_line(name_, "error", e.file(), e.what()));
    }
}

}  // namespace meshtex::cli
