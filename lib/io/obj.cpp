// Wavefront OBJ writer (v, vt, vn, f, OpenSubdiv's crease and corner tags,
// and materials: mtllib and usemtl, the .mtl written beside the .obj by
// mtl.cpp) and sniffer; the reader is obj_reader.cpp.
#include "formats.h"
#include "mtl.h"
#include "text_scanner.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace meshtex::io {

namespace {

std::string one_line(std::string text) {
    std::replace_if(
        text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
    return text;
}

// Formats items [0, count) in chunks on every thread, chunk by chunk with
// write(TextWriter&, first, last), and appends them in order, so the bytes
// do not depend on the thread count. Text formatting is most of the time of
// writing a large mesh.
template <class Write>
void write_in_parallel(TextWriter& out, size_t count, size_t bytes_per_item, ProgressCounter& progress,
                       const Write& write) {
    constexpr size_t kChunk = size_t(1) << 15;
    std::vector<std::string> parts((count + kChunk - 1) / kChunk);
    parallel_for(parts.size(), 1, [&](size_t begin, size_t end) {
        for (size_t c = begin; c < end; ++c) {
            size_t first = c * kChunk, last = std::min(count, first + kChunk);
            TextWriter part((last - first) * bytes_per_item + 64);
            write(part, first, last);
            parts[c] = part.finish();
            progress.add(last - first);
        }
    });
    for (const std::string& part : parts) out << std::string_view(part);
}

void write_values(TextWriter& out, const char* keyword, const Channel& channel, ProgressCounter& progress) {
    if (!channel.present()) return;
    write_in_parallel(out, channel.value_count(), size_t(channel.dimension) * 21 + 4, progress,
                      [&](TextWriter& part, size_t first, size_t last) {
                          for (size_t i = first; i < last; ++i) {
                              part << keyword;
                              const double* value = channel.value(i);
                              for (int k = 0; k < channel.dimension; ++k) part << ' ' << value[k];
                              part << '\n';
                          }
                      });
}

// Faces, with a usemtl line wherever the material changes when
// `material_names` are given.
void write_faces(TextWriter& out, const Mesh& mesh, const std::vector<std::string>* material_names,
                 ProgressCounter& progress) {
    const bool uv = mesh.uv.present(), normal = mesh.normal.present();
    write_in_parallel(out, mesh.face_count(), 4 + 4 * 30, progress, [&](TextWriter& part, size_t first, size_t last) {
        for (size_t f = first; f < last; ++f) {
            if (material_names && (f == 0 || mesh.face_material[f] != mesh.face_material[f - 1]))
                part << "usemtl " << std::string_view((*material_names)[mesh.face_material[f]]) << '\n';
            part << 'f';
            for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c) {
                part << ' ' << mesh.face_vertices[c] + 1;
                if (uv) part << '/' << mesh.uv.indices[c] + 1;
                if (normal) part << (uv ? "/" : "//") << mesh.normal.indices[c] + 1;
            }
            part << '\n';
        }
    });
}

void write_positions(TextWriter& out, const std::vector<Vec3>& positions, ProgressCounter& progress) {
    write_in_parallel(out, positions.size(), 64, progress, [&](TextWriter& part, size_t first, size_t last) {
        for (size_t v = first; v < last; ++v)
            part << "v " << positions[v].x << ' ' << positions[v].y << ' ' << positions[v].z << '\n';
    });
}

}   // namespace

// The first statement is one of OBJ's keywords followed by arguments.
bool sniff_obj(std::string_view bytes) {
    std::string_view line = first_statement(bytes.substr(0, 1 << 16));
    static const char* keywords[] = {"v", "vt", "vn", "vp", "f", "o", "g", "s", "l", "p",
                                     "mtllib", "usemtl", "t"};
    size_t end = 0;
    while (end < line.size() && !std::isspace(static_cast<unsigned char>(line[end]))) ++end;
    if (end == line.size()) return false;
    std::string_view word = line.substr(0, end);
    return std::any_of(std::begin(keywords), std::end(keywords), [&](const char* k) { return word == k; });
}

// Material names as usemtl and newmtl take them: one line, not empty, unique.
static std::vector<std::string> material_names(const std::vector<Material>& materials) {
    std::vector<std::string> names;
    for (size_t i = 0; i < materials.size(); ++i) {
        std::string name = one_line(materials[i].name);
        name.erase(0, name.find_first_not_of(" \t"));
        name.erase(name.find_last_not_of(" \t") + 1);
        if (name.empty() || std::find(names.begin(), names.end(), name) != names.end())
            name = fmt::format("material_{}", i);
        names.push_back(std::move(name));
    }
    return names;
}

static std::string write_obj_text(const Mesh& mesh, const MeshWriteOptions& options, const std::string& mtl_name,
                                  const std::vector<std::string>* names) {
    // Reserved for typical sizes: shortest doubles of up to ~20 characters, indices of ~8.
    TextWriter out(64 + mesh.vertex_count() * 64 + mesh.uv.values.size() * 21 + mesh.normal.values.size() * 21 +
                   mesh.face_count() * 4 + mesh.corner_count() * 30 +
                   (mesh.creases.size() + mesh.corners.size()) * 48);
    if (!options.generator.empty()) out << "# generated by " << one_line(options.generator) << '\n';
    if (!mtl_name.empty()) out << "mtllib " << std::string_view(mtl_name) << '\n';
    const size_t uvs = mesh.uv.present() ? mesh.uv.value_count() : 0;
    const size_t normals = mesh.normal.present() ? mesh.normal.value_count() : 0;
    ProgressCounter progress(options.progress, mesh.vertex_count() + uvs + normals + mesh.face_count());
    write_positions(out, mesh.positions, progress);
    write_values(out, "vt", mesh.uv, progress);
    write_values(out, "vn", mesh.normal, progress);
    write_faces(out, mesh, names, progress);
    for (const EdgeCrease& crease : mesh.creases)
        out << "t crease 2/1/0 " << crease.v0 << ' ' << crease.v1 << ' ' << crease.sharpness << '\n';
    for (const VertexCorner& corner : mesh.corners)
        out << "t corner 1/1/0 " << corner.vertex << ' ' << corner.sharpness << '\n';
    return out.finish();
}

MeshFiles write_obj_files(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag) {
    MeshFiles files;
    if (mesh.face_material.empty()) {
        files.bytes = write_obj_text(mesh, options, "", nullptr);
        return files;
    }
    const std::vector<std::string> names = material_names(mesh.materials);
    if (options.file_name.empty()) {
        // usemtl keeps the names and the grouping; only an .mtl could hold more.
        const bool only_names = std::all_of(mesh.materials.begin(), mesh.materials.end(), [](const Material& m) {
            Material named;
            named.name = m.name;
            return m == named;
        });
        if (!only_names)
            diag.warn_unmodelled(fmt::format("OBJ materials go to an .mtl beside the file, and there is none here: "
                                             "the properties of {} materials dropped (usemtl names kept)",
                                             mesh.materials.size()));
        files.bytes = write_obj_text(mesh, options, "", &names);
        return files;
    }
    const std::string stem = file_stem(options.file_name), mtl_name = stem + ".mtl";
    files.bytes = write_obj_text(mesh, options, mtl_name, &names);
    ImageFileNames images(stem);
    std::vector<SideFile> image_files;
    files.side_files.push_back({mtl_name, write_mtl(mesh.materials, names, images, image_files, diag)});
    for (SideFile& image : image_files) files.side_files.push_back(std::move(image));
    return files;
}

std::string write_obj(const Mesh& mesh, const MeshWriteOptions& options, Diagnostics& diag) {
    MeshWriteOptions one_file = options;
    one_file.file_name.clear();
    return write_obj_files(mesh, one_file, diag).bytes;
}

}   // namespace meshtex::io
