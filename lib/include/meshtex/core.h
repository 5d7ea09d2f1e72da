// meshtex core: the mesh and image data model, errors, and deterministic
// parallel loops. Every other module speaks in these types.
#pragma once

#include <meshtex/detail/uninitialized_allocator.h>
#include <meshtex/material.h>

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace meshtex {

// ---------------------------------------------------------------------------
// Small vector types. Geometry is double everywhere in the library.

struct Vec2 {
    double x = 0, y = 0;
    friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
    friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
    friend Vec2 operator*(Vec2 a, double s) { return {a.x * s, a.y * s}; }
    friend bool operator==(Vec2, Vec2) = default;
};

struct Vec3 {
    double x = 0, y = 0, z = 0;
    friend Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
    friend Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
    friend Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
    friend bool operator==(Vec3, Vec3) = default;
};

inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(Vec3 v) { return std::sqrt(dot(v, v)); }

// v scaled to unit length, as v * (1 / length(v)). A vector with no length
// to divide by gives `fallback` instead (the zero vector unless one is given;
// pass v itself to keep such a vector as it is): length 0, which includes a
// vector so short that its squared length underflows (every component below
// about 1e-162 in magnitude), and NaN, from a NaN component. Overflow is not
// caught: where the squared length is infinite (a component beyond about
// 1e154 in magnitude, or infinite) the result is 0 in each finite component
// and NaN in each infinite one, so a caller that can meet such vectors tests
// std::isfinite(length(v)) first. Cost: a square root and a division.
inline Vec3 normalized(Vec3 v, Vec3 fallback = {}) {
    const double l = length(v);
    return l > 0 ? v * (1 / l) : fallback;
}

inline double cross2(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

// ---------------------------------------------------------------------------
// Mesh: a polygon mesh as flat arrays, the shape of OBJ, of OpenSubdiv's
// TopologyDescriptor and of Draco's corners, so seams cost nothing.
//
// Face f has corners face_offsets[f] .. face_offsets[f+1]-1; corner c refers
// to position face_vertices[c]. A face-varying channel has its own value
// array and, when present, one index per corner, so a vertex on a UV seam
// simply has two corners pointing at two UV values.

struct Channel {
    int dimension = 0;                // components per value (uv 2, normal 3, tangent 4)
    std::vector<double> values;       // value_count() * dimension numbers
    std::vector<uint32_t> indices;    // one per corner, or empty: channel absent

    bool present() const { return !indices.empty(); }
    size_t value_count() const { return dimension ? values.size() / dimension : 0; }
    const double* value(size_t i) const { return values.data() + i * dimension; }
};

// OpenSubdiv-style sharpness: 0 smooth, 10 or more infinitely sharp.
struct EdgeCrease {
    uint32_t v0, v1;
    double sharpness;
};
struct VertexCorner {
    uint32_t vertex;
    double sharpness;
};

struct Mesh {
    std::vector<Vec3> positions;
    std::vector<uint32_t> face_offsets{0};   // face_count() + 1 entries, starts at 0
    std::vector<uint32_t> face_vertices;     // one position index per corner

    Channel uv{2, {}, {}};          // UV origin bottom left (OBJ convention)
    Channel normal{3, {}, {}};
    Channel tangent{4, {}, {}};     // xyz + handedness sign (MikkTSpace)
    // UV sets after the first (`uv` is set 0): glTF's TEXCOORD_1, 2, ..., a
    // lightmap set. Each is a present 2-D channel; see uv_set().
    std::vector<Channel> extra_uvs;

    std::vector<EdgeCrease> creases;
    std::vector<VertexCorner> corners;

    // Materials (material.h) and one index into them per face, or no
    // indices: the mesh has no material binding. A program that rebuilds
    // faces carries face_material along (a split face's parts keep its
    // material).
    std::vector<Material> materials;
    std::vector<uint32_t> face_material;

    size_t vertex_count() const { return positions.size(); }
    size_t face_count() const { return face_offsets.size() - 1; }
    size_t corner_count() const { return face_vertices.size(); }
    uint32_t face_size(size_t f) const { return face_offsets[f + 1] - face_offsets[f]; }
    uint32_t face_begin(size_t f) const { return face_offsets[f]; }

    // Appends a face over the given position indices; channel indices are the
    // caller's to append (or none).
    void add_face(std::initializer_list<uint32_t> vertices);
    bool is_triangle_mesh() const;
};

// The mesh's per-corner channels: uv, normal, tangent, then the extra UV
// sets. Code that rebuilds corners (fans, splits, face selections) carries
// every one of them through this list, so a new channel cannot be missed.
std::vector<Channel*> corner_channels(Mesh& mesh);
std::vector<const Channel*> corner_channels(const Mesh& mesh);

// The number of UV sets: 0 without UVs, else 1 + extra_uvs.size().
size_t uv_set_count(const Mesh& mesh);
// UV set n: set 0 is mesh.uv, set n > 0 is extra_uvs[n - 1]. Precondition:
// n < uv_set_count(mesh) (or n == 0).
const Channel& uv_set(const Mesh& mesh, size_t n);
// Makes UV set n the mesh's `uv` by exchanging it with set 0, so code that
// reads or writes `uv` works on set n; a second call with the same n
// restores the order. n == uv_set_count(mesh) (and n > 0) first appends an
// empty set, so a program can write a new set n there and swap it into
// place (meshtex-atlas --uv-set 1). Precondition: n <= uv_set_count(mesh).
void swap_uv_sets(Mesh& mesh, size_t n);

// Checks the structural invariants every reader must establish: offsets
// monotonic from 0, faces of 3 or more corners, indices in range, channel
// index arrays empty or one per corner, extra UV sets 2-D, present and only
// beside a present uv, values finite, crease and corner
// vertices in range, face_material empty or one index per face below
// materials.size(). Returns an empty string when valid, else what is wrong
// (with the first offending element) for the caller to put in an Error.
std::string find_mesh_defect(const Mesh& mesh);

// Splits every face of more than three corners into a fan of triangles,
// carrying face-varying indices and face materials along. Faces that are already triangles keep
// their order; a face of n corners becomes n-2 consecutive triangles.
// Cost O(corners). Returns how many faces were split.
size_t triangulate(Mesh& mesh);

// Whether a material the mesh's faces use has a texture bound (to UV set
// `uv_set` when given).
bool has_bound_textures(const Mesh& mesh, std::optional<uint32_t> uv_set = std::nullopt);

// Unit area-weighted vertex normals: each face adds its vector area
// (Newell's method, so non-planar polygons count fairly) to its vertices.
// Zero for a vertex without face area. Cost O(corners).
std::vector<Vec3> smooth_vertex_normals(const Mesh& mesh, const std::vector<Vec3>& positions);

// Replaces the normal channel with smooth_vertex_normals, one per vertex.
void set_smooth_normals(Mesh& mesh);

// Axis-aligned bounding box of the positions (empty mesh: min > max).
struct Box3 {
    Vec3 min{HUGE_VAL, HUGE_VAL, HUGE_VAL};
    Vec3 max{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    bool empty() const { return min.x > max.x; }
    Vec3 size() const { return max - min; }
};
Box3 bounding_box(const std::vector<Vec3>& points);
// The length of a non-empty box's diagonal, without overflow in between
// (the plain sum of squares, or std::hypot when that overflows, so boxes
// near 1e200 get their length and every other box the usual digits); +inf
// only when the length itself exceeds double's range (a mesh spanning
// -1e308 to 1e308), which callers report as input they cannot handle.
double diagonal_length(const Box3& box);

// The largest |coordinate| among `points` (0 for none).
double largest_coordinate(const std::vector<Vec3>& points);
// The power of two 2^floor(log2 magnitude), 1 for 0 or a non-finite value:
// computing in units of it keeps squares of coordinates up to `magnitude`
// from overflowing, and, being a power of two, changes no digit.
double power_of_two_unit(double magnitude);

// ---------------------------------------------------------------------------
// Image: float data for data maps (height, normal, masks), any channel
// count, rows from the top, channels interleaved. No colour space is implied;
// the io module never converts.

struct Image {
    int width = 0, height = 0, channels = 0;
    std::vector<float, detail::UninitializedAllocator<float>> pixels;   // width * height * channels

    // Tag for an image whose every pixel the caller writes: its pixels are
    // left unwritten (detail::UninitializedAllocator), not zeroed first.
    struct Unfilled {};

    Image() = default;
    Image(int w, int h, int c) : width(w), height(h), channels(c), pixels(size_t(w) * h * c, 0.0f) {}
    Image(int w, int h, int c, Unfilled) : width(w), height(h), channels(c) { pixels.resize(size_t(w) * h * c); }
    float& at(int x, int y, int c) { return pixels[(size_t(y) * width + x) * channels + c]; }
    float at(int x, int y, int c) const { return pixels[(size_t(y) * width + x) * channels + c]; }
    bool empty() const { return pixels.empty(); }
};

// ---------------------------------------------------------------------------
// Errors. Library functions throw Error for anything a user's input or
// environment can cause; the exit status travels with it so programs map it
// without guessing. Broken internal preconditions are asserts.

enum class ExitStatus : int {
    Success = 0,
    ProblemsFound = 1,     // ran, but found problems (check, diff over threshold)
    Usage = 2,
    InvalidInput = 3,      // unreadable or invalid input
    OutputFailed = 4,      // output could not be written
    Unsupported = 5,       // unsupported feature or format
    Internal = 70,
};

// A message about a parameter names it by its C++ name, relative to namespace
// meshtex, never by a program's flag: the library has callers that are not
// programs, and one parameter is set by different flags in different programs.
// The forms, all unambiguous across modules (hence the namespace: normalmap
// and io both have image options):
//   a field of an options struct    uv::AtlasOptions::resolution
//   a field of a member struct      render::RenderOptions::framing.fov_y
//   fields given as one value       render::RenderOptions::{width,height}
//   an enumerator, standing for the setting of the one field of its type
//                                   subdiv::Boundary::None
//   an argument of a function       pixel_type_for_bits(bits)
//   a function                      check::rules()
// The Error lists the names its message holds (parameters()), so a program
// can put its own names in their place without parsing the prose: cli's
// Program does, for the parameters it binds to its flags (cli.h). Plain
// descriptions ("the tolerance must be a finite positive number") name no
// parameter, and a pointer to another program ("assign them with
// meshtex-uv") is right whoever calls; neither is listed.
class Error : public std::runtime_error {
public:
    // file: the file the problem is in ("" if none, "-" for standard input);
    // where: a location inside it ("line 12", "byte 84", "face 3"), or "".
    Error(ExitStatus status, std::string file, const std::string& what, std::string where = {})
        : std::runtime_error(what), status_(status), file_(std::move(file)), where_(std::move(where)) {}
    ExitStatus status() const { return status_; }
    const std::string& file() const { return file_; }
    const std::string& where() const { return where_; }

    // The parameters the message names, each spelled in what() exactly as
    // listed, in no particular order.
    const std::vector<std::string>& parameters() const { return parameters_; }
    // Adds `names` to parameters(); each must occur in what(). Returns *this,
    // for `throw Error(...).naming({"uv::AtlasOptions::resolution"})`.
    Error& naming(std::vector<std::string> names) {
        for (std::string& name : names) {
            assert(std::string_view(what()).find(name) != std::string_view::npos);
            parameters_.push_back(std::move(name));
        }
        return *this;
    }

private:
    ExitStatus status_;
    std::string file_, where_;
    std::vector<std::string> parameters_;
};

// Warnings and notes that a library call wants the user to see (data dropped
// by a writer, faces changed by a reader). Programs print them to stderr.
struct Diagnostics {
    std::vector<std::string> warnings;
    std::vector<std::string> notes;    // shown with -v
    // The parameters the warnings and notes name, as in Error::parameters().
    std::vector<std::string> parameters;
    // Indices of the warnings that only drop data meshtex does not model
    // (groups, materials, colours, unknown attributes), as opposed to
    // changes to the geometry, topology or attributes it does model.
    std::vector<size_t> unmodelled;
    void warn(std::string message) { warnings.push_back(std::move(message)); }
    // A warning naming `names` (each must occur in `message`).
    void warn(std::string message, const std::vector<std::string>& names) {
        for (const std::string& name : names) {
            assert(message.find(name) != std::string::npos);
            parameters.push_back(name);
        }
        warn(std::move(message));
    }
    void warn_unmodelled(std::string message) {
        unmodelled.push_back(warnings.size());
        warnings.push_back(std::move(message));
    }
    void note(std::string message) { notes.push_back(std::move(message)); }
};

// ---------------------------------------------------------------------------
// Deterministic parallel loops. The range is cut into chunks of `grain`
// items that do not depend on the thread count, so a loop whose chunks write
// disjoint outputs, and a reduction combined in chunk order, give identical
// results for any number of threads.

// Limits every later parallel loop to n threads (0: all cores).
void set_thread_count(int n);
int thread_count();

// Calls body(begin, end) for consecutive chunks of [0, count), possibly on
// several threads at once.
void parallel_for(size_t count, size_t grain, const std::function<void(size_t, size_t)>& body);

// Progress of one long library call (meshtex(7), --progress): called with
// the work done so far and the work in all, in units the call chooses
// (texels, faces, bytes). Calls never overlap and `done` never decreases;
// the last call has done == total. A program connects it to its progress
// bar; an empty sink costs nothing. Progress never changes a result.
using ProgressSink = std::function<void(size_t done, size_t total)>;

// Counts the finished work of one call for a ProgressSink from any thread,
// and calls the sink at a bounded rate: when another thousandth of `total`
// is done, and at finish(). Meant for per-chunk updates (one atomic add per
// chunk), never per element.
class ProgressCounter {
public:
    ProgressCounter(const ProgressSink& sink, size_t total);
    ~ProgressCounter();   // finish()
    ProgressCounter(const ProgressCounter&) = delete;
    ProgressCounter& operator=(const ProgressCounter&) = delete;
    // Thread-safe.
    void add(size_t amount);
    // Reports done == total, once.
    void finish();

private:
    void report(size_t done);
    const ProgressSink* sink_;
    size_t total_;
    std::atomic<size_t> done_{0}, step_{0};
    std::mutex mutex_;
    size_t reported_ = 0;
    bool finished_ = false;
};

// parallel_for that adds each chunk's item count to `progress` when the
// chunk is done; chunking, and so the results, are those of parallel_for.
void parallel_for(size_t count, size_t grain, const std::function<void(size_t, size_t)>& body,
                  ProgressCounter& progress);

// Work that grows as it runs: runs every task of `tasks`, and every task a
// running task adds through the TaskFeed it is given, possibly on several
// threads at once and in an order that varies with the thread count. For
// work whose results the caller puts in an order of its own (charts that
// are split and flattened again, gathered sorted at the end), so that the
// thread count changes nothing. Tasks given first are started first, so
// put the longest first. With one thread the tasks run on the caller.
class TaskFeed {
public:
    virtual void add(std::function<void(TaskFeed&)> task) = 0;

protected:
    ~TaskFeed() = default;
};
void parallel_tasks(std::vector<std::function<void(TaskFeed&)>> tasks);

// Reduces chunk results in chunk order: result = combine(...combine(combine(
// identity, chunk0), chunk1)..., chunkN).
template <class T, class ChunkFn, class CombineFn>
T parallel_reduce(size_t count, size_t grain, T identity, ChunkFn chunk, CombineFn combine) {
    if (grain == 0) grain = 1;
    size_t chunks = (count + grain - 1) / grain;
    std::vector<T> partial(chunks, identity);
    parallel_for(chunks, 1, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i)
            partial[i] = chunk(i * grain, std::min(count, (i + 1) * grain));
    });
    T result = identity;
    for (auto& p : partial) result = combine(std::move(result), std::move(p));
    return result;
}

// ---------------------------------------------------------------------------
// Names of values, for flags, config files and reports. Every enum a user
// names has a table of NamedValue beside it in its module's header, and
// from the table `std::string_view name(E)` and
// `std::optional<E> parse_e(std::string_view)`; programs build their flag
// choices from the same table (cli::add_choice). A value may have more than
// one name (an alias); name() gives the first.

template <class T>
struct NamedValue {
    std::string_view name;
    T value;
};

// The first name of `value` in `table`, or "" when it has none.
template <class T>
constexpr std::string_view name_in(std::span<const NamedValue<std::type_identity_t<T>>> table, const T& value) {
    for (const NamedValue<T>& entry : table)
        if (entry.value == value) return entry.name;
    return {};
}

// The value `name` names in `table` (exact, case-sensitive), or nullopt.
// T is given: parse_in<Filter>(kFilterNames, text).
template <class T>
constexpr std::optional<T> parse_in(std::span<const NamedValue<std::type_identity_t<T>>> table, std::string_view name) {
    for (const NamedValue<T>& entry : table)
        if (entry.name == name) return entry.value;
    return std::nullopt;
}

// The coordinate axes by name, as --axis flags take them.
inline constexpr NamedValue<Vec3> kAxisNames[] = {{"x", {1, 0, 0}}, {"y", {0, 1, 0}}, {"z", {0, 0, 1}}};

}  // namespace meshtex
