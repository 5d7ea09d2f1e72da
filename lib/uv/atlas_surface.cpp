// The normalised surface the atlas works on (atlas_internal.h): positions
// centred and scaled to unit diagonal in double (docs/uv-mapping.md:
// absolute thresholds on raw coordinates give tiny meshes no charts and far
// ones degenerate charts), per-face normals and areas, and the consistently
// oriented manifold adjacency charts may grow across.
#include "atlas_internal.h"

#include <meshtex/edge_map.h>

#include <fmt/format.h>

#include <cfloat>

namespace meshtex::uv {

// A face is degenerate when its doubled area is at most this times its
// bounding box diagonal squared: relative, so scale does not change it.
static constexpr double kDegenerateFace = 1e-12;

static bool finite(Vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Newell's vector area of face f (twice the area for a planar polygon) and
// whether it names a vertex twice.
static Vec3 face_vector_area(const Mesh& mesh, const std::vector<Vec3>& p, size_t f, bool& repeated) {
    const uint32_t begin = mesh.face_begin(f), size = mesh.face_size(f);
    Vec3 sum;
    repeated = false;
    for (uint32_t k = 0; k < size; ++k) {
        const uint32_t a = mesh.face_vertices[begin + k], b = mesh.face_vertices[begin + (k + 1) % size];
        for (uint32_t j = k + 1; j < size; ++j) repeated |= mesh.face_vertices[begin + j] == a;
        sum = sum + cross(p[a], p[b]);
    }
    return sum;
}

static void normalise_positions(const Mesh& mesh, const std::string& name, AtlasSurface& s) {
    if (mesh.face_count() == 0) throw Error(ExitStatus::InvalidInput, name, "the mesh has no faces to chart");
    for (size_t v = 0; v < mesh.vertex_count(); ++v)
        if (!finite(mesh.positions[v]))
            throw Error(ExitStatus::InvalidInput, name, "a vertex position is not finite", fmt::format("vertex {}", v));
    const Box3 box = bounding_box(mesh.positions);
    const double diagonal = diagonal_length(box);
    if (!std::isfinite(diagonal))
        throw Error(ExitStatus::InvalidInput, name, "the mesh's extent overflows double precision (its diagonal is over 1.8e308)");
    if (!(diagonal > 0)) throw Error(ExitStatus::InvalidInput, name, "the mesh has zero extent: all its vertices coincide");
    s.scale = diagonal;
    // The centre on a grid of 2^-8 of the diagonal's power of two: the
    // midpoint of a moved copy's box is rounded at the offset's magnitude,
    // the grid point is not, so a move by whole grid steps keeps p - centre
    // exact. Off the midpoint by at most 2^-8 of the diagonal, which no
    // choice depends on. (A copy scaled by a power of two normalises to the
    // same bits as it is: its box, grid, centre and diagonal scale exactly.)
    const double grid = std::ldexp(1.0, std::ilogb(diagonal) - 8);
    auto on_grid = [&](double x) { return grid >= DBL_MIN ? std::round(x / grid) * grid : x; };
    const Vec3 mid = box.min * 0.5 + box.max * 0.5;   // halves first: no overflow near 1e308
    const Vec3 centre{on_grid(mid.x), on_grid(mid.y), on_grid(mid.z)};
    s.positions.resize(mesh.vertex_count());
    for (size_t v = 0; v < mesh.vertex_count(); ++v) s.positions[v] = (mesh.positions[v] - centre) * (1 / s.scale);
}

static void measure_faces(const Mesh& mesh, AtlasSurface& s) {
    const size_t faces = mesh.face_count();
    s.normal.assign(faces, Vec3{});
    s.area.assign(faces, 0.0);
    s.degenerate.assign(faces, false);
    for (size_t f = 0; f < faces; ++f) {
        bool repeated = false;
        const Vec3 twice = face_vector_area(mesh, s.positions, f, repeated);
        Vec3 lo = s.positions[mesh.face_vertices[mesh.face_begin(f)]], hi = lo;
        for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c) {
            const Vec3 p = s.positions[mesh.face_vertices[c]];
            lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
            hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
        }
        const double doubled = length(twice), diagonal = length(hi - lo);
        if (repeated || !(doubled > kDegenerateFace * diagonal * diagonal)) {
            s.degenerate[f] = true;
            continue;
        }
        s.area[f] = 0.5 * doubled;
        s.normal[f] = twice * (1 / doubled);
    }
}

// Two faces are neighbours across an edge used by exactly those two, each
// traversing it once and in opposite directions; degenerate faces have no
// neighbours (they become charts of their own).
static void link_faces(const Mesh& mesh, AtlasSurface& s) {
    s.across.assign(mesh.corner_count(), kNoFace);
    const EdgeMap map = build_edge_map(mesh);
    for (size_t e = 0; e < map.edge_count(); ++e) {
        if (map.use_count(e) != 2) continue;
        const EdgeSide a = map.sides[map.side_offsets[e]], b = map.sides[map.side_offsets[e] + 1];
        if (a.face == b.face || s.degenerate[a.face] || s.degenerate[b.face]) continue;
        if (mesh.face_vertices[a.corner] == mesh.face_vertices[b.corner]) continue;   // same direction
        s.across[a.corner] = b.face;
        s.across[b.corner] = a.face;
    }
}

AtlasSurface make_atlas_surface(const Mesh& mesh, const std::string& name) {
    AtlasSurface s;
    s.mesh = &mesh;
    normalise_positions(mesh, name, s);
    measure_faces(mesh, s);
    bool any = false;
    for (size_t f = 0; f < mesh.face_count() && !any; ++f) any = !s.degenerate[f];
    if (!any) throw Error(ExitStatus::InvalidInput, name, "every face has zero area: nothing to chart");
    link_faces(mesh, s);
    return s;
}

}  // namespace meshtex::uv
