// PLY writer: binary little endian by default, or ASCII. Positions are
// doubles so round trips are exact; UVs per vertex, or as a MeshLab-style
// per-face `texcoord` list when they have seams; normals per vertex, with
// vertices split where corners of one vertex carry different normals.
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

constexpr uint32_t kNone = UINT32_MAX;

bool same_value(const Channel& channel, uint32_t a, uint32_t b) {
    return a == b || std::memcmp(channel.value(a), channel.value(b), channel.dimension * sizeof(double)) == 0;
}

// What the file holds: the mesh's vertices followed by copies split off at
// normal seams, one output vertex per corner, and per output vertex at most
// one normal and one UV. Without splits the mesh's own arrays are used, so
// the common case copies nothing.
struct Layout {
    size_t mesh_vertices = 0;
    std::vector<uint32_t> copies;              // output vertex mesh_vertices + i copies position copies[i]
    std::vector<uint32_t> split_corners;       // corner -> output vertex, only after splitting
    const uint32_t* corner_vertex = nullptr;   // split_corners or the mesh's face_vertices
    size_t corner_count = 0;
    std::vector<uint32_t> vertex_normal;       // output vertex -> normal value, kNone: unreferenced; empty: no normals
    std::vector<uint32_t> vertex_uv;           // likewise for UVs; empty with face_texcoords
    bool face_texcoords = false;               // UVs per corner in a face list (seams)
    bool wide_counts = false;                  // a list longer than 255: int list counts

    size_t vertex_count() const { return mesh_vertices + copies.size(); }
    uint32_t position(size_t v) const { return v < mesh_vertices ? uint32_t(v) : copies[v - mesh_vertices]; }
};

// The channel's value of each output vertex, or nullopt when two corners of
// one vertex carry different values (a seam).
std::optional<std::vector<uint32_t>> per_vertex_values(const Channel& channel, const Layout& layout) {
    std::vector<uint32_t> value(layout.vertex_count(), kNone);
    for (size_t c = 0; c < layout.corner_count; ++c) {
        uint32_t& v = value[layout.corner_vertex[c]];
        if (v == kNone) v = channel.indices[c];
        else if (!same_value(channel, v, channel.indices[c])) return std::nullopt;
    }
    return value;
}

// Gives each distinct normal of a vertex its own copy of the vertex, so that
// normal seams survive a format with one normal per vertex. The first copy
// keeps the vertex's index; further copies are appended, chained by `next`.
size_t split_at_normal_seams(const Mesh& mesh, Layout& layout) {
    const Channel& normal = mesh.normal;
    layout.split_corners = mesh.face_vertices;
    layout.corner_vertex = layout.split_corners.data();
    std::vector<uint32_t> next(layout.mesh_vertices, kNone);
    layout.vertex_normal.assign(layout.mesh_vertices, kNone);
    for (size_t c = 0; c < layout.corner_count; ++c) {
        uint32_t n = normal.indices[c], w = layout.split_corners[c];
        if (layout.vertex_normal[w] == kNone) layout.vertex_normal[w] = n;
        while (!same_value(normal, layout.vertex_normal[w], n)) {
            if (next[w] == kNone) {
                next[w] = uint32_t(layout.vertex_count());
                layout.copies.push_back(layout.position(w));
                layout.vertex_normal.push_back(n);
                next.push_back(kNone);
            }
            w = next[w];
        }
        layout.split_corners[c] = w;
    }
    return size_t(std::count_if(next.begin(), next.begin() + layout.mesh_vertices, [](uint32_t n) { return n != kNone; }));
}

Layout plan_layout(const Mesh& mesh, Diagnostics& diag) {
    Layout layout;
    layout.mesh_vertices = mesh.vertex_count();
    layout.corner_vertex = mesh.face_vertices.data();
    layout.corner_count = mesh.corner_count();
    if (mesh.normal.present()) {
        if (auto values = per_vertex_values(mesh.normal, layout)) {
            layout.vertex_normal = std::move(*values);
        } else {
            size_t split = split_at_normal_seams(mesh, layout);
            diag.warn(fmt::format("ply stores one normal per vertex: {} vertices split at normal seams ({} written)",
                                  split, layout.vertex_count()));
        }
    }
    if (mesh.uv.present()) {
        if (auto values = per_vertex_values(mesh.uv, layout)) layout.vertex_uv = std::move(*values);
        else layout.face_texcoords = true;
    }
    // uchar list counts hold 255: the corners, or twice the corners for texcoords.
    uint32_t widest = layout.face_texcoords ? 127 : 255;
    for (size_t f = 0; f < mesh.face_count(); ++f) layout.wide_counts |= mesh.face_size(f) > widest;
    if (layout.vertex_count() > size_t(INT32_MAX))
        throw Error(ExitStatus::Unsupported, "", "ply: more than 2^31 vertices do not fit 'int' vertex indices");
    return layout;
}

std::string write_header(const Mesh& mesh, const Layout& layout, const MeshWriteOptions& options) {
    std::string h = fmt::format("ply\nformat {} 1.0\ncomment generated by {}\n",
                                options.ascii ? "ascii" : "binary_little_endian", options.generator);
    h += fmt::format("element vertex {}\nproperty double x\nproperty double y\nproperty double z\n",
                     layout.vertex_count());
    if (!layout.vertex_normal.empty()) h += "property double nx\nproperty double ny\nproperty double nz\n";
    if (!layout.vertex_uv.empty()) h += "property double u\nproperty double v\n";
    const char* count = layout.wide_counts ? "int" : "uchar";
    h += fmt::format("element face {}\nproperty list {} int vertex_indices\n", mesh.face_count(), count);
    // double, not MeshLab's float: exact round trips matter more to us than
    // readers that only accept float (our reader takes any numeric type).
    if (layout.face_texcoords) h += fmt::format("property list {} double texcoord\n", count);
    h += "end_header\n";
    return h;
}

// The value of channel `index` (or zeros for kNone), component k.
double component(const Channel& channel, uint32_t index, int k) {
    return index == kNone ? 0.0 : channel.value(index)[k];
}

template <class Emit>
void emit_vertex(const Mesh& mesh, const Layout& layout, size_t v, Emit&& emit) {
    const Vec3& p = mesh.positions[layout.position(v)];
    emit(p.x), emit(p.y), emit(p.z);
    if (!layout.vertex_normal.empty())
        for (int k = 0; k < 3; ++k) emit(component(mesh.normal, layout.vertex_normal[v], k));
    if (!layout.vertex_uv.empty())
        for (int k = 0; k < 2; ++k) emit(component(mesh.uv, layout.vertex_uv[v], k));
}

class BinaryWriter {
public:
    explicit BinaryWriter(char* p) : p_(p) {}
    template <class T>
    void put(T value) {
        if constexpr (std::endian::native == std::endian::big && sizeof(T) > 1) {
            auto bits = swap_bytes(std::bit_cast<std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>>(value));
            std::memcpy(p_, &bits, sizeof bits);
        } else {
            std::memcpy(p_, &value, sizeof value);
        }
        p_ += sizeof(T);
    }
    void count(uint32_t n, bool wide) { wide ? put(int32_t(n)) : put(uint8_t(n)); }
    char* end() const { return p_; }

private:
    char* p_;
};

std::string write_binary(const Mesh& mesh, const Layout& layout, std::string out) {
    size_t doubles_per_vertex = 3 + (layout.vertex_normal.empty() ? 0 : 3) + (layout.vertex_uv.empty() ? 0 : 2);
    size_t count_size = layout.wide_counts ? 4 : 1;
    size_t lists = layout.face_texcoords ? 2 : 1;
    size_t header_size = out.size();
    size_t body = layout.vertex_count() * doubles_per_vertex * 8 + mesh.face_count() * count_size * lists +
                  mesh.corner_count() * (4 + (layout.face_texcoords ? 16 : 0));
    out.resize(header_size + body);
    BinaryWriter w(out.data() + header_size);
    for (size_t v = 0; v < layout.vertex_count(); ++v)
        emit_vertex(mesh, layout, v, [&](double x) { w.put(x); });
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        uint32_t b = mesh.face_begin(f), n = mesh.face_size(f);
        w.count(n, layout.wide_counts);
        for (uint32_t c = b; c < b + n; ++c) w.put(int32_t(layout.corner_vertex[c]));
        if (!layout.face_texcoords) continue;
        w.count(2 * n, layout.wide_counts);
        for (uint32_t c = b; c < b + n; ++c) w.put(mesh.uv.value(mesh.uv.indices[c])[0]), w.put(mesh.uv.value(mesh.uv.indices[c])[1]);
    }
    assert(w.end() == out.data() + out.size());
    return out;
}

template <class T>
void append_number(std::string& out, T value) {
    char buffer[32];
    auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr);
}

std::string write_ascii(const Mesh& mesh, const Layout& layout, std::string out) {
    out.reserve(out.size() + layout.vertex_count() * 64 + mesh.corner_count() * (layout.face_texcoords ? 48 : 8));
    for (size_t v = 0; v < layout.vertex_count(); ++v) {
        const char* separator = "";
        emit_vertex(mesh, layout, v, [&](double x) { out += separator, append_number(out, x), separator = " "; });
        out += '\n';
    }
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        uint32_t b = mesh.face_begin(f), n = mesh.face_size(f);
        append_number(out, n);
        for (uint32_t c = b; c < b + n; ++c) out += ' ', append_number(out, layout.corner_vertex[c]);
        if (layout.face_texcoords) {
            out += ' ', append_number(out, 2 * n);
            for (uint32_t c = b; c < b + n; ++c)
                for (int k = 0; k < 2; ++k) out += ' ', append_number(out, mesh.uv.value(mesh.uv.indices[c])[k]);
        }
        out += '\n';
    }
    return out;
}

}  // namespace

std::string write_ply(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag) {
    Layout layout = plan_layout(mesh, diag);
    std::string header = write_header(mesh, layout, options);
    return options.ascii ? write_ascii(mesh, layout, std::move(header)) : write_binary(mesh, layout, std::move(header));
}

}  // namespace meshtex::io
