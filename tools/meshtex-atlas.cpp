// meshtex-atlas: segments a mesh into charts, flattens and packs them into
// one UV atlas (uv::make_atlas), validates the layout and writes the mesh
// with face-varying UVs only when the layout is valid.
#include <meshtex/cli.h>
#include <meshtex/uv.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

using namespace meshtex;

int main(int argc, char** argv) {
    cli::enable_huge_pages(argv);
    cli::Program program("meshtex-atlas", "Segment a mesh into charts, flatten them and pack them into a UV atlas.");
    std::string input = "-", output = "-";
    uv::AtlasOptions options;
    CLI::App& app = program.app();
    app.add_option("MESH", input, "Input mesh (- for standard input)");
    app.add_option("-o,--output", output, "Output mesh (- for standard output)");
    app.add_option("--resolution", options.resolution, "Atlas side in texels, 16 to 16384")->capture_default_str();
    app.add_option("--padding", options.padding, "Free texels around every chart (charts 2 x padding apart)")
        ->capture_default_str();
    app.add_option("--texel-density", options.texel_density,
                   "Texels per world unit (0: the largest density at which the charts fit)")
        ->capture_default_str();
    app.add_option("--max-stretch", options.max_stretch, "Largest L2 stretch of a chart before it is split, >= 1")
        ->capture_default_str();
    app.add_option("--cone", options.cone_degrees, "Largest angle in degrees of a face normal to its chart's mean normal")
        ->capture_default_str();
    app.add_option("--merge-stretch", options.merge_stretch,
                   "Largest L2 stretch of a chart made by merging two neighbours, >= 1 (0: no merging)")
        ->capture_default_str();
    app.add_option("--arap-iterations", options.arap_iterations,
                   "As-rigid-as-possible steps after LSCM per chart, 0 to 100 (0: LSCM only)")
        ->capture_default_str();
    app.add_flag("--replace", options.replace, "Overwrite UVs the mesh already has");
    app.footer("The charts do not depend on where the mesh is, its scale, or quarter turns about the axes\n"
               "(meshtex-atlas(1), Normalisation).");
    uint32_t uv_set = 0;
    cli::add_uv_set_flag(app, uv_set, cli::UvSetUse::Write);
    program.bind_parameters({{"uv::AtlasOptions::resolution", "--resolution"},
                             {"uv::AtlasOptions::padding", "--padding"},
                             {"uv::AtlasOptions::texel_density", "--texel-density"},
                             {"uv::AtlasOptions::max_stretch", "--max-stretch"},
                             {"uv::AtlasOptions::cone_degrees", "--cone"},
                             {"uv::AtlasOptions::merge_stretch", "--merge-stretch"},
                             {"uv::AtlasOptions::arap_iterations", "--arap-iterations"},
                             {"uv::AtlasOptions::replace", "--replace"}});
    program.add_mesh_format_flags(true, true);
    return program.run(argc, argv, [&] {
        Mesh mesh;
        {
            cli::Stage stage(program, "read");
            mesh = program.read_mesh(input);
        }
        const bool rebinds = has_bound_textures(mesh, uv_set);
        cli::select_uv_set(mesh, uv_set, cli::UvSetUse::Write, input);
        uv::AtlasResult result;
        {
            cli::Stage stage(program, "atlas");
            cli::Progress progress(program, "atlas");
            options.progress = progress.sink();
            result = uv::make_atlas(mesh, options, input);
            options.progress = nullptr;
        }
        cli::restore_uv_sets(mesh, uv_set);
        if (rebinds)
            program.warning(input, fmt::format("the mesh's materials bind textures laid out for its old UV set {}: "
                                               "they no longer fit the new one (bake them again, or rebind with "
                                               "meshtex-pack)",
                                               uv_set));
        cli::JsonObject& report = program.report();
        report.set("/atlas/charts", result.charts);
        report.set("/atlas/seam_texels", result.seam_texels);
        report.set("/atlas/merges", result.merges);
        report.set("/atlas/uv_set", size_t(uv_set));
        report.set("/atlas/resolution", options.resolution);
        report.set("/atlas/padding", options.padding);
        report.set("/atlas/texel_density", result.texel_density);
        report.set("/atlas/covered_texels", result.covered_texels);
        report.set("/atlas/utilisation", result.utilisation);
        report.set("/atlas/stretch/l2", result.l2_stretch);
        report.set("/atlas/stretch/linf", result.linf_stretch);
        report.set("/atlas/flipped", result.flipped);
        report.set("/atlas/overlapping_texels", result.overlapping_texels);
        report.set("/atlas/bad_angle_vertices", result.bad_angle_vertices);
        report.set("/atlas/failed_flattenings", result.failed_flattenings);
        report.set("/atlas/stretch_splits", result.stretch_splits);
        report.set("/atlas/degenerate_faces", result.degenerate_faces);
        for (const auto& [stage, seconds] : result.stage_seconds) report.set("/atlas/seconds/" + stage, seconds);
        for (const auto& [stage, seconds] : result.stage_cpu_seconds) report.set("/atlas/cpu_seconds/" + stage, seconds);
        report.set("/counts/vertices", mesh.vertex_count());
        report.set("/counts/faces", mesh.face_count());
        if (!result.valid())
            throw Error(ExitStatus::ProblemsFound, input,
                        fmt::format("the atlas failed validation ({} flipped faces, {} overlapping texels, {} "
                                    "chart-boundary vertices over 2 pi); nothing written",
                                    result.flipped, result.overlapping_texels, result.bad_angle_vertices));
        {
            cli::Stage stage(program, "write");
            program.write_mesh(output, mesh, {});
        }
        return 0;
    });
}
