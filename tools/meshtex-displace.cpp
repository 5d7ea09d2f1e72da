// meshtex-displace: moves a mesh's vertices along their normals by a height
// map sampled at their UVs, optionally subdividing first.
#include <meshtex/cli.h>
#include <meshtex/displace.h>

#include <CLI/CLI.hpp>

#include <map>

using namespace meshtex;

template <class T>
static std::vector<std::string> names(const std::map<std::string, T>& table) {
    std::vector<std::string> keys;
    for (const auto& entry : table) keys.push_back(entry.first);
    return keys;
}

int main(int argc, char** argv) {
    cli::enable_huge_pages(argv);
    cli::Program program("meshtex-displace",
                         "Displace a mesh along its normals by a height map sampled at its UVs, welded at UV seams.");
    CLI::App& app = program.app();
    std::string input = "-", output = "-", height_path;
    displace::DisplaceOptions options;
    const std::map<std::string, texture::Filter> filters{
        {"nearest", texture::Filter::Nearest}, {"bilinear", texture::Filter::Bilinear},
        {"bicubic", texture::Filter::Bicubic}};
    const std::map<std::string, texture::Wrap> wraps{
        {"repeat", texture::Wrap::Repeat}, {"clamp", texture::Wrap::Clamp}, {"mirror", texture::Wrap::Mirror}};
    const std::map<std::string, displace::NormalSource> normal_sources{
        {"smooth", displace::NormalSource::Smooth}, {"mesh", displace::NormalSource::Mesh}};
    const std::map<std::string, subdiv::Scheme> schemes{
        {"catmull-clark", subdiv::Scheme::CatmullClark}, {"loop", subdiv::Scheme::Loop},
        {"bilinear", subdiv::Scheme::Bilinear}};

    app.add_option("INPUT", input, "Input mesh with UVs (- for standard input)");
    app.add_option("--height", height_path, "Height map image (PNG, EXR, TIFF, ...)")->required();
    app.add_option("-o,--output", output, "Output mesh (- for standard output)");
    program.add_mesh_format_flags(true, true);
    std::string filter = "bilinear", wrap = "repeat", normals = "smooth", scheme = "catmull-clark";
    app.add_option("--scale", options.scale, "Object units per unit of height")->capture_default_str();
    app.add_option("--midlevel", options.midlevel, "Height that does not move the surface")->capture_default_str();
    app.add_option("--channel", options.channel, "Image channel holding the height (0 = first)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    app.add_option("--filter", filter, "Height sampling: nearest, bilinear, bicubic")
        ->check(CLI::IsMember(names(filters)))
        ->capture_default_str();
    app.add_option("--wrap", wrap, "UVs outside [0, 1]: repeat, clamp, mirror")
        ->check(CLI::IsMember(names(wraps)))
        ->capture_default_str();
    app.add_option("--normals", normals, "Direction: smooth (area-weighted vertex normals) or mesh (its own normals)")
        ->check(CLI::IsMember(names(normal_sources)))
        ->capture_default_str();
    app.add_option("--levels", options.levels, "Uniform subdivision levels before displacing")
        ->check(CLI::Range(0, 10))
        ->capture_default_str();
    app.add_option("--scheme", scheme, "Subdivision scheme with --levels: catmull-clark, loop, bilinear")
        ->check(CLI::IsMember(names(schemes)))
        ->capture_default_str();

    return program.run(argc, argv, [&] {
        options.sampler = {filters.at(filter), wraps.at(wrap)};
        options.normals = normal_sources.at(normals);
        options.subdivision.scheme = schemes.at(scheme);
        Mesh mesh;
        Image height;
        {
            cli::Stage stage(program, "read");
            mesh = program.read_mesh(input);
            ImageSourceFormat stored;
            height = read_image(program.read_file(height_path), height_path, &stored);
            // 256 levels step visibly once scaled into geometry.
            if (stored.bits <= 8 && !stored.floating)
                program.warning(height_path, "an 8-bit height map bands when displaced; use 16 bits or float");
        }
        displace::DisplaceResult result;
        {
            cli::Stage stage(program, "displace");
            Diagnostics diag;
            result = displace::displace(mesh, height, options, input, height_path, diag);
            program.print(diag, input);
        }
        {
            cli::Stage stage(program, "write");
            program.write_mesh(output, result.mesh, {});
        }
        auto& report = program.report();
        report.set("/displace/max_displacement", result.max_displacement);
        report.set("/displace/displacement_bound", result.displacement_bound);
        report.set("/displace/seam_vertices", result.seam_vertices);
        report.set("/displace/unmoved_vertices", result.unmoved_vertices);
        report.set("/displace/levels", options.levels);
        report.set("/image/width", height.width);
        report.set("/image/height", height.height);
        report.set("/image/channels", height.channels);
        report.set("/counts/input_faces", mesh.face_count());
        report.set("/counts/vertices", result.mesh.vertex_count());
        report.set("/counts/faces", result.mesh.face_count());
        return 0;
    });
}
