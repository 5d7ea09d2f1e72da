// PLY writer: binary little endian by default, or ASCII. Positions are
// doubles so round trips are exact.
//
// The default form is the one other programs read: one UV (`s t`, the names
// Blender and assimp look for) and one normal (`nx ny nz`) per vertex, with a
// vertex duplicated for each distinct (UV, normal) pair among its corners, so
// seams and hard edges survive; polygons are kept. No face property but
// `vertex_indices`: OpenMesh 9 does not skip other face lists unless asked to
// read custom properties, and reads the rest of each record as further faces
// (it kept 20,822 of 187,392 faces of an ASCII file with `texcoord` lists, and
// stopped after the first in binary). When vertices were split, each vertex
// also carries `meshtex_vertex`, the index of the vertex it was copied from
// (its own for the first copy), which the reader uses to weld the copies
// back, exactly and without guessing from positions. Readers that do not know
// it skip it, as they skip any scalar property they do not use.
//
// With MeshWriteOptions::ply_face_uvs, UVs go into MeshLab's per-face
// `texcoord` lists instead (corner by corner, no splits for UV seams), and
// only normal seams split vertices.
#include "flat_index.h"
#include "formats.h"

#include <fmt/format.h>

#include <bit>
#include <cassert>
#include <charconv>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>

namespace meshtex::io {

namespace {

constexpr uint32_t kNone = UINT32_MAX;

bool same_value(const Channel& channel, uint32_t a, uint32_t b) {
    return a == b || std::memcmp(channel.value(a), channel.value(b), channel.dimension * sizeof(double)) == 0;
}

// What the file holds: the mesh's vertices followed by the copies split off
// at seams, one output vertex per corner, and per output vertex at most one
// normal and one UV. Without splits the mesh's own arrays are used, so the
// common case copies nothing.
struct Layout {
    size_t mesh_vertices = 0;
    std::vector<uint32_t> copies;              // output vertex mesh_vertices + i copies vertex copies[i]
    std::vector<uint32_t> split_corners;       // corner -> output vertex, only after splitting
    const uint32_t* corner_vertex = nullptr;   // split_corners or the mesh's face_vertices
    size_t corner_count = 0;
    std::vector<uint32_t> vertex_normal;       // output vertex -> normal value, kNone: unreferenced; empty: no normals
    std::vector<uint32_t> vertex_uv;           // likewise for UVs; empty with face_texcoords
    bool face_texcoords = false;               // UVs per corner in a face list
    bool wide_counts = false;                  // a list longer than 255: int list counts

    size_t vertex_count() const { return mesh_vertices + copies.size(); }
    uint32_t source(size_t v) const { return v < mesh_vertices ? uint32_t(v) : copies[v - mesh_vertices]; }
    bool split() const { return !copies.empty(); }
};

// The channel's value of each mesh vertex, or nullopt when two corners of
// one vertex carry different values (a seam).
std::optional<std::vector<uint32_t>> per_vertex_values(const Mesh& mesh, const Channel& channel) {
    std::vector<uint32_t> value(mesh.vertex_count(), kNone);
    for (size_t c = 0; c < mesh.corner_count(); ++c) {
        uint32_t& v = value[mesh.face_vertices[c]];
        if (v == kNone) v = channel.indices[c];
        else if (!same_value(channel, v, channel.indices[c])) return std::nullopt;
    }
    return value;
}

// The bits of a corner's value in `channel`, or nothing when it is not split on.
void put_bits(const Channel* channel, size_t corner, uint64_t* out) {
    if (!channel) return;
    const double* value = channel->value(channel->indices[corner]);
    for (int k = 0; k < channel->dimension; ++k) out[k] = std::bit_cast<uint64_t>(value[k]);
}

// Gives each distinct (uv, normal) pair among a vertex's corners its own copy
// of the vertex (bit-identical values are one pair). The first pair met, in
// corner order, keeps the vertex's index; further copies are appended in the
// order they are met, so the layout depends on the mesh alone. `uv` and
// `normal` are the channels to split on (null: not split on). Cost: one hash
// insert per corner. Returns how many mesh vertices were split.
size_t split_at_seams(const Mesh& mesh, const Channel* uv, const Channel* normal, Layout& layout) {
    layout.split_corners.resize(layout.corner_count);
    layout.corner_vertex = layout.split_corners.data();
    if (uv) layout.vertex_uv.assign(layout.mesh_vertices, kNone);
    if (normal) layout.vertex_normal.assign(layout.mesh_vertices, kNone);
    std::vector<bool> claimed(layout.mesh_vertices, false), copied(layout.mesh_vertices, false);
    FlatIndex<uint64_t, 6> pairs(layout.mesh_vertices + layout.mesh_vertices / 4);   // key: vertex, u, v, nx, ny, nz
    std::vector<uint32_t> output_of_pair;
    for (size_t c = 0; c < layout.corner_count; ++c) {
        uint32_t w = mesh.face_vertices[c];
        FlatIndex<uint64_t, 6>::Key key{w, 0, 0, 0, 0, 0};
        put_bits(uv, c, &key[1]);
        put_bits(normal, c, &key[3]);
        auto [pair, inserted] = pairs.insert(key);
        if (inserted) {
            uint32_t out = w;
            if (claimed[w]) {
                out = uint32_t(layout.vertex_count());
                layout.copies.push_back(w);
                copied[w] = true;
                if (uv) layout.vertex_uv.push_back(kNone);
                if (normal) layout.vertex_normal.push_back(kNone);
            }
            claimed[w] = true;
            if (uv) layout.vertex_uv[out] = uv->indices[c];
            if (normal) layout.vertex_normal[out] = normal->indices[c];
            output_of_pair.push_back(out);
        }
        layout.split_corners[c] = output_of_pair[pair];
    }
    return size_t(std::count(copied.begin(), copied.end(), true));
}

// "UV", "normal" or "UV and normal": the seams a vertex was split at.
std::string seam_kinds(bool uv, bool normal) {
    return uv && normal ? "UV and normal" : uv ? "UV" : "normal";
}

Layout plan_layout(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag) {
    Layout layout;
    layout.mesh_vertices = mesh.vertex_count();
    layout.corner_vertex = mesh.face_vertices.data();
    layout.corner_count = mesh.corner_count();
    layout.face_texcoords = mesh.uv.present() && options.ply_face_uvs;
    const Channel* uv_channel = mesh.uv.present() && !layout.face_texcoords ? &mesh.uv : nullptr;
    const Channel* normal_channel = mesh.normal.present() ? &mesh.normal : nullptr;
    std::optional<std::vector<uint32_t>> uv, normal;
    if (uv_channel) uv = per_vertex_values(mesh, *uv_channel);
    if (normal_channel) normal = per_vertex_values(mesh, *normal_channel);
    bool uv_seams = uv_channel && !uv, normal_seams = normal_channel && !normal;
    if (uv_seams || normal_seams) {
        size_t split = split_at_seams(mesh, uv_channel, normal_channel, layout);
        diag.warn(fmt::format("ply stores one {} per vertex: {} vertices split at {} seams ({} written; meshtex "
                              "welds them back on reading, other programs see the seams as cuts)",
                              seam_kinds(uv_channel, normal_channel), split, seam_kinds(uv_seams, normal_seams),
                              layout.vertex_count()));
    } else {
        if (uv) layout.vertex_uv = std::move(*uv);
        if (normal) layout.vertex_normal = std::move(*normal);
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
    if (layout.split())
        h += "comment meshtex_vertex: the vertex a copy split off at a seam was copied from\n";
    h += fmt::format("element vertex {}\nproperty double x\nproperty double y\nproperty double z\n",
                     layout.vertex_count());
    if (!layout.vertex_normal.empty()) h += "property double nx\nproperty double ny\nproperty double nz\n";
    if (!layout.vertex_uv.empty()) h += "property double s\nproperty double t\n";
    if (layout.split()) h += "property int meshtex_vertex\n";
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

// Emits vertex v's doubles through `emit` and, when split, its source
// through `emit_index`.
template <class Emit, class EmitIndex>
void emit_vertex(const Mesh& mesh, const Layout& layout, size_t v, Emit&& emit, EmitIndex&& emit_index) {
    const Vec3& p = mesh.positions[layout.source(v)];
    emit(p.x), emit(p.y), emit(p.z);
    if (!layout.vertex_normal.empty())
        for (int k = 0; k < 3; ++k) emit(component(mesh.normal, layout.vertex_normal[v], k));
    if (!layout.vertex_uv.empty())
        for (int k = 0; k < 2; ++k) emit(component(mesh.uv, layout.vertex_uv[v], k));
    if (layout.split()) emit_index(layout.source(v));
}

template <class T>
T byte_swapped(T value) {
    using Bits = std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>;
    Bits bits = std::bit_cast<Bits>(value);
    if constexpr (sizeof(T) == 4) bits = __builtin_bswap32(bits);
    else bits = __builtin_bswap64(bits);
    return std::bit_cast<T>(bits);
}

class BinaryWriter {
public:
    explicit BinaryWriter(char* p) : p_(p) {}
    template <class T>
    void put(T value) {
        if constexpr (std::endian::native == std::endian::big && sizeof(T) > 1) value = byte_swapped(value);
        std::memcpy(p_, &value, sizeof value);
        p_ += sizeof(T);
    }
    void count(uint32_t n, bool wide) { wide ? put(int32_t(n)) : put(uint8_t(n)); }
    char* end() const { return p_; }

private:
    char* p_;
};

std::string write_binary(const Mesh& mesh, const Layout& layout, std::string out) {
    size_t doubles_per_vertex = 3 + (layout.vertex_normal.empty() ? 0 : 3) + (layout.vertex_uv.empty() ? 0 : 2);
    size_t vertex_size = doubles_per_vertex * 8 + (layout.split() ? 4 : 0);
    size_t count_size = layout.wide_counts ? 4 : 1;
    size_t lists = layout.face_texcoords ? 2 : 1;
    size_t header_size = out.size();
    size_t body = layout.vertex_count() * vertex_size + mesh.face_count() * count_size * lists +
                  mesh.corner_count() * (4 + (layout.face_texcoords ? 16 : 0));
    out.resize(header_size + body);
    BinaryWriter w(out.data() + header_size);
    for (size_t v = 0; v < layout.vertex_count(); ++v)
        emit_vertex(mesh, layout, v, [&](double x) { w.put(x); }, [&](uint32_t i) { w.put(int32_t(i)); });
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
        auto emit = [&](auto x) { out += separator, append_number(out, x), separator = " "; };
        emit_vertex(mesh, layout, v, emit, emit);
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
    Layout layout = plan_layout(mesh, options, diag);
    std::string header = write_header(mesh, layout, options);
    return options.ascii ? write_ascii(mesh, layout, std::move(header)) : write_binary(mesh, layout, std::move(header));
}

}  // namespace meshtex::io
