// Sphere and cylinder projections (docs/uv-mapping.md, same heading): u is
// the angle about the axis, theta = atan2(d . side, d . seam) of d = p - c,
// as u = theta / 2 pi in [0, 1); v is the polar angle (sphere) or the height
// along the axis (cylinder). Seams and poles are resolved per face in
// seams.cpp, faces the axis pierces are split first (pierce.cpp), and with
// planar caps the cylinder's end faces get a disk each.
#include "projection_internal.h"

#include <fmt/format.h>

#include <algorithm>
#include <numbers>

namespace meshtex::uv::detail {

namespace {

enum FaceKind : uint8_t { Side = 0, TopCap = 1, BottomCap = 2 };

// Everything the per-vertex formulas need.
struct AngularSetup {
    bool sphere = true;
    Frame frame;
    Vec3 center;
    double pole_radius = 0;           // radial distance at or below which u is undefined
    double low = 0, high = 1;         // cylinder: axis coordinates of v = 0 and 1
    double v_scale = 1;               // cylinder with caps: the side takes v in [0, 0.5]
};

}  // namespace

static double wrapped_turns(double theta) {
    double u = theta / (2 * std::numbers::pi);
    if (u < 0) u += 1;
    return u >= 1 ? u - 1 : u;   // -tiny / 2 pi + 1 rounds to 1
}

static void map_vertex(const AngularSetup& s, Vec3 p, Vec2& uv, uint8_t& pole) {
    const Vec3 d = p - s.center;
    const double x = dot(d, s.frame.seam), y = dot(d, s.frame.side), h = dot(d, s.frame.axis);
    const double radial = std::hypot(x, y);
    uv.x = wrapped_turns(std::atan2(y, x));
    // atan2 of (radial, height), not acos: exact to the last bits near the poles.
    uv.y = s.sphere ? 1 - std::atan2(radial, h) / std::numbers::pi : (h - s.low) / (s.high - s.low) * s.v_scale;
    pole = radial <= s.pole_radius ? 1 : 0;
    if (s.sphere && pole && std::abs(h) <= s.pole_radius) pole |= 2;   // the centre: v undefined too
}

// Maps vertices `first` onward into `vertices`, grown to the vertex count
// (all of them at first, then the pierce points a split added).
static AngularVertices map_vertices(const Mesh& mesh, const AngularSetup& setup, size_t first,
                                    AngularVertices vertices = {}) {
    const size_t count = mesh.positions.size();
    vertices.uv.resize(count);
    vertices.pole.resize(count);
    parallel_for(count - first, 8192, [&](size_t begin, size_t end) {
        for (size_t v = first + begin; v < first + end; ++v)
            map_vertex(setup, mesh.positions[v], vertices.uv[v], vertices.pole[v]);
    });
    return vertices;
}

// The cylinder's v range: options.height_range, else the mesh's extent
// along the axis.
static void set_height_range(const Mesh& mesh, const ProjectionOptions& options, const std::string& name,
                             AngularSetup& setup) {
    if (options.height_range) {
        setup.low = options.height_range->x;
        setup.high = options.height_range->y;
        if (!std::isfinite(setup.low) || !std::isfinite(setup.high) || setup.low == setup.high)
            throw Error(ExitStatus::Usage, name, "the height range must be two different finite numbers");
        return;
    }
    setup.low = HUGE_VAL;
    setup.high = -HUGE_VAL;
    for (Vec3 p : mesh.positions) {
        double h = dot(p - setup.center, setup.frame.axis);
        setup.low = std::min(setup.low, h);
        setup.high = std::max(setup.high, h);
    }
    if (!(setup.high > setup.low))
        throw Error(ExitStatus::InvalidInput, name, "the mesh has zero extent along the cylinder axis");
}

// Faces whose normal is within the cap angle of +axis or -axis.
static std::vector<uint8_t> classify_caps(const Mesh& mesh, const ProjectionOptions& options, Vec3 axis) {
    std::vector<uint8_t> kind(mesh.face_count(), Side);
    if (!options.planar_caps) return kind;
    const double cos_limit = std::cos(options.cap_angle_degrees * std::numbers::pi / 180);
    parallel_for(mesh.face_count(), 4096, [&](size_t begin, size_t end) {
        for (size_t f = begin; f < end; ++f) {
            const Vec3 n = newell_normal(mesh, f);
            const double along = dot(n, axis), len = length(n);
            if (!(len > 0)) continue;
            if (along >= cos_limit * len) kind[f] = TopCap;
            else if (-along >= cos_limit * len) kind[f] = BottomCap;
        }
    });
    return kind;
}

// Planar caps in the upper half of the texture, each a disk of the mesh's
// largest radius R in its own square: the bottom (-axis) cap in
// [0, 0.5] x [0.5, 1], the top (+axis) cap in [0.5, 1] x [0.5, 1]. Seen
// from outside (along -normal) neither is mirrored: the top uses
// (seam, side), the bottom (seam, -side).
static Vec2 cap_uv(const AngularSetup& s, Vec3 p, uint8_t kind, double radius) {
    const Vec3 d = p - s.center;
    const double x = dot(d, s.frame.seam) / radius, y = dot(d, s.frame.side) / radius;
    return kind == TopCap ? Vec2{0.75 + 0.25 * x, 0.75 + 0.25 * y} : Vec2{0.25 + 0.25 * x, 0.75 - 0.25 * y};
}

static double largest_radius(const Mesh& mesh, const AngularSetup& s) {
    double radius = 0;
    for (Vec3 p : mesh.positions) {
        const Vec3 d = p - s.center;
        radius = std::max(radius, std::hypot(dot(d, s.frame.seam), dot(d, s.frame.side)));
    }
    return radius > 0 ? radius : 1;
}

// One UV value per vertex where the corner has the vertex's own value,
// one per cap vertex and cap, and the unwrapped and pole values
// deduplicated by value.
static Channel build_channel(const Mesh& mesh, const AngularSetup& setup, const AngularVertices& vertices,
                             const std::vector<uint8_t>& kind, const std::vector<Vec2>& corner_uv) {
    const size_t nv = mesh.positions.size();
    const bool caps = std::any_of(kind.begin(), kind.end(), [](uint8_t k) { return k != Side; });
    const double radius = caps ? largest_radius(mesh, setup) : 1;
    UvChannelBuilder builder(3 * nv, mesh.corner_count());
    for (size_t f = 0; f < mesh.face_count(); ++f)
        for (uint32_t c = mesh.face_begin(f); c < mesh.face_begin(f + 1); ++c) {
            const uint32_t v = mesh.face_vertices[c];
            if (kind[f] != Side) builder.set_keyed(c, kind[f] * nv + v, cap_uv(setup, mesh.positions[v], kind[f], radius));
            else if (corner_uv[c] == vertices.uv[v]) builder.set_keyed(c, v, corner_uv[c]);
            else builder.set_exact(c, corner_uv[c]);
        }
    return builder.finish();
}

void project_sphere_or_cylinder(Mesh& mesh, const ProjectionOptions& options, const std::string& name,
                                double diagonal, ProjectionResult& result) {
    AngularSetup setup;
    setup.sphere = options.map == Projection::Sphere;
    setup.center = result.center;
    const Vec3 axis = options.axis ? *options.axis
                      : setup.sphere ? Vec3{0, 1, 0}
                                     : principal_axis(mesh.positions, setup.center);
    try {
        setup.frame = make_frame(axis, options.seam);
    } catch (const Error& e) {
        // A computed axis that make_frame refuses is the input's doing.
        if (!options.axis && !setup.sphere)
            throw Error(ExitStatus::InvalidInput, name, fmt::format("the positions have no principal axis ({})", e.what()));
        throw Error(e.status(), name, e.what()).naming(e.parameters());
    }
    result.frame = setup.frame;
    setup.pole_radius = 1e-9 * diagonal;
    if (!setup.sphere) set_height_range(mesh, options, name, setup);
    if (!setup.sphere && options.planar_caps) {
        if (!(options.cap_angle_degrees >= 0 && options.cap_angle_degrees < 90))
            throw Error(ExitStatus::Usage, name, "the cap angle must be at least 0 and less than 90 degrees");
        setup.v_scale = 0.5;
    }

    std::vector<uint8_t> kind = setup.sphere ? std::vector<uint8_t>(mesh.face_count(), Side)
                                             : classify_caps(mesh, options, setup.frame.axis);
    AngularVertices vertices = map_vertices(mesh, setup, 0);
    std::vector<uint32_t> split(mesh.face_count(), no_split);
    parallel_for(mesh.face_count(), 4096, [&](size_t begin, size_t end) {
        for (size_t f = begin; f < end; ++f)
            if (kind[f] == Side) split[f] = split_needed(mesh, vertices, f);
    });
    const size_t old_vertices = mesh.positions.size();
    result.pierced_faces = split_faces_at_axis(mesh, split, setup.center, setup.frame.axis, kind);
    if (result.pierced_faces) vertices = map_vertices(mesh, setup, old_vertices, std::move(vertices));

    std::vector<uint8_t> side(kind.size());
    for (size_t f = 0; f < kind.size(); ++f) {
        side[f] = kind[f] == Side;
        result.cap_faces += !side[f];
    }
    std::vector<Vec2> corner_uv(mesh.corner_count());
    unwrap_faces(mesh, vertices, side, corner_uv, result);
    mesh.uv = build_channel(mesh, setup, vertices, kind, corner_uv);
}

}  // namespace meshtex::uv::detail
