// PLY reader.
//
// Format: Greg Turk, "The PLY Polygon File Format" (1994): a text header of
// `element` and `property` lines, then the element records in ASCII or
// binary (either byte order). Texture coordinates follow the conventions of
// MeshLab/vcglib: per vertex `u v` (or `s t`, `texture_u texture_v`,
// `texture_s texture_t`), or a per-face list `texcoord` holding u v for each
// corner of the face ("wedge" UVs, which keep seams). UV sets after the
// first are per-vertex `s1 t1`, `s2 t2`, ... as meshtex's writer names them.
//
// Vertices meshtex's writer split at UV and normal seams carry
// `meshtex_vertex`, the vertex each was copied from; the reader welds them
// back into that vertex (after checking that the copy has the same position
// and names a vertex that is no copy itself), so a PLY round trip keeps the
// mesh's vertices and every corner's values exactly. Vertices are never
// welded by position alone: coincident vertices may be apart on purpose.
//
// The reader never trusts a count: every element count is checked against
// the body's size before anything is reserved, and every list count against
// the bytes that remain.
#include "formats.h"

#include <fmt/format.h>

#include <bit>
#include <cassert>
#include <charconv>
#include <cstring>
#include <limits>
#include <optional>
#include <set>
#include <type_traits>

namespace meshtex::io {

namespace {

// ---------------------------------------------------------------------------
// Scalar types (Turk 1994, "property" types; the sized aliases are from
// later versions of the ply library and are common in practice).

enum class Scalar : uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

size_t scalar_size(Scalar s) {
    static constexpr size_t sizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
    return sizes[size_t(s)];
}

bool is_integer(Scalar s) { return s < Scalar::Float32; }

std::optional<Scalar> scalar_from_name(std::string_view name) {
    static constexpr std::pair<std::string_view, Scalar> names[] = {
        {"char", Scalar::Int8},     {"int8", Scalar::Int8},       {"uchar", Scalar::UInt8},
        {"uint8", Scalar::UInt8},   {"short", Scalar::Int16},     {"int16", Scalar::Int16},
        {"ushort", Scalar::UInt16}, {"uint16", Scalar::UInt16},   {"int", Scalar::Int32},
        {"int32", Scalar::Int32},   {"uint", Scalar::UInt32},     {"uint32", Scalar::UInt32},
        {"float", Scalar::Float32}, {"float32", Scalar::Float32}, {"double", Scalar::Float64},
        {"float64", Scalar::Float64}};
    for (auto [n, s] : names)
        if (n == name) return s;
    return std::nullopt;
}

// The range of an integer type, for checking ASCII values against their declaration.
std::pair<int64_t, int64_t> integer_range(Scalar s) {
    switch (s) {
        case Scalar::Int8: return {INT8_MIN, INT8_MAX};
        case Scalar::UInt8: return {0, UINT8_MAX};
        case Scalar::Int16: return {INT16_MIN, INT16_MAX};
        case Scalar::UInt16: return {0, UINT16_MAX};
        case Scalar::Int32: return {INT32_MIN, INT32_MAX};
        default: return {0, UINT32_MAX};
    }
}

// ---------------------------------------------------------------------------
// Header.

struct Property {
    std::string name;
    Scalar type;                       // the item type, for a list
    bool list = false;
    Scalar count_type = Scalar::UInt8;
};

struct Element {
    std::string name;
    uint64_t count = 0;
    std::vector<Property> properties;
    size_t line = 0;                   // header line, for errors

    bool has_lists() const {
        return std::any_of(properties.begin(), properties.end(), [](const Property& p) { return p.list; });
    }
    // Bytes of a binary record whose lists are all empty.
    size_t min_record_size() const {
        size_t size = 0;
        for (const Property& p : properties) size += scalar_size(p.list ? p.count_type : p.type);
        return size;
    }
};

enum class Encoding { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct Header {
    Encoding encoding = Encoding::Ascii;
    std::vector<Element> elements;
    size_t body_offset = 0;            // first byte after end_header's newline
    size_t body_line = 0;              // the line the body starts on
};

// A header longer than this is not a header (OpenMesh 9 hangs on a header cut
// inside `end_header`; we stop here instead).
constexpr size_t kMaxHeaderBytes = 64 * 1024;

std::vector<std::string_view> split_words(std::string_view line) {
    std::vector<std::string_view> words;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) words.push_back(line.substr(start, i - start));
    }
    return words;
}

class HeaderParser {
public:
    HeaderParser(std::string_view bytes, const MeshReadOptions& options) : bytes_(bytes), options_(options) {}

    Header parse() {
        std::string_view window = bytes_.substr(0, kMaxHeaderBytes);
        size_t pos = 0;
        bool have_format = false;
        for (;;) {
            size_t eol = window.find('\n', pos);
            if (eol == std::string_view::npos)
                fail(options_, "truncated or missing PLY header (no 'end_header' line in the first 64 KiB)");
            std::string_view line = window.substr(pos, eol - pos);
            if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
            pos = eol + 1;
            ++line_;
            if (line_ == 1) {
                if (line != "ply") error("not a PLY file (the first line is not 'ply')");
                continue;
            }
            std::vector<std::string_view> words = split_words(line);
            if (words.empty() || words[0] == "comment" || words[0] == "obj_info") continue;
            if (words[0] == "end_header") break;
            if (words[0] == "format") {
                parse_format(words);
                have_format = true;
            } else if (words[0] == "element") {
                parse_element(words);
            } else if (words[0] == "property") {
                parse_property(words);
            } else {
                error(fmt::format("unknown PLY header keyword '{}'", words[0]));
            }
        }
        if (!have_format) error("PLY header has no 'format' line");
        header_.body_offset = pos;
        header_.body_line = line_ + 1;
        return std::move(header_);
    }

private:
    [[noreturn]] void error(const std::string& what) { fail(options_, what, fmt::format("line {}", line_)); }

    void parse_format(const std::vector<std::string_view>& words) {
        if (words.size() != 3) error("expected 'format <encoding> 1.0'");
        if (words[1] == "ascii") header_.encoding = Encoding::Ascii;
        else if (words[1] == "binary_little_endian") header_.encoding = Encoding::BinaryLittleEndian;
        else if (words[1] == "binary_big_endian") header_.encoding = Encoding::BinaryBigEndian;
        else error(fmt::format("unknown PLY format '{}'", words[1]));
        if (words[2] != "1.0")
            throw Error(ExitStatus::Unsupported, options_.name,
                        fmt::format("unsupported PLY version '{}' (meshtex reads 1.0)", words[2]),
                        fmt::format("line {}", line_));
    }

    void parse_element(const std::vector<std::string_view>& words) {
        if (words.size() != 3) error("expected 'element <name> <count>'");
        Element element;
        element.name = words[1];
        element.line = line_;
        auto [end, ec] = std::from_chars(words[2].data(), words[2].data() + words[2].size(), element.count);
        if (ec != std::errc() || end != words[2].data() + words[2].size())
            error(fmt::format("invalid count '{}' for element '{}'", words[2], words[1]));
        for (const Element& e : header_.elements)
            if (e.name == element.name && (e.name == "vertex" || e.name == "face"))
                error(fmt::format("element '{}' declared twice", e.name));
        header_.elements.push_back(std::move(element));
    }

    Scalar type(std::string_view name) {
        if (auto s = scalar_from_name(name)) return *s;
        error(fmt::format("unknown PLY type '{}'", name));
    }

    void parse_property(const std::vector<std::string_view>& words) {
        if (header_.elements.empty()) error("property before any element");
        Property property;
        if (words.size() == 3 && words[1] != "list") {
            property.type = type(words[1]);
            property.name = words[2];
        } else if (words.size() == 5 && words[1] == "list") {
            property.list = true;
            property.count_type = type(words[2]);
            property.type = type(words[3]);
            property.name = words[4];
            if (!is_integer(property.count_type)) error("list count type must be an integer type");
        } else {
            error("expected 'property <type> <name>' or 'property list <count type> <item type> <name>'");
        }
        header_.elements.back().properties.push_back(std::move(property));
    }

    std::string_view bytes_;
    const MeshReadOptions& options_;
    Header header_;
    size_t line_ = 0;
};

// Rejects counts the body cannot hold, before anything is reserved: a binary
// record needs at least its fixed-size part, an ASCII number at least two
// bytes (a digit and a separator).
void check_counts(const Header& header, size_t body_size, const MeshReadOptions& options) {
    uint64_t remaining = body_size + (header.encoding == Encoding::Ascii);   // the last number needs no separator
    for (const Element& e : header.elements) {
        uint64_t record = header.encoding == Encoding::Ascii ? 2 * e.properties.size() : e.min_record_size();
        if (record && e.count > remaining / record)
            fail(options,
                 fmt::format("element '{}' claims {} records, more than the {} bytes after the header can hold",
                             e.name, e.count, body_size),
                 fmt::format("line {}", e.line));
        remaining -= e.count * record;
    }
}

// ---------------------------------------------------------------------------
// Body sources: the same element readers run over binary and ASCII bodies.

template <class T>
T swap_bytes(T v) {
    if constexpr (sizeof(T) == 2) return T(__builtin_bswap16(v));
    else if constexpr (sizeof(T) == 4) return T(__builtin_bswap32(v));
    else return T(__builtin_bswap64(v));
}

template <class T, bool kSwap>
T load(const char* p) {
    using Bits = std::conditional_t<sizeof(T) == 1, uint8_t,
                 std::conditional_t<sizeof(T) == 2, uint16_t, std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>>>;
    Bits bits;
    std::memcpy(&bits, p, sizeof bits);
    if constexpr (kSwap && sizeof(T) > 1) bits = swap_bytes(bits);
    return std::bit_cast<T>(bits);
}

// Where the readers are, for error messages.
struct Location {
    const char* element = "";
    uint64_t record = 0;
};

template <bool kSwap>
class BinarySource {
public:
    BinarySource(std::string_view bytes, size_t offset, const MeshReadOptions& options)
        : bytes_(bytes), pos_(offset), options_(options) {}

    Location at;
    static constexpr bool kBinary = true;

    double number(Scalar s) {
        need(scalar_size(s));
        const char* p = bytes_.data() + pos_;
        pos_ += scalar_size(s);
        return value_at(p, s);
    }

    // The value of type `s` stored at `p`, unchecked.
    static double value_at(const char* p, Scalar s) {
        switch (s) {
            case Scalar::Int8: return load<int8_t, kSwap>(p);
            case Scalar::UInt8: return load<uint8_t, kSwap>(p);
            case Scalar::Int16: return load<int16_t, kSwap>(p);
            case Scalar::UInt16: return load<uint16_t, kSwap>(p);
            case Scalar::Int32: return load<int32_t, kSwap>(p);
            case Scalar::UInt32: return load<uint32_t, kSwap>(p);
            case Scalar::Float32: return load<float, kSwap>(p);
            case Scalar::Float64: return load<double, kSwap>(p);
        }
        return 0;
    }

    int64_t integer(Scalar s) {
        assert(is_integer(s));
        return int64_t(number(s));   // exact: every integer type fits a double
    }

    // An upper bound on the scalars left, for reserving.
    size_t max_items() const { return bytes_.size() - pos_; }
    size_t offset() const { return pos_; }
    // The bytes from here to the end, and a move past `n` of them, for
    // readers that decode records in place.
    std::string_view rest() const { return bytes_.substr(pos_); }
    void advance(size_t n) { pos_ += n; }

    // Checks that a list of `count` items of type `s` fits in what remains.
    void check_list(int64_t count, Scalar s) {
        if (count < 0 || uint64_t(count) > (bytes_.size() - pos_) / scalar_size(s))
            fail(options_, fmt::format("list of {} items in {} {} runs past the end of the file", count, at.element, at.record),
                 fmt::format("byte {}", pos_));
    }

    void skip(const Property& p) {
        if (!p.list) {
            need(scalar_size(p.type));
            pos_ += scalar_size(p.type);
            return;
        }
        int64_t n = integer(p.count_type);
        check_list(n, p.type);
        pos_ += size_t(n) * scalar_size(p.type);
    }

    // Skips `count` records of `e`; records without lists are skipped at once.
    void skip_records(const Element& e) {
        at.element = e.name.c_str();
        if (!e.has_lists()) {
            uint64_t size = e.min_record_size();
            if (size && e.count > (bytes_.size() - pos_) / size) truncated();
            pos_ += e.count * size;
            return;
        }
        for (at.record = 0; at.record < e.count; ++at.record)
            for (const Property& p : e.properties) skip(p);
    }

private:
    void need(size_t n) {
        if (bytes_.size() - pos_ < n) truncated();
    }
    [[noreturn]] void truncated() {
        fail(options_, fmt::format("truncated PLY body in {} {}", at.element, at.record), fmt::format("byte {}", pos_));
    }

    std::string_view bytes_;
    size_t pos_;
    const MeshReadOptions& options_;
};

class AsciiSource {
public:
    AsciiSource(std::string_view bytes, size_t offset, size_t line, const MeshReadOptions& options)
        : bytes_(bytes), pos_(offset), line_(line), options_(options) {}

    Location at;
    static constexpr bool kBinary = false;

    double number(Scalar s) {
        if (is_integer(s)) return double(integer(s));
        std::string_view t = token();
        double value;
        auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
        if (ec != std::errc() || end != t.data() + t.size()) error(fmt::format("expected a number, found '{}'", t));
        return value;
    }

    int64_t integer(Scalar s) {
        std::string_view t = token();
        int64_t value;
        auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
        if (ec != std::errc() || end != t.data() + t.size()) error(fmt::format("expected an integer, found '{}'", t));
        auto [lo, hi] = integer_range(s);
        if (value < lo || value > hi) error(fmt::format("value {} out of range for its type", value));
        return value;
    }

    size_t max_items() const { return (bytes_.size() - pos_ + 1) / 2; }
    size_t offset() const { return pos_; }

    // Each item needs at least a digit and a separator.
    void check_list(int64_t count, Scalar) {
        if (count < 0 || uint64_t(count) > (bytes_.size() - pos_ + 1) / 2)
            error(fmt::format("list of {} items runs past the end of the file", count));
    }

    void skip(const Property& p) {
        if (!p.list) {
            token();
            return;
        }
        int64_t n = integer(p.count_type);
        check_list(n, p.type);
        for (int64_t i = 0; i < n; ++i) token();
    }

    void skip_records(const Element& e) {
        at.element = e.name.c_str();
        if (e.properties.empty()) return;   // records of nothing: no tokens
        for (at.record = 0; at.record < e.count; ++at.record)
            for (const Property& p : e.properties) skip(p);
    }

private:
    std::string_view token() {
        while (pos_ < bytes_.size() && is_space(bytes_[pos_])) line_ += bytes_[pos_++] == '\n';
        if (pos_ == bytes_.size()) error("truncated PLY body");
        size_t start = pos_;
        while (pos_ < bytes_.size() && !is_space(bytes_[pos_])) ++pos_;
        return bytes_.substr(start, pos_ - start);
    }
    static bool is_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

    [[noreturn]] void error(const std::string& what) {
        fail(options_, fmt::format("{} in {} {}", what, at.element, at.record), fmt::format("line {}", line_));
    }

    std::string_view bytes_;
    size_t pos_;
    size_t line_;
    const MeshReadOptions& options_;
};

// ---------------------------------------------------------------------------
// Element readers.

// One warning per dropped element or property name.
class DropWarnings {
public:
    explicit DropWarnings(Diagnostics& diag) : diag_(diag) {}
    void element(const Element& e) {
        if (seen_.insert(e.name).second) diag_.warn_unmodelled(fmt::format("ply: element '{}' dropped", e.name));
    }
    void property(const Element& e, const Property& p) {
        if (seen_.insert(e.name + "." + p.name).second)
            diag_.warn_unmodelled(fmt::format("ply: {} property '{}' dropped", e.name, p.name));
    }

private:
    Diagnostics& diag_;
    std::set<std::string> seen_;
};

enum VertexRole : uint8_t { X, Y, Z, NX, NY, NZ, U, V, SourceVertex, ExtraUv, Unused };

// Which vertex property feeds which role; normals and UVs only as complete sets.
struct VertexLayout {
    std::vector<VertexRole> roles;     // per property
    std::vector<uint32_t> extra_slot;  // per ExtraUv property: 2 * (set - 1) + component
    size_t extra_uv_sets = 0;          // UV sets 1, 2, ... as `s1 t1`, `s2 t2`, ...
    bool has_position = false, has_normal = false, has_uv = false, has_source = false;
};

VertexLayout vertex_layout(const Element& e, DropWarnings& drops) {
    VertexLayout layout;
    layout.roles.assign(e.properties.size(), Unused);
    auto find = [&](std::string_view name) {
        for (size_t i = 0; i < e.properties.size(); ++i)
            if (!e.properties[i].list && e.properties[i].name == name) return i;
        return e.properties.size();
    };
    auto assign = [&](std::initializer_list<std::string_view> names, VertexRole first) {
        std::vector<size_t> found;
        for (std::string_view n : names) found.push_back(find(n));
        if (std::find(found.begin(), found.end(), e.properties.size()) != found.end()) return false;
        for (size_t k = 0; k < found.size(); ++k) layout.roles[found[k]] = VertexRole(first + k);
        return true;
    };
    layout.has_position = assign({"x", "y", "z"}, X);
    layout.has_normal = assign({"nx", "ny", "nz"}, NX);
    layout.has_uv = assign({"u", "v"}, U) || assign({"s", "t"}, U) || assign({"texture_u", "texture_v"}, U) ||
                    assign({"texture_s", "texture_t"}, U);
    layout.extra_slot.assign(e.properties.size(), 0);
    for (;;) {   // UV sets after the first, in order up to the first missing one
        const size_t set = layout.extra_uv_sets + 1;
        const size_t s = find(fmt::format("s{}", set)), t = find(fmt::format("t{}", set));
        if (s == e.properties.size() || t == e.properties.size()) break;
        layout.roles[s] = layout.roles[t] = ExtraUv;
        layout.extra_slot[s] = uint32_t(2 * (set - 1));
        layout.extra_slot[t] = uint32_t(2 * (set - 1) + 1);
        layout.extra_uv_sets = set;
    }
    size_t source = find("meshtex_vertex");
    if (source < e.properties.size() && is_integer(e.properties[source].type)) {
        layout.roles[source] = SourceVertex;
        layout.has_source = true;
    }
    for (size_t i = 0; i < layout.roles.size(); ++i)
        if (layout.roles[i] == Unused) drops.property(e, e.properties[i]);
    return layout;
}

// What the elements give; assembled into a Mesh at the end.
struct PlyData {
    Mesh mesh;
    std::vector<double> vertex_uv, vertex_normal;
    std::vector<std::vector<double>> vertex_extra_uvs;   // UV sets 1, 2, ...: 2 per vertex each
    std::vector<int64_t> source;       // meshtex_vertex, when the file has it
    bool has_vertex_uv = false, has_vertex_normal = false, has_face_texcoord = false;
    uint64_t vertex_count = 0;         // declared by the header; faces may come first
    size_t short_faces = 0;
};

// The body's bytes parsed so far, for MeshReadOptions::progress: reported
// every kRecordsPerReport records, so the per-record loops stay tight.
class BodyProgress {
public:
    static constexpr uint64_t kRecordsPerReport = 1 << 16;
    BodyProgress(const ProgressSink& sink, size_t body_offset, size_t size)
        : counter_(sink, size - body_offset), counted_(body_offset) {}
    void at(size_t offset) {
        counter_.add(offset - counted_);
        counted_ = offset;
    }
    // Records decoded in parallel chunks: each chunk's bytes, from any
    // thread; then the offset after them all.
    void add(size_t bytes) { counter_.add(bytes); }
    void moved_to(size_t offset) { counted_ = offset; }

private:
    ProgressCounter counter_;
    size_t counted_;
};

// Records per chunk of the readers that decode records in parallel.
constexpr size_t kRecordGrain = size_t(1) << 15;

// Binary vertex records without lists all have one size, so chunks of them
// decode at once, in place, into arrays sized up front. A non-finite value
// fails at the first vertex that holds one, as the record-by-record loop
// does. The caller has checked that the records are all there.
template <class Source>
void read_fixed_vertices(const Element& e, const VertexLayout& layout, Source& src, PlyData& data,
                         const MeshReadOptions& options, BodyProgress& progress) {
    const size_t size = e.min_record_size(), count = e.count, properties = e.properties.size();
    std::vector<size_t> offset(properties, 0);
    for (size_t i = 1; i < properties; ++i) offset[i] = offset[i - 1] + scalar_size(e.properties[i - 1].type);
    const char* body = src.rest().data();
    data.mesh.positions.resize(count);
    if (layout.has_normal) data.vertex_normal.resize(3 * count);
    if (layout.has_uv) data.vertex_uv.resize(2 * count);
    if (layout.has_source) data.source.resize(count);
    data.vertex_extra_uvs.assign(layout.extra_uv_sets, std::vector<double>(2 * count));
    std::vector<uint64_t> bad((count + kRecordGrain - 1) / kRecordGrain, UINT64_MAX);   // per chunk
    parallel_for(count, kRecordGrain, [&](size_t first, size_t last) {
        double value[Unused + 1] = {};
        std::vector<double> extra(2 * layout.extra_uv_sets);
        for (size_t r = first; r < last; ++r) {
            const char* record = body + r * size;
            for (size_t i = 0; i < properties; ++i) {
                const double x = Source::value_at(record + offset[i], e.properties[i].type);
                if (layout.roles[i] == ExtraUv) extra[layout.extra_slot[i]] = x;
                else value[layout.roles[i]] = x;
            }
            if (!std::all_of(value, value + ExtraUv, [](double x) { return std::isfinite(x); }) ||
                !std::all_of(extra.begin(), extra.end(), [](double x) { return std::isfinite(x); })) {
                bad[first / kRecordGrain] = r;
                return;
            }
            data.mesh.positions[r] = {value[X], value[Y], value[Z]};
            if (layout.has_normal) std::copy(value + NX, value + NZ + 1, &data.vertex_normal[3 * r]);
            if (layout.has_uv) std::copy(value + U, value + V + 1, &data.vertex_uv[2 * r]);
            if (layout.has_source) data.source[r] = int64_t(value[SourceVertex]);   // exact: an integer type
            for (size_t n = 0; n < layout.extra_uv_sets; ++n)
                std::copy(&extra[2 * n], &extra[2 * n] + 2, &data.vertex_extra_uvs[n][2 * r]);
        }
        progress.add((last - first) * size);
    });
    for (uint64_t r : bad)
        if (r != UINT64_MAX) fail(options, fmt::format("non-finite value in vertex {}", r), fmt::format("vertex {}", r));
    src.advance(count * size);
    progress.moved_to(src.offset());
}

template <class Source>
void read_vertices(const Element& e, Source& src, PlyData& data, DropWarnings& drops, const MeshReadOptions& options,
                   BodyProgress& progress) {
    VertexLayout layout = vertex_layout(e, drops);
    if (!layout.has_position) fail(options, "vertex element has no x, y and z properties", fmt::format("line {}", e.line));
    data.has_vertex_normal = layout.has_normal;
    data.has_vertex_uv = layout.has_uv;
    if constexpr (Source::kBinary) {
        const size_t size = e.min_record_size();
        if (!e.has_lists() && size && e.count <= src.rest().size() / size)
            return read_fixed_vertices(e, layout, src, data, options, progress);
    }
    data.mesh.positions.reserve(e.count);
    if (layout.has_normal) data.vertex_normal.reserve(3 * e.count);
    if (layout.has_uv) data.vertex_uv.reserve(2 * e.count);
    if (layout.has_source) data.source.reserve(e.count);
    data.vertex_extra_uvs.resize(layout.extra_uv_sets);
    for (std::vector<double>& set : data.vertex_extra_uvs) set.reserve(2 * e.count);
    src.at.element = "vertex";
    double value[Unused + 1] = {};
    std::vector<double> extra(2 * layout.extra_uv_sets);
    for (src.at.record = 0; src.at.record < e.count; ++src.at.record) {
        for (size_t i = 0; i < layout.roles.size(); ++i) {
            if (e.properties[i].list) src.skip(e.properties[i]);
            else if (layout.roles[i] == ExtraUv) extra[layout.extra_slot[i]] = src.number(e.properties[i].type);
            else value[layout.roles[i]] = src.number(e.properties[i].type);
        }
        // Roles that are absent stay 0, so one check covers all.
        if (!std::all_of(value, value + ExtraUv, [](double x) { return std::isfinite(x); }) ||
            !std::all_of(extra.begin(), extra.end(), [](double x) { return std::isfinite(x); }))
            fail(options, fmt::format("non-finite value in vertex {}", src.at.record),
                 fmt::format("vertex {}", src.at.record));
        for (size_t n = 0; n < layout.extra_uv_sets; ++n)
            data.vertex_extra_uvs[n].insert(data.vertex_extra_uvs[n].end(), {extra[2 * n], extra[2 * n + 1]});
        data.mesh.positions.push_back({value[X], value[Y], value[Z]});
        if (layout.has_normal) data.vertex_normal.insert(data.vertex_normal.end(), {value[NX], value[NY], value[NZ]});
        if (layout.has_uv) data.vertex_uv.insert(data.vertex_uv.end(), {value[U], value[V]});
        if (layout.has_source) data.source.push_back(int64_t(value[SourceVertex]));   // exact: an integer type
        if (src.at.record % BodyProgress::kRecordsPerReport == 0) progress.at(src.offset());
    }
}

enum class FaceRole : uint8_t { Unused, Indices, TexCoord };

std::vector<FaceRole> face_roles(const Element& e, DropWarnings& drops, const MeshReadOptions& options) {
    std::vector<FaceRole> roles(e.properties.size(), FaceRole::Unused);
    bool have_indices = false, have_texcoord = false;
    for (size_t i = 0; i < roles.size(); ++i) {
        const Property& p = e.properties[i];
        if (p.list && !have_indices && (p.name == "vertex_indices" || p.name == "vertex_index")) {
            if (!is_integer(p.type))
                fail(options, fmt::format("face property '{}' must be a list of integers", p.name),
                     fmt::format("line {}", e.line));
            roles[i] = FaceRole::Indices;
            have_indices = true;
        } else if (p.list && !have_texcoord && p.name == "texcoord") {
            roles[i] = FaceRole::TexCoord;
            have_texcoord = true;
        } else {
            drops.property(e, p);
        }
    }
    if (!have_indices) fail(options, "face element has no vertex_indices list", fmt::format("line {}", e.line));
    return roles;
}

template <class Source>
void read_face_indices(const Property& p, Source& src, PlyData& data, const MeshReadOptions& options) {
    Mesh& mesh = data.mesh;
    int64_t n = src.integer(p.count_type);
    src.check_list(n, p.type);
    if (mesh.face_vertices.size() + uint64_t(n) > UINT32_MAX)
        fail(options, "more than 2^32 face corners", fmt::format("face {}", src.at.record));
    for (int64_t k = 0; k < n; ++k) {
        int64_t index = src.integer(p.type);
        if (index < 0 || uint64_t(index) >= data.vertex_count)
            fail(options, fmt::format("vertex index {} out of range ({} vertices)", index, data.vertex_count),
                 fmt::format("face {}", src.at.record));
        mesh.face_vertices.push_back(uint32_t(index));
    }
}

template <class Source>
void read_texcoords(const Property& p, Source& src, std::vector<double>& out, const MeshReadOptions& options) {
    int64_t n = src.integer(p.count_type);
    src.check_list(n, p.type);
    for (int64_t k = 0; k < n; ++k) {
        double t = src.number(p.type);
        if (!std::isfinite(t))
            fail(options, fmt::format("non-finite texcoord in face {}", src.at.record), fmt::format("face {}", src.at.record));
        out.push_back(t);
    }
}

// Where each record of a binary face element whose one list is the
// vertex indices begins, and where its corners begin; nullopt for records
// the record-by-record reader has to judge (a count that is negative, under
// 3 or runs past the end; more corners than 2^32), so that it reports what
// it always has.
struct FaceRecords {
    std::vector<uint64_t> offset;        // per record, from the start of `bytes`
    std::vector<uint32_t> corner_begin;  // per record, and the total
    uint64_t end = 0;                    // the bytes of all records
};

template <class Source>
std::optional<FaceRecords> locate_face_records(const Element& e, size_t list, std::string_view bytes) {
    size_t before = 0, after = 0;   // the fixed-size properties around the list
    for (size_t i = 0; i < e.properties.size(); ++i)
        (i < list ? before : after) += i == list ? 0 : scalar_size(e.properties[i].type);
    const Property& p = e.properties[list];
    const size_t count_size = scalar_size(p.count_type), item = scalar_size(p.type);
    FaceRecords records;
    records.offset.resize(e.count);
    records.corner_begin.resize(e.count + 1);
    uint64_t at = 0, corners = 0;
    for (size_t r = 0; r < e.count; ++r) {
        if (bytes.size() - at < before + count_size) return std::nullopt;
        const double n = Source::value_at(bytes.data() + at + before, p.count_type);
        if (n < 3 || n > double((bytes.size() - at - before - count_size) / item)) return std::nullopt;
        const uint64_t size = before + count_size + uint64_t(n) * item + after;
        if (bytes.size() - at < size || corners + uint64_t(n) > UINT32_MAX) return std::nullopt;
        records.offset[r] = at, records.corner_begin[r] = uint32_t(corners);
        at += size, corners += uint64_t(n);
    }
    records.corner_begin[e.count] = uint32_t(corners);
    records.end = at;
    return records;
}

// Binary faces whose one list is the vertex indices, decoded in parallel
// chunks once the records are located; an index out of range fails at the
// first face that holds one, as the record-by-record loop does. False (and
// nothing read) when the records need that loop.
template <class Source>
bool read_listed_faces(const Element& e, const std::vector<FaceRole>& roles, Source& src, PlyData& data,
                       const MeshReadOptions& options, BodyProgress& progress) {
    const size_t list = size_t(std::find(roles.begin(), roles.end(), FaceRole::Indices) - roles.begin());
    for (size_t i = 0; i < e.properties.size(); ++i)
        if (i != list && e.properties[i].list) return false;
    const std::string_view bytes = src.rest();
    const std::optional<FaceRecords> records = locate_face_records<Source>(e, list, bytes);
    if (!records) return false;
    size_t before = 0;
    for (size_t i = 0; i < list; ++i) before += scalar_size(e.properties[i].type);
    const Property& p = e.properties[list];
    const size_t first_item = before + scalar_size(p.count_type), item = scalar_size(p.type);
    Mesh& mesh = data.mesh;
    mesh.face_offsets = records->corner_begin;
    mesh.face_vertices.resize(records->corner_begin.back());
    struct Bad {
        uint64_t face = UINT64_MAX;
        int64_t index = 0;
    };
    std::vector<Bad> bad((e.count + kRecordGrain - 1) / kRecordGrain);   // per chunk, its first
    parallel_for(e.count, kRecordGrain, [&](size_t first, size_t last) {
        for (size_t r = first; r < last; ++r) {
            const char* items = bytes.data() + records->offset[r] + first_item;
            for (uint32_t c = records->corner_begin[r], k = 0; c < records->corner_begin[r + 1]; ++c, ++k) {
                const int64_t index = int64_t(Source::value_at(items + k * item, p.type));
                if (index < 0 || uint64_t(index) >= data.vertex_count) {
                    bad[first / kRecordGrain] = {r, index};
                    return;
                }
                mesh.face_vertices[c] = uint32_t(index);
            }
        }
        progress.add(size_t((last < e.count ? records->offset[last] : records->end) - records->offset[first]));
    });
    for (const Bad& b : bad)
        if (b.face != UINT64_MAX)
            fail(options, fmt::format("vertex index {} out of range ({} vertices)", b.index, data.vertex_count),
                 fmt::format("face {}", b.face));
    src.advance(records->end);
    progress.moved_to(src.offset());
    return true;
}

template <class Source>
void read_faces(const Element& e, Source& src, PlyData& data, DropWarnings& drops, const MeshReadOptions& options,
                BodyProgress& progress) {
    std::vector<FaceRole> roles = face_roles(e, drops, options);
    data.has_face_texcoord = std::count(roles.begin(), roles.end(), FaceRole::TexCoord) > 0;
    if constexpr (Source::kBinary)
        if (read_listed_faces(e, roles, src, data, options, progress)) return;
    Mesh& mesh = data.mesh;
    mesh.face_offsets.reserve(e.count + 1);
    mesh.face_vertices.reserve(std::min<uint64_t>(3 * e.count, src.max_items()));   // triangles, if the bytes allow
    std::vector<double> texcoord;
    src.at.element = "face";
    for (src.at.record = 0; src.at.record < e.count; ++src.at.record) {
        if (src.at.record % BodyProgress::kRecordsPerReport == 0) progress.at(src.offset());
        texcoord.clear();
        size_t begin = mesh.face_vertices.size();
        for (size_t i = 0; i < roles.size(); ++i) {
            if (roles[i] == FaceRole::Indices) read_face_indices(e.properties[i], src, data, options);
            else if (roles[i] == FaceRole::TexCoord) read_texcoords(e.properties[i], src, texcoord, options);
            else src.skip(e.properties[i]);
        }
        size_t corners = mesh.face_vertices.size() - begin;
        if (corners < 3) {
            mesh.face_vertices.resize(begin);
            ++data.short_faces;
            continue;
        }
        if (data.has_face_texcoord && texcoord.size() != 2 * corners)
            fail(options, fmt::format("texcoord list of {} values for a face of {} corners", texcoord.size(), corners),
                 fmt::format("face {}", src.at.record));
        mesh.face_offsets.push_back(uint32_t(mesh.face_vertices.size()));
        mesh.uv.values.insert(mesh.uv.values.end(), texcoord.begin(), texcoord.end());
    }
}

bool same_position(const Vec3& a, const Vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The first vertex whose meshtex_vertex does not name a vertex that is its
// own source and sits at the same position, or nullopt when all do.
std::optional<size_t> bad_source(const std::vector<int64_t>& source, const std::vector<Vec3>& positions) {
    for (size_t v = 0; v < source.size(); ++v) {
        int64_t s = source[v];
        if (s < 0 || uint64_t(s) >= source.size() || source[size_t(s)] != s ||
            !same_position(positions[v], positions[size_t(s)]))
            return v;
    }
    return std::nullopt;
}

// Merges each copy into the vertex its meshtex_vertex names: vertices that
// are their own source keep their order, copies take their source's new
// index. Channels keep their values, indexed per corner as before. A file
// whose sources do not hold (edited by another program) keeps its vertices,
// with a warning. Cost O(vertices + corners).
void weld_copies(PlyData& data, Diagnostics& diag) {
    Mesh& mesh = data.mesh;
    if (auto v = bad_source(data.source, mesh.positions)) {
        diag.warn(fmt::format("ply: meshtex_vertex of vertex {} names no vertex at its position: "
                              "vertices kept as the file has them",
                              *v));
        return;
    }
    std::vector<uint32_t> index(data.source.size());
    size_t kept = 0;
    for (size_t v = 0; v < data.source.size(); ++v)
        if (data.source[v] == int64_t(v)) mesh.positions[kept] = mesh.positions[v], index[v] = uint32_t(kept++);
    for (size_t v = 0; v < data.source.size(); ++v) index[v] = index[size_t(data.source[v])];
    mesh.positions.resize(kept);
    for (uint32_t& w : mesh.face_vertices) w = index[w];
}

// Turns per-vertex values and per-face texcoords into the mesh's channels,
// then welds split vertices.
Mesh assemble(PlyData&& data, Diagnostics& diag) {
    Mesh& mesh = data.mesh;
    if (data.short_faces) diag.warn(fmt::format("ply: {} faces with fewer than 3 corners skipped", data.short_faces));
    if (data.has_face_texcoord) {
        mesh.uv.indices.resize(mesh.corner_count());
        for (size_t c = 0; c < mesh.uv.indices.size(); ++c) mesh.uv.indices[c] = uint32_t(c);
        if (data.has_vertex_uv) diag.warn("ply: vertex UVs dropped in favour of the faces' texcoord lists");
    } else if (data.has_vertex_uv) {
        mesh.uv.values = std::move(data.vertex_uv);
        mesh.uv.indices = mesh.face_vertices;
    }
    if (data.has_vertex_normal) {
        mesh.normal.values = std::move(data.vertex_normal);
        mesh.normal.indices = mesh.face_vertices;
    }
    if (mesh.uv.present())
        for (std::vector<double>& set : data.vertex_extra_uvs)
            mesh.extra_uvs.push_back(Channel{2, std::move(set), mesh.face_vertices});
    if (!data.source.empty()) weld_copies(data, diag);
    return std::move(mesh);
}

template <class Source>
Mesh read_body(const Header& header, Source& src, size_t size, const MeshReadOptions& options, Diagnostics& diag) {
    PlyData data;
    DropWarnings drops(diag);
    BodyProgress progress(options.progress, header.body_offset, size);
    for (const Element& e : header.elements)
        if (e.name == "vertex") data.vertex_count = e.count;
    if (data.vertex_count > UINT32_MAX) fail(options, fmt::format("{} vertices are more than meshtex holds", data.vertex_count));
    for (const Element& e : header.elements) {
        if (e.name == "vertex") read_vertices(e, src, data, drops, options, progress);
        else if (e.name == "face") read_faces(e, src, data, drops, options, progress);
        else {
            drops.element(e);
            src.skip_records(e);
        }
    }
    return assemble(std::move(data), diag);
}
}  // namespace

bool sniff_ply(std::string_view bytes) { return bytes.starts_with("ply\n") || bytes.starts_with("ply\r\n"); }

Mesh read_ply(std::string_view bytes, const MeshReadOptions& options, Diagnostics& diag) {
    Header header = HeaderParser(bytes, options).parse();
    check_counts(header, bytes.size() - header.body_offset, options);
    switch (header.encoding) {
        case Encoding::Ascii: {
            AsciiSource src(bytes, header.body_offset, header.body_line, options);
            return read_body(header, src, bytes.size(), options, diag);
        }
        case Encoding::BinaryLittleEndian: {
            BinarySource<std::endian::native != std::endian::little> src(bytes, header.body_offset, options);
            return read_body(header, src, bytes.size(), options, diag);
        }
        case Encoding::BinaryBigEndian: {
            BinarySource<std::endian::native != std::endian::big> src(bytes, header.body_offset, options);
            return read_body(header, src, bytes.size(), options, diag);
        }
    }
    return {};
}

}  // namespace meshtex::io
