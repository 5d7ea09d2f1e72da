// Mesh format names, detection, capabilities, and the read/write dispatch
// that enforces the data model's invariants on every reader's result.
#include "formats.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstring>

namespace meshtex {

namespace {

struct FormatEntry {
    MeshFormat format;
    const char* name;
    const char* aliases;   // further extensions, space separated
    FormatCapabilities caps;
};

//  polygons uv normals tangents creases split_at_seams
constexpr FormatEntry kFormats[] = {
    {MeshFormat::Obj, "obj", "", {true, true, true, false, true, false}},
    {MeshFormat::Ply, "ply", "", {true, true, true, false, false, false}},
    {MeshFormat::Off, "off", "", {true, false, false, false, false, false}},
    {MeshFormat::Stl, "stl", "stla stlb", {false, false, false, false, false, false}},
    {MeshFormat::Om, "om", "", {true, true, true, false, true, false}},
    {MeshFormat::Drc, "drc", "draco", {false, true, true, true, false, false}},
    {MeshFormat::Gltf, "gltf", "", {false, true, true, true, false, true}},
    {MeshFormat::Glb, "glb", "", {false, true, true, true, false, true}},
};

const FormatEntry& entry(MeshFormat format) {
    for (const auto& e : kFormats)
        if (e.format == format) return e;
    return kFormats[0];
}

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

std::string_view skip_space(std::string_view s) {
    size_t i = 0;
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    return s.substr(i);
}

// The first line that is not blank and not a # comment.
std::string_view first_statement(std::string_view s) {
    while (!s.empty()) {
        s = skip_space(s);
        size_t eol = s.find('\n');
        std::string_view line = s.substr(0, eol);
        if (!line.empty() && line[0] != '#') return line;
        if (eol == std::string_view::npos) break;
        s.remove_prefix(eol + 1);
    }
    return {};
}

bool looks_like_obj(std::string_view s) {
    std::string_view line = first_statement(s.substr(0, 1 << 16));
    static const char* keywords[] = {"v", "vt", "vn", "vp", "f", "o", "g", "s", "l", "p",
                                     "mtllib", "usemtl", "t"};
    size_t end = 0;
    while (end < line.size() && !std::isspace(static_cast<unsigned char>(line[end]))) ++end;
    if (end == line.size()) return false;
    std::string_view word = line.substr(0, end);
    return std::any_of(std::begin(keywords), std::end(keywords), [&](const char* k) { return word == k; });
}

}  // namespace

const char* mesh_format_name(MeshFormat format) { return entry(format).name; }

std::optional<MeshFormat> mesh_format_from_name(std::string_view name) {
    std::string n = lower(name);
    for (const auto& e : kFormats) {
        if (n == e.name) return e.format;
        std::string_view aliases = e.aliases;
        while (!aliases.empty()) {
            size_t sp = aliases.find(' ');
            if (aliases.substr(0, sp) == n) return e.format;
            aliases = sp == std::string_view::npos ? std::string_view{} : aliases.substr(sp + 1);
        }
    }
    return std::nullopt;
}

std::optional<MeshFormat> mesh_format_from_path(std::string_view path) {
    size_t slash = path.find_last_of('/');
    std::string_view base = slash == std::string_view::npos ? path : path.substr(slash + 1);
    size_t dot = base.find_last_of('.');
    if (dot == std::string_view::npos || dot == 0) return std::nullopt;
    return mesh_format_from_name(base.substr(dot + 1));
}

std::optional<MeshFormat> sniff_mesh_format(std::string_view bytes) {
    if (starts_with(bytes, "ply\n") || starts_with(bytes, "ply\r\n")) return MeshFormat::Ply;
    if (starts_with(bytes, "DRACO")) return MeshFormat::Drc;
    if (starts_with(bytes, "glTF")) return MeshFormat::Glb;
    if (bytes.size() >= 4 && bytes[0] == 'O' && bytes[1] == 'M' &&
        (bytes[2] == 'T' || bytes[2] == 'Q' || bytes[2] == 'P'))
        return MeshFormat::Om;
    // Binary STL: an 80-byte header, a triangle count, 50 bytes per triangle.
    // Checked before ASCII STL because many binary headers begin with "solid".
    if (bytes.size() >= 84) {
        uint32_t n;
        std::memcpy(&n, bytes.data() + 80, 4);
        if (bytes.size() == 84 + 50 * uint64_t(n)) return MeshFormat::Stl;
    }
    std::string_view text = skip_space(bytes.substr(0, 1 << 16));
    if (starts_with(text, "\xEF\xBB\xBF")) text = skip_space(text.substr(3));
    if (starts_with(text, "solid") && text.find("facet") != std::string_view::npos) return MeshFormat::Stl;
    if (starts_with(text, "{") && text.find("\"asset\"") != std::string_view::npos) return MeshFormat::Gltf;
    std::string_view head = first_statement(bytes.substr(0, 1 << 16));
    for (const char* magic : {"OFF", "COFF", "NOFF", "CNOFF", "STOFF", "STCOFF"})
        if (starts_with(head, magic) &&
            (head.size() == std::strlen(magic) || std::isspace(static_cast<unsigned char>(head[std::strlen(magic)]))))
            return MeshFormat::Off;
    if (looks_like_obj(bytes)) return MeshFormat::Obj;
    return std::nullopt;
}

MeshFormat detect_mesh_format(std::string_view bytes, std::string_view path, std::optional<MeshFormat> declared) {
    if (declared) return *declared;
    if (auto sniffed = sniff_mesh_format(bytes)) return *sniffed;
    if (auto by_name = mesh_format_from_path(path)) return *by_name;
    throw Error(ExitStatus::Unsupported, std::string(path),
                "unknown mesh format (not recognised by content or extension; use detect_mesh_format(declared))")
        .naming({"detect_mesh_format(declared)"});
}

FormatCapabilities mesh_format_capabilities(MeshFormat format) { return entry(format).caps; }

namespace io {
void fail(const MeshReadOptions& options, const std::string& what, const std::string& where) {
    throw Error(ExitStatus::InvalidInput, options.name, what, where);
}
}  // namespace io

Mesh read_mesh(std::string_view bytes, MeshFormat format, const MeshReadOptions& options, Diagnostics& diag) {
    if (bytes.empty()) io::fail(options, "file is empty");
    Mesh mesh;
    switch (format) {
        case MeshFormat::Obj: mesh = io::read_obj(bytes, options, diag); break;
        case MeshFormat::Ply: mesh = io::read_ply(bytes, options, diag); break;
        case MeshFormat::Off: mesh = io::read_off(bytes, options, diag); break;
        case MeshFormat::Stl: mesh = io::read_stl(bytes, options, diag); break;
        case MeshFormat::Om: mesh = io::read_om(bytes, options, diag); break;
        case MeshFormat::Drc: mesh = io::read_drc(bytes, options, diag); break;
        case MeshFormat::Gltf:
        case MeshFormat::Glb: mesh = io::read_gltf(bytes, options, diag); break;
    }
    if (std::string defect = find_mesh_defect(mesh); !defect.empty()) io::fail(options, defect);
    if (mesh.face_count() == 0) io::fail(options, fmt::format("no faces ({} vertices)", mesh.vertex_count()));
    return mesh;
}

// Whether `mesh` holds anything `format` cannot, so write_mesh must adapt a copy.
static bool needs_fitting(const Mesh& mesh, const FormatCapabilities& caps) {
    return (mesh.uv.present() && !caps.uv) || (mesh.normal.present() && !caps.normals) ||
           (mesh.tangent.present() && !caps.tangents) ||
           (!caps.creases && (!mesh.creases.empty() || !mesh.corners.empty())) ||
           (!caps.polygons && !mesh.is_triangle_mesh());
}

// Drops what `format` cannot hold, warning once per kind of loss.
static void fit_to_format(Mesh& mesh, MeshFormat format, Diagnostics& diag) {
    const FormatCapabilities caps = entry(format).caps;
    const char* name = entry(format).name;
    auto drop = [&](Channel& channel, bool kept, const char* what) {
        if (channel.present() && !kept) {
            channel = Channel{channel.dimension, {}, {}};
            diag.warn(fmt::format("{} cannot hold {}: dropped", name, what));
        }
    };
    drop(mesh.uv, caps.uv, "UVs");
    drop(mesh.normal, caps.normals, "normals");
    drop(mesh.tangent, caps.tangents, "tangents");
    if (!caps.creases && (!mesh.creases.empty() || !mesh.corners.empty())) {
        diag.warn(fmt::format("{} cannot hold creases or corners: {} dropped", name,
                              mesh.creases.size() + mesh.corners.size()));
        mesh.creases.clear();
        mesh.corners.clear();
    }
    if (!caps.polygons) {
        if (size_t split = triangulate(mesh))
            diag.warn(fmt::format("{} holds triangles only: {} polygons triangulated", name, split));
    }
}

static std::string write_fitted(const Mesh& mesh, MeshFormat format, const MeshWriteOptions& options,
                                Diagnostics& diag) {
    switch (format) {
        case MeshFormat::Obj: return io::write_obj(mesh, options, diag);
        case MeshFormat::Ply: return io::write_ply(mesh, options, diag);
        case MeshFormat::Off: return io::write_off(mesh, options, diag);
        case MeshFormat::Stl: return io::write_stl(mesh, options, diag);
        case MeshFormat::Om: return io::write_om(mesh, options, diag);
        case MeshFormat::Drc: return io::write_drc(mesh, options, diag);
        case MeshFormat::Gltf: return io::write_gltf(mesh, options, diag);
        case MeshFormat::Glb: return io::write_glb(mesh, options, diag);
    }
    throw Error(ExitStatus::Internal, "", "unknown mesh format");
}

std::string write_mesh(const Mesh& mesh, MeshFormat format, const MeshWriteOptions& options, Diagnostics& diag) {
    // Copy only when the format forces a change: meshes of millions of faces
    // usually need none.
    if (!needs_fitting(mesh, entry(format).caps)) return write_fitted(mesh, format, options, diag);
    Mesh fitted = mesh;
    fit_to_format(fitted, format, diag);
    return write_fitted(fitted, format, options, diag);
}

}  // namespace meshtex
