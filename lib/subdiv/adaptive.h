// Internal: tessellating a limit surface face by face, each face only as
// finely as an error measure asks, watertight because every base edge has
// one rate that both of its faces use (OpenSubdiv, "Tessellation"). Used by
// subdivide's --tolerance and by displace's.
#pragma once

#include "limit_surface.h"

#include <cstdint>

namespace meshtex::subdiv {

struct AdaptiveOptions {
    double tolerance = 0;    // > 0
    // Segments per base edge of a face cut in one piece, at most: the finest
    // rate LimitSurface keeps its approximated regions clear of the samples
    // at. A quad or triangle face that needs more is cut into cells instead
    // (domain_quadtree.h); only Bfr's quadrant faces (not quads nor
    // triangles) stop here.
    int max_rate = 128;
    // false: never cut a face into cells, each face stopping at max_rate
    // (the tessellation before issue 21; tests/bench/subdivide_corners.cpp).
    bool split = true;
    // Uniform levels the surface's base mesh already stands for (1 when the
    // caller refined once to make every face a quad), so uniform_levels counts
    // from the user's mesh.
    int level_offset = 0;
    // The most output facets: past it tessellate_surface stops and says so
    // (TessellationResult::budget_exceeded), whatever the thread count.
    size_t max_facets = SIZE_MAX;
    bool uvs = true;         // write the UV channel (if the surface has one)
    bool normals = true;     // write limit normals
    // Progress in base faces measured and tessellated (may be empty).
    ProgressSink progress;
    // The base faces' material indices (Mesh::face_material), which each
    // face's facets inherit; null or empty: none.
    const std::vector<uint32_t>* face_material = nullptr;
};

// Fills everything but angle_creases. With budget_exceeded set, nothing else
// is: the caller asks again with a larger tolerance.
TessellationResult tessellate_surface(const LimitSurface& surface, const AdaptiveOptions& options,
                                      const FacetError& error);

}  // namespace meshtex::subdiv
