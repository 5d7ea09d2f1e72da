// STL reader and writer.
//
// Format: 3D Systems, "StereoLithography Interface Specification" (1988).
// Binary: an 80-byte header, a uint32 triangle count, then per triangle a
// float32 normal, three float32 vertices and a uint16 attribute (50 bytes),
// all little endian. ASCII: `solid name`, then per triangle `facet normal
// n n n` / `outer loop` / three `vertex x y z` / `endloop` / `endfacet`, and
// `endsolid name`.
//
// STL is a triangle soup: the reader welds corners at identical positions
// back into shared vertices so that topology (edges, seams, components) is
// recovered. Facet normals are dropped; they follow from the triangles.
#include "formats.h"
#include "text_scanner.h"

#include <fmt/format.h>

#include <bit>
#include <cassert>
#include <charconv>
#include <cstring>

namespace meshtex::io {

namespace {

constexpr size_t kHeaderSize = 84;    // 80 bytes of text + uint32 count
constexpr size_t kTriangleSize = 50;

// Welds positions that are bit for bit identical (-0 taken as +0) into one
// vertex, through an open-addressing table kept at most half full.
class Welder {
public:
    explicit Welder(std::vector<Vec3>& positions, size_t expected = 0) : positions_(positions) {
        slots_.assign(std::bit_ceil(std::max<size_t>(64, 2 * expected)), kEmpty);
    }

    uint32_t add(Vec3 p) {
        p = {p.x + 0.0, p.y + 0.0, p.z + 0.0};   // -0 + 0 is +0 (IEEE 754 §6.3)
        if (2 * (positions_.size() + 1) > slots_.size()) grow();
        size_t mask = slots_.size() - 1;
        for (size_t i = hash(p) & mask;; i = (i + 1) & mask) {
            if (slots_[i] == kEmpty) {
                slots_[i] = uint32_t(positions_.size());
                positions_.push_back(p);
                return slots_[i];
            }
            if (std::memcmp(&positions_[slots_[i]], &p, sizeof p) == 0) return slots_[i];
        }
    }

private:
    static constexpr uint32_t kEmpty = UINT32_MAX;

    static size_t hash(const Vec3& p) {
        uint64_t h = std::bit_cast<uint64_t>(p.x) * 0x9E3779B97F4A7C15ull;
        h = (h ^ std::bit_cast<uint64_t>(p.y)) * 0xC2B2AE3D27D4EB4Full;
        h = (h ^ std::bit_cast<uint64_t>(p.z)) * 0x165667B19E3779F9ull;
        return size_t(h ^ (h >> 32));
    }

    void grow() {
        slots_.assign(2 * slots_.size(), kEmpty);
        size_t mask = slots_.size() - 1;
        for (uint32_t v = 0; v < positions_.size(); ++v) {
            size_t i = hash(positions_[v]) & mask;
            while (slots_[i] != kEmpty) i = (i + 1) & mask;
            slots_[i] = v;
        }
    }

    std::vector<Vec3>& positions_;
    std::vector<uint32_t> slots_;
};

void add_triangle(Mesh& mesh, Welder& welder, const Vec3 (&corners)[3]) {
    for (const Vec3& p : corners) mesh.face_vertices.push_back(welder.add(p));
    mesh.face_offsets.push_back(uint32_t(mesh.face_vertices.size()));
}

bool finite(const Vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

float load_float(const char* p) {
    uint32_t bits;
    std::memcpy(&bits, p, 4);
    if constexpr (std::endian::native == std::endian::big) bits = __builtin_bswap32(bits);
    return std::bit_cast<float>(bits);
}

uint32_t load_count(std::string_view bytes) {
    uint32_t n;
    std::memcpy(&n, bytes.data() + 80, 4);
    if constexpr (std::endian::native == std::endian::big) n = __builtin_bswap32(n);
    return n;
}

Mesh read_binary(std::string_view bytes, const MeshReadOptions& options) {
    size_t count = load_count(bytes);
    Mesh mesh;
    mesh.face_offsets.reserve(count + 1);
    mesh.face_vertices.reserve(3 * count);
    Welder welder(mesh.positions, count);   // a closed mesh has about half as many vertices as triangles: no growth
    for (size_t t = 0; t < count; ++t) {
        const char* record = bytes.data() + kHeaderSize + t * kTriangleSize + 12;   // past the facet normal
        Vec3 corners[3];
        for (int k = 0; k < 3; ++k) {
            const char* p = record + 12 * k;
            corners[k] = {load_float(p), load_float(p + 4), load_float(p + 8)};
            if (!finite(corners[k]))
                fail(options, fmt::format("non-finite vertex in triangle {}", t),
                     fmt::format("byte {}", p - bytes.data()));
        }
        add_triangle(mesh, welder, corners);
    }
    return mesh;
}

// ASCII STL as whitespace-separated words with line numbers.
class Words {
public:
    Words(std::string_view text, const MeshReadOptions& options) : text_(text), options_(options) {}

    // The next word, or "" at the end of the text.
    std::string_view next() {
        while (pos_ < text_.size() && is_space(text_[pos_])) line_ += text_[pos_++] == '\n';
        size_t start = pos_;
        while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
        return text_.substr(start, pos_ - start);
    }

    // The rest of the current line (a solid's name).
    void skip_line() {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    }

    void expect(std::string_view keyword) {
        std::string_view word = next();
        if (!is_keyword(word, keyword)) error(fmt::format("expected '{}', found {}", keyword, quoted(word)));
    }

    double number() {
        std::string_view word = next();
        double value;
        auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
        if (ec != std::errc() || end != word.data() + word.size())
            error(fmt::format("expected a number, found {}", quoted(word)));
        return value;
    }

    // Keywords are lower case in the specification; some exporters shout.
    static bool is_keyword(std::string_view word, std::string_view keyword) {
        return word.size() == keyword.size() &&
               std::equal(word.begin(), word.end(), keyword.begin(), [](char a, char b) { return (a | 0x20) == b; });
    }

    static std::string quoted(std::string_view word) {
        return word.empty() ? "end of file" : fmt::format("'{}'", word.substr(0, 40));
    }

    [[noreturn]] void error(const std::string& what) { fail(options_, what, fmt::format("line {}", line_)); }

private:
    static bool is_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

    std::string_view text_;
    const MeshReadOptions& options_;
    size_t pos_ = 0;
    size_t line_ = 1;
};

void read_facet(Words& words, Mesh& mesh, Welder& welder) {
    words.expect("normal");
    for (int k = 0; k < 3; ++k) words.number();   // dropped: derivable, often wrong
    words.expect("outer");
    words.expect("loop");
    Vec3 corners[3];
    for (Vec3& p : corners) {
        words.expect("vertex");
        p.x = words.number(), p.y = words.number(), p.z = words.number();
        if (!finite(p)) words.error("non-finite vertex coordinate");
    }
    words.expect("endloop");
    words.expect("endfacet");
    add_triangle(mesh, welder, corners);
}

// One or more solids, each `solid name` ... `endsolid name`.
Mesh read_ascii(std::string_view text, const MeshReadOptions& options) {
    Mesh mesh;
    Welder welder(mesh.positions);
    Words words(text, options);
    words.expect("solid");
    words.skip_line();
    for (;;) {
        std::string_view word = words.next();
        if (Words::is_keyword(word, "facet")) {
            read_facet(words, mesh, welder);
        } else if (Words::is_keyword(word, "endsolid")) {
            words.skip_line();
            word = words.next();
            if (word.empty()) break;
            if (!Words::is_keyword(word, "solid"))
                words.error(fmt::format("expected 'solid' or the end of the file, found {}", Words::quoted(word)));
            words.skip_line();
        } else {
            words.error(fmt::format("expected 'facet' or 'endsolid', found {}", Words::quoted(word)));
        }
    }
    return mesh;
}

// ASCII STL starts with "solid" and, being text, holds no NUL byte; binary
// headers often start with "solid" too, but counts and attributes hold zeros.
bool is_ascii(std::string_view bytes) {
    size_t start = bytes.find_first_not_of(" \t\r\n");
    return start != std::string_view::npos && Words::is_keyword(bytes.substr(start, 5), "solid") &&
           bytes.find('\0') == std::string_view::npos;
}

Vec3 facet_normal(const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 n = cross(b - a, c - a);
    return std::isfinite(length(n)) ? normalized(n) : Vec3{};
}

void put_float(char*& p, double value) {
    uint32_t bits = std::bit_cast<uint32_t>(float(value));
    if constexpr (std::endian::native == std::endian::big) bits = __builtin_bswap32(bits);
    std::memcpy(p, &bits, 4);
    p += 4;
}

// 80 bytes of text that must not start with "solid", or sniffers would take
// the file for ASCII.
std::string header_text(const MeshWriteOptions& options) {
    std::string text = options.generator.substr(0, 80);
    if (text.empty() || Words::is_keyword(std::string_view(text).substr(0, 5), "solid")) text = "meshtex";
    text.resize(80, ' ');
    return text;
}

std::string write_binary(const Mesh& mesh, const MeshWriteOptions& options) {
    std::string out(kHeaderSize + kTriangleSize * mesh.face_count(), '\0');
    std::memcpy(out.data(), header_text(options).data(), 80);
    uint32_t count = uint32_t(mesh.face_count());
    if constexpr (std::endian::native == std::endian::big) count = __builtin_bswap32(count);
    std::memcpy(out.data() + 80, &count, 4);
    char* p = out.data() + kHeaderSize;
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t* v = mesh.face_vertices.data() + mesh.face_begin(f);
        const Vec3 &a = mesh.positions[v[0]], &b = mesh.positions[v[1]], &c = mesh.positions[v[2]];
        for (const Vec3& q : {facet_normal(a, b, c), a, b, c}) put_float(p, q.x), put_float(p, q.y), put_float(p, q.z);
        p += 2;   // attribute byte count: 0
    }
    return out;
}

void append_vector(std::string& out, const char* keyword, const Vec3& q) {
    out += keyword;
    char buffer[24];
    for (double x : {q.x, q.y, q.z}) {
        out += ' ';
        out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, float(x)).ptr);
    }
    out += '\n';
}

std::string write_ascii(const Mesh& mesh, const MeshWriteOptions& options) {
    std::string out = fmt::format("solid {}\n", options.generator);
    out.reserve(mesh.face_count() * 200);
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t* v = mesh.face_vertices.data() + mesh.face_begin(f);
        const Vec3 &a = mesh.positions[v[0]], &b = mesh.positions[v[1]], &c = mesh.positions[v[2]];
        append_vector(out, "facet normal", facet_normal(a, b, c));
        out += "  outer loop\n";
        for (const Vec3* q : {&a, &b, &c}) append_vector(out, "    vertex", *q);
        out += "  endloop\nendfacet\n";
    }
    out += fmt::format("endsolid {}\n", options.generator);
    return out;
}

}  // namespace

// Binary STL: an 80-byte header, a triangle count, 50 bytes per triangle;
// tested first because many binary headers begin with "solid". ASCII STL:
// "solid", and a facet further on.
bool sniff_stl(std::string_view bytes) {
    if (bytes.size() >= kHeaderSize && bytes.size() == kHeaderSize + kTriangleSize * uint64_t(load_count(bytes)))
        return true;
    std::string_view text = skip_space(bytes.substr(0, 1 << 16));
    text = skip_space(without_bom(text));
    return text.starts_with("solid") && text.find("facet") != std::string_view::npos;
}

Mesh read_stl(std::string_view bytes, const MeshReadOptions& options, Diagnostics& diag) {
    Mesh mesh;
    if (bytes.size() >= kHeaderSize && bytes.size() == kHeaderSize + kTriangleSize * uint64_t(load_count(bytes))) {
        mesh = read_binary(bytes, options);
    } else if (is_ascii(bytes)) {
        mesh = read_ascii(bytes, options);
    } else if (bytes.size() < kHeaderSize) {
        fail(options, fmt::format("too short for a binary STL ({} bytes; the header alone is 84)", bytes.size()));
    } else {
        uint32_t n = load_count(bytes);
        fail(options, fmt::format("binary STL size mismatch: {} triangles need {} bytes, the file has {}", n,
                                  kHeaderSize + kTriangleSize * uint64_t(n), bytes.size()));
    }
    diag.note(fmt::format("stl: {} corners welded into {} vertices; facet normals dropped (derivable)",
                          mesh.corner_count(), mesh.vertex_count()));
    return mesh;
}

std::string write_stl(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag) {
    assert(mesh.is_triangle_mesh());   // write_mesh triangulates for STL
    diag.note("stl: positions stored as 32-bit floats");
    return options.ascii ? write_ascii(mesh, options) : write_binary(mesh, options);
}

}  // namespace meshtex::io
