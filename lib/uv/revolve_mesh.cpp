// The mesh of a surface of revolution (revolve_internal.h): ring points are
// classified (poles, sharp rings), given v, and swept about the axis into
// positions, UVs, normals, faces and creases (docs/uv-mapping.md).
#include "revolve_internal.h"

#include <fmt/format.h>

#include <algorithm>

namespace meshtex::uv {

namespace {

// A ring of the mesh and where its values start in the mesh's arrays.
struct Ring {
    RingPoint point;
    double v = 0;
    bool pole = false, sharp = false;
    uint32_t vertex = 0, uv = 0, normal_below = 0, normal_above = 0;
};

// The mesh's columns: theta_i = sweep * i / N, computed directly for each i.
struct Columns {
    int n = 0;
    bool full_turn = false;
    double sweep = 0;                  // radians
    std::vector<double> cos, sin;      // at theta_i, i = 0..N
    std::vector<double> mid_cos, mid_sin;   // at theta_{i+1/2}, i = 0..N-1
    // Columns with their own vertices: column N of a full turn is column 0.
    int distinct() const { return full_turn ? n : n + 1; }
};

// A face corner: position, UV and normal value.
struct Corner {
    uint32_t vertex, uv, normal;
};

}  // namespace

constexpr double kInfiniteSharpness = 10;

static Vec2 unit(Vec2 v) { return v * (1 / norm(v)); }

// The outward normal in the profile plane: the tangent turned clockwise, so a
// profile running up at positive radius faces away from the axis.
static Vec2 outward(Vec2 tangent) { return {tangent.y, -tangent.x}; }

// Poles, sharp rings and smooth ring tangents, from which the normals come.
static std::vector<Ring> classify_rings(const std::vector<RingPoint>& points, double epsilon, double crease_angle) {
    std::vector<Ring> rings(points.size());
    for (size_t j = 0; j < points.size(); ++j) {
        Ring& ring = rings[j];
        ring.point = points[j];
        ring.pole = ring.point.p.x <= epsilon;
        if (ring.pole) {
            ring.point.p.x = 0;   // exactly on the axis
            continue;
        }
        Vec2 below = ring.point.below, above = ring.point.above;
        double turn = std::atan2(std::abs(cross2(below, above)), below.x * above.x + below.y * above.y);
        Vec2 sum = below + above;
        ring.sharp = turn > crease_angle || norm(sum) < 1e-6;
        if (!ring.sharp) ring.point.below = ring.point.above = unit(sum);
    }
    return rings;
}

// v per ring (even texel density): the arc length from the profile's start over
// its whole length, v = 0 at the first ring and 1 at the last exactly, or the
// ring index for VMode::Index.
static void assign_v(std::vector<Ring>& rings, VMode mode) {
    size_t last = rings.size() - 1;
    for (size_t j = 0; j <= last; ++j)
        rings[j].v = mode == VMode::Index ? double(j) / double(last) : rings[j].point.arc / rings[last].point.arc;
    rings[0].v = 0;
    rings[last].v = 1;
}

static Columns make_columns(int n, double sweep_degrees) {
    Columns c;
    c.n = n;
    c.full_turn = sweep_degrees == 360;
    c.sweep = c.full_turn ? 2 * kPi : sweep_degrees * (kPi / 180);
    for (int i = 0; i <= n; ++i) {
        double theta = c.sweep * i / n;
        c.cos.push_back(std::cos(theta));
        c.sin.push_back(std::sin(theta));
    }
    for (int i = 0; i < n; ++i) {
        double theta = c.sweep * (2 * i + 1) / (2.0 * n);
        c.mid_cos.push_back(std::cos(theta));
        c.mid_sin.push_back(std::sin(theta));
    }
    return c;
}

static Vec3 in_frame(const Frame& f, double r, double h, double c, double s) {
    return f.seam * (r * c) + f.side * (r * s) + f.axis * h;
}

static void push(Channel& channel, Vec3 v) { channel.values.insert(channel.values.end(), {v.x, v.y, v.z}); }

// One position per ring and distinct column (one for a pole), N + 1 UVs per
// ring (N for a pole, at the middles of the columns), and the normal sets
// the bands next to each ring use.
static void add_ring_values(std::vector<Ring>& rings, const Columns& columns, const Frame& frame, Mesh& mesh) {
    for (size_t j = 0; j < rings.size(); ++j) {
        Ring& ring = rings[j];
        double r = ring.point.p.x, h = ring.point.p.y;
        ring.vertex = uint32_t(mesh.positions.size());
        ring.uv = uint32_t(mesh.uv.value_count());
        if (ring.pole) {
            mesh.positions.push_back(Vec3{} + frame.axis * h);   // + 0 turns -0 into 0
            for (int i = 0; i < columns.n; ++i) mesh.uv.values.insert(mesh.uv.values.end(), {(i + 0.5) / columns.n, ring.v});
        } else {
            for (int i = 0; i < columns.distinct(); ++i)
                mesh.positions.push_back(in_frame(frame, r, h, columns.cos[i], columns.sin[i]));
            for (int i = 0; i <= columns.n; ++i)
                mesh.uv.values.insert(mesh.uv.values.end(), {double(i) / columns.n, ring.v});
        }
        auto add_normals = [&](Vec2 tangent) {
            uint32_t first = uint32_t(mesh.normal.value_count());
            Vec2 n = outward(tangent);
            if (ring.pole) {   // the adjacent segment's normal at the middle of each column
                for (int i = 0; i < columns.n; ++i)
                    push(mesh.normal, in_frame(frame, n.x, n.y, columns.mid_cos[i], columns.mid_sin[i]));
            } else {
                for (int i = 0; i < columns.distinct(); ++i)
                    push(mesh.normal, in_frame(frame, n.x, n.y, columns.cos[i], columns.sin[i]));
            }
            return first;
        };
        bool band_below = j > 0 && !(ring.pole && rings[j - 1].pole);
        bool band_above = j + 1 < rings.size() && !(ring.pole && rings[j + 1].pole);
        if (ring.pole || ring.sharp) {
            if (band_below) ring.normal_below = add_normals(ring.point.below);
            if (band_above) ring.normal_above = add_normals(ring.point.above);
        } else {
            ring.normal_below = ring.normal_above = add_normals(ring.point.below);
        }
    }
}

// Corner of `ring` at column i for the band above (upper = false) or below
// it; a pole's corner takes the face's column middle instead.
static Corner ring_corner(const Ring& ring, const Columns& columns, int i, bool band_above) {
    uint32_t normal = band_above ? ring.normal_above : ring.normal_below;
    if (ring.pole) return {ring.vertex, ring.uv + uint32_t(i), normal + uint32_t(i)};
    uint32_t column = uint32_t(i % columns.distinct());
    return {ring.vertex + column, ring.uv + uint32_t(i), normal + column};
}

static void add_face(Mesh& mesh, std::initializer_list<Corner> corners) {
    for (const Corner& c : corners) {
        mesh.face_vertices.push_back(c.vertex);
        mesh.uv.indices.push_back(c.uv);
        mesh.normal.indices.push_back(c.normal);
    }
    mesh.face_offsets.push_back(uint32_t(mesh.face_vertices.size()));
}

// Quads (i, j), (i+1, j), (i+1, j+1), (i, j+1), counter-clockwise in UV and so
// facing outward; one triangle per column next to a pole, none between two
// poles. Returns the faces of column 0, which by symmetry stand for all.
static std::vector<size_t> add_bands(const std::vector<Ring>& rings, const Columns& columns, bool triangulate,
                                     Mesh& mesh, Diagnostics& diag) {
    std::vector<size_t> column0;
    for (size_t j = 0; j + 1 < rings.size(); ++j) {
        const Ring &low = rings[j], &high = rings[j + 1];
        if (low.pole && high.pole) {
            diag.warn(fmt::format("profile points {} and {} both lie on the axis: no faces between them", j + 1, j + 2));
            continue;
        }
        for (int i = 0; i < columns.n; ++i) {
            if (i == 0) column0.push_back(mesh.face_count());
            Corner a = ring_corner(low, columns, i, true), b = ring_corner(low, columns, i + 1, true);
            Corner c = ring_corner(high, columns, i + 1, false), d = ring_corner(high, columns, i, false);
            if (low.pole) {
                add_face(mesh, {a, c, d});
            } else if (high.pole) {
                add_face(mesh, {a, b, d});
            } else if (triangulate) {
                if (i == 0) column0.push_back(mesh.face_count() + 1);
                add_face(mesh, {a, b, c});
                add_face(mesh, {a, c, d});
            } else {
                add_face(mesh, {a, b, c, d});
            }
        }
    }
    return column0;
}

static void add_creases(const std::vector<Ring>& rings, const Columns& columns, Mesh& mesh) {
    for (const Ring& ring : rings) {
        if (!ring.sharp) continue;
        for (int i = 0; i < columns.n; ++i)
            mesh.creases.push_back({ring.vertex + uint32_t(i % columns.distinct()),
                                    ring.vertex + uint32_t((i + 1) % columns.distinct()), kInfiniteSharpness});
    }
}

RevolvedMesh build_mesh(const std::vector<RingPoint>& points, int n, const RevolveOptions& options,
                        const Frame& frame, double epsilon, const std::string& name, Diagnostics& diag) {
    RevolvedMesh revolved;
    RevolveResult& result = revolved.result;
    std::vector<Ring> rings = classify_rings(points, epsilon, options.crease_angle_degrees * (kPi / 180));
    assign_v(rings, options.v_mode);
    if (double(rings.size() - 1) * n * (options.triangulate ? 2 : 1) > kMaxFaces)
        revolve_usage_error(fmt::format("{} rings of {} segments make more than {} faces", rings.size(), n, kMaxFaces));
    Columns columns = make_columns(n, options.sweep_degrees);
    Mesh& mesh = result.mesh;
    add_ring_values(rings, columns, frame, mesh);
    revolved.measured_faces = add_bands(rings, columns, options.triangulate, mesh, diag);
    if (mesh.face_count() == 0)
        throw Error(ExitStatus::InvalidInput, name, "the profile lies on the axis: the surface has no area");
    if (options.creases) add_creases(rings, columns, mesh);

    // The profile part each measured face may be nearest to: its own band
    // and the ones next to it.
    for (size_t j = 0; j + 1 < rings.size(); ++j) {
        if (rings[j].pole && rings[j + 1].pole) continue;
        size_t from = j == 0 ? 0 : j - 1, to = std::min(j + 2, rings.size() - 1);
        std::pair<double, double> part{rings[from].point.parameter, rings[to].point.parameter};
        revolved.face_parameters.push_back(part);
        if (options.triangulate && !rings[j].pole && !rings[j + 1].pole) revolved.face_parameters.push_back(part);
    }
    result.segments = n;
    result.profile_points = rings.size();
    for (const Ring& ring : rings) {
        result.poles += ring.pole;
        result.sharp_rings += ring.sharp;
    }
    return revolved;
}

}  // namespace meshtex::uv
