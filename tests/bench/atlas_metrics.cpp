// One measure for every atlas of tests/bench/atlas.sh, whichever tool made
// it: reads a mesh with UVs and prints one JSON line with
//   charts, l2_stretch, linf_stretch, flipped, overlap_texels
//     from uv::measure_distortion (Sander et al. 2001 stretch; overlap on a
//     RESOLUTION grid of the UV square), and
//   utilisation: texel centres of a RESOLUTION x RESOLUTION atlas that some
//     UV triangle covers (raster::rasterize's centre pass, each texel counted
//     once however many triangles hold it), over all texels, and
//   seam_texels: per mesh edge (two vertices) with sides on two or more
//     faces whose UVs at its ends differ, the UV length of every side, times
//     RESOLUTION (both sides of a seam count).
// Usage: meshtex-bench-atlas-metrics MESH [RESOLUTION]   (default 1024)
#include <meshtex/cli.h>
#include <meshtex/raster.h>
#include <meshtex/uv.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cmath>
#include <map>

using namespace meshtex;

namespace {

// Covered texel centres / all texels; UVs outside [0, 1] are clipped, not
// wrapped, so a layout spilling out of the square loses that part.
double utilisation(const Mesh& mesh, int resolution) {
    std::vector<raster::TexelTriangle> triangles;
    size_t corner = 0;
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t n = mesh.face_size(f);
        auto texel = [&](size_t c) {
            const double* t = mesh.uv.value(mesh.uv.indices[c]);
            return raster::uv_to_texel({t[0], t[1]}, resolution, resolution);
        };
        for (uint32_t k = 1; k + 1 < n; ++k)
            triangles.push_back({{texel(corner), texel(corner + k), texel(corner + k + 1)}});
        corner += n;
    }
    const raster::TexelCoverage coverage = raster::rasterize(triangles, resolution, resolution, false);
    size_t covered = 0;
    for (const raster::TexelSample& s : coverage.texels) covered += s.triangle != raster::kNoTriangle;
    return double(covered) / double(coverage.texels.size());
}

// UV seams from the mesh alone, whichever tool made the UVs: sides of one
// mesh edge that disagree on the UVs of its ends.
double seam_texels(const Mesh& mesh, int resolution) {
    struct Side {
        Vec2 from, to;   // UVs at the lower and the higher vertex
    };
    std::map<std::pair<uint32_t, uint32_t>, std::vector<Side>> sides;
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t n = mesh.face_size(f), begin = mesh.face_begin(f);
        for (uint32_t k = 0; k < n; ++k) {
            const uint32_t ca = begin + k, cb = begin + (k + 1) % n;
            const uint32_t a = mesh.face_vertices[ca], b = mesh.face_vertices[cb];
            const double *ua = mesh.uv.value(mesh.uv.indices[ca]), *ub = mesh.uv.value(mesh.uv.indices[cb]);
            Side side{{ua[0], ua[1]}, {ub[0], ub[1]}};
            if (b < a) std::swap(side.from, side.to);
            sides[{std::min(a, b), std::max(a, b)}].push_back(side);
        }
    }
    double total = 0;
    for (const auto& [edge, on] : sides) {
        bool seam = false;
        for (const Side& s : on) seam |= !(s.from == on[0].from && s.to == on[0].to);
        if (!seam) continue;
        for (const Side& s : on) total += std::hypot(s.to.x - s.from.x, s.to.y - s.from.y);
    }
    return total * resolution;
}

// A JSON number, or null for an infinite stretch (a UV triangle of no area
// is left out, but a sliver can still make it overflow).
std::string number(double x) { return std::isfinite(x) ? fmt::format("{:.6g}", x) : "null"; }

}  // namespace

int main(int argc, char** argv) {
    cli::Program program("meshtex-bench-atlas-metrics", "Charts, utilisation, stretch, flips and overlap of a UV atlas");
    std::string path;
    int resolution = 1024;
    program.app().add_option("MESH", path)->required();
    program.app().add_option("RESOLUTION", resolution)->check(CLI::Range(1, 16384));
    return program.run(argc, argv, [&] {
        const Mesh mesh = program.read_mesh(path);
        if (!mesh.uv.present()) throw Error(ExitStatus::InvalidInput, path, "the mesh has no UVs");
        const uv::DistortionMetrics m = uv::measure_distortion(mesh, {.overlap_resolution = resolution});
        fmt::print("{{\"charts\": {}, \"seam_texels\": {:.1f}, \"utilisation\": {:.6f}, \"l2_stretch\": {}, \"linf_stretch\": {}, "
                   "\"flipped\": {}, \"overlap_texels\": {}, \"degenerate_uv\": {}}}\n",
                   m.charts, seam_texels(mesh, resolution), utilisation(mesh, resolution), number(m.l2_stretch), number(m.linf_stretch), m.flipped, m.overlap_texels,
                   m.degenerate_uv);
        return 0;
    });
}
