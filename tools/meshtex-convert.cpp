// meshtex-convert: any supported mesh format to any other, keeping what both
// formats can hold, warning about what the output drops, and measuring what
// a lossy output (Draco quantization, 32-bit floats) changed.
#include <meshtex/cli.h>
#include <meshtex/io.h>
#include <meshtex/normalmap.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>

using namespace meshtex;

// "Convert a mesh between OBJ, PLY, ... and GLB.", from the format registry.
static std::string summary() {
    std::string titles;
    const auto formats = mesh_formats();
    for (size_t i = 0; i < formats.size(); ++i)
        titles += std::string(i == 0 ? "" : i + 1 == formats.size() ? " and " : ", ") + formats[i].title;
    return "Convert a mesh between " + titles + ".";
}

static std::string joined(const std::vector<std::string_view>& words) {
    std::string out;
    for (std::string_view word : words) out += std::string(out.empty() ? "" : ",") + std::string(word);
    return out.empty() ? "-" : out;
}

// --list-formats: one line per format of the registry, in columns separated
// by spaces: name, extensions, "lossy" or "exact", and what it holds (lists
// comma-separated, "-" for none).
static std::string format_table() {
    size_t name_width = 0, extensions_width = 0;
    for (const MeshFormatInfo& f : mesh_formats()) {
        name_width = std::max(name_width, std::string_view(f.name).size());
        extensions_width = std::max(extensions_width, joined(f.extensions).size());
    }
    std::string table;
    for (const MeshFormatInfo& f : mesh_formats())
        table += fmt::format("{:{}} {:{}} {:5} {}\n", f.name, name_width, joined(f.extensions), extensions_width,
                             f.lossy() ? "lossy" : "exact", joined(capability_names(f.holds)));
    return table;
}

// Whether a material that faces use binds a normal map.
static bool uses_normal_map(const Mesh& mesh) {
    std::vector<bool> used(mesh.materials.size(), false);
    for (uint32_t m : mesh.face_material) used[m] = true;
    for (size_t m = 0; m < used.size(); ++m)
        if (used[m] && mesh.materials[m].normal_texture) return true;
    return false;
}

int main(int argc, char** argv) {
    cli::enable_huge_pages(argv);
    cli::Program program("meshtex-convert", summary());
    CLI::App& app = program.app();
    std::string input = "-", output = "-", measure = "auto";
    MeshWriteOptions options;
    bool list_formats = false;
    app.add_option("INPUT", input, "Input mesh (- for standard input)");
    app.add_option("-o,--output", output, "Output mesh (- for standard output)");
    program.add_mesh_format_flags(true, true);
    app.add_flag("--list-formats", list_formats,
                 "Print every mesh format: name, extensions, lossy or exact, and what it can hold");
    app.add_flag("--ascii", options.ascii, "PLY and STL: write text instead of binary");
    app.add_flag("--external", options.external,
                 "glTF: write the buffer to a .bin and the images to files beside the .gltf (default: embedded)");
    app.add_option("--draco-position-bits", options.draco.position_bits, "DRC: position quantization bits (0: lossless)")
        ->check(CLI::Range(0, 30));
    app.add_option("--draco-uv-bits", options.draco.uv_bits, "DRC: UV quantization bits (0: lossless)")
        ->check(CLI::Range(0, 30));
    app.add_option("--draco-normal-bits", options.draco.normal_bits, "DRC: normal quantization bits (0: lossless)")
        ->check(CLI::Range(0, 30));
    app.add_option("--draco-tangent-bits", options.draco.tangent_bits, "DRC: tangent quantization bits (0: lossless)")
        ->check(CLI::Range(0, 30));
    app.add_option("--draco-level", options.draco.compression_level, "DRC: compression level, as draco_encoder -cl")
        ->check(CLI::Range(0, 10));
    app.add_flag("--draco-preserve-order", options.draco.preserve_order,
                 "DRC: sequential encoding, which keeps face order (compresses less)");
    app.add_flag("--draco", options.draco.gltf_extension,
                 "glTF/GLB: KHR_draco_mesh_compression (required) with the --draco-* settings");
    app.add_flag("--meshopt", options.meshopt.enabled,
                 "glTF/GLB: EXT_meshopt_compression with KHR_mesh_quantization (both required), as gltfpack -c");
    app.add_option("--meshopt-position-bits", options.meshopt.position_bits,
                   "glTF/GLB --meshopt: position quantization bits, as gltfpack -vp")
        ->check(CLI::Range(1, 16));
    app.add_option("--meshopt-uv-bits", options.meshopt.uv_bits,
                   "glTF/GLB --meshopt: UV quantization bits, as gltfpack -vt")
        ->check(CLI::Range(1, 16));
    app.add_option("--meshopt-normal-bits", options.meshopt.normal_bits,
                   "glTF/GLB --meshopt: normal and tangent quantization bits, as gltfpack -vn")
        ->check(CLI::Range(2, 16));
    app.add_flag("--meshopt-preserve-order", options.meshopt.preserve_order,
                 "glTF/GLB --meshopt: keep face and corner order (compresses less)");
    program.bind_parameters({{"MeshoptOptions::position_bits", "--meshopt-position-bits"},
                             {"MeshoptOptions::uv_bits", "--meshopt-uv-bits"},
                             {"MeshoptOptions::normal_bits", "--meshopt-normal-bits"}});
    app.add_option("--measure-error", measure,
                   "Re-read the output and report the largest position, UV and normal change: auto (lossy formats), always, never")
        ->check(CLI::IsMember({"auto", "always", "never"}));

    return program.run(argc, argv, [&] {
        if (list_formats) {
            program.write_file("-", format_table());
            return 0;
        }
        MeshFormat format = program.output_format_for(output);
        const bool gltf = format == MeshFormat::Gltf || format == MeshFormat::Glb;
        if (options.meshopt.enabled && !gltf)
            throw Error(ExitStatus::Usage, "",
                        fmt::format("--meshopt writes glTF or GLB, not {}", mesh_format_name(format)));
        if (options.draco.gltf_extension && !gltf && format != MeshFormat::Drc)
            throw Error(ExitStatus::Usage, "",
                        fmt::format("--draco writes glTF, GLB or DRC, not {}", mesh_format_name(format)));
        if (options.draco.gltf_extension && options.meshopt.enabled)
            throw Error(ExitStatus::Usage, "", "--draco and --meshopt exclude each other");
        bool measuring = measure == "always" || (measure == "auto" && mesh_format_info(format).lossy());
        Mesh mesh;
        {
            cli::Stage stage(program, "read");
            mesh = program.read_mesh(input);
        }
        // A normal map needs tangents, and a glTF viewer left to generate
        // them does so its own way (the glTF-Validator's
        // MESH_PRIMITIVE_GENERATED_TANGENT_SPACE): give it MikkTSpace's,
        // the frames bakers use, as meshtex-pack does (an OBJ has none).
        if ((format == MeshFormat::Gltf || format == MeshFormat::Glb) && !mesh.tangent.present() &&
            mesh.uv.present() && uses_normal_map(mesh)) {
            cli::Stage stage(program, "tangents");
            triangulate(mesh);
            if (!mesh.normal.present()) set_smooth_normals(mesh);
            mesh.tangent = normalmap::mikktspace_tangents(mesh, input);
            program.note(input, "a material binds a normal map: MikkTSpace tangents computed for it");
        }
        std::string_view bytes;
        {
            cli::Stage stage(program, "write");
            bytes = program.write_mesh(output, mesh, options);
        }
        auto& report = program.report();
        report.set("/counts/vertices", mesh.vertex_count());
        report.set("/counts/faces", mesh.face_count());
        report.set("/counts/corners", mesh.corner_count());
        report.set("/bytes/output", bytes.size());
        if (measuring) {
            cli::Stage stage(program, "measure");
            Diagnostics ignored;
            // Resources resolve to the files just staged beside the output
            // (a .gltf's external .bin), as a reader of the output would.
            const size_t slash = output.find_last_of('/');
            const std::string directory = slash == std::string::npos ? "" : output.substr(0, slash + 1);
            auto staged = [&](const std::string& uri) {
                const std::string* side = program.staged_file(directory + uri);
                if (!side) throw Error(ExitStatus::InvalidInput, output, fmt::format("'{}' was not written", uri));
                return *side;
            };
            cli::Progress progress(program, "measure", 0, output == "-" ? "<stdout>" : output);
            MeshReadOptions reading{output, staged};
            Mesh reread = read_mesh(bytes, format, reading, ignored);
            const MeshDifference diff = compare_meshes(mesh, reread, progress.sink());
            report.set("/error/max_position", diff.max_position_error);
            report.set("/error/max_uv", diff.max_uv_error);
            report.set("/error/max_normal", diff.max_normal_error);
            report.set("/error/order_preserved", diff.topology_matches);
            program.note(output, fmt::format("largest change: position {:.3g}, uv {:.3g}, normal {:.3g}",
                                             diff.max_position_error, diff.max_uv_error, diff.max_normal_error));
        }
        return 0;
    });
}
