// meshtex-diff: an asset against a reference, with tolerances: images by
// per-texel differences (idiff's thresholds), meshes by the symmetric
// Hausdorff distance between their surfaces. Exit 1 when over tolerance.
#include <meshtex/cli.h>
#include <meshtex/diff.h>
#include <meshtex/imageops.h>

#include <CLI/CLI.hpp>

#include <fmt/format.h>

#include <cmath>

#include <cstdio>

using namespace meshtex;


int main(int argc, char** argv) {
    cli::enable_huge_pages(argv);
    cli::Program program("meshtex-diff", "Compare a mesh or an image against a reference, with tolerances.");
    CLI::App& app = program.app();
    std::string a, b, difference_path;
    // hausdorff_error 0: the default, 1e-5 of the reference's diagonal.
    double max_distance = 0, hausdorff_error = 0, fail = 1e-6, warn = -1, fail_percent = 0, scale = 1;
    bool relative = false;
    double max_uv_distance = 0.5;
    int resolution = 1024;
    app.add_option("REFERENCE", a, "The reference mesh or image")->required();
    app.add_option("OTHER", b, "The mesh or image to compare with it")->required();
    app.add_option("--max-distance", max_distance, "Meshes: the largest Hausdorff distance that passes")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    app.add_flag("--relative", relative,
                 "Meshes: read --max-distance and --hausdorff-error as fractions of the reference's bounding-box diagonal");
    app.add_option("--hausdorff-error", hausdorff_error,
                   "Meshes: the error bound of the Hausdorff distance (default 1e-5 of the reference's diagonal; "
                   "1e-4 of the distance where larger)")
        ->check(CLI::PositiveNumber);
    app.add_option("--max-uv-distance", max_uv_distance,
                   "Meshes: the largest UV difference at the same surface point that passes, in texels at "
                   "--resolution (beyond what --max-distance explains)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    uint32_t uv_set = 0;
    CLI::Option* uv_set_flag =
        cli::add_uv_set_flag(app, uv_set, cli::UvSetUse::Read)
            ->description("Meshes: compare this UV set only (both must have it); without it, meshes whose counts of "
                          "UV sets differ fail and set 0 is compared");
    app.add_option("--resolution", resolution, "Meshes: the texture size --max-uv-distance counts texels of")
        ->check(CLI::Range(1, 1 << 16))
        ->capture_default_str();
    app.add_option("--fail", fail, "Images: a texel fails when a channel differs by more than this")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    app.add_option("--fail-percent", fail_percent, "Images: the run fails when more than this percentage of texels fail")
        ->check(CLI::Range(0.0, 100.0))
        ->capture_default_str();
    app.add_option("--warn", warn, "Images: warn when a channel differs by more than this (default: --fail)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("-o,--output", difference_path, "Images: write |reference - other| * --diff-scale here");
    app.add_option("--diff-scale", scale, "Images: amplification of the difference image")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    int png_level = kDefaultPngLevel;
    cli::add_png_level(app, png_level);

    return program.run(argc, argv, [&]() -> int {
        if (is_image_path(a) != is_image_path(b))
            throw Error(ExitStatus::Usage, "", fmt::format("cannot compare an image with a mesh: {} and {}", a, b));
        auto& report = program.report();
        bool passed = true;
        if (is_image_path(a)) {
            Image ia, ib;
            {
                cli::Stage stage(program, "read");
                ia = program.read_image(a);
                ib = program.read_image(b);
            }
            diff::ImageDifference d = diff::compare_images(ia, ib, fail, a, b);
            passed = fail_percent > 0 ? d.percent_over <= fail_percent : d.over_threshold == 0;
            double warn_level = warn < 0 ? fail : warn;
            if (passed && d.max > warn_level)
                program.warning(b, fmt::format("differs by up to {:g} (over --warn {:g})", d.max, warn_level));
            std::printf("%s: mean %.6g, rms %.6g, psnr %.4g dB, max %.6g at texel (%d, %d) channel %d, %zu texels "
                        "(%.4g%%) over %g: %s\n",
                        b.c_str(), d.mean, d.rms, d.psnr, d.max, d.max_x, d.max_y, d.max_channel, d.over_threshold,
                        d.percent_over, fail, passed ? "PASS" : "FAIL");
            report.set("/diff/kind", "image");
            report.set("/diff/mean", d.mean);
            report.set("/diff/rms", d.rms);
            report.set("/diff/psnr", std::isfinite(d.psnr) ? d.psnr : 1e300);
            report.set("/diff/max", d.max);
            report.set("/diff/max_texel", std::vector<double>{double(d.max_x), double(d.max_y), double(d.max_channel)});
            report.set("/diff/over_threshold", d.over_threshold);
            report.set("/diff/percent_over", d.percent_over);
            if (!difference_path.empty()) {
                cli::Stage stage(program, "write");
                ImageWriteOptions options;
                options.color_space = "Raw";
                options.png_level = png_level;
                program.write_image(difference_path, imageops::difference_image(ia, ib, scale),
                                    image_extension(difference_path), options);
            }
        } else {
            Mesh ma, mb;
            {
                cli::Stage stage(program, "read");
                ma = program.read_mesh(a);
                mb = program.read_mesh(b);
            }
            const size_t sets_a = uv_set_count(ma), sets_b = uv_set_count(mb);
            cli::select_uv_set(ma, uv_set, cli::UvSetUse::Read, a);
            cli::select_uv_set(mb, uv_set, cli::UvSetUse::Read, b);
            const double diagonal = diagonal_length(bounding_box(ma.positions));
            double unit = relative ? diagonal : 1;
            // 1e-5 of the diagonal: far below what float32 formats keep of a
            // position's place, and cheap (meshtex-diff(1) gives the cost).
            const double bound = hausdorff_error > 0 ? hausdorff_error * unit : 1e-5 * diagonal;
            if (!std::isfinite(bound))
                throw Error(ExitStatus::InvalidInput, a,
                            "the mesh's extent overflows double precision (its diagonal is over 1.8e308), "
                            "so no error bound can be relative to it");
            Diagnostics diag;
            diff::MeshDistance d;
            {
                cli::Progress progress(program, "distance");
                d = diff::compare_surfaces(ma, mb, bound > 0 ? bound : 1e-9, a, b, diag, progress.sink());
            }
            program.print(diag, b);
            double allowed = max_distance * unit;
            const diff::UvDistance uv = diff::compare_uvs(ma, mb, max_uv_distance / resolution, allowed);
            const std::vector<std::string> materials = diff::material_differences(ma, mb);
            std::vector<std::string> differences = materials;
            if (sets_a != sets_b && uv_set_flag->count() == 0)
                differences.push_back(fmt::format("{} UV set{}, the reference {}", sets_b, sets_b == 1 ? "" : "s", sets_a));
            for (const std::string& difference : differences) std::printf("%s: %s\n", b.c_str(), difference.c_str());
            passed = d.hausdorff <= allowed + d.error_bound && uv.over == 0 && differences.empty();
            if (!uv.measured && (ma.uv.present() || mb.uv.present()))
                program.warning(ma.uv.present() ? b : a, "has no UVs: the UVs are not compared");
            std::printf("%s: hausdorff %.9g (reference to other %.9g, other to reference %.9g, within %.3g), mean "
                        "%.9g, diagonal %.9g, allowed %.9g",
                        b.c_str(), d.hausdorff, d.a_to_b, d.b_to_a, d.achieved_error, d.mean, d.diagonal, allowed);
            if (uv.measured)
                std::printf("; uv mean %.4g, max %.4g texels at face %zu, %zu of %zu corners over %.3g",
                            uv.mean * resolution, uv.max * resolution, uv.worst_face, uv.over, uv.corners,
                            max_uv_distance);
            std::printf(": %s\n", passed ? "PASS" : "FAIL");
            report.set("/diff/kind", "mesh");
            report.set("/diff/hausdorff", d.hausdorff);
            report.set("/diff/reference_to_other", d.a_to_b);
            report.set("/diff/other_to_reference", d.b_to_a);
            report.set("/diff/error_bound", d.error_bound);
            report.set("/diff/achieved_error", d.achieved_error);
            report.set("/diff/mean", d.mean);
            report.set("/diff/diagonal", d.diagonal);
            report.set("/diff/topology_matches", d.attributes.topology_matches);
            if (d.attributes.topology_matches) {
                report.set("/diff/max_position_difference", d.attributes.max_position_error);
                report.set("/diff/max_uv_difference", d.attributes.max_uv_error);
                report.set("/diff/max_normal_difference", d.attributes.max_normal_error);
            }
            report.set("/diff/material_differences", materials);
            report.set("/counts/uv_sets", std::vector<double>{double(sets_a), double(sets_b)});
            report.set("/diff/uv/measured", uv.measured);
            if (uv.measured) {
                report.set("/diff/uv/mean", uv.mean);
                report.set("/diff/uv/max", uv.max);
                report.set("/diff/uv/worst_face", uv.worst_face);
                report.set("/diff/uv/corners_over", uv.over);
                report.set("/diff/uv/resolution", resolution);
                report.set("/diff/uv/set", size_t(uv_set));
            }
            report.set("/counts/vertices", std::vector<double>{double(d.vertices_a), double(d.vertices_b)});
            report.set("/counts/faces", std::vector<double>{double(d.faces_a), double(d.faces_b)});
        }
        report.set("/diff/passed", passed);
        return passed ? 0 : 1;
    });
}
