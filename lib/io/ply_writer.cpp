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
// UV sets after the first are further vertex properties `s1 t1`, `s2 t2`,
// ..., split on like the first. With MeshWriteOptions::ply_face_uvs, UV set 0
// goes into MeshLab's per-face `texcoord` lists instead (corner by corner, no
// splits for its seams), and only normal and further UV seams split vertices.
#include "flat_index.h"
#include "formats.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cassert>
#include <charconv>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>

namespace meshtex::io {

namespace {

constexpr uint32_t kNone = UINT32_MAX;

bool same_value(const Channel& channel, uint32_t a, uint32_t b) {
    return a == b || std::memcmp(channel.value(a), channel.value(b), channel.dimension * sizeof(double)) == 0;
}

// A channel written per output vertex, and the value each vertex takes.
struct VertexChannel {
    const Channel* channel;
    std::vector<std::string> names;   // one property per component
    std::vector<uint32_t> value;      // output vertex -> value index, kNone: unreferenced
};

// What the file holds: the mesh's vertices followed by the copies split off
// at seams, one output vertex per corner, and per output vertex at most one
// value of each channel written per vertex. Without splits the mesh's own
// arrays are used, so the common case copies nothing.
struct Layout {
    size_t mesh_vertices = 0;
    std::vector<uint32_t> copies;              // output vertex mesh_vertices + i copies vertex copies[i]
    std::vector<uint32_t> split_corners;       // corner -> output vertex, only after splitting
    const uint32_t* corner_vertex = nullptr;   // split_corners or the mesh's face_vertices
    size_t corner_count = 0;
    std::vector<VertexChannel> vertex_channels;  // normal, then the UV sets written per vertex, in file order
    bool face_texcoords = false;               // UV set 0 per corner in a face list
    bool wide_counts = false;                  // a list longer than 255: int list counts

    size_t vertex_count() const { return mesh_vertices + copies.size(); }
    uint32_t source(size_t v) const { return v < mesh_vertices ? uint32_t(v) : copies[v - mesh_vertices]; }
    bool split() const { return !copies.empty(); }
    size_t doubles_per_vertex() const {
        size_t n = 3;
        for (const VertexChannel& c : vertex_channels) n += size_t(c.channel->dimension);
        return n;
    }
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

// One id per value index of `channel`, equal for bit-identical values, so
// corners compare by id. Cost: one hash insert per value.
std::vector<uint32_t> value_ids(const Channel& channel) {
    FlatIndex<uint64_t, 4> index(channel.value_count());
    std::vector<uint32_t> ids(channel.value_count());
    for (size_t i = 0; i < ids.size(); ++i) {
        FlatIndex<uint64_t, 4>::Key key{};
        std::memcpy(key.data(), channel.value(i), sizeof(double) * size_t(channel.dimension));
        ids[i] = index.insert(key).first;
    }
    return ids;
}

// Gives each distinct tuple of values (bit-identical values are one) of the
// per-vertex channels among a vertex's corners its own copy of the vertex.
// The first tuple met, in corner order, keeps the vertex's index; further
// copies are appended in the order they are met, so the layout depends on
// the mesh alone. A vertex's copies are chained, so a corner finds its copy
// in a comparison or two. Returns how many mesh vertices were split.
size_t split_at_seams(const Mesh& mesh, Layout& layout) {
    const size_t width = layout.vertex_channels.size();
    std::vector<std::vector<uint32_t>> ids;
    for (VertexChannel& vc : layout.vertex_channels) {
        ids.push_back(value_ids(*vc.channel));
        vc.value.assign(layout.mesh_vertices, kNone);
    }
    layout.split_corners.resize(layout.corner_count);
    layout.corner_vertex = layout.split_corners.data();
    std::vector<uint32_t> first_copy(layout.mesh_vertices, kNone), next_copy(layout.mesh_vertices, kNone);
    std::vector<uint32_t> copy_key(layout.mesh_vertices * width), key(width);
    std::vector<bool> copied(layout.mesh_vertices, false);
    for (size_t c = 0; c < layout.corner_count; ++c) {
        const uint32_t w = mesh.face_vertices[c];
        for (size_t k = 0; k < width; ++k) key[k] = ids[k][layout.vertex_channels[k].channel->indices[c]];
        uint32_t out = first_copy[w];
        while (out != kNone && !std::equal(key.begin(), key.end(), copy_key.begin() + size_t(out) * width))
            out = next_copy[out];
        if (out == kNone) {
            out = w;
            if (first_copy[w] != kNone) {
                out = uint32_t(layout.vertex_count());
                layout.copies.push_back(w);
                copied[w] = true;
                next_copy.push_back(kNone);
                copy_key.resize(copy_key.size() + width);
                for (VertexChannel& vc : layout.vertex_channels) vc.value.push_back(kNone);
            }
            next_copy[out] = first_copy[w];
            first_copy[w] = out;
            std::copy(key.begin(), key.end(), copy_key.begin() + size_t(out) * width);
            for (VertexChannel& vc : layout.vertex_channels) vc.value[out] = vc.channel->indices[c];
        }
        layout.split_corners[c] = out;
    }
    return size_t(std::count(copied.begin(), copied.end(), true));
}

// "UV", "normal" or "UV and normal": the seams a vertex was split at.
std::string seam_kinds(bool uv, bool normal) {
    return uv && normal ? "UV and normal" : uv ? "UV" : "normal";
}

// The channels written per vertex: the normal, UV set 0 unless it goes to
// face lists, and the further UV sets (`s1 t1`, `s2 t2`, ...).
std::vector<VertexChannel> vertex_channels(const Mesh& mesh, bool face_texcoords) {
    std::vector<VertexChannel> channels;
    if (mesh.normal.present()) channels.push_back({&mesh.normal, {"nx", "ny", "nz"}, {}});
    if (mesh.uv.present() && !face_texcoords) channels.push_back({&mesh.uv, {"s", "t"}, {}});
    for (size_t n = 1; n <= mesh.extra_uvs.size(); ++n)
        channels.push_back({&mesh.extra_uvs[n - 1], {fmt::format("s{}", n), fmt::format("t{}", n)}, {}});
    return channels;
}

Layout plan_layout(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag) {
    Layout layout;
    layout.mesh_vertices = mesh.vertex_count();
    layout.corner_vertex = mesh.face_vertices.data();
    layout.corner_count = mesh.corner_count();
    layout.face_texcoords = mesh.uv.present() && options.ply_face_uvs;
    layout.vertex_channels = vertex_channels(mesh, layout.face_texcoords);
    bool uv_seams = false, normal_seams = false, split_uvs = false;
    for (VertexChannel& vc : layout.vertex_channels) {
        const bool normal = vc.channel == &mesh.normal;
        split_uvs |= !normal;
        if (auto values = per_vertex_values(mesh, *vc.channel)) vc.value = std::move(*values);
        else (normal ? normal_seams : uv_seams) = true;
    }
    if (uv_seams || normal_seams) {
        size_t split = split_at_seams(mesh, layout);
        diag.warn(fmt::format("ply stores one {} per vertex: {} vertices split at {} seams ({} written; meshtex "
                              "welds them back on reading, other programs see the seams as cuts)",
                              seam_kinds(split_uvs, mesh.normal.present()), split, seam_kinds(uv_seams, normal_seams),
                              layout.vertex_count()));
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
    for (const VertexChannel& vc : layout.vertex_channels)
        for (const std::string& name : vc.names) h += fmt::format("property double {}\n", name);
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
    for (const VertexChannel& vc : layout.vertex_channels)
        for (int k = 0; k < vc.channel->dimension; ++k) emit(component(*vc.channel, vc.value[v], k));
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
    size_t vertex_size = layout.doubles_per_vertex() * 8 + (layout.split() ? 4 : 0);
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
