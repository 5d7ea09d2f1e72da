// meshtex cli: the contract every program keeps (man/meshtex.7, and
// docs/architecture.md, "How a program is built"), implemented once. A
// program constructs a Program, adds its own flags, and calls run() with a
// body that reads inputs, calls the library and stages outputs through the
// Program; everything else — flag parsing, exit statuses, the one-line error
// format, -q/-v, progress, --report, --depfile, --threads, --version, atomic
// output and pipes — happens here.
#pragma once

#include <meshtex/core.h>
#include <meshtex/io.h>

#include <chrono>
#include <condition_variable>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace CLI {
class App;
class Option;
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
    void set(const std::string& pointer, std::string_view value) { set(pointer, std::string(value)); }
    void set(const std::string& pointer, const std::vector<std::string>& values);
    void set(const std::string& pointer, const std::vector<double>& values);
    // Appends an object to the array at `pointer` (created if absent).
    void append(const std::string& pointer, const JsonObject& object);
    // Pretty-printed with two-space indents and a final newline. Non-finite
    // numbers are written as null (JSON has no NaN).
    std::string dump() const;
    // One line per top-level member that is an object: "name: key value,
    // sub.key value, ..." over its numbers, strings and booleans (arrays of
    // numbers as a,b,c), in insertion order: what -v prints of a report.
    std::vector<std::string> summary_lines() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

enum class Verbosity { Quiet = 0, Normal = 1, Verbose = 2, Debug = 3 };

class Program;

// How a program shows progress (meshtex(7), --progress).
enum class ProgressMode {
    Off,    // standard error is not a terminal, and no --progress
    Bar,    // a bar on standard error: a terminal, or --progress
    Json,   // --progress=json: one JSON object per line on standard error
};

// The progress of one stage ("subdivide", "read"), in units the stage
// chooses (faces, texels, bytes; total 0 while unknown), reported in the
// program's ProgressMode: a bar, drawn once the stage has taken half a
// second and redrawn at most ten times a second, with the stage, the
// percentage and an estimate of the time left, cleared when the stage ends;
// or JSON lines, at the start, at most ten a second, and at the end with
// fraction 1. A bar is also redrawn while nothing is counted, so a stage
// spent inside a library that reports nothing (Draco's encoder, OpenMesh's
// reader) still shows its name and the time it has taken. Only the
// outermost Progress alive reports (a file read inside meshtex-check's
// "check" stage does not). Diagnostics the Program prints meanwhile clear
// the bar, print their line and redraw it. All members are thread-safe.
class Progress {
public:
    Progress(Program& program, std::string stage, size_t total = 0, std::string file = {});
    // The end: done = total.
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;
    void advance(size_t amount = 1);
    void set(size_t done);
    void set(size_t done, size_t total);
    // A sink for one library call (the options' `progress`), reporting into
    // this stage; it must not outlive the Progress.
    ProgressSink sink();

private:
    friend class Program;
    void tick(std::stop_token stop);
    void update_locked(bool final);
    void draw_locked();
    void clear_locked();
    Program& program_;
    bool reporting_ = false;
    std::string stage_, file_;
    size_t total_, done_ = 0;
    bool drawn_ = false;
    bool printed_ = false;                     // a JSON line was written, for these:
    size_t printed_done_ = 0, printed_total_ = 0;
    std::chrono::steady_clock::time_point start_, last_;
    Progress* outer_ = nullptr;
    std::condition_variable_any tick_;
    std::jthread ticker_;   // redraws the bar (Bar mode only)
};

// The bar's line for a terminal `width` columns wide, without "\r":
// "meshtex-subdivide: subdivide [##########          ]  42% ETA 3s",
// shortened to fit in width - 1 columns (the bar first, then the stage);
// with total 0 (unknown) the count of units done in place of the bar.
// The estimate appears once a hundredth of the work is done.
std::string progress_bar_line(std::string_view program, std::string_view stage, size_t done, size_t total,
                              double elapsed_seconds, int width);

// One --progress=json line, with its newline: {"program": .., "stage": ..,
// "done": .., "total": .., "fraction": .., "elapsed_seconds": ..}, plus
// "file" when `file` is not empty. fraction is done / total (0 while total
// is 0).
std::string progress_json_line(std::string_view program, std::string_view stage, std::string_view file, size_t done,
                               size_t total, double elapsed_seconds);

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
    // flag that sets it, spelled as the user types it ("--resolution"), or
    // the flag and value that select an enumerator ("--boundary none"); only
    // where a value may come from a flag or a configuration file's key alike
    // (meshtex-check's settings) the name both share ("max-stretch"). Errors and warnings the
    // Program prints show that name; a parameter the program does not bind
    // keeps the library's. Each program binds the parameters its own flags
    // set, next to its flags. Every Program binds read_mesh's
    // detect_mesh_format(declared) to --input-format.
    void bind_parameters(std::initializer_list<std::pair<std::string_view, std::string_view>> bindings);
    // `message` with each of `parameters` that this program binds replaced by
    // its name: the text run() and print() show. A name matches whole, not
    // as the start of a longer one (..::tolerance in ..::tolerance_relative).
    std::string user_message(std::string_view message, const std::vector<std::string>& parameters) const;

    // An old spelling of a flag, kept for one release (meshtex(7), "FLAG
    // VOCABULARY"): run() reads `old_flag VALUE` or `old_flag=VALUE` as
    // `new_flag=rewrite(VALUE)` and warns with the new spelling. When
    // old_flag is new_flag (a value that became optional), only a value in
    // the next argument that `takes` accepts is rewritten, to the `=` form
    // CLI11 reads unambiguously; the flag alone is left as it is.
    struct DeprecatedSpelling {
        std::string old_flag, new_flag;
        std::function<std::string(std::string_view value)> rewrite;   // null: the value as given
        std::function<bool(std::string_view next)> takes;             // null: any next argument
    };
    void add_deprecated_spelling(DeprecatedSpelling spelling);

    // Adds --input-format and/or --output-format (mesh format names); with
    // the output, --ply-face-uvs, which write_mesh applies
    // (MeshWriteOptions::ply_face_uvs).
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
    ProgressMode progress_mode() const { return progress_mode_; }
    bool progress_enabled() const { return progress_mode_ != ProgressMode::Off; }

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
    // with --ply-face-uvs if given, printing the writer's warnings, and
    // stages the files the format puts beside it (an OBJ's .mtl and images,
    // a .gltf's .bin with options.external; write_mesh_files, io.h) in the
    // same directory. Returns the bytes staged for `path`, for programs that
    // measure what the format lost.
    std::string_view write_mesh(const std::string& path, const Mesh& mesh, const MeshWriteOptions& options);
    // Reads an image file (read_file) and decodes it (read_image, io.h),
    // showing the decoding as the stage "decode".
    Image read_image(const std::string& path, ImageSourceFormat* source = nullptr);
    // Encodes `image` in `format` (an image_extension: "png", "exr" ...) with
    // `options`, showing it as the stage "encode", and stages it for `path`
    // (write_file). Errors name `path`.
    void write_image(const std::string& path, const Image& image, const std::string& format,
                     ImageWriteOptions options);
    // The same from rows asked for as the encoder needs them (image_rows.h):
    // the stage "encode" then also counts the rows' making.
    void write_image(const std::string& path, const ImageRows& rows, const std::string& format,
                     ImageWriteOptions options);
    // The bytes staged for `path` by write_file or write_mesh (the last, if
    // staged twice), or null: lets a program re-read what it wrote, side
    // files included, before the run commits it.
    const std::string* staged_file(const std::string& path) const;
    // The output format for `path`: --output-format, else the extension, else
    // Error(Usage) (standard output has no extension).
    MeshFormat output_format_for(const std::string& path) const;

    // The --report document. The Program fills tool, version, inputs,
    // outputs, threads, stages, warnings and status; programs add their
    // counts and error figures.
    JsonObject& report() { return report_; }

    // Prints one diagnostic line on standard error (a newline is added):
    // the one place the Program's messages pass, so a progress bar is
    // cleared before the line and redrawn after it.
    void print_line(const std::string& line);

private:
    friend class Stage;
    friend class Progress;
    void commit_outputs();
    void discard_outputs();
    void write_report(int status, const std::string& error);
    void write_depfile();
    std::vector<std::string> depfile_targets() const;

    struct StagedOutput {
        std::string path;      // target, or "-"
        std::string temp;      // temporary file beside it ("" for stdout and devices, written directly)
        std::string bytes;     // kept until committed
        bool committed = false;
    };

    std::string name_, summary_;
    std::unique_ptr<CLI::App> app_;
    Verbosity verbosity_ = Verbosity::Normal;
    std::string progress_flag_;
    ProgressMode progress_mode_ = ProgressMode::Off;
    std::mutex output_mutex_;          // standard error, and the progress below
    Progress* progress_ = nullptr;     // the outermost Progress alive
    bool ply_face_uvs_ = false;
    int threads_ = 0;
    std::string report_path_, depfile_path_, depfile_target_;
    std::string input_format_name_, output_format_name_;
    std::vector<std::string> inputs_;
    std::vector<StagedOutput> outputs_;
    std::vector<std::string> warnings_;
    std::map<std::string, std::string, std::less<>> parameter_names_;
    std::vector<DeprecatedSpelling> deprecated_;
    std::vector<std::string> deprecation_warnings_;
    std::vector<std::string> rewrite_deprecated(int argc, char** argv);
    JsonObject report_;
};

// The text of a depfile (--depfile) in the form GCC's -MD -MP writes:
// "T1 T2: P1 P2\n", then "\nP:\n" for each prerequisite, so Make treats a
// deleted or renamed prerequisite as out of date rather than stopping with
// "No rule to make target". Prerequisites "-" (standard input) and repeats
// are left out; spaces and '#' are escaped with a backslash and '$' doubled,
// as GNU Make reads them.
std::string depfile_text(const std::vector<std::string>& targets, const std::vector<std::string>& prerequisites);

// The usage error of --depfile without a target to name.
inline constexpr const char* kDepfileNeedsTarget =
    "--depfile needs an output file, or --depfile-target NAME when the output is standard output";

// A flag that takes one of the names of a table of NamedValue (core.h; the
// enums' tables sit beside them, e.g. texture::kFilterNames) and stores the
// value it names in `value`, which keeps its current value unless the flag
// is given. --help lists the names, sorted, and shows the current value's
// first name as the default. The table is copied.
CLI::Option* add_choice_flag(CLI::App& app, const std::string& flag, std::vector<std::string> names,
                             const std::string& current, std::function<void(const std::string&)> store,
                             const std::string& help);

template <class T>
CLI::Option* add_choice(CLI::App& app, const std::string& flag, T& value,
                        std::span<const NamedValue<std::type_identity_t<T>>> choices, const std::string& help) {
    std::vector<std::string> names;
    for (const NamedValue<T>& choice : choices) names.emplace_back(choice.name);
    auto store = [&value, table = std::vector<NamedValue<T>>(choices.begin(), choices.end())](const std::string& name) {
        value = *parse_in<T>(table, name);
    };
    return add_choice_flag(app, flag, std::move(names), std::string(name_in(choices, value)), store, help);
}

// ===========================================================================
// --uv-set N (lib/cli/uv_set_flag.cpp): which of a mesh's UV sets a program
// reads, or writes (meshtex-atlas, meshtex-uv). The program swaps the set in
// as the mesh's `uv` after reading and back before writing, so the library
// works on `uv` alone and the file keeps its set order.

// What the chosen set is for.
enum class UvSetUse {
    Read,    // the set must exist
    Write,   // the set may also be one past the last: a new set is added
};

// Adds --uv-set N (default 0) to `app`, for `use`.
CLI::Option* add_uv_set_flag(CLI::App& app, uint32_t& set, UvSetUse use);

// Swaps UV set `set` of `mesh` (read from `file`) into mesh.uv
// (swap_uv_sets). Error(InvalidInput, file) when the mesh lacks the set:
// "has 1 UV set: --uv-set 2 names none (0 to 0)"; with UvSetUse::Write
// one past the last is allowed, except on a mesh without UVs (set 0 first).
void select_uv_set(Mesh& mesh, uint32_t set, UvSetUse use, const std::string& file);

// Undoes select_uv_set before the mesh is written (a second swap); nothing
// when the program's result no longer has the set's slot (an adaptive
// tessellation keeps UV set 0 only, and says so).
void restore_uv_sets(Mesh& mesh, uint32_t set);

// ====================================================================
// The forms a program's --size accepts.
enum class SizeSyntax {
    WidthByHeight,         // "WxH" (x or X): meshtex-render
    SideOrWidthByHeight,   // also "N" for N x N: meshtex-bake
};

struct ImageSize {
    int width = 0, height = 0;
};

// Parses --size: decimal integers W and H joined by x or X, or with
// SideOrWidthByHeight a single N for both. Only the form is checked; the
// range is the library's (render::check_render_options,
// bake::check_bake_options). Throws Error(Usage, "", "--size 'TEXT':
// expected WIDTHxHEIGHT, e.g. 512x512") for WidthByHeight, "--size 'TEXT':
// expected W or WxH, e.g. 1024 or 2048x1024" for SideOrWidthByHeight.
ImageSize parse_size(std::string_view text, SizeSyntax syntax);

// What an output image holds, which decides its colour handling.
enum class ImageContent {
    Colour,   // linear RGB: sRGB-encoded in integer files, linear in float ones
    Data,     // heights, normals, scalars: written as computed, tagged "Raw"
};

// How a program writes its output image.
struct ImageEncoding {
    std::string format;         // an image_extension (io.h): "png", "exr", "tif" ...
    int bits = 8;               // per channel (16 for half), as reported
    ImageWriteOptions write;    // pixel type and colour-space tag
    bool srgb = false;          // Colour to sRGB-encode before writing
};

// The encoding of a program with --bits (meshtex-bake, meshtex-normalmap):
// the format is `image_format` as given ("tiff" read as "tif"), else the
// extension of `output`; `bits` 0 means the default, 16 (half) for exr and
// 8 otherwise; the pixel type is pixel_type_for_bits's (io.h), `what`
// naming the image in its errors ("a normal map"). Colour is linear in exr
// and 32-bit files, sRGB otherwise. Throws Error(Usage, "", "the output
// format cannot come from the name: give --image-format") when neither
// names a format, and pixel_type_for_bits's errors for a format or depth it
// cannot write.
ImageEncoding image_encoding(const std::string& output, const std::string& image_format, int bits,
                             ImageContent content, std::string_view what);

// The encoding of meshtex-render's colour output (no --bits): the format is
// `image_format` read as an extension would be (any case), else the
// extension of `output`; any format the writer knows. exr is written as
// linear half, hdr and pfm as linear float, everything else as 8-bit sRGB.
// Throws the same Error(Usage) as image_encoding when no format is named.
ImageEncoding preview_encoding(const std::string& output, const std::string& image_format);

// Adds --png-level N to `app`, stored in `level` (start it at
// kDefaultPngLevel, io.h): libdeflate's level for the PNG the program
// writes, 0 (stored) to 12 (smallest); CLI11 refuses anything else as a
// usage error. Returns the option.
CLI::Option* add_png_level(CLI::App& app, int& level);

// Re-executes the program once with glibc's huge-page tunable set (when the
// kernel runs transparent huge pages in madvise mode), and its heap kept
// for reuse rather than given back (mmap and trim thresholds), so the large
// arrays of mesh programs cost far fewer page faults. Call first thing in main();
// returns at once when there is nothing to do. Set GLIBC_TUNABLES to any
// value naming glibc.malloc.hugetlb to opt out (e.g. glibc.malloc.hugetlb=0).
void enable_huge_pages(char** argv);

// "meshtex-info 0.1.0 (OpenMesh 9.0, Draco 1.5.5, ...)": the versions of the
// libraries this build links.
std::string version_string(const std::string& program);

}  // namespace meshtex::cli
