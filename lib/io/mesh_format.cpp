// Mesh format names and detection from the registry (format_registry.cpp),
// and the read/write dispatch that enforces the data model's invariants on
// every reader's result and fits meshes to what the writer's format holds.
#include "formats.h"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cmath>
#include <utility>

namespace meshtex {

namespace {

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

}  // namespace

const char* mesh_format_name(MeshFormat format) { return mesh_format_info(format).name; }

std::optional<MeshFormat> mesh_format_from_name(std::string_view name) {
    const std::string n = lower(name);
    for (const MeshFormatInfo& info : mesh_formats())
        if (std::find(info.extensions.begin(), info.extensions.end(), n) != info.extensions.end()) return info.format;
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
    for (io::SniffPass pass : {io::SniffPass::Magic, io::SniffPass::Size, io::SniffPass::Text})
        for (const io::FormatEntry& entry : io::format_registry())
            if (entry.pass == pass && entry.sniff(bytes)) return entry.info.format;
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

FormatCapabilities mesh_format_capabilities(MeshFormat format) { return mesh_format_info(format).holds; }

namespace io {
void fail(const MeshReadOptions& options, const std::string& what, const std::string& where) {
    throw Error(ExitStatus::InvalidInput, options.name, what, where);
}
}  // namespace io

Mesh read_mesh(std::string_view bytes, MeshFormat format, const MeshReadOptions& options, Diagnostics& diag) {
    if (bytes.empty()) io::fail(options, "file is empty");
    Mesh mesh = io::format_entry(format).read(bytes, options, diag);
    if (std::string defect = find_mesh_defect(mesh); !defect.empty()) io::fail(options, defect);
    if (mesh.face_count() == 0) io::fail(options, fmt::format("no faces ({} vertices)", mesh.vertex_count()));
    return mesh;
}

// Whether `mesh` holds anything `format` cannot, so write_mesh must adapt a copy.
static bool needs_fitting(const Mesh& mesh, const FormatCapabilities& caps) {
    return (mesh.uv.present() && !caps.uv) || (!mesh.extra_uvs.empty() && !caps.uv_sets) || (mesh.normal.present() && !caps.normals) ||
           (mesh.tangent.present() && !caps.tangents) ||
           (!caps.creases && (!mesh.creases.empty() || !mesh.corners.empty())) ||
           (!caps.polygons && !mesh.is_triangle_mesh());
}

// Drops what `format` cannot hold, warning once per kind of loss.
static void fit_to_format(Mesh& mesh, MeshFormat format, Diagnostics& diag) {
    const FormatCapabilities caps = mesh_format_capabilities(format);
    const char* name = mesh_format_name(format);
    auto drop = [&](Channel& channel, bool kept, const char* what) {
        if (channel.present() && !kept) {
            channel = Channel{channel.dimension, {}, {}};
            diag.warn(fmt::format("{} cannot hold {}: dropped", name, what));
        }
    };
    if (!mesh.extra_uvs.empty() && (!caps.uv_sets || !caps.uv)) {
        diag.warn(fmt::format("{} holds {} UV set: UV sets 1 to {} dropped", name, caps.uv ? "one" : "no",
                              mesh.extra_uvs.size()));
        mesh.extra_uvs.clear();
    }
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

// Formats without float64 store float32: a finite double beyond float's
// range (3.4e38) would be written as infinity, which no reader accepts, so
// it is refused before writing (Unsupported: the format cannot hold it),
// naming the value in the mesh being written.
static bool fits_float32(double value) { return std::isfinite(float(value)); }

// The least i in [0, count) for which bad(i), or count; a reduction over
// fixed chunks, so the same i for any thread count.
template <class Bad>
static size_t first_where(size_t count, const Bad& bad) {
    return parallel_reduce(
        count, size_t(1) << 16, count,
        [&](size_t begin, size_t end) {
            for (size_t i = begin; i < end; ++i)
                if (bad(i)) return i;
            return count;
        },
        [](size_t a, size_t b) { return std::min(a, b); });
}

static void check_float32_range(const Mesh& mesh, MeshFormat format) {
    const char* title = mesh_format_info(format).title;
    static constexpr char kAxis[] = {'x', 'y', 'z'};
    const size_t v = first_where(mesh.positions.size(), [&](size_t i) {
        const Vec3& p = mesh.positions[i];
        return !fits_float32(p.x) || !fits_float32(p.y) || !fits_float32(p.z);
    });
    if (v < mesh.positions.size())
        for (int k = 0; k < 3; ++k)
            if (double x = (&mesh.positions[v].x)[k]; !fits_float32(x))
                throw Error(ExitStatus::Unsupported, "",
                            fmt::format("{} stores float32, which cannot hold vertex {}'s {} = {}", title, v, kAxis[k], x));
    std::vector<std::pair<const Channel*, std::string>> channels = {
        {&mesh.uv, "UV"}, {&mesh.normal, "normal"}, {&mesh.tangent, "tangent"}};
    for (size_t n = 1; n <= mesh.extra_uvs.size(); ++n)
        channels.emplace_back(&mesh.extra_uvs[n - 1], fmt::format("UV set {}", n));
    for (const auto& [channel, name] : channels) {
        if (!channel->present()) continue;
        const std::vector<double>& values = channel->values;
        const size_t i = first_where(values.size(), [&](size_t j) { return !fits_float32(values[j]); });
        if (i < values.size())
            throw Error(ExitStatus::Unsupported, "",
                        fmt::format("{} stores float32, which cannot hold {} value {}'s component {} = {}", title,
                                    name, i / channel->dimension, i % channel->dimension, values[i]));
    }
}

MeshFiles write_mesh_files(const Mesh& mesh, MeshFormat format, const MeshWriteOptions& options, Diagnostics& diag) {
    const io::FormatEntry& entry = io::format_entry(format);
    auto write = [&](const Mesh& m) {
        if (!mesh_format_capabilities(format).float64) check_float32_range(m, format);
        if (entry.write_files) return entry.write_files(m, options, diag);
        if (!m.materials.empty())
            diag.warn_unmodelled(fmt::format("{} cannot hold materials: {} dropped", entry.info.name, m.materials.size()));
        return MeshFiles{entry.write(m, options, diag), {}};
    };
    // Copy only when the format forces a change: meshes of millions of faces
    // usually need none.
    if (!needs_fitting(mesh, mesh_format_capabilities(format))) return write(mesh);
    Mesh fitted = mesh;
    fit_to_format(fitted, format, diag);
    return write(fitted);
}

std::string write_mesh(const Mesh& mesh, MeshFormat format, const MeshWriteOptions& options, Diagnostics& diag) {
    MeshWriteOptions one_file = options;
    one_file.file_name.clear();
    MeshFiles files = write_mesh_files(mesh, format, one_file, diag);
    assert(files.side_files.empty());
    return std::move(files.bytes);
}

}  // namespace meshtex
