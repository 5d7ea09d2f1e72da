// --tolerance near extraordinary vertices before and after issue 21, in
// process: the cube with one corner pulled (size 2, eight valence-3
// vertices) under Catmull-Clark, and its Loop case, the octahedron with one
// vertex pulled (six valence-4 vertices), each face cut at one rate of at
// most 128 (before) and with the faces that need more cut into cells of
// their domain, squares or triangles (after). Per tolerance: faces,
// CPU seconds on one thread (median of RUNS; CPU time, because these
// machines are shared and their wall times swing with the load), the
// measured distance to the limit, met or not.
// Usage: meshtex-bench-subdivide-corners [RUNS]
// Prints a Markdown table, a row per shape and tolerance.
#include <meshtex/subdiv.h>

#include "../../lib/subdiv/adaptive.h"
#include "../fixtures/cubes.h"
#include "../fixtures/octahedra.h"

#include <algorithm>
#include <array>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace meshtex;

using testing::pulled_corner_cube;
using testing::pulled_vertex_octahedron;

struct Row {
    size_t faces = 0;
    double seconds = 0, distance = 0;
    bool met = false;
};

template <class Run>
static Row median_of(int runs, Run run) {
    std::vector<double> times;
    Row row;
    for (int r = 0; r < runs; ++r) {
        std::clock_t start = std::clock();
        row = run();
        times.push_back(double(std::clock() - start) / CLOCKS_PER_SEC);
    }
    std::sort(times.begin(), times.end());
    row.seconds = times[times.size() / 2];
    return row;
}

struct Shape {
    const char* name;
    Mesh mesh;
    subdiv::Scheme scheme;
};

int main(int argc, char** argv) {
    int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
    set_thread_count(1);
    const Shape shapes[] = {{"cube, catmull-clark", pulled_corner_cube(), subdiv::Scheme::CatmullClark},
                            {"octahedron, loop", pulled_vertex_octahedron(), subdiv::Scheme::Loop}};
    std::printf("| shape | tolerance | before: faces | s | distance | after: faces | s | distance | split faces |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    for (const Shape& shape : shapes)
        for (double tolerance : {1e-3, 1e-4, 1e-5}) {
            subdiv::SubdivideOptions scheme;
            scheme.scheme = shape.scheme;
            Row before = median_of(runs, [&] {
                subdiv::LimitSurface surface(shape.mesh, scheme, "shape");
                subdiv::AdaptiveOptions options;
                options.tolerance = tolerance;
                options.uvs = options.normals = false;
                options.split = false;
                subdiv::TessellationResult t = subdiv::tessellate_surface(
                    surface, options, [](const subdiv::FacetSamples& s) { return s.position_error; });
                return Row{t.mesh.face_count(), 0, t.max_error, t.met};
            });
            size_t split = 0;
            Row after = median_of(runs, [&] {
                subdiv::SubdivideOptions options = scheme;
                options.tolerance = tolerance;
                Diagnostics diag;
                subdiv::SubdivideResult r = subdiv::subdivide(shape.mesh, options, "shape", diag);
                split = r.split_faces;
                return Row{r.mesh.face_count(), 0, r.max_distance, r.tolerance_met};
            });
            std::printf("| %s | %g | %zu | %.3f | %.3g%s | %zu | %.3f | %.3g%s | %zu |\n", shape.name, tolerance,
                        before.faces, before.seconds, before.distance, before.met ? "" : " (not met)", after.faces,
                        after.seconds, after.distance, after.met ? "" : " (not met)", split);
        }
}
