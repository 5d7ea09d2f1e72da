// The cells of the domain quadtree: squares of a quad's (s, t) domain, and
// triangles of a triangle's barycentric domain split at their edge
// midpoints as Loop refinement splits a face.
#include "domain_cells.h"

#include <cassert>
#include <cmath>

namespace meshtex::subdiv {

namespace {

constexpr uint32_t U = kDomainUnit;

uint32_t units(uint64_t count, uint32_t size) {
    assert(count * size <= U);
    return uint32_t(count * size);
}

LeafSide square_side(const QuadtreeLeaf& leaf, int k) {
    const uint32_t size = U >> leaf.depth;
    const uint32_t x0 = units(leaf.i, size), x1 = units(leaf.i + 1, size);
    const uint32_t y0 = units(leaf.j, size), y1 = units(leaf.j + 1, size);
    // Bfr's quad edges: bottom, right, top, left (counter-clockwise).
    LeafSide side;
    switch (k) {
    case 0:
        side = {LeafSide::FixedT, y0, x0, x1, y0 == 0 ? 0 : -1, x0, x1};
        break;
    case 1:
        side = {LeafSide::FixedS, x1, y0, y1, x1 == U ? 1 : -1, y0, y1};
        break;
    case 2:
        side = {LeafSide::FixedT, y1, x0, x1, y1 == U ? 2 : -1, U - x1, U - x0};
        break;
    default:
        side = {LeafSide::FixedS, x0, y0, y1, x0 == 0 ? 3 : -1, U - y1, U - y0};
        break;
    }
    return side;
}

// An upright triangle (i, j), (i + 1, j), (i, j + 1) touches the base edges
// t = 0, s + t = 1 and s = 0; an inverted one never does (its corners lie
// inside the triangle of its parent).
LeafSide triangle_side(const QuadtreeLeaf& leaf, int k) {
    const uint32_t size = U >> leaf.depth;
    const uint32_t s0 = units(leaf.i, size), s1 = units(leaf.i + 1, size);
    const uint32_t t0 = units(leaf.j, size), t1 = units(leaf.j + 1, size);
    const uint32_t sum = units(uint64_t(leaf.i) + leaf.j + 1, size);
    LeafSide side;
    if (leaf.inverted) {
        const LeafSide sides[3] = {{LeafSide::FixedT, t1, s0, s1},
                                   {LeafSide::FixedSum, sum, s0, s1},
                                   {LeafSide::FixedS, s1, t0, t1}};
        return sides[k];
    }
    switch (k) {
    case 0:
        side = {LeafSide::FixedT, t0, s0, s1, t0 == 0 ? 0 : -1, s0, s1};
        break;
    case 1:   // base edge 1 runs from (1, 0) to (0, 1): its parameter is t
        side = {LeafSide::FixedSum, sum, s0, s1, sum == U ? 1 : -1, t0, t1};
        break;
    default:   // base edge 2 runs from (0, 1) to (0, 0): its parameter is 1 - t
        side = {LeafSide::FixedS, s0, t0, t1, s0 == 0 ? 2 : -1, U - t1, U - t0};
        break;
    }
    return side;
}

}  // namespace

int corner_count(DomainShape shape) { return shape == DomainShape::Quad ? 4 : 3; }

DomainCell leaf_cell(const QuadtreeLeaf& leaf) {
    double size = std::ldexp(1.0, -leaf.depth);
    if (leaf.inverted) return {(leaf.i + 1) * size, (leaf.j + 1) * size, -size};
    return {leaf.i * size, leaf.j * size, size};
}

std::array<QuadtreeLeaf, 4> leaf_children(const QuadtreeLeaf& leaf, DomainShape shape) {
    const int d = leaf.depth + 1;
    const uint32_t i = 2 * leaf.i, j = 2 * leaf.j;
    if (shape == DomainShape::Quad)
        return {{{d, 0, i, j}, {d, 0, i + 1, j}, {d, 0, i, j + 1}, {d, 0, i + 1, j + 1}}};
    if (!leaf.inverted)
        return {{{d, 0, i, j}, {d, 0, i + 1, j}, {d, 0, i, j + 1}, {d, 0, i, j, true}}};
    // Corners (i + 1, j + 1), (i, j + 1), (i + 1, j) of the parent, in the
    // children's units (2i + 2, 2j + 2), (2i, 2j + 2), (2i + 2, 2j).
    return {{{d, 0, i + 1, j + 1, true}, {d, 0, i, j + 1, true}, {d, 0, i + 1, j, true}, {d, 0, i + 1, j + 1}}};
}

LeafSide leaf_side(const QuadtreeLeaf& leaf, DomainShape shape, int k) {
    assert(k >= 0 && k < corner_count(shape));
    return shape == DomainShape::Quad ? square_side(leaf, k) : triangle_side(leaf, k);
}

void base_edge_point(DomainShape shape, int k, uint32_t p, double st[2]) {
    double x = double(p) / double(U);
    if (shape == DomainShape::Quad) {
        const double s[4] = {x, 1, 1 - x, 0}, t[4] = {0, x, 1, 1 - x};
        st[0] = s[k];
        st[1] = t[k];
    } else {
        const double s[3] = {x, 1 - x, 0}, t[3] = {0, x, 1 - x};
        st[0] = s[k];
        st[1] = t[k];
    }
}

bool strictly_inside(DomainShape shape, const double st[2]) {
    if (shape == DomainShape::Quad) return st[0] > 0 && st[0] < 1 && st[1] > 0 && st[1] < 1;
    return st[0] > 0 && st[1] > 0 && st[0] + st[1] < 1;
}

}  // namespace meshtex::subdiv
