// Planar and box projections (uv.h, "Projections").
#include "projection_internal.h"

#include <algorithm>

namespace meshtex::uv::detail {

// The bounding box's thinnest axis, the first of x, y, z on a tie.
static Vec3 thinnest_axis(const std::vector<Vec3>& positions) {
    const Vec3 size = bounding_box(positions).size();
    if (size.x <= size.y && size.x <= size.z) return {1, 0, 0};
    return size.y <= size.z ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
}

// Planar: u along the frame's seam, v along side = cross(direction, seam),
// so cross(u, v) = direction and the UVs read unmirrored looking along
// -direction. Scaled by the larger extent, so the aspect ratio is kept and
// the UVs fill [0, 1] in that direction.
void project_planar(Mesh& mesh, const ProjectionOptions& options, const std::string& name, ProjectionResult& result) {
    const Vec3 direction = options.axis.value_or(thinnest_axis(mesh.positions));
    try {
        result.frame = make_frame(direction, options.seam);
    } catch (const Error& e) {
        throw Error(e.status(), name, e.what()).naming(e.parameters());
    }
    const Frame& frame = result.frame;
    std::vector<Vec2> uv(mesh.positions.size());
    Vec2 low{HUGE_VAL, HUGE_VAL}, high{-HUGE_VAL, -HUGE_VAL};
    for (size_t v = 0; v < uv.size(); ++v) {
        const Vec3 d = mesh.positions[v] - result.center;
        uv[v] = {dot(d, frame.seam), dot(d, frame.side)};
        low = {std::min(low.x, uv[v].x), std::min(low.y, uv[v].y)};
        high = {std::max(high.x, uv[v].x), std::max(high.y, uv[v].y)};
    }
    const double extent = std::max(high.x - low.x, high.y - low.y);
    if (!(extent > 0))
        throw Error(ExitStatus::InvalidInput, name, "the mesh projects to a single point along the planar direction");
    mesh.uv.values.reserve(2 * uv.size());
    for (Vec2 p : uv) mesh.uv.values.insert(mesh.uv.values.end(), {(p.x - low.x) / extent, (p.y - low.y) / extent});
    mesh.uv.indices = mesh.face_vertices;
}

namespace {

// One cell of the box layout: the face direction it takes, and the UV axes
// (a, b) with cross(a, b) = normal, so the cell reads unmirrored from
// outside. b is up (+y) on the four sides; the top's b is -z and the
// bottom's +z, so both caps line up with the +z side.
struct BoxCell {
    Vec3 a, b;
};
constexpr BoxCell box_cells[6] = {
    {{0, 0, -1}, {0, 1, 0}},   // +x
    {{1, 0, 0}, {0, 0, -1}},   // +y
    {{1, 0, 0}, {0, 1, 0}},    // +z
    {{0, 0, 1}, {0, 1, 0}},    // -x
    {{1, 0, 0}, {0, 0, 1}},    // -y
    {{-1, 0, 0}, {0, 1, 0}},   // -z
};

}  // namespace

// The cell of a face: its Newell normal's dominant axis (the first on a
// tie) and sign; cells 0-2 are +x, +y, +z, cells 3-5 -x, -y, -z.
static int box_cell(Vec3 n) {
    const double m[3] = {n.x, n.y, n.z};
    int axis = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs(m[i]) > std::abs(m[axis])) axis = i;
    return m[axis] < 0 ? axis + 3 : axis;
}

// Box: cells in a 3 x 2 layout, +x +y +z along the bottom row (v in
// [0, 0.5]) and -x -y -z along the top, each a square of side 1/3 centred
// in its 1/3 x 1/2 cell. One scale for all: the bounding box's largest
// extent L fills a square's side, coordinates taken relative to the centre.
void project_box(Mesh& mesh, ProjectionResult& result) {
    const Vec3 size = bounding_box(mesh.positions).size();
    const double extent = std::max({size.x, size.y, size.z});
    const size_t nv = mesh.positions.size();
    std::vector<uint8_t> cell(mesh.face_count());
    parallel_for(mesh.face_count(), 4096, [&](size_t begin, size_t end) {
        for (size_t f = begin; f < end; ++f) cell[f] = uint8_t(box_cell(newell_normal(mesh, f)));
    });
    UvChannelBuilder builder(6 * nv, mesh.corner_count());
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const BoxCell& axes = box_cells[cell[f]];
        const double column = cell[f] % 3, row = cell[f] / 3;
        for (uint32_t c = mesh.face_begin(f); c < mesh.face_begin(f + 1); ++c) {
            const uint32_t v = mesh.face_vertices[c];
            const Vec3 d = mesh.positions[v] - result.center;
            const double a = 0.5 + dot(d, axes.a) / extent, b = 0.5 + dot(d, axes.b) / extent;
            builder.set_keyed(c, cell[f] * nv + v, {(column + a) / 3, row / 2 + 1.0 / 12 + b / 3});
        }
    }
    mesh.uv = builder.finish();
}

}  // namespace meshtex::uv::detail
