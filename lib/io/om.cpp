// OpenMesh's native binary format (.om) through OpenMesh 9.0's own reader
// and writer, by way of the PolyMesh adapter.
//
// Layout (OpenMesh/Core/IO/OMFormat.hh, version 2.2 as 9.0 writes it): a
// 16-byte header ("OM", mesh type T/Q/P, version byte major << 5 | minor,
// then uint32 vertex, face and edge counts), then chunks, each a uint16
// chunk header (name flag, entity, type, dimension, scalar bits), an
// optional property name, and data; a chunk of entity 7 ends the file.
// Since 2.0 (OpenMesh 8) topology is stored as halfedges (next, to-vertex,
// face) that the reader copies into the kernel unchecked, and every count
// comes from the header, so OpenMesh would write out of bounds on a hostile
// file: Validator walks every chunk, checks sizes against the bytes and
// indices against the counts, and only then are the bytes handed to OpenMesh.
//
// The OM writer stores texcoords only per vertex and as floats, and skips
// the standard halfedge properties, so UVs and normals travel as persistent
// custom halfedge properties "meshtex:uv" (Vec2d) and "meshtex:normal"
// (Vec3d), UV sets after the first as "meshtex:uv1", "meshtex:uv2", ...
// (Vec2d), and creases as "meshtex:crease" / "meshtex:corner" (double).
#include <OpenMesh/Core/IO/MeshIO.hh>

#include "formats.h"

#include <meshtex/adapters/openmesh.h>

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <set>
#include <sstream>
#include <streambuf>

namespace meshtex::io {

namespace {

constexpr const char* kUvProperty = "meshtex:uv";
constexpr const char* kNormalProperty = "meshtex:normal";

// OMFormat::Chunk::Entity and ::Type.
enum Entity { kVertex = 0, kMesh = 1, kFace = 2, kEdge = 4, kHalfedge = 6, kSentinel = 7 };
enum Type { kPos = 0, kNormal = 1, kTexcoord = 2, kStatus = 3, kColor = 4, kCustom = 6, kTopology = 7 };

constexpr uint8_t version(unsigned major, unsigned minor) { return uint8_t(major << 5 | minor); }
constexpr uint8_t kNewestVersion = version(2, 2);

struct OmHeader {
    char mesh_type;
    uint8_t version;
    uint32_t vertices, faces, edges;
};

// The uint16 chunk header, bit fields from the lowest bit (OMFormat.cc).
struct ChunkHeader {
    bool named;
    unsigned entity, type, dim, bits;
};

// What Validator learnt, for the reader to act on.
struct OmContents {
    OmHeader header;
    std::set<std::pair<unsigned, std::string>> custom;   // (entity, property name)
    size_t trailing_bytes = 0;                            // after the end chunk
};

// A little-endian cursor over the file that fails with the byte offset.
class Cursor {
public:
    Cursor(std::string_view bytes, const MeshReadOptions& options) : bytes_(bytes), options_(options) {}
    size_t offset() const { return pos_; }
    const std::string& file() const { return options_.name; }
    size_t left() const { return bytes_.size() - pos_; }
    void need(uint64_t n, const char* what) const {
        if (n > left())
            fail(options_, fmt::format("truncated: {} needs {} bytes, {} left", what, n, left()),
                 fmt::format("byte {}", pos_));
    }
    // A signed or unsigned little-endian integer of `size` bytes (1, 2, 4, 8).
    int64_t integer(unsigned size, bool is_signed, const char* what) {
        need(size, what);
        uint64_t v = 0;
        for (unsigned i = 0; i < size; ++i) v |= uint64_t(uint8_t(bytes_[pos_ + i])) << (8 * i);
        pos_ += size;
        if (is_signed && size < 8 && (v >> (8 * size - 1)) & 1) v |= ~uint64_t(0) << (8 * size);
        return int64_t(v);
    }
    std::string name(const char* what) {
        size_t n = size_t(integer(1, false, what));
        need(n, what);
        std::string s(bytes_.substr(pos_, n));
        pos_ += n;
        return s;
    }
    void skip(uint64_t n, const char* what) {
        need(n, what);
        pos_ += size_t(n);
    }
    [[noreturn]] void fail_here(const std::string& what, size_t at) const {
        fail(options_, what, fmt::format("byte {}", at));
    }

private:
    std::string_view bytes_;
    const MeshReadOptions& options_;
    size_t pos_ = 0;
};

OmHeader read_header(Cursor& in) {
    in.need(16, "the header");
    OmHeader h;
    if (in.integer(1, false, "magic") != 'O' || in.integer(1, false, "magic") != 'M')
        in.fail_here("not an OM file (no \"OM\" magic)", 0);
    h.mesh_type = char(in.integer(1, false, "mesh type"));
    if (h.mesh_type != 'T' && h.mesh_type != 'Q' && h.mesh_type != 'P')
        in.fail_here(fmt::format("unknown mesh type byte {} (not T, Q or P)", int(uint8_t(h.mesh_type))), 2);
    h.version = uint8_t(in.integer(1, false, "version"));
    if (h.version > kNewestVersion)
        in.fail_here(fmt::format("OM version {}.{} is newer than OpenMesh 9.0 reads (2.2)", h.version >> 5,
                                 h.version & 31),
                     3);
    if (h.version < version(2, 0))
        throw Error(ExitStatus::Unsupported, in.file(),
                    fmt::format("OM version {}.{} (OpenMesh 7 and older) is not read: its faces are vertex lists "
                                "that OpenMesh may split, shifting the properties after them",
                                h.version >> 5, h.version & 31),
                    "byte 3");
    h.vertices = uint32_t(in.integer(4, false, "vertex count"));
    h.faces = uint32_t(in.integer(4, false, "face count"));
    h.edges = uint32_t(in.integer(4, false, "edge count"));
    // OpenMesh handles are ints, and each vertex, face and edge needs at
    // least one byte of chunk data, so absurd counts fail here.
    if (std::max({h.vertices, h.faces, h.edges}) > uint32_t(std::numeric_limits<int>::max() / 2))
        in.fail_here(fmt::format("header counts {}, {}, {} exceed what OpenMesh can index", h.vertices, h.faces,
                                 h.edges),
                     4);
    uint64_t least = uint64_t(h.vertices) + h.faces + h.edges;
    if (least > in.left())
        in.fail_here(fmt::format("header claims {} vertices, {} faces and {} edges, more than the {} bytes hold",
                                 h.vertices, h.faces, h.edges, in.left()),
                     4);
    return h;
}

ChunkHeader read_chunk_header(Cursor& in) {
    unsigned v = unsigned(in.integer(2, false, "a chunk header"));
    return {bool(v >> 1 & 1), v >> 2 & 7, v >> 5 & 15, v >> 11 & 7, v >> 14 & 3};
}

// Bytes per element of the properties meshtex writes, 0 for any other.
size_t meshtex_value_size(const std::string& name) {
    if (name == kUvProperty || (name.starts_with(kUvProperty) && name.size() > std::strlen(kUvProperty))) return 16;
    if (name == kNormalProperty) return 24;
    if (name == kOpenMeshCreaseProperty || name == kOpenMeshCornerProperty) return 8;
    return 0;
}

// Validates the whole chunk stream the way OpenMesh 9.0's OMReader will read
// it: each chunk's size against the bytes left, chunk order (elements exist
// before data is attached to them, so OpenMesh never writes past a
// property's end), and every topology index against the header's counts.
class Validator {
public:
    Validator(std::string_view bytes, const MeshReadOptions& options) : in_(bytes, options) {}

    OmContents run() {
        contents_.header = read_header(in_);
        const OmHeader& h = contents_.header;
        halfedges_ = 2 * uint64_t(h.edges);
        for (;;) {
            if (in_.left() == 0) in_.fail_here("truncated: no end chunk", in_.offset());
            chunk_start_ = in_.offset();
            ChunkHeader c = read_chunk_header(in_);
            if (c.entity == kSentinel) break;
            std::string name = c.named ? in_.name("a property name") : std::string();
            chunk(c, name);
        }
        contents_.trailing_bytes = in_.left();
        if (h.vertices && !have_positions_) in_.fail_here("no vertex positions", in_.offset());
        if (h.edges && !have_halfedges_) in_.fail_here("no halfedge topology", in_.offset());
        if (h.faces && !have_faces_) in_.fail_here("no face topology", in_.offset());
        check_face_loops();
        return std::move(contents_);
    }

private:
    [[noreturn]] void bad(const std::string& what) const { in_.fail_here(what, chunk_start_); }
    void require(bool condition, const char* what) const {
        if (!condition) bad(what);
    }

    void chunk(const ChunkHeader& c, const std::string& name) {
        const OmHeader& h = contents_.header;
        switch (c.entity) {
            case kVertex: return vertex_chunk(c, name);
            case kFace: return face_chunk(c, name);
            case kEdge:
                require(have_halfedges_, "edge data before the halfedge topology");
                return attribute(c, name, h.edges);
            case kHalfedge:
                if (c.type == kTopology) return halfedge_topology(c);
                require(have_halfedges_, "halfedge data before the halfedge topology");
                return attribute(c, name, halfedges_);
            case kMesh:
                require(c.type == kCustom, "mesh chunk that is not a custom property");
                return custom(c.entity, name, 1);
            default: bad(fmt::format("unknown chunk entity {}", c.entity));
        }
    }

    // Status, colour and custom chunks: the kinds every entity shares.
    void attribute(const ChunkHeader& c, const std::string& name, uint64_t count) {
        switch (c.type) {
            case kCustom: return custom(c.entity, name, count);
            case kStatus:
                // OMReader asserts one value per element (found by fuzz.om).
                require(c.dim == 0, "status chunk of more than one value per element");
                return in_.skip(count * 4, "a status chunk");
            case kColor:
                require(c.entity == kVertex || c.entity == kFace, "colour chunk on an edge or halfedge");
                // OMReader asserts 3 values per element (found by fuzz.om).
                require(c.dim == 2, "colour chunk that is not 3 values per element");
                return in_.skip(count * 3, "a colour chunk");
            default: bad(fmt::format("unknown chunk type {} for entity {}", c.type, c.entity));
        }
    }

    // Float vectors: OMReader picks float or double by the bits field alone.
    void vectors(const ChunkHeader& c, uint64_t count, const char* what) {
        require(c.bits <= 1 && c.dim == 2, "vector chunk that is neither 3 floats nor 3 doubles");
        in_.skip(count * (c.bits ? 24 : 12), what);
    }

    void vertex_chunk(const ChunkHeader& c, const std::string& name) {
        const uint32_t n = contents_.header.vertices;
        if (c.type == kPos) {
            require(!have_positions_, "second position chunk");
            vectors(c, n, "the vertex positions");
            have_positions_ = true;
            return;
        }
        require(have_positions_, "vertex data before the vertex positions");
        switch (c.type) {
            case kNormal: return vectors(c, n, "the vertex normals");
            case kTexcoord:
                // OMReader reads 2 floats, asserting the header says so (found by fuzz.om).
                require(c.dim == 1, "texcoord chunk that is not 2 values per vertex");
                return in_.skip(uint64_t(n) * 8, "the vertex texcoords");
            case kTopology:
                for (uint32_t v = 0; v < n; ++v) halfedge_index(c.bits, true);
                return;
            default: return attribute(c, name, n);
        }
    }

    void face_chunk(const ChunkHeader& c, const std::string& name) {
        const uint32_t n = contents_.header.faces;
        if (c.type == kTopology) {
            require(!have_faces_, "second face topology chunk");
            require(have_halfedges_ || n == 0, "face topology before the halfedge topology");
            face_halfedge_.reserve(n);
            for (uint32_t f = 0; f < n; ++f) face_halfedge_.push_back(uint32_t(halfedge_index(c.bits, false)));
            have_faces_ = true;
            return;
        }
        require(have_faces_, "face data before the face topology");
        if (c.type == kNormal) return vectors(c, n, "the face normals");
        attribute(c, name, n);
    }

    // A halfedge index of 2^bits bytes: in range, or -1 (none) if allowed.
    int64_t halfedge_index(unsigned bits, bool may_be_none) {
        size_t at = in_.offset();
        int64_t h = in_.integer(1u << bits, true, "a halfedge index");
        if ((h < 0 || uint64_t(h) >= halfedges_) && !(may_be_none && h == -1))
            in_.fail_here(fmt::format("halfedge index {} out of range (0 to {})", h, int64_t(halfedges_) - 1), at);
        return h;
    }

    // Per edge, for both halfedges: next halfedge, to-vertex, face (-1: none).
    void halfedge_topology(const ChunkHeader& c) {
        const OmHeader& h = contents_.header;
        require(!have_halfedges_, "second halfedge topology chunk");
        require(have_positions_, "halfedges before the vertex positions");
        const unsigned size = 1u << c.bits;
        in_.need(halfedges_ * 3 * size, "the halfedge topology");
        next_.resize(halfedges_);
        face_.resize(halfedges_);
        for (uint64_t i = 0; i < halfedges_; ++i) {
            next_[i] = uint32_t(halfedge_index(c.bits, false));
            size_t at = in_.offset();
            int64_t v = in_.integer(size, true, "a to-vertex index");
            if (v < 0 || v >= int64_t(h.vertices))
                in_.fail_here(fmt::format("halfedge {} points to vertex {} of {}", i, v, h.vertices), at);
            at = in_.offset();
            face_[i] = in_.integer(size, true, "a face index");
            if (face_[i] < -1 || face_[i] >= int64_t(h.faces))
                in_.fail_here(fmt::format("halfedge {} is in face {} of {}", i, face_[i], h.faces), at);
        }
        have_halfedges_ = true;
    }

    // A custom property: [type name since 2.2,] uint32 byte size, data. The
    // meshtex properties must have exactly the size the reader expects.
    void custom(unsigned entity, const std::string& name, uint64_t count) {
        if (contents_.header.version > version(2, 1)) in_.name("a property type");
        size_t at = in_.offset();
        uint64_t size = uint64_t(in_.integer(4, false, "a property size"));
        if (uint64_t expected = count * meshtex_value_size(name); expected && size != expected)
            in_.fail_here(fmt::format("property {} has {} bytes, expected {}", name, size, expected), at);
        in_.skip(size, "a custom property");
        contents_.custom.emplace(entity, name);
    }

    // Every face's halfedges must form one loop of 3 or more in that face,
    // or walking it (OpenMesh's circulators, from_openmesh) never ends.
    void check_face_loops() const {
        for (size_t f = 0; f < face_halfedge_.size(); ++f) {
            uint32_t start = face_halfedge_[f], h = start;
            uint64_t steps = 0;
            do {
                if (face_[h] != int64_t(f) || ++steps > halfedges_)
                    in_.fail_here(fmt::format("face {} has no closed loop of halfedges", f), in_.offset());
                h = next_[h];
            } while (h != start);
            if (steps < 3) in_.fail_here(fmt::format("face {} has {} corners", f, steps), in_.offset());
        }
    }

    Cursor in_;
    OmContents contents_;
    size_t chunk_start_ = 0;
    uint64_t halfedges_ = 0;
    bool have_positions_ = false, have_halfedges_ = false, have_faces_ = false;
    std::vector<uint32_t> next_, face_halfedge_;
    std::vector<int64_t> face_;
};

template <class Value>
void copy_halfedge_values(PolyMesh& pm, OpenMesh::HPropHandleT<Value> from, OpenMesh::HPropHandleT<Value> to) {
    for (auto h : pm.halfedges()) pm.property(to, h) = pm.property(from, h);
}

// The properties read_om adds before reading, so that OpenMesh restores the
// custom chunks into them (it matches them by name).
struct CustomProperties {
    OpenMesh::HPropHandleT<OpenMesh::Vec2d> uv;
    OpenMesh::HPropHandleT<OpenMesh::Vec3d> normal;
    OpenMesh::EPropHandleT<double> crease;
    OpenMesh::VPropHandleT<double> corner;

    std::vector<OpenMesh::HPropHandleT<OpenMesh::Vec2d>> uv_sets;   // UV sets 1, 2, ... the file holds

    CustomProperties(PolyMesh& pm, const OmContents& contents) {
        for (size_t n = 1; contents.custom.count({kHalfedge, openmesh_uv_set_property(n)}); ++n)
            pm.add_property(uv_sets.emplace_back(), openmesh_uv_set_property(n));
        pm.add_property(uv, kUvProperty);
        pm.add_property(normal, kNormalProperty);
        pm.add_property(crease, kOpenMeshCreaseProperty);
        pm.add_property(corner, kOpenMeshCornerProperty);
    }
};

// Moves the custom halfedge properties into the standard halfedge
// texcoords and normals that from_openmesh reads, and drops the vertex
// ones the file did not have (requested, they would read as zeros).
void settle_channels(PolyMesh& pm, const CustomProperties& custom, const OmContents& contents,
                     const OpenMesh::IO::Options& found) {
    if (contents.custom.count({kHalfedge, kUvProperty})) {
        pm.request_halfedge_texcoords2D();
        copy_halfedge_values(pm, custom.uv, pm.halfedge_texcoords2D_pph());
    }
    if (contents.custom.count({kHalfedge, kNormalProperty})) {
        pm.request_halfedge_normals();
        copy_halfedge_values(pm, custom.normal, pm.halfedge_normals_pph());
    }
    if (pm.has_halfedge_texcoords2D() || !found.vertex_has_texcoord()) pm.release_vertex_texcoords2D();
    if (pm.has_halfedge_normals() || !found.vertex_has_normal()) pm.release_vertex_normals();
}

void compare_counts(const PolyMesh& pm, const OmHeader& h, Diagnostics& diag) {
    if (pm.n_vertices() != h.vertices || pm.n_faces() != h.faces || pm.n_edges() != h.edges)
        diag.warn(fmt::format("header says {} vertices, {} faces, {} edges; OpenMesh built {}, {}, {}", h.vertices,
                              h.faces, h.edges, pm.n_vertices(), pm.n_faces(), pm.n_edges()));
}

template <class Value>
void add_persistent_copy(PolyMesh& pm, const char* name, OpenMesh::HPropHandleT<Value> source) {
    OpenMesh::HPropHandleT<Value> copy;
    pm.add_property(copy, name);
    copy_halfedge_values(pm, source, copy);
    pm.property(copy).set_persistent(true);
}

template <class Handle>
void make_persistent(PolyMesh& pm, const char* name) {
    Handle handle;
    if (pm.get_property_handle(handle, name)) pm.property(handle).set_persistent(true);
}

}  // namespace

// "OM" and the mesh type: triangles, quads or polygons.
bool sniff_om(std::string_view bytes) {
    return bytes.size() >= 4 && bytes[0] == 'O' && bytes[1] == 'M' &&
           (bytes[2] == 'T' || bytes[2] == 'Q' || bytes[2] == 'P');
}

// The file's bytes as a stream for OpenMesh's reader, without a copy, in
// windows of 1 MiB: each refill reports how far the reader has got, so a
// long read shows its progress in bytes.
class ProgressReadBuffer : public std::streambuf {
public:
    ProgressReadBuffer(std::string_view bytes, const ProgressSink& sink)
        : bytes_(bytes), counter_(sink, bytes.size()) {
        window_at(0);
    }

private:
    static constexpr size_t kWindow = size_t(1) << 20;

    void window_at(size_t position) {
        char* base = const_cast<char*>(bytes_.data());   // read only: the put area stays empty
        const size_t end = std::min(bytes_.size(), position + kWindow);
        setg(base + position, base + position, base + end);
        if (position > reported_) counter_.add(position - reported_);
        reported_ = std::max(reported_, position);
    }
    size_t position() const { return size_t(gptr() - bytes_.data()); }

    int_type underflow() override {
        if (position() >= bytes_.size()) return traits_type::eof();
        window_at(position());
        return traits_type::to_int_type(*gptr());
    }
    pos_type seekoff(off_type offset, std::ios_base::seekdir dir, std::ios_base::openmode which) override {
        const off_type from = dir == std::ios_base::beg ? 0 : dir == std::ios_base::cur ? off_type(position())
                                                                                        : off_type(bytes_.size());
        return seekpos(pos_type(from + offset), which);
    }
    pos_type seekpos(pos_type target, std::ios_base::openmode which) override {
        if (!(which & std::ios_base::in) || off_type(target) < 0 || size_t(off_type(target)) > bytes_.size())
            return pos_type(off_type(-1));
        window_at(size_t(off_type(target)));
        return target;
    }

    std::string_view bytes_;
    ProgressCounter counter_;
    size_t reported_ = 0;
};

Mesh read_om(std::string_view bytes, const MeshReadOptions& options, Diagnostics& diag) {
    const OmContents contents = Validator(bytes, options).run();
    if (contents.trailing_bytes)
        diag.warn(fmt::format("{} bytes after the end chunk ignored", contents.trailing_bytes));

    PolyMesh pm;
    pm.request_vertex_normals();
    pm.request_vertex_texcoords2D();
    const CustomProperties custom(pm, contents);

    OpenMesh::IO::Options found = OpenMesh::IO::Options::Binary | OpenMesh::IO::Options::VertexNormal |
                                  OpenMesh::IO::Options::VertexTexCoord | OpenMesh::IO::Options::Custom;
    ProgressReadBuffer buffer(bytes, options.progress);
    std::istream stream(&buffer);
    OpenMeshMessages messages;
    const bool ok = OpenMesh::IO::read_mesh(pm, stream, ".om", found);
    const std::string text = messages.text();
    if (!ok) fail(options, text.empty() ? "OpenMesh could not read the file" : "OpenMesh: " + text);
    if (!text.empty()) diag.warn("OpenMesh: " + text);
    compare_counts(pm, contents.header, diag);
    settle_channels(pm, custom, contents, found);
    return from_openmesh(pm);
}

std::string write_om(const Mesh& mesh, const MeshWriteOptions&, Diagnostics& diag) {
    PolyMesh pm = to_openmesh(mesh, diag);
    if (pm.has_halfedge_texcoords2D()) add_persistent_copy(pm, kUvProperty, pm.halfedge_texcoords2D_pph());
    if (pm.has_halfedge_normals()) add_persistent_copy(pm, kNormalProperty, pm.halfedge_normals_pph());
    for (size_t n = 1; n <= mesh.extra_uvs.size(); ++n)
        make_persistent<OpenMesh::HPropHandleT<OpenMesh::Vec2d>>(pm, openmesh_uv_set_property(n).c_str());
    make_persistent<OpenMesh::EPropHandleT<double>>(pm, kOpenMeshCreaseProperty);
    make_persistent<OpenMesh::VPropHandleT<double>>(pm, kOpenMeshCornerProperty);

    std::ostringstream stream;
    OpenMeshMessages messages;
    if (!OpenMesh::IO::write_mesh(pm, stream, ".om", OpenMesh::IO::Options::Binary))
        throw Error(ExitStatus::OutputFailed, "", "OpenMesh could not write OM: " + messages.text());
    return std::move(stream).str();
}

}  // namespace meshtex::io
