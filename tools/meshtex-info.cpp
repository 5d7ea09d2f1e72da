// meshtex-info: what a mesh holds: counts, bounds, attributes, topology,
// UV statistics and distortion metrics, as text or JSON.
#include "distortion_report.h"

#include <meshtex/cli.h>
#include <meshtex/core.h>
#include <meshtex/statistics.h>
#include <meshtex/uv.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <optional>

using namespace meshtex;

static cli::JsonObject statistics_json(const std::string& path, const MeshStatistics& s,
                                       const std::optional<uv::DistortionMetrics>& distortion, bool has_normal,
                                       bool has_tangent) {
    const bool has_uv = distortion.has_value();
    cli::JsonObject j;
    j.set("/file", path);
    j.set("/counts/vertices", s.vertices);
    j.set("/counts/faces", s.faces);
    j.set("/counts/triangles", s.triangles);
    j.set("/counts/quads", s.quads);
    j.set("/counts/polygons", s.polygons);
    j.set("/counts/corners", s.corners);
    j.set("/counts/edges", s.edges);
    j.set("/counts/uv_values", s.uv_values);
    j.set("/counts/normal_values", s.normal_values);
    j.set("/counts/tangent_values", s.tangent_values);
    j.set("/counts/creases", s.creases);
    j.set("/counts/vertex_corners", s.vertex_corners);
    j.set("/attributes/uv", has_uv);
    j.set("/attributes/normal", has_normal);
    j.set("/attributes/tangent", has_tangent);
    j.set("/bounds/min", std::vector<double>{s.bounds.min.x, s.bounds.min.y, s.bounds.min.z});
    j.set("/bounds/max", std::vector<double>{s.bounds.max.x, s.bounds.max.y, s.bounds.max.z});
    j.set("/topology/components", s.components);
    j.set("/topology/isolated_vertices", s.isolated_vertices);
    j.set("/topology/boundary_edges", s.boundary_edges);
    j.set("/topology/boundary_loops", s.boundary_loops);
    j.set("/topology/non_manifold_edges", s.non_manifold_edges);
    j.set("/topology/non_manifold_vertices", s.non_manifold_vertices);
    j.set("/topology/manifold", s.manifold);
    j.set("/topology/euler_characteristic", static_cast<long long>(s.euler_characteristic));
    if (s.manifold) j.set("/topology/genus", s.genus);
    j.set("/geometry/surface_area", s.surface_area);
    j.set("/geometry/degenerate_faces", s.degenerate_faces);
    j.set("/geometry/repeated_vertex_faces", s.repeated_vertex_faces);
    if (has_uv) {
        j.set("/uv/min", std::vector<double>{s.uv_min.x, s.uv_min.y});
        j.set("/uv/max", std::vector<double>{s.uv_max.x, s.uv_max.y});
        j.set("/uv/area", s.uv_area);
        j.set("/uv/flipped_faces", s.flipped_uv_faces);
        j.set("/uv/zero_area_faces", s.zero_area_uv_faces);
        add_distortion(j, "/uv/distortion", *distortion);
    }
    return j;
}

static void distortion_text(const uv::DistortionMetrics& m, std::string& t) {
    auto line = [&](const char* key, const std::string& value) { t += fmt::format("{:<24}{}\n", key, value); };
    line("uv triangles", fmt::format("{} ({} zero UV area, {} zero surface area)", m.triangles, m.degenerate_uv,
                                     m.degenerate_3d));
    line("stretch L2 / Linf", fmt::format("{:.6g} / {:.6g}", m.l2_stretch, m.linf_stretch));
    line("angle / area distortion", fmt::format("{:.6g} / {:.6g}", m.angle_distortion, m.area_distortion));
    line("uv charts", fmt::format("{}", m.charts));
    line("uv flipped / spanning", fmt::format("{} / {} faces", m.flipped, m.spanning));
    line("uv overlap", m.overlap_resolution
                           ? fmt::format("{} texels at {}x{} ({:.6g} of those covered)", m.overlap_texels,
                                         m.overlap_resolution, m.overlap_resolution, m.overlap_fraction)
                           : std::string("not measured"));
    line("texel density", fmt::format("{:.6g} .. {:.6g} per unit, spread {:.6g}", m.density_min, m.density_max,
                                      m.density_spread));
}

static std::string statistics_text(const std::string& path, const MeshStatistics& s, const Mesh& mesh,
                                   const std::optional<uv::DistortionMetrics>& distortion, uint32_t uv_set) {
    std::string attributes;
    for (auto [present, name] : {std::pair{mesh.uv.present(), "uv"}, {mesh.normal.present(), "normal"},
                                 {mesh.tangent.present(), "tangent"},
                                 {!mesh.creases.empty() || !mesh.corners.empty(), "creases"}})
        if (present) attributes += std::string(attributes.empty() ? "" : ", ") + name;
    std::string t;
    auto line = [&](const char* key, const std::string& value) { t += fmt::format("{:<24}{}\n", key, value); };
    line("file", path == "-" ? "<stdin>" : path);
    line("vertices", fmt::format("{}", s.vertices));
    line("faces", fmt::format("{} ({} triangles, {} quads, {} polygons)", s.faces, s.triangles, s.quads, s.polygons));
    line("corners", fmt::format("{}", s.corners));
    line("edges", fmt::format("{}", s.edges));
    line("attributes", attributes.empty() ? "none" : attributes);
    line("uv sets", uv_set_count(mesh) > 1 ? fmt::format("{} (statistics of set {})", uv_set_count(mesh), uv_set)
                                            : fmt::format("{}", uv_set_count(mesh)));
    line("uv values", fmt::format("{}", s.uv_values));
    line("normal values", fmt::format("{}", s.normal_values));
    line("tangent values", fmt::format("{}", s.tangent_values));
    line("creases / corners", fmt::format("{} / {}", s.creases, s.vertex_corners));
    line("bounds min", fmt::format("{:.9g} {:.9g} {:.9g}", s.bounds.min.x, s.bounds.min.y, s.bounds.min.z));
    line("bounds max", fmt::format("{:.9g} {:.9g} {:.9g}", s.bounds.max.x, s.bounds.max.y, s.bounds.max.z));
    Vec3 size = s.bounds.size();
    line("bounds size", fmt::format("{:.9g} {:.9g} {:.9g}", size.x, size.y, size.z));
    line("surface area", fmt::format("{:.9g}", s.surface_area));
    line("components", fmt::format("{}", s.components));
    line("isolated vertices", fmt::format("{}", s.isolated_vertices));
    line("boundary edges", fmt::format("{} in {} loops", s.boundary_edges, s.boundary_loops));
    line("non-manifold", fmt::format("{} edges, {} vertices", s.non_manifold_edges, s.non_manifold_vertices));
    line("euler characteristic", fmt::format("{}", s.euler_characteristic));
    line("genus", s.manifold ? fmt::format("{:g}", s.genus) : std::string("n/a (not manifold)"));
    line("degenerate faces", fmt::format("{} zero-area, {} with a repeated vertex", s.degenerate_faces, s.repeated_vertex_faces));
    if (mesh.uv.present()) {
        line("uv range", fmt::format("[{:.9g}, {:.9g}] x [{:.9g}, {:.9g}]", s.uv_min.x, s.uv_max.x, s.uv_min.y, s.uv_max.y));
        line("uv area", fmt::format("{:.9g}", s.uv_area));
        line("uv faces", fmt::format("{} flipped, {} zero-area", s.flipped_uv_faces, s.zero_area_uv_faces));
        distortion_text(*distortion, t);
    }
    return t;
}

int main(int argc, char** argv) {
    cli::enable_huge_pages(argv);
    cli::Program program("meshtex-info", "Print what a mesh holds: counts, bounds, attributes, topology and UV statistics.");
    std::string input = "-";
    bool json = false;
    uv::DistortionOptions distortion_options;
    program.app().add_option("MESH", input, "Mesh file (- for standard input)");
    program.app().add_flag("--json", json, "Print JSON instead of text");
    program.app()
        .add_option("--overlap-resolution", distortion_options.overlap_resolution,
                    "Texels per side of the UV overlap test (0 skips it)")
        ->check(CLI::Range(0, 16384));
    uint32_t uv_set = 0;
    cli::add_uv_set_flag(program.app(), uv_set, cli::UvSetUse::Read)
        ->description("UV set the UV statistics are of: 0 is the first, 1 the second, ...");
    program.add_mesh_format_flags(true, false);
    return program.run(argc, argv, [&] {
        Mesh mesh;
        {
            cli::Stage stage(program, "read");
            mesh = program.read_mesh(input);
        }
        const size_t uv_sets = uv_set_count(mesh);
        cli::select_uv_set(mesh, uv_set, cli::UvSetUse::Read, input);
        MeshStatistics stats;
        {
            cli::Stage stage(program, "analyse");
            stats = compute_statistics(mesh);
        }
        std::optional<uv::DistortionMetrics> distortion;
        if (mesh.uv.present()) {
            cli::Stage stage(program, "distortion");
            distortion = uv::measure_distortion(mesh, distortion_options);
        }
        cli::JsonObject summary =
            statistics_json(input, stats, distortion, mesh.normal.present(), mesh.tangent.present());
        summary.set("/counts/uv_sets", uv_sets);
        if (uv_sets > 0) summary.set("/uv/set", size_t(uv_set));
        program.report().append("/meshes", summary);
        program.write_file("-", json ? summary.dump() : statistics_text(input, stats, mesh, distortion, uv_set));
        return 0;
    });
}
