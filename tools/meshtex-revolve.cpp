// meshtex-revolve: a surface of revolution with arc-length UVs, welded seam,
// fan-triangle poles and analytic normals from a (radius, height) profile.
#include <meshtex/cli.h>
#include <meshtex/io.h>
#include <meshtex/uv.h>

#include "distortion_report.h"

#include <CLI/CLI.hpp>

using namespace meshtex;

int main(int argc, char** argv) {
    cli::enable_huge_pages(argv);
    cli::Program program("meshtex-revolve",
                         "Revolve a (radius, height) profile into a mesh with UVs, normals and welded seams.");
    CLI::App& app = program.app();
    std::string input = "-", output = "-";
    uv::RevolveOptions options;
    app.add_option("PROFILE", input, "Profile: one 'radius height' pair per line (- for standard input)");
    app.add_option("-o,--output", output, "Output mesh (- for standard output)");
    cli::add_choice(app, "--axis", options.axis, kAxisNames, "Axis of revolution");
    app.add_option("--segments", options.segments, "Segments N around the axis (ignored with --tolerance)")
        ->capture_default_str();
    app.add_option("--sweep", options.sweep_degrees, "Sweep angle in degrees, (0, 360]; 360 welds the seam")
        ->capture_default_str();
    cli::add_choice(app, "--v-mode", options.v_mode, uv::kVModeNames,
                    "v along the profile: by arc length or by point index");
    app.add_flag("--triangulate", options.triangulate, "Triangles instead of quads");
    app.add_option("--crease-angle", options.crease_angle_degrees,
                   "Profile turns sharper than this (degrees) split the normals")
        ->capture_default_str();
    app.add_flag("--creases", options.creases, "Also mark the split rings as infinitely sharp creases");
    app.add_option("--tolerance", options.tolerance,
                   "Largest distance to the true surface; picks the segments and the profile sampling")
        ->capture_default_str();
    cli::add_choice(app, "--smooth", options.smoothing, uv::kProfileSmoothingNames,
                    "Smooth curve through (catmull-rom) or controlled by (bspline) the points");
    app.add_option("--samples-per-span", options.samples_per_span,
                   "Samples per span of a smooth profile (ignored with --tolerance)")
        ->capture_default_str();
    program.add_mesh_format_flags(false, true);

    return program.run(argc, argv, [&] {
        program.output_format_for(output);   // a usage error before any work
        uv::check_revolve_options(options);   // so a bad flag exits 2 whatever the profile holds
        std::vector<Vec2> profile;
        {
            cli::Stage stage(program, "read");
            profile = read_profile(program.read_file(input), input);
        }
        uv::RevolveResult result;
        {
            cli::Stage stage(program, "revolve");
            Diagnostics diag;
            result = uv::revolve(profile, options, input, diag);
            program.print(diag, input);
        }
        {
            cli::Stage stage(program, "write");
            program.write_mesh(output, result.mesh, {});
        }
        auto& report = program.report();
        report.set("/revolve/segments", result.segments);
        report.set("/revolve/profile_points", result.profile_points);
        report.set("/revolve/merged_points", result.merged_points);
        report.set("/revolve/poles", result.poles);
        report.set("/revolve/sharp_rings", result.sharp_rings);
        report.set("/revolve/max_distance", result.max_distance);
        report.set("/revolve/tolerance", options.tolerance);
        report.set("/counts/vertices", result.mesh.vertex_count());
        report.set("/counts/faces", result.mesh.face_count());
        {
            cli::Stage stage(program, "measure");
            add_distortion(report, "/uv", uv::measure_distortion(result.mesh));
        }
        return 0;
    });
}
