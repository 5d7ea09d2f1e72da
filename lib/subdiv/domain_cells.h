// Internal: the geometry of the domain quadtree's leaves (domain_quadtree.h)
// for both shapes of domain: where a leaf's cell lies, its four children,
// and the line each of its sides lies on. Sides are in integer units of
// 2^-kDomainBits, so the sides of neighbouring leaves compare exactly.
#pragma once

#include "domain_quadtree.h"

#include <array>

namespace meshtex::subdiv {

// The line a leaf side lies on and the part of it the side covers. Lines
// come in families: t fixed (at = t, along s), s fixed (at = s, along t),
// and for triangles s + t fixed (at = s + t, along s). A side on the
// domain's boundary also says which base edge it lies on and where, in that
// edge's parameter (from its corner k to corner k + 1).
struct LeafSide {
    enum Family { FixedT, FixedS, FixedSum };
    Family family = FixedT;
    uint32_t at = 0, begin = 0, end = 0;
    int base_edge = -1;   // -1: inside the domain
    uint32_t edge_begin = 0, edge_end = 0;
};

// 4 for a quad's domain, 3 for a triangle's: the corners of every cell.
int corner_count(DomainShape shape);

// Where the leaf's cell lies in the face's domain (an inverted triangle's
// cell has a negative size).
DomainCell leaf_cell(const QuadtreeLeaf& leaf);

// The leaf's four children at depth + 1 (rate 1), in the order they are
// visited: a square's quadrants row by row; a triangle's corner triangles
// at its corners 0, 1, 2, then the middle one, of the other orientation.
std::array<QuadtreeLeaf, 4> leaf_children(const QuadtreeLeaf& leaf, DomainShape shape);

// Side k of the leaf's cell, from its corner k to corner k + 1.
LeafSide leaf_side(const QuadtreeLeaf& leaf, DomainShape shape, int k);

// The domain point at parameter p (in units) of base edge k.
void base_edge_point(DomainShape shape, int k, uint32_t p, double st[2]);

// Whether st lies strictly inside the domain, off its boundary.
bool strictly_inside(DomainShape shape, const double st[2]);

}  // namespace meshtex::subdiv
