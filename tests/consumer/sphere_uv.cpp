// sphere-uv IN OUT: reads a mesh, gives it sphere-projected UVs (replacing
// any it has) and writes it, in the formats the file names say. The example
// of docs/library.md, built by tests/consumer/ against an installed meshtex.
#include <meshtex/core.h>
#include <meshtex/io.h>
#include <meshtex/uv.h>
#include <meshtex/version.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace {

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw meshtex::Error(meshtex::ExitStatus::InvalidInput, path, "cannot open");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

void write_file(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    if (!(out << bytes) || !out.flush()) throw meshtex::Error(meshtex::ExitStatus::OutputFailed, path, "cannot write");
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: sphere-uv IN OUT (meshtex " << MESHTEX_VERSION_STRING << ")\n";
        return 2;
    }
    const std::string input = argv[1], output = argv[2];
    try {
        // Read: the format from the content, else the extension.
        const std::string bytes = read_file(input);
        meshtex::Diagnostics diag;
        meshtex::MeshReadOptions read_options;
        read_options.name = input;
        const meshtex::MeshFormat in_format = meshtex::detect_mesh_format(bytes, input, std::nullopt);
        meshtex::Mesh mesh = meshtex::read_mesh(bytes, in_format, read_options, diag);

        // Project: a sphere around the bounding box's centre, pole axis y.
        meshtex::uv::ProjectionOptions projection;
        projection.map = meshtex::uv::Projection::Sphere;
        projection.replace = true;
        const meshtex::uv::ProjectionResult result = meshtex::uv::project(mesh, projection, input);

        // Write: the format from the output's extension.
        const auto out_format = meshtex::mesh_format_from_path(output);
        if (!out_format) throw meshtex::Error(meshtex::ExitStatus::Usage, output, "unknown mesh format");
        write_file(output, meshtex::write_mesh(mesh, *out_format, {}, diag));

        for (const std::string& warning : diag.warnings) std::cerr << "sphere-uv: warning: " << warning << "\n";
        std::cout << mesh.face_count() << " faces, " << result.seam_faces << " across the seam\n";
        return 0;
    } catch (const meshtex::Error& e) {
        // file, message and location; the message names parameters by their
        // C++ names (uv::ProjectionOptions::replace), listed in parameters().
        std::cerr << "sphere-uv: error: " << (e.file().empty() ? "" : e.file() + ": ") << e.what()
                  << (e.where().empty() ? "" : " (" + e.where() + ")") << "\n";
        return static_cast<int>(e.status());
    }
}
