// Internal: tessellating a limit surface face by face, each face only as
// finely as an error measure asks, watertight because every base edge has
// one rate that both of its faces use (subdiv.md, section 6). Used by
// subdivide's --tolerance and by displace's.
#pragma once

#include "limit_surface.h"

#include <functional>

namespace meshtex::subdiv {

// What the error measure sees of one output facet: its corners on the limit
// surface, and how far its linear interpolation strays from the limit at its
// edge midpoints and centre (for a quad, against the midpoints of both
// diagonals, so the bound holds however a renderer splits it).
struct FacetSamples {
    const LimitPoint* corners[4] = {};
    int corner_count = 0;
    double position_error = 0;   // max |interpolated position - limit position|
    double normal_error = 0;     // max |interpolated unit normal - limit unit normal|
};

// The error of one facet in output units; the facet is fine when it is at most
// the tolerance.
using FacetError = std::function<double(const FacetSamples&)>;

struct AdaptiveOptions {
    double tolerance = 0;    // > 0
    // Segments per base edge, at most: the finest rate LimitSurface keeps
    // its approximated regions clear of the samples at.
    int max_rate = 128;
    // Uniform levels the surface's base mesh already stands for (1 when the
    // caller refined once to make every face a quad), so uniform_levels counts
    // from the user's mesh.
    int level_offset = 0;
    bool uvs = true;         // write the UV channel (if the surface has one)
    bool normals = true;     // write limit normals
};

struct AdaptiveResult {
    Mesh mesh;
    double max_error = 0;          // largest facet error of the output
    bool met = true;               // false: some face reached max_rate still above the tolerance
    int max_rate_used = 0;
    size_t faces_without_limit = 0;   // base faces left out (holes; boundary faces under Boundary::None)
    // The coarsest uniform level whose limit tessellation could meet the
    // tolerance: at the level below, at least one face measurably fails.
    int uniform_levels = 0;
    size_t uniform_faces = 0;      // faces of that uniform level
};

AdaptiveResult tessellate_to_tolerance(const LimitSurface& surface, const AdaptiveOptions& options,
                                       const FacetError& error);

}  // namespace meshtex::subdiv
