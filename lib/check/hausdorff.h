// The one-sided Hausdorff distance from one triangle surface to another,
// bracketed between a distance some point has and a bound no point
// exceeds, refined until the two are within the error asked for.
//
// Written here rather than taken from CGAL: Polygon Mesh Processing's
// bounded_error_Hausdorff_distance (CGAL 5.5) did not finish in minutes on
// two near-coincident surfaces of 17 000 quads each at an error of 1e-3 of
// the diagonal (a displaced mesh against the one it was baked from), where
// this refinement takes about a second. The bounds are those of Tang,
// Lee and Kim, "Interactive Hausdorff distance computation for general
// polygonal models" (SIGGRAPH 2009).
#pragma once

#include <meshtex/core.h>

#include <array>
#include <cstdint>
#include <vector>

namespace meshtex::diff {

struct TriangleSoup {
    std::vector<Vec3> positions;
    std::vector<std::array<uint32_t, 3>> triangles;
};

struct OneSidedHausdorff {
    double lower = 0;          // the distance of the farthest point found
    double upper = 0;          // no point of FROM is farther from TO
    double vertex_sum = 0;     // FROM's vertices' distances to TO (for a mean)
    size_t pieces = 0;         // sub-triangles bounded
    bool stopped = false;      // the piece budget ran out before upper - lower met the error
};

// Refines FROM's triangles (each into four at its edge midpoints) while a
// piece's upper bound exceeds the lower bound found so far by more than
// max(absolute_error, relative_error * lower). A piece's upper bound is the
// smallest of: its corners' largest distance plus 2/3 of its longest edge
// (the distance is 1-Lipschitz, and every point of a triangle is within
// 2/3 of the longest edge of the corner with the largest barycentric
// weight); for each TO triangle near it (closest to a corner or the
// centroid, and their neighbours), the piece's largest corner distance to
// that one triangle (the distance to a convex set is convex, so it peaks at
// a corner); for each two of them, the peak of the smaller of the two
// distances' linear interpolations (each bounds its convex distance from
// above); and for two neighbours that flatten into a convex quadrilateral,
// the distance to it plus the flattening's height.
// Rounds refine every open piece at once, so the result is the same for
// any thread count. TO's triangles without area are left out (at least one
// must have area). At most `piece_budget` pieces are open in a round; past
// it the refinement stops and `upper` is the bound reached.
// Cost: O(triangles log) queries where the surfaces are apart, near, or
// coincide with other triangulations (pairs of coplanar TO triangles are
// bounded as one); where the farthest distance is reached all along a fold
// of TO, pieces along it refine to O(fold length / sqrt(distance * error)).
OneSidedHausdorff one_sided_hausdorff(const TriangleSoup& from, const TriangleSoup& to, double absolute_error,
                                      double relative_error, ProgressCounter& progress,
                                      size_t piece_budget = size_t(1) << 22);

}  // namespace meshtex::diff
