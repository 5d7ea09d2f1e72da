// meshtex-subdivide: subdivision surfaces through OpenSubdiv, with every
// scheme option set explicitly and UVs carried as face-varying data.
#include <meshtex/cli.h>
#include <meshtex/subdiv.h>

#include <CLI/CLI.hpp>

#include "face_budget_flags.h"

using namespace meshtex;

int main(int argc, char** argv) {
    cli::enable_huge_pages(argv);
    cli::Program program("meshtex-subdivide",
                         "Subdivide a mesh (Catmull-Clark, Loop or bilinear) through OpenSubdiv, keeping UV seams.");
    CLI::App& app = program.app();
    std::string input = "-", output = "-";
    subdiv::SubdivideOptions options;
    app.add_option("INPUT", input, "Input mesh (- for standard input)");
    app.add_option("-o,--output", output, "Output mesh (- for standard output)");
    program.add_mesh_format_flags(true, true);
    cli::add_choice(app, "--scheme", options.scheme, subdiv::kSchemeNames,
                    "Subdivision scheme: catmull-clark, loop (triangles only), bilinear");
    app.add_option("--levels", options.levels, "Uniform refinement levels")->check(CLI::Range(0, 10))->capture_default_str();
    CLI::Option* levels = app.get_option("--levels");
    app.add_option("--tolerance", options.tolerance,
                   "Tessellate the limit surface adaptively, each face only as finely as it needs to lie within "
                   "this distance of the limit (instead of --levels)")
        ->check(CLI::PositiveNumber)
        ->excludes(levels);
    app.add_flag("--tolerance-relative", options.tolerance_relative,
                 "Read --tolerance as a fraction of the bounding-box diagonal");
    bool best_effort = false;
    add_face_budget_flags(app, options.max_faces, best_effort);
    app.add_flag("--limit", options.limit, "Move the output vertices onto the limit surface");
    app.add_flag("--limit-normals", options.limit_normals,
                 "With --limit or --tolerance: write the limit surface's normals");
    cli::add_choice(app, "--boundary", options.boundary, subdiv::kBoundaryNames,
                    "Boundary interpolation: none, edge, edge-and-corner");
    cli::add_choice(app, "--uv-interp", options.uv_interpolation, subdiv::kUvInterpolationNames,
                    "UV interpolation, smooth to linear: none, corners-only, corners-plus1, corners-plus2, boundaries, all");
    cli::add_choice(app, "--triangle-rule", options.triangle_rule, subdiv::kTriangleRuleNames,
                    "Catmull-Clark weights on triangles: catmull-clark, smooth");
    app.add_option("--crease-angle", options.crease_angle_degrees,
                   "Make edges sharper than this dihedral angle (degrees) infinitely sharp creases (0: off)")
        ->check(CLI::Range(0.0, 180.0))
        ->capture_default_str();
    program.bind_parameters({{"subdiv::SubdivideOptions::levels", "--levels"},
                             {"subdiv::SubdivideOptions::limit", "--limit"},
                             {"subdiv::SubdivideOptions::tolerance", "--tolerance"},
                             {"subdiv::SubdivideOptions::tolerance_relative", "--tolerance-relative"},
                             {"subdiv::SubdivideOptions::max_faces", "--max-faces"},
                             {"subdiv::Boundary::None", "--boundary none"}});

    return program.run(argc, argv, [&] {
        subdiv::check_subdivide_options(options);   // a bad flag exits 2 whatever the input holds
        program.output_format_for(output);
        Mesh mesh;
        {
            cli::Stage stage(program, "read");
            mesh = program.read_mesh(input);
        }
        subdiv::SubdivideResult result;
        {
            cli::Stage stage(program, "subdivide");
            cli::Progress progress(program, "subdivide");
            options.progress = progress.sink();
            Diagnostics diag;
            result = subdiv::subdivide(mesh, options, input, diag);
            options.progress = nullptr;
            program.print(diag, input);
        }
        {
            cli::Stage stage(program, "write");
            program.write_mesh(output, result.mesh, {});
        }
        auto& report = program.report();
        if (options.tolerance > 0) {
            report.set("/subdivide/tolerance", result.tolerance);
            report.set("/subdivide/max_distance", result.max_distance);
            report.set("/subdivide/tolerance_met", result.tolerance_met);
            report.set("/subdivide/budget_exceeded", result.budget_exceeded);
            report.set("/subdivide/split_faces", result.split_faces);
            report.set("/subdivide/max_rate", result.max_rate);
            report.set("/subdivide/faces_without_limit", result.faces_without_limit);
            report.set("/subdivide/uniform_levels", result.uniform_levels);
            report.set("/subdivide/uniform_faces", result.uniform_faces);
        }
        report.set("/subdivide/levels", result.levels);
        report.set("/subdivide/limit_levels", result.limit_levels);
        report.set("/subdivide/angle_creases", result.angle_creases);
        report.set("/subdivide/max_sharpness", result.max_sharpness);
        report.set("/counts/input_faces", mesh.face_count());
        report.set("/counts/vertices", result.mesh.vertex_count());
        report.set("/counts/faces", result.mesh.face_count());
        // Ran, but a limit kept the output above the tolerance (warned above).
        if (options.tolerance > 0 && !result.tolerance_met && !best_effort) return 1;
        return 0;
    });
}
