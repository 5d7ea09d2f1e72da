// Internal: one base face's tessellation with its points on the limit
// surface and its measured error, the unit the adaptive tessellator
// assembles (adaptive.cpp) whether Bfr cut the face in one piece or the
// domain quadtree cut it in many (domain_quadtree.cpp).
#pragma once

#include "limit_surface.h"

#include <vector>

namespace meshtex::subdiv {

// Boundary points come first, in Bfr's order: corner 0, the points inside
// edge 0 from corner 0 to corner 1, corner 1, and so on; then the inner
// points. rates[i] - 1 points lie inside edge i.
struct FacePatch {
    std::vector<int> rates;          // one per edge, then the inner rate
    std::vector<double> coords;      // (s, t) per point in the face's parameter domain
    std::vector<LimitPoint> points;
    std::vector<int> facets;         // 4 per facet; a triangle's fourth is -1
    double error = 0;                // the largest facet error
    std::vector<uint32_t> pieces;    // per facet, the cell it came from (split faces only)
};

// A cell of a face's parameter domain: the points (s, t) + size * (x, y) for
// (x, y) in the face's own domain (unit square or unit triangle). A negative
// size turns the cell half a turn, which is how the middle triangle of a
// split triangle sits (domain_quadtree.h); the orientation is kept.
struct DomainCell {
    double s = 0, t = 0, size = 1;
};

inline bool is_triangle(const int* facet) { return facet[3] < 0; }

// Bfr's tessellation of `cell` (the whole domain by default, which is the
// only choice for a face split into quadrants: not a quad, not a triangle) at `rates` (one per edge, then
// the inner rate), its coordinates in the face's domain. Points and error
// are left empty.
FacePatch tessellation_pattern(const LimitSurface::Face& face, std::vector<int> rates, DomainCell cell = {});

// Evaluates every point of `patch` on the limit and sets its error: each
// facet's linear interpolation against the limit at its edge midpoints and
// centre (subdiv.h's FacetSamples).
void measure_patch(const LimitSurface::Face& face, FacePatch& patch, const FacetError& measure);

// The error of one facet of `patch` (its points evaluated), as measure_patch
// takes it.
double facet_error(const LimitSurface::Face& face, const FacePatch& patch, const int* facet, const FacetError& measure);

}  // namespace meshtex::subdiv
