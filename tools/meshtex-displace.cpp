// meshtex-displace: moves a mesh's vertices along their normals by a height
// map sampled at their UVs, optionally subdividing first.
#include <meshtex/cli.h>
#include <meshtex/displace.h>

#include <CLI/CLI.hpp>

#include "face_budget_flags.h"

using namespace meshtex;

int main(int argc, char** argv) {
    cli::enable_huge_pages(argv);
    cli::Program program("meshtex-displace",
                         "Displace a mesh along its normals by a height map sampled at its UVs, welded at UV seams.");
    CLI::App& app = program.app();
    std::string input = "-", output = "-", height_path;
    displace::DisplaceOptions options;
    app.add_option("INPUT", input, "Input mesh with UVs (- for standard input)");
    app.add_option("--height", height_path, "Height map image (PNG, EXR, TIFF, ...)")->required();
    app.add_option("-o,--output", output, "Output mesh (- for standard output)");
    program.add_mesh_format_flags(true, true);
    app.add_option("--scale", options.scale, "Object units per unit of height")->capture_default_str();
    app.add_option("--midlevel", options.midlevel, "Height that does not move the surface")->capture_default_str();
    app.add_option("--channel", options.channel, "Image channel holding the height (0 = first)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cli::add_choice(app, "--filter", options.sampler.filter, texture::kFilterNames,
                    "Height sampling: nearest, bilinear, bicubic");
    cli::add_choice(app, "--wrap", options.sampler.wrap, texture::kWrapNames, "UVs outside [0, 1]: repeat, clamp, mirror");
    cli::add_choice(app, "--normals", options.normals, displace::kNormalSourceNames,
                    "Direction: smooth (area-weighted vertex normals) or mesh (its own normals)");
    CLI::Option* levels = app.add_option("--levels", options.levels, "Uniform subdivision levels before displacing")
                              ->check(CLI::Range(0, 10))
                              ->capture_default_str();
    app.add_option("--tolerance", options.tolerance,
                   "Refine the limit surface adaptively until the displaced surface is within this distance of the "
                   "exact one (instead of --levels)")
        ->check(CLI::PositiveNumber)
        ->excludes(levels);
    app.add_flag("--tolerance-relative", options.tolerance_relative,
                 "Read --tolerance as a fraction of the bounding-box diagonal");
    bool best_effort = false;
    add_face_budget_flags(app, options.subdivision.max_faces, best_effort);
    cli::add_choice(app, "--scheme", options.subdivision.scheme, subdiv::kSchemeNames,
                    "Subdivision scheme with --levels or --tolerance: catmull-clark, loop, bilinear");
    uint32_t uv_set = 0;
    cli::add_uv_set_flag(app, uv_set, cli::UvSetUse::Read);
    program.bind_parameters({{"displace::DisplaceOptions::scale", "--scale"},
                             {"displace::DisplaceOptions::midlevel", "--midlevel"},
                             {"displace::DisplaceOptions::levels", "--levels"},
                             {"displace::DisplaceOptions::tolerance", "--tolerance"},
                             {"displace::DisplaceOptions::tolerance_relative", "--tolerance-relative"},
                             {"subdiv::SubdivideOptions::max_faces", "--max-faces"},
                             {"displace::NormalSource::Mesh", "--normals mesh"},
                             {"displace::NormalSource::Smooth", "--normals smooth"}});

    return program.run(argc, argv, [&] {
        displace::check_displace_options(options);   // a bad flag exits 2 whatever the input holds
        program.output_format_for(output);
        Mesh mesh;
        Image height;
        {
            cli::Stage stage(program, "read");
            mesh = program.read_mesh(input);
            ImageSourceFormat stored;
            height = program.read_image(height_path, &stored);
            // 256 levels step visibly once scaled into geometry.
            if (stored.bits <= 8 && !stored.floating)
                program.warning(height_path, "an 8-bit height map bands when displaced; use 16 bits or float");
        }
        cli::select_uv_set(mesh, uv_set, cli::UvSetUse::Read, input);
        displace::DisplaceResult result;
        {
            cli::Stage stage(program, "displace");
            Diagnostics diag;
            {
                // Subdivision is the long part; sampling the height follows.
                cli::Progress progress(program, "subdivide", 0, input);
                options.subdivision.progress = progress.sink();
                result = displace::displace(mesh, height, options, input, height_path, diag);
            }
            program.print(diag, input);
        }
        cli::restore_uv_sets(result.mesh, uv_set);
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
        if (options.tolerance > 0) {
            report.set("/displace/tolerance", result.tolerance);
            report.set("/displace/max_error", result.max_error);
            report.set("/displace/tolerance_met", result.tolerance_met);
            report.set("/displace/budget_exceeded", result.budget_exceeded);
            report.set("/displace/split_faces", result.split_faces);
            report.set("/displace/max_rate", result.max_rate);
            report.set("/displace/uniform_levels", result.uniform_levels);
            report.set("/displace/uniform_faces", result.uniform_faces);
        }
        report.set("/image/width", height.width);
        report.set("/image/height", height.height);
        report.set("/image/channels", height.channels);
        report.set("/counts/input_faces", mesh.face_count());
        report.set("/counts/vertices", result.mesh.vertex_count());
        report.set("/counts/faces", result.mesh.face_count());
        // Ran, but a limit kept the output above the tolerance (warned above).
        if (options.tolerance > 0 && !result.tolerance_met && !best_effort) return 1;
        return 0;
    });
}
