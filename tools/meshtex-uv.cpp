// meshtex-uv: gives a mesh UVs by a sphere, cylinder, planar or box
// projection, with seams unwrapped per face and poles resolved
// (uv::project), and reports the projection and its distortion.
#include "distortion_report.h"

#include <meshtex/cli.h>
#include <meshtex/uv.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <charconv>

using namespace meshtex;

// "X,Y,Z" (or "LO,HI" for count 2): exactly `count` finite numbers.
static std::vector<double> parse_numbers(const std::string& flag, const std::string& text, size_t count) {
    std::vector<double> values;
    const char *p = text.data(), *end = text.data() + text.size();
    for (;;) {
        double value = 0;
        auto [next, ec] = std::from_chars(p, end, value);
        if (ec != std::errc() || !std::isfinite(value)) break;
        values.push_back(value);
        if (next == end && values.size() == count) return values;
        if (next == end || *next != ',') break;
        p = next + 1;
    }
    throw Error(ExitStatus::Usage, "", fmt::format("{} wants {} comma-separated numbers, not '{}'", flag, count, text));
}

static std::optional<Vec3> parse_vector(const std::string& flag, const std::string& text, bool named_axes) {
    if (text.empty()) return std::nullopt;
    if (named_axes) {
        if (std::optional<Vec3> axis = parse_in<Vec3>(kAxisNames, text)) return axis;
    }
    std::vector<double> v = parse_numbers(flag, text, 3);
    return Vec3{v[0], v[1], v[2]};
}

static std::vector<double> components(Vec3 v) { return {v.x, v.y, v.z}; }

// A projection overlaps and stretches by design; say so at the default
// verbosity when it matters for baking, with the program that avoids it.
static void warn_about_layout(cli::Program& program, const std::string& input, const uv::DistortionMetrics& m) {
    if (m.overlap_fraction > 0.001)
        program.warning(input, fmt::format("{:.3g}% of the covered texels at {}x{} lie under overlapping faces: "
                                           "fine for tiling textures, but a bake needs an atlas (meshtex-atlas)",
                                           100 * m.overlap_fraction, m.overlap_resolution, m.overlap_resolution));
    if (m.l2_stretch > 1.5)
        program.warning(input, fmt::format("the projection stretches textures (L2 stretch {:.3g}, 1 is none; "
                                           "meshtex-atlas flattens with less)",
                                           m.l2_stretch));
}

int main(int argc, char** argv) {
    cli::enable_huge_pages(argv);
    cli::Program program("meshtex-uv", "Give a mesh UVs by a sphere, cylinder, planar or box projection.");
    std::string input = "-", output = "-", center, axis, seam, height_range;
    uv::ProjectionOptions options;
    CLI::App& app = program.app();
    app.add_option("MESH", input, "Input mesh (- for standard input)");
    app.add_option("-o,--output", output, "Output mesh (- for standard output)");
    cli::add_choice(app, "--map", options.map, uv::kProjectionNames, "Projection: sphere, cylinder, planar or box")
        ->required()
        ->default_str("");
    app.add_option("--center", center, "Projection centre X,Y,Z (default: bounding-box centre)");
    app.add_option("--axis", axis,
                   "Axis X,Y,Z or x|y|z: sphere pole axis (default y), cylinder axis (default: principal axis), "
                   "planar direction (default: thinnest bounding-box axis)");
    app.add_option("--seam", seam, "Direction X,Y,Z of u = 0 (sphere, cylinder) or of u (planar)");
    app.add_option("--height-range", height_range, "Cylinder: axis coordinates LO,HI of v = 0 and v = 1");
    static constexpr NamedValue<bool> kCaps[] = {{"none", false}, {"planar", true}};
    cli::add_choice(app, "--caps", options.planar_caps, kCaps,
                    "Cylinder: none, or planar caps for faces facing along the axis");
    app.add_option("--cap-angle", options.cap_angle_degrees, "Cylinder caps: largest angle in degrees to the axis")
        ->check(CLI::Range(0.0, 89.999))
        ->capture_default_str();
    app.add_flag("--replace", options.replace, "Overwrite UVs the mesh already has");
    uint32_t uv_set = 0;
    cli::add_uv_set_flag(app, uv_set, cli::UvSetUse::Write);
    program.bind_parameters({{"uv::ProjectionOptions::replace", "--replace"}});
    program.add_mesh_format_flags(true, true);
    return program.run(argc, argv, [&] {
        options.center = parse_vector("--center", center, false);
        options.axis = parse_vector("--axis", axis, true);
        options.seam = parse_vector("--seam", seam, false);
        if (!height_range.empty()) {
            std::vector<double> range = parse_numbers("--height-range", height_range, 2);
            options.height_range = Vec2{range[0], range[1]};
        }
        Mesh mesh;
        {
            cli::Stage stage(program, "read");
            mesh = program.read_mesh(input);
        }
        const bool rebinds = has_bound_textures(mesh, uv_set);
        cli::select_uv_set(mesh, uv_set, cli::UvSetUse::Write, input);
        uv::ProjectionResult result;
        {
            cli::Stage stage(program, "project");
            result = uv::project(mesh, options, input);
        }
        if (rebinds)
            program.warning(input, fmt::format("the mesh's materials bind textures laid out for its old UV set {}: "
                                               "they no longer fit the new one (bake them again, or rebind with "
                                               "meshtex-pack)",
                                               uv_set));
        cli::JsonObject& report = program.report();
        report.set("/projection/map", uv::name(options.map));
        report.set("/projection/center", components(result.center));
        if (options.map != uv::Projection::Box) {
            report.set("/projection/axis", components(result.frame.axis));
            report.set("/projection/seam", components(result.frame.seam));
        }
        report.set("/projection/seam_faces", result.seam_faces);
        report.set("/projection/pole_corners", result.pole_corners);
        report.set("/projection/pierced_faces", result.pierced_faces);
        report.set("/projection/cap_faces", result.cap_faces);
        report.set("/counts/vertices", mesh.vertex_count());
        report.set("/counts/faces", mesh.face_count());
        {
            cli::Stage stage(program, "measure");
            const uv::DistortionMetrics distortion = uv::measure_distortion(mesh);
            add_distortion(report, "/uv", distortion);
            warn_about_layout(program, input, distortion);
        }
        report.set("/projection/uv_set", size_t(uv_set));
        cli::restore_uv_sets(mesh, uv_set);
        {
            cli::Stage stage(program, "write");
            program.write_mesh(output, mesh, {});
        }
        return 0;
    });
}
