// meshtex cli: the contract every program keeps (DESIGN.md, "The contract of
// every program"), implemented once. A program constructs a Program, adds its
// own flags, and calls run() with a body that reads inputs, calls the library
// and stages outputs through the Program; everything else — flag parsing,
// exit statuses, the one-line error format, -q/-v, progress, --report,
// --depfile, --threads, --version, atomic output and pipes — happens here.
#pragma once

#include <meshtex/core.h>
#include <meshtex/io.h>

#include <chrono>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace CLI {
class App;
}

namespace meshtex::cli {

// A JSON object built by JSON-pointer paths ("/counts/faces"), used for
// --report files and machine-readable output such as meshtex-info --json.
// Keys keep their insertion order, so output is deterministic.
class JsonObject {
public:
    JsonObject();
    ~JsonObject();
    JsonObject(JsonObject&&) noexcept;
    JsonObject& operator=(JsonObject&&) noexcept;

    void set(const std::string& pointer, double value);
    void set(const std::string& pointer, long long value);
    void set(const std::string& pointer, size_t value) { set(pointer, static_cast<long long>(value)); }
    void set(const std::string& pointer, int value) { set(pointer, static_cast<long long>(value)); }
    void set(const std::string& pointer, bool value);
    void set(const std::string& pointer, const std::string& value);
    void set(const std::string& pointer, const char* value) { set(pointer, std::string(value)); }
    void set(const std::string& pointer, const std::vector<std::string>& values);
    void set(const std::string& pointer, const std::vector<double>& values);
    // Appends an object to the array at `pointer` (created if absent).
    void append(const std::string& pointer, const JsonObject& object);
    // Pretty-printed with two-space indents and a final newline. Non-finite
    // numbers are written as null (JSON has no NaN).
    std::string dump() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

enum class Verbosity { Quiet = 0, Normal = 1, Verbose = 2, Debug = 3 };

class Program;

// A progress bar on standard error, shown only when it is a terminal or
// with --progress, only once the work has taken half a second, and redrawn
// at most ten times a second, so short runs and logs stay clean.
class Progress {
public:
    Progress(const Program& program, std::string label, size_t total);
    ~Progress();
    void advance(size_t amount = 1);
    void set(size_t done);

private:
    void draw(bool final);
    bool enabled_;
    std::string label_;
    size_t total_, done_ = 0;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point start_, last_draw_;
    std::string prefix_;
};

// Times a stage (wall and process CPU) into the report's /stages object.
class Stage {
public:
    Stage(Program& program, std::string name);
    ~Stage();

private:
    Program& program_;
    std::string name_;
    std::chrono::steady_clock::time_point wall_start_;
    double cpu_start_;
};

class Program {
public:
    // name: "meshtex-info"; summary: one line for --help.
    Program(std::string name, std::string summary);
    ~Program();

    // The CLI11 application, for the program's own flags and positionals.
    CLI::App& app();

    // Library errors and warnings name parameters by their C++ names (core.h,
    // above Error). Binds each parameter to this program's name for it: the
    // flag that sets it ("--resolution"), the flag and value that select an
    // enumerator ("--boundary none"), or, where the message has always named
    // it so, the flag without dashes ("size"). Errors and warnings the
    // Program prints show that name; a parameter the program does not bind
    // keeps the library's. Each program binds the parameters its own flags
    // set, next to its flags. Every Program binds read_mesh's
    // detect_mesh_format(declared) to --input-format.
    void bind_parameters(std::initializer_list<std::pair<std::string_view, std::string_view>> bindings);
    // `message` with each of `parameters` that this program binds replaced by
    // its name: the text run() and print() show. A name matches whole, not
    // as the start of a longer one (..::tolerance in ..::tolerance_relative).
    std::string user_message(std::string_view message, const std::vector<std::string>& parameters) const;

    // Adds --input-format and/or --output-format (mesh format names).
    void add_mesh_format_flags(bool input, bool output);
    std::optional<MeshFormat> input_format() const;
    std::optional<MeshFormat> output_format() const;

    // Parses the command line, applies --threads, runs `body` and returns the
    // process exit status: body's return value (0, or 1 for "ran, found
    // problems") after committing staged outputs, or the status of a thrown
    // Error, after printing the one-line error. Staged outputs are discarded
    // on failure, so an existing output file is never damaged.
    int run(int argc, char** argv, const std::function<int()>& body);

    const std::string& name() const { return name_; }
    Verbosity verbosity() const { return verbosity_; }
    bool progress_enabled() const { return progress_; }

    // Diagnostics on standard error in the contract's format:
    // "meshtex-VERB: warning: FILE: message". Also collected in the report.
    void warning(const std::string& file, const std::string& message);
    void note(const std::string& file, const std::string& message);
    void print(const Diagnostics& diag, const std::string& file);

    // Reads a whole file, or standard input for "-", and records it as an
    // input (report) and dependency (depfile). Throws Error(InvalidInput).
    std::string read_file(const std::string& path);
    // Reads a mesh: the file's bytes, the format from --input-format, the
    // content or the extension, and resources (glTF buffers) relative to it.
    Mesh read_mesh(const std::string& path);

    // Stages `bytes` for `path` ("-": standard output): written now to a
    // temporary file beside the target (so a full disk fails early) and
    // renamed into place when the run succeeds. Throws Error(OutputFailed).
    void write_file(const std::string& path, std::string bytes);
    // Writes a mesh in the format of --output-format or the path's extension,
    // printing the writer's warnings. Returns the bytes staged for `path`,
    // for programs that measure what the format lost.
    std::string_view write_mesh(const std::string& path, const Mesh& mesh, const MeshWriteOptions& options);
    // The output format for `path`: --output-format, else the extension, else
    // Error(Usage) (standard output has no extension).
    MeshFormat output_format_for(const std::string& path) const;

    // The --report document. The Program fills tool, version, inputs,
    // outputs, threads, stages, warnings and status; programs add their
    // counts and error figures.
    JsonObject& report() { return report_; }

private:
    friend class Stage;
    void commit_outputs();
    void discard_outputs();
    void write_report(int status, const std::string& error);
    void write_depfile();

    struct StagedOutput {
        std::string path;      // target, or "-"
        std::string temp;      // temporary file beside it ("" for stdout)
        std::string bytes;     // kept until committed
        bool committed = false;
    };

    std::string name_, summary_;
    std::unique_ptr<CLI::App> app_;
    Verbosity verbosity_ = Verbosity::Normal;
    bool progress_ = false;
    int threads_ = 0;
    std::string report_path_, depfile_path_;
    std::string input_format_name_, output_format_name_;
    std::vector<std::string> inputs_;
    std::vector<StagedOutput> outputs_;
    std::vector<std::string> warnings_;
    std::map<std::string, std::string, std::less<>> parameter_names_;
    JsonObject report_;
};

// Re-executes the program once with glibc's huge-page tunable set (when the
// kernel runs transparent huge pages in madvise mode), so the large arrays
// of mesh programs cost far fewer page faults. Call first thing in main();
// returns at once when there is nothing to do. Set GLIBC_TUNABLES to any
// value naming glibc.malloc.hugetlb to opt out (e.g. glibc.malloc.hugetlb=0).
void enable_huge_pages(char** argv);

// "meshtex-info 0.1.0 (OpenMesh 9.0, Draco 1.5.5, ...)": the versions of the
// libraries this build links.
std::string version_string(const std::string& program);

}  // namespace meshtex::cli
