// The direction a mesh faces, for a preview's default view: the horizontal
// axis end that holds most of its surface detail.
//
// Written here because no library we use names a mesh's front: meshes carry
// no such convention beyond glTF's +z, which scans and sculpts ignore (spot
// faces -z, the Stanford bunny -x).
#include <meshtex/render.h>

#include <array>
#include <cmath>

namespace meshtex::render {

namespace {

// +z, +x, -z, -x: azimuths 0, 90, 180 and 270 degrees.
constexpr std::array<double, 4> kAzimuths{0, 90, 180, 270};

// Direction k's horizontal unit vector, as (x, z).
std::array<double, 2> direction(int k) {
    constexpr std::array<std::array<double, 2>, 4> kDirections{{{0, 1}, {1, 0}, {0, -1}, {-1, 0}}};
    return kDirections[size_t(k)];
}

// A face's detail: how far its vertices' smooth normals turn from its own
// normal, times its perimeter. Summed over a surface this approximates the
// integral of |dihedral angle| over its edges, whatever the tessellation.
double face_detail(const Mesh& mesh, size_t f, const std::vector<Vec3>& positions,
                   const std::vector<Vec3>& vertex_normals) {
    const uint32_t begin = mesh.face_begin(f), n = mesh.face_size(f);
    Vec3 area{0, 0, 0};
    double perimeter = 0;
    for (uint32_t k = 0; k < n; ++k) {
        const Vec3& a = positions[mesh.face_vertices[begin + k]];
        const Vec3& b = positions[mesh.face_vertices[begin + (k + 1) % n]];
        area = area + cross(a, b);
        perimeter += length(b - a);
    }
    const double twice_area = length(area);
    if (!(twice_area > 0)) return 0;
    const Vec3 normal = area * (1 / twice_area);
    double turning = 0;
    for (uint32_t k = 0; k < n; ++k) turning += length(normal - vertex_normals[mesh.face_vertices[begin + k]]);
    return turning / n * perimeter;
}

}  // namespace

double detect_front_azimuth(const Mesh& mesh) {
    const Box3 box = bounding_box(mesh.positions);
    if (box.empty()) return 0;
    const Vec3 centre = (box.min + box.max) * 0.5, half = (box.max - box.min) * 0.5;
    // Relative to the centre, so that a mesh far from the origin keeps its
    // normals' precision (Newell's sums of cross products of positions).
    std::vector<Vec3> positions(mesh.positions.size());
    for (size_t v = 0; v < positions.size(); ++v) positions[v] = mesh.positions[v] - centre;
    const std::vector<Vec3> vertex_normals = smooth_vertex_normals(mesh, positions);
    std::array<double, 4> detail{};
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const double d = face_detail(mesh, f, positions, vertex_normals);
        if (d == 0) continue;
        Vec3 middle{0, 0, 0};
        const uint32_t begin = mesh.face_begin(f), n = mesh.face_size(f);
        for (uint32_t k = 0; k < n; ++k) middle = middle + positions[mesh.face_vertices[begin + k]];
        middle = middle * (1.0 / n);
        // How far towards each direction, as a fraction of the half extent.
        const double x = half.x > 0 ? middle.x / half.x : 0, z = half.z > 0 ? middle.z / half.z : 0;
        for (int k = 0; k < 4; ++k) {
            const auto [dx, dz] = direction(k);
            const double reach = dx * x + dz * z;
            if (reach > 0) detail[size_t(k)] += d * reach;
        }
    }
    // Each axis' stronger end and its ratio to the opposite end; the axis of
    // the larger ratio wins if it passes 1.2. Ties go to the lower index (+z
    // before +x), so the answer is deterministic.
    constexpr double kWinningRatio = 1.2;
    int best = -1;
    double best_ratio = 0;
    for (int axis = 0; axis < 2; ++axis) {
        const int a = axis, b = axis + 2;
        const int strong = detail[size_t(b)] > detail[size_t(a)] ? b : a, weak = strong == a ? b : a;
        const double ratio = detail[size_t(strong)] / std::max(detail[size_t(weak)], 1e-300);
        if (detail[size_t(strong)] > 0 && ratio >= kWinningRatio && ratio > best_ratio) best = strong, best_ratio = ratio;
    }
    return best < 0 ? 0 : kAzimuths[size_t(best)];
}

Framing resolve_front(const Mesh& mesh, Framing framing) {
    if (framing.front == FrontAxis::Detected) {
        framing.azimuth += detect_front_azimuth(mesh);
        framing.front = FrontAxis::PlusZ;
    }
    return framing;
}

}  // namespace meshtex::render
