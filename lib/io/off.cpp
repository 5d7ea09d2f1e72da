// Object File Format (Geomview OFF), ASCII form: reader and writer.
//
// Reference: Geomview manual, "OFF Files": header keyword [ST][C][N][4][n]OFF,
// then "nv nf ne", nv vertex lines (x y z, then normal, colour and texture
// coordinates as the prefixes say), nf face lines "n i0 .. i(n-1)" with an
// optional colour. Vertex and face lines are read one per line, as nearly
// all writers produce them, so colours of any length are simply dropped.
#include "formats.h"
#include "text_scanner.h"

#include <fmt/format.h>

#include <cmath>

namespace meshtex::io {

namespace {

// What the header keyword's prefixes say each vertex line holds beyond xyz.
struct VertexExtras {
    bool texcoords = false, colours = false, normals = false;
};

std::string describe(const VertexExtras& extras) {
    std::string out;
    for (auto [present, name] : {std::pair{extras.normals, "normals"},
                                 {extras.colours, "colours"},
                                 {extras.texcoords, "texture coordinates"}})
        if (present) out += (out.empty() ? "" : ", ") + std::string(name);
    return out.empty() ? "values beyond xyz" : out;
}

class OffReader {
public:
    OffReader(std::string_view bytes, const MeshReadOptions& options, Diagnostics& diag)
        : in_(without_bom(bytes), {'#', false}), options_(options), diag_(diag) {}

    Mesh read() {
        read_keyword();
        read_counts();
        read_vertices();
        read_faces();
        if (in_.skip_empty_lines())
            diag_.warn(fmt::format("ignored data after the last face (from {})", in_.where()));
        report_dropped();
        return std::move(mesh_);
    }

private:
    [[noreturn]] void fail_here(const std::string& what) const { fail(options_, what, in_.where()); }
    [[noreturn]] void unsupported(const std::string& what) const {
        throw Error(ExitStatus::Unsupported, options_.name, what, in_.where());
    }

    // [ST][C][N][4][n]OFF, optionally followed by BINARY on the same line.
    void read_keyword() {
        if (!in_.skip_empty_lines()) fail_here("not an OFF file (no header)");
        std::string_view keyword = in_.token();
        std::string_view rest = keyword;
        auto take = [&](std::string_view prefix) {
            bool found = rest.substr(0, prefix.size()) == prefix;
            if (found) rest.remove_prefix(prefix.size());
            return found;
        };
        extras_.texcoords = take("ST");
        extras_.colours = take("C");
        extras_.normals = take("N");
        bool four = take("4"), n_dimensional = take("n");
        if (rest != "OFF") fail_here(fmt::format("not an OFF file (header {})", quote_token(keyword)));
        if (four || n_dimensional) unsupported(fmt::format("{} (4D or n-dimensional OFF) is not supported", keyword));
    }

    size_t count(std::string_view token, const char* what) {
        size_t value;
        if (token.empty()) fail_here(fmt::format("missing {} count", what));
        if (!parse_number(token, value)) fail_here(fmt::format("malformed {} count {}", what, quote_token(token)));
        return value;
    }

    // "nv nf [ne]" on one line (on the keyword's line for some writers); ne is
    // not needed. Counts are checked against the bytes left before anything
    // is reserved: a vertex needs at least 6 bytes ("0 0 0\n"), a face 2.
    void read_counts() {
        std::string_view first = in_.token();
        if (first == "BINARY") unsupported("binary OFF is not supported");
        if (first.empty()) {
            in_.next_line();
            if (!in_.skip_empty_lines()) fail_here("file ends before the vertex and face counts");
            first = in_.token();
        }
        vertex_total_ = count(first, "vertex");
        face_total_ = count(in_.token(), "face");
        if (std::string_view edges = in_.token(); !edges.empty()) count(edges, "edge");
        if (!in_.at_line_end()) fail_here("unexpected values after the vertex, face and edge counts");
        in_.next_line();
        const size_t left = in_.remaining() + 1;   // the last line may lack its line end
        if (vertex_total_ > left / 6 || face_total_ > left / 2 || vertex_total_ * 6 + face_total_ * 2 > left)
            fail_here(fmt::format("header claims {} vertices and {} faces, more than the {} bytes left can hold",
                                  vertex_total_, face_total_, in_.remaining()));
        mesh_.positions.reserve(vertex_total_);
        mesh_.face_offsets.reserve(face_total_ + 1);
        mesh_.face_vertices.reserve(std::min(3 * face_total_, left / 2));
    }

    // The next value of a vertex or face, which may continue on the next line.
    std::string_view value(const char* items, size_t done, size_t total) {
        if (!in_.skip_empty_lines()) fail_here(fmt::format("file ends after {} of {} {}", done, total, items));
        return in_.token();
    }

    void read_vertices() {
        for (size_t i = 0; i < vertex_total_; ++i) {
            double xyz[3];
            for (double& x : xyz) {
                std::string_view token = value("vertices", i, vertex_total_);
                if (!parse_number(token, x)) fail_here(fmt::format("malformed number {}", quote_token(token)));
                if (!std::isfinite(x)) fail_here(fmt::format("non-finite coordinate {}", quote_token(token)));
            }
            mesh_.positions.push_back({xyz[0], xyz[1], xyz[2]});
            vertices_with_extras_ += !in_.at_line_end();
            in_.next_line();
        }
    }

    void read_face(size_t f) {
        size_t n;
        std::string_view token = value("faces", f, face_total_);
        if (!parse_number(token, n)) fail_here(fmt::format("malformed face size {}", quote_token(token)));
        const size_t first = mesh_.face_vertices.size();
        for (size_t k = 0; k < n; ++k) {
            size_t index;
            token = value("faces", f, face_total_);
            if (!parse_number(token, index)) fail_here(fmt::format("malformed vertex index {}", quote_token(token)));
            if (index >= vertex_total_)
                fail_here(fmt::format("vertex index {} out of range ({} vertices)", index, vertex_total_));
            mesh_.face_vertices.push_back(uint32_t(index));
        }
        coloured_faces_ += !in_.at_line_end();
        in_.next_line();
        if (n < 3) {
            ++short_faces_;
            mesh_.face_vertices.resize(first);
            return;
        }
        if (mesh_.face_vertices.size() >= UINT32_MAX) fail_here("too many face corners");
        mesh_.face_offsets.push_back(uint32_t(mesh_.face_vertices.size()));
    }

    void read_faces() {
        for (size_t f = 0; f < face_total_; ++f) read_face(f);
    }

    void report_dropped() {
        if (vertices_with_extras_)
            diag_.warn_unmodelled(fmt::format("dropped per-vertex {} ({} vertices)", describe(extras_), vertices_with_extras_));
        if (coloured_faces_) diag_.warn_unmodelled(fmt::format("dropped colours of {} faces", coloured_faces_));
        if (short_faces_) diag_.warn(fmt::format("skipped {} faces with fewer than 3 vertices", short_faces_));
    }

    TextScanner in_;
    const MeshReadOptions& options_;
    Diagnostics& diag_;
    Mesh mesh_;
    VertexExtras extras_;
    size_t vertex_total_ = 0, face_total_ = 0;
    size_t vertices_with_extras_ = 0, coloured_faces_ = 0, short_faces_ = 0;
};

}   // namespace

// The first statement is a header keyword, alone or followed by white space.
bool sniff_off(std::string_view bytes) {
    std::string_view head = first_statement(bytes.substr(0, 1 << 16));
    for (std::string_view magic : {"OFF", "COFF", "NOFF", "CNOFF", "STOFF", "STCOFF"})
        if (head.starts_with(magic) &&
            (head.size() == magic.size() || std::isspace(static_cast<unsigned char>(head[magic.size()]))))
            return true;
    return false;
}

Mesh read_off(std::string_view bytes, const MeshReadOptions& options, Diagnostics& diag) {
    return OffReader(bytes, options, diag).read();
}

// OFF has no field for a generator, and comments are not read by every OFF
// reader, so the output is the bare format.
std::string write_off(const Mesh& mesh, const MeshWriteOptions&, Diagnostics&) {
    TextWriter out(32 + mesh.vertex_count() * 64 + mesh.face_count() * 4 + mesh.corner_count() * 9);
    out << "OFF\n" << mesh.vertex_count() << ' ' << mesh.face_count() << " 0\n";
    for (const Vec3& p : mesh.positions) out << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        out << mesh.face_size(f);
        for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c) out << ' ' << mesh.face_vertices[c];
        out << '\n';
    }
    return out.finish();
}

}   // namespace meshtex::io
