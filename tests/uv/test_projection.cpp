// uv::project: sphere, cylinder, planar and box projections on fixtures
// built here with known answers, their seams, poles and pierced faces, the
// errors, and every projection of the shared real meshes.
#include <meshtex/io.h>
#include <meshtex/uv.h>

#include "../../lib/uv/projection_internal.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

using namespace meshtex;
using std::numbers::pi;

namespace {

// A latitude/longitude sphere about +y: one vertex at each pole (on the
// axis), `rings` - 1 rings of `segments` vertices, vertex (i, j) at
// longitude 2 pi i / segments measured from +x toward -z (the default
// frame's seam and side) and polar angle pi j / rings from +y, so its exact
// UV is (i / segments, 1 - j / rings). Faces wind counter-clockwise seen
// from outside: quads, and triangles at the poles.
Mesh uv_sphere(int rings, int segments, double radius = 1) {
    Mesh m;
    m.positions.push_back({0, radius, 0});
    for (int j = 1; j < rings; ++j)
        for (int i = 0; i < segments; ++i) {
            double polar = pi * j / rings, longitude = 2 * pi * i / segments;
            m.positions.push_back({radius * std::sin(polar) * std::cos(longitude), radius * std::cos(polar),
                                   -radius * std::sin(polar) * std::sin(longitude)});
        }
    m.positions.push_back({0, -radius, 0});
    const uint32_t south = uint32_t(m.positions.size() - 1);
    auto id = [&](int i, int j) { return uint32_t(1 + (j - 1) * segments + i % segments); };
    for (int i = 0; i < segments; ++i) m.add_face({0, id(i, 1), id(i + 1, 1)});
    for (int j = 1; j + 1 < rings; ++j)
        for (int i = 0; i < segments; ++i) m.add_face({id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j)});
    for (int i = 0; i < segments; ++i) m.add_face({id(i, rings - 1), south, id(i + 1, rings - 1)});
    return m;
}

// A cylinder about +z of radius 1 and height 2 (z in [-1, 1]) with rings
// at the given heights; caps as one polygon each, or as fans around a
// vertex on the axis.
Mesh cylinder(int segments, const std::vector<double>& heights, bool fan_caps) {
    Mesh m;
    const int rings = int(heights.size());
    for (double z : heights)
        for (int i = 0; i < segments; ++i) {
            double a = 2 * pi * i / segments;
            m.positions.push_back({std::cos(a), std::sin(a), z});
        }
    auto id = [&](int i, int j) { return uint32_t(j * segments + i % segments); };
    for (int j = 0; j + 1 < rings; ++j)
        for (int i = 0; i < segments; ++i) m.add_face({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    auto add_polygon = [&](std::vector<uint32_t> v) {
        m.face_vertices.insert(m.face_vertices.end(), v.begin(), v.end());
        m.face_offsets.push_back(uint32_t(m.face_vertices.size()));
    };
    std::vector<uint32_t> top, bottom;
    for (int i = 0; i < segments; ++i) {
        top.push_back(id(i, rings - 1));
        bottom.push_back(id(segments - i, 0));
    }
    if (!fan_caps) {
        add_polygon(top);
        add_polygon(bottom);
        return m;
    }
    m.positions.push_back({0, 0, heights.back()});
    m.positions.push_back({0, 0, heights.front()});
    const uint32_t top_centre = uint32_t(m.positions.size() - 2), bottom_centre = top_centre + 1;
    for (int i = 0; i < segments; ++i) {
        m.add_face({top_centre, top[i], top[(i + 1) % segments]});
        m.add_face({bottom_centre, bottom[i], bottom[(i + 1) % segments]});
    }
    return m;
}

// A regular icosahedron turned so +y points through the centre of a face:
// the sphere projection's axis pierces two faces.
Mesh face_up_icosahedron() {
    const double g = (1 + std::sqrt(5.0)) / 2;
    Mesh m;
    m.positions = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                   {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
    const uint32_t faces[20][3] = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                   {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                                   {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
    for (auto& f : faces) m.add_face({f[0], f[1], f[2]});
    // Rotate the centroid of face {0, 5, 1} onto +y (Rodrigues).
    Vec3 c = (m.positions[0] + m.positions[5] + m.positions[1]) * (1.0 / 3);
    c = c * (1 / length(c));
    const Vec3 y{0, 1, 0}, k = cross(c, y) * (1 / length(cross(c, y)));
    const double cos_a = dot(c, y), sin_a = length(cross(c, y));
    for (Vec3& p : m.positions) p = p * cos_a + cross(k, p) * sin_a + k * (dot(k, p) * (1 - cos_a));
    return m;
}

std::vector<Vec2> face_uvs(const Mesh& m, size_t f) {
    std::vector<Vec2> uv;
    for (uint32_t c = m.face_begin(f); c < m.face_begin(f + 1); ++c) {
        const double* p = m.uv.value(m.uv.indices[c]);
        uv.push_back({p[0], p[1]});
    }
    return uv;
}

double u_span(const Mesh& m, size_t f) {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (Vec2 p : face_uvs(m, f)) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
    return hi - lo;
}

double uv_signed_area(const Mesh& m, size_t f) {
    std::vector<Vec2> uv = face_uvs(m, f);
    double area = 0;
    for (size_t k = 0; k < uv.size(); ++k) area += cross2(uv[k], uv[(k + 1) % uv.size()]);
    return area / 2;
}

size_t spanning_faces(const Mesh& m) {
    size_t count = 0;
    for (size_t f = 0; f < m.face_count(); ++f) count += u_span(m, f) > 0.5;
    return count;
}

// Faces whose UV winding is against the mesh's majority (zero area aside).
size_t flipped_faces(const Mesh& m) {
    size_t positive = 0, negative = 0;
    for (size_t f = 0; f < m.face_count(); ++f) {
        double a = uv_signed_area(m, f);
        positive += a > 0;
        negative += a < 0;
    }
    return std::min(positive, negative);
}

uv::ProjectionOptions map(uv::Projection projection) {
    uv::ProjectionOptions options;
    options.map = projection;
    return options;
}

void expect_valid_uvs(const Mesh& m) {
    ASSERT_TRUE(m.uv.present());
    ASSERT_EQ(m.uv.indices.size(), m.corner_count());
    EXPECT_EQ(find_mesh_defect(m), "");
}

}  // namespace

TEST(Projection, SphereGivesTheAnalyticUVsAwayFromSeamAndPoles) {
    const int rings = 12, segments = 20;
    Mesh m = uv_sphere(rings, segments);
    uv::ProjectionResult r = uv::project(m, map(uv::Projection::Sphere), "sphere");
    expect_valid_uvs(m);
    double worst = 0;
    size_t checked = 0;
    for (int j = 1; j < rings; ++j)
        for (int i = 1; i < segments; ++i) {   // i = 0 is on the seam
            const uint32_t vertex = uint32_t(1 + (j - 1) * segments + i);
            for (size_t c = 0; c < m.corner_count(); ++c) {
                if (m.face_vertices[c] != vertex) continue;
                const double* uv = m.uv.value(m.uv.indices[c]);
                worst = std::max({worst, std::abs(uv[0] - double(i) / segments), std::abs(uv[1] - (1 - double(j) / rings))});
                ++checked;
            }
        }
    EXPECT_GT(checked, size_t(4 * (rings - 2) * (segments - 1)));
    EXPECT_LT(worst, 1e-9);
    EXPECT_EQ(r.pole_corners, size_t(2 * segments));
    EXPECT_EQ(r.seam_faces, size_t(rings));      // one column of faces touches the seam
    EXPECT_EQ(r.pierced_faces, 0u);
}

TEST(Projection, SphereSeamFacesReachPastOneAndNothingSpansOrFlips) {
    Mesh m = uv_sphere(9, 13);
    uv::project(m, map(uv::Projection::Sphere), "sphere");
    EXPECT_EQ(spanning_faces(m), 0u);
    EXPECT_EQ(flipped_faces(m), 0u);
    for (size_t f = 0; f < m.face_count(); ++f) EXPECT_GT(uv_signed_area(m, f), 0) << "face " << f;
    // The faces between the last column and the seam end at u = 1 exactly.
    bool reaches_one = false;
    for (size_t f = 0; f < m.face_count(); ++f)
        for (Vec2 p : face_uvs(m, f)) reaches_one |= p.x == 1.0;
    EXPECT_TRUE(reaches_one);
}

TEST(Projection, PoleCornersGetTheMeanUOfTheirFace) {
    const int segments = 16;
    Mesh m = uv_sphere(6, segments);
    uv::project(m, map(uv::Projection::Sphere), "sphere");
    const uint32_t south = uint32_t(m.positions.size() - 1);
    size_t poles = 0;
    for (size_t f = 0; f < m.face_count(); ++f) {
        std::vector<Vec2> uv = face_uvs(m, f);
        for (size_t k = 0; k < uv.size(); ++k) {
            uint32_t v = m.face_vertices[m.face_begin(f) + k];
            if (v != 0 && v != south) continue;
            double others = 0;
            for (size_t o = 0; o < uv.size(); ++o)
                if (o != k) others += uv[o].x / double(uv.size() - 1);
            EXPECT_NEAR(uv[k].x, others, 1e-15);
            EXPECT_EQ(uv[k].y, v == 0 ? 1.0 : 0.0);
            ++poles;
        }
    }
    EXPECT_EQ(poles, size_t(2 * segments));
}

TEST(Projection, PiercedFacesAreSplitAtTheAxis) {
    Mesh m = face_up_icosahedron();
    uv::ProjectionOptions options = map(uv::Projection::Sphere);
    options.center = Vec3{0, 0, 0};
    uv::ProjectionResult r = uv::project(m, options, "icosahedron");
    expect_valid_uvs(m);
    EXPECT_EQ(r.pierced_faces, 2u);
    EXPECT_EQ(m.face_count(), 20u - 2 + 6);
    ASSERT_EQ(m.vertex_count(), 14u);
    EXPECT_NEAR(m.positions[12].x, 0, 1e-15);
    EXPECT_NEAR(m.positions[12].z, 0, 1e-15);
    EXPECT_EQ(r.pole_corners, 6u);
    EXPECT_EQ(spanning_faces(m), 0u);
    for (size_t f = 0; f < m.face_count(); ++f) EXPECT_GT(uv_signed_area(m, f), 0) << "face " << f;
}

TEST(Projection, TriangleAroundTheAxisIsSplitIntoThree) {
    Mesh m;
    m.positions = {{1, 0, 0}, {-0.5, 0, -0.8}, {-0.5, 0, 0.8}};   // counter-clockwise seen from +y
    m.add_face({0, 1, 2});
    m.normal.values = {0, 1, 0, 0, 1, 0, 0, 0.6, 0.8};
    m.normal.indices = {0, 1, 2};
    uv::ProjectionOptions options = map(uv::Projection::Sphere);
    options.center = Vec3{0, -1, 0};
    uv::ProjectionResult r = uv::project(m, options, "triangle");
    expect_valid_uvs(m);
    EXPECT_EQ(r.pierced_faces, 1u);
    ASSERT_EQ(m.face_count(), 3u);
    ASSERT_EQ(m.vertex_count(), 4u);
    EXPECT_EQ(m.positions[3], (Vec3{0, 0, 0}));
    // The new corner's normal is the normalised mean of the face's normals.
    const double* n = m.normal.value(m.normal.indices[2]);
    const double len = std::hypot(0.0, 2.6, 0.8);
    EXPECT_NEAR(n[1], 2.6 / len, 1e-15);
    EXPECT_NEAR(n[2], 0.8 / len, 1e-15);
    EXPECT_EQ(spanning_faces(m), 0u);
    for (size_t f = 0; f < 3; ++f) EXPECT_GT(uv_signed_area(m, f), 0);
}

// The axis exactly on an edge: the corners at its ends are half a turn
// apart, so the face is split there into two triangles.
TEST(Projection, TriangleWithAnEdgeThroughTheAxisIsSplitIntoTwo) {
    Mesh m;
    m.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 0, 1}};   // counter-clockwise seen from +y
    m.add_face({0, 1, 2});
    for (auto projection : {uv::Projection::Sphere, uv::Projection::Cylinder}) {
        Mesh copy = m;
        uv::ProjectionOptions options = map(projection);
        options.center = Vec3{0, -1, 0};
        options.axis = Vec3{0, 1, 0};
        options.height_range = Vec2{0, 2};   // a flat face has no extent of its own along the axis
        uv::ProjectionResult r = uv::project(copy, options, "edge");
        expect_valid_uvs(copy);
        EXPECT_EQ(r.pierced_faces, 1u);
        ASSERT_EQ(copy.face_count(), 2u);
        EXPECT_EQ(spanning_faces(copy), 0u);
        if (projection == uv::Projection::Sphere) {
            for (size_t f = 0; f < 2; ++f) EXPECT_GT(uv_signed_area(copy, f), 0);
        }
    }
}

// Two non-planar quads whose shared edge the axis crosses (found by
// Blender's STL import of a sphere-mapped subdivided cube, which merged a
// pair of sliver triangles folded onto each other): both are split at the
// same point on the edge, so neither fan has a triangle on it and the two
// fans close up along the axis.
TEST(Projection, NonPlanarQuadsWithAnEdgeThroughTheAxisGetNoSlivers) {
    Mesh m;
    m.positions = {{0, 0, -1}, {0, 0, 1}, {1, 0.3, 1}, {1, 0, -1}, {-1, 0, -1}, {-1, 0.2, 1}};
    m.add_face({0, 1, 2, 3});   // edge 0-1 (x = 0) is shared, in opposite directions
    m.add_face({1, 0, 4, 5});
    uv::ProjectionOptions options = map(uv::Projection::Sphere);
    options.center = Vec3{0, 2, 0.25};
    options.axis = Vec3{0, 1, 0};
    uv::ProjectionResult r = uv::project(m, options, "roof");
    EXPECT_EQ(r.pierced_faces, 2u);
    std::set<std::vector<uint32_t>> vertex_sets;
    double area = 0;
    for (size_t f = 0; f < m.face_count(); ++f) {
        std::vector<uint32_t> corners(m.face_vertices.begin() + m.face_begin(f),
                                      m.face_vertices.begin() + m.face_begin(f + 1));
        const Vec3 a = m.positions[corners[0]], b = m.positions[corners[1]], c = m.positions[corners[2]];
        const double face_area = 0.5 * length(cross(b - a, c - a));
        EXPECT_GT(face_area, 0.01) << "face " << f << " is a sliver";
        area += face_area;
        std::sort(corners.begin(), corners.end());
        EXPECT_TRUE(vertex_sets.insert(corners).second) << "face " << f << " repeats another's corners";
    }
    // The pierce point is on the edge: the fans share it, edge 0-1 is gone,
    // the six spokes from the point are used twice (no crack, no fold) and
    // the outline's six edges once.
    EXPECT_EQ(m.vertex_count(), 7u);
    EXPECT_NEAR(m.positions[6].x, 0, 1e-15);
    EXPECT_NEAR(m.positions[6].z, 0.25, 1e-15);
    std::map<std::pair<uint32_t, uint32_t>, int> uses;
    for (size_t f = 0; f < m.face_count(); ++f)
        for (uint32_t k = 0; k < m.face_size(f); ++k) {
            uint32_t a = m.face_vertices[m.face_begin(f) + k], b = m.face_vertices[m.face_begin(f) + (k + 1) % m.face_size(f)];
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
    size_t interior = 0;
    for (const auto& [edge, count] : uses) {
        EXPECT_LE(count, 2);
        interior += count == 2;
    }
    EXPECT_EQ(m.face_count(), 6u);
    EXPECT_EQ(interior, 6u);
    EXPECT_EQ(uses.size(), 12u);
}

TEST(Projection, TriangleWithACornerOnTheAxisIsNotSplit) {
    Mesh m;
    m.positions = {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}};
    m.add_face({0, 1, 2});
    uv::ProjectionOptions options = map(uv::Projection::Sphere);
    options.center = Vec3{0, 0, 0};
    uv::ProjectionResult r = uv::project(m, options, "corner");
    EXPECT_EQ(r.pierced_faces, 0u);
    EXPECT_EQ(r.pole_corners, 1u);
    std::vector<Vec2> uv = face_uvs(m, 0);
    EXPECT_NEAR(uv[0].x, 0.125, 1e-15);
    EXPECT_GT(uv_signed_area(m, 0), 0);
}

TEST(Projection, CylinderSideVIsTheNormalisedHeightExactly) {
    const std::vector<double> heights{-1, -0.25, 0.5, 1};
    Mesh m = cylinder(12, heights, false);
    uv::ProjectionOptions options = map(uv::Projection::Cylinder);
    options.axis = Vec3{0, 0, 1};
    uv::ProjectionResult r = uv::project(m, options, "cylinder");
    expect_valid_uvs(m);
    for (size_t f = 0; f < 3 * 12; ++f)
        for (uint32_t c = m.face_begin(f); c < m.face_begin(f + 1); ++c) {
            double z = m.positions[m.face_vertices[c]].z;
            EXPECT_EQ(m.uv.value(m.uv.indices[c])[1], (z - -1) / 2);
        }
    // Without caps the two polygon caps are pierced and split into fans.
    EXPECT_EQ(r.pierced_faces, 2u);
    EXPECT_EQ(m.face_count(), 3u * 12 + 2 * 12);
    EXPECT_EQ(spanning_faces(m), 0u);
}

TEST(Projection, CylinderHeightRangeSetsV) {
    Mesh m = cylinder(8, {-1, 1}, true);
    uv::ProjectionOptions options = map(uv::Projection::Cylinder);
    options.axis = Vec3{0, 0, 1};
    options.height_range = Vec2{-3, 5};
    uv::project(m, options, "cylinder");
    EXPECT_EQ(m.uv.value(m.uv.indices[0])[1], 0.25);
    options.height_range = Vec2{1, 1};
    options.replace = true;
    try {
        uv::project(m, options, "cylinder");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::Usage);
    }
}

TEST(Projection, CylinderPlanarCapsGetTheirOwnSquares) {
    const int segments = 10;
    Mesh m = cylinder(segments, {-1, 1}, true);
    uv::ProjectionOptions options = map(uv::Projection::Cylinder);
    options.planar_caps = true;
    uv::ProjectionResult r = uv::project(m, options, "cylinder");
    EXPECT_NEAR(std::abs(r.frame.axis.z), 1, 1e-12);   // the principal axis of a tall cylinder
    EXPECT_EQ(r.cap_faces, size_t(2 * segments));
    EXPECT_EQ(r.pole_corners, 0u);
    for (size_t f = 0; f < m.face_count(); ++f) {
        bool cap = f >= size_t(segments);
        bool top = cap && ((f - segments) % 2 == 0) == (r.frame.axis.z > 0);
        for (Vec2 p : face_uvs(m, f)) {
            if (!cap) {
                EXPECT_LE(p.y, 0.5);
                continue;
            }
            EXPECT_GE(p.y, 0.5 - 1e-15);
            EXPECT_LE(p.y, 1 + 1e-15);
            EXPECT_GE(p.x, top ? 0.5 - 1e-15 : -1e-15);
            EXPECT_LE(p.x, top ? 1 + 1e-15 : 0.5 + 1e-15);
        }
        EXPECT_GT(uv_signed_area(m, f), 0) << "face " << f;
    }
    // The centre vertex of each cap lands at the centre of its square.
    Vec2 centre = face_uvs(m, segments)[0];
    EXPECT_NEAR(centre.y, 0.75, 1e-15);
}

TEST(Projection, PrincipalAxisOfALongBoxIsZ) {
    std::vector<Vec3> points;
    for (int i = 0; i < 8; ++i) points.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 0.5 : -0.5, i & 4 ? 7.0 : -3.0});
    Vec3 axis = uv::detail::principal_axis(points, {0, 0, 2});
    EXPECT_NEAR(axis.x, 0, 1e-12);
    EXPECT_NEAR(axis.y, 0, 1e-12);
    EXPECT_NEAR(axis.z, 1, 1e-12);
    for (Vec3& p : points) p = p * -1.0 + Vec3{1e6, 1e6, 1e6};
    EXPECT_NEAR(uv::detail::principal_axis(points, {1e6, 1e6, 1e6 - 2}).z, 1, 1e-12);   // sign fixed
}

TEST(Projection, BoxPutsEachCubeFaceInItsCellUnmirrored) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const uint32_t faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
    for (auto& f : faces) m.add_face({f[0], f[1], f[2], f[3]});
    uv::project(m, map(uv::Projection::Box), "cube");
    expect_valid_uvs(m);
    EXPECT_EQ(m.uv.value_count(), 24u);
    // -z, +z, -y, +x, +y, -x: cells 5, 2, 4, 0, 1, 3 of the 3 x 2 layout.
    const int cells[6] = {5, 2, 4, 0, 1, 3};
    for (size_t f = 0; f < 6; ++f) {
        EXPECT_NEAR(uv_signed_area(m, f), 1.0 / 9, 1e-15) << "face " << f;   // one scale, not mirrored
        double column = cells[f] % 3, row = cells[f] / 3;
        for (Vec2 p : face_uvs(m, f)) {
            EXPECT_GE(p.x, column / 3 - 1e-15);
            EXPECT_LE(p.x, (column + 1) / 3 + 1e-15);
            EXPECT_GE(p.y, row / 2 + 1.0 / 12 - 1e-15);
            EXPECT_LE(p.y, row / 2 + 5.0 / 12 + 1e-15);
        }
    }
}

TEST(Projection, PlanarKeepsAspectAndIsNotMirrored) {
    Mesh m;
    m.positions = {{0, 0, 5}, {4, 0, 5}, {4, 2, 5}, {0, 2, 5}};
    m.add_face({0, 1, 2, 3});   // counter-clockwise seen from +z
    uv::ProjectionResult r = uv::project(m, map(uv::Projection::Planar), "quad");
    EXPECT_EQ(r.frame.axis, (Vec3{0, 0, 1}));   // the thinnest axis
    std::vector<Vec2> uv = face_uvs(m, 0);
    EXPECT_EQ(uv[0], (Vec2{0, 0}));
    EXPECT_EQ(uv[1], (Vec2{1, 0}));
    EXPECT_EQ(uv[2], (Vec2{1, 0.5}));
    EXPECT_GT(uv_signed_area(m, 0), 0);
}

// Corner by corner, up to a whole turn in u per face: a vertex exactly on
// the seam may land a rounding error to either side of it once moved, and
// its faces are then unwrapped from the other side.
TEST(Projection, FarAwayAndTinyMeshesGetTheSameUVs) {
    for (auto projection : {uv::Projection::Sphere, uv::Projection::Cylinder, uv::Projection::Planar,
                            uv::Projection::Box}) {
        // Turned off the axes, so no face normal is near a tie between two
        // box cells (which a rounding error could break either way).
        auto turned_sphere = [] {
            Mesh m = uv_sphere(10, 14);
            const double c = std::cos(0.3), s = std::sin(0.3);
            for (Vec3& p : m.positions) p = {c * p.x - s * p.y, s * p.x + c * p.y, p.z};
            for (Vec3& p : m.positions) p = {p.x, c * p.y - s * p.z, s * p.y + c * p.z};
            return m;
        };
        Mesh reference = turned_sphere();
        uv::ProjectionOptions options = map(projection);
        uv::project(reference, options, "sphere");
        // (Scaled by 1e-6 and moved by 1e6 at once the positions themselves
        // keep only 1e-4 of the shape: no projection can do better.)
        for (auto [scale, offset] : {std::pair{1.0, 1e6}, std::pair{1e-6, 0.0}, std::pair{1e6, 0.0}}) {
            Mesh moved = turned_sphere();
            for (Vec3& p : moved.positions) p = p * scale + Vec3{offset, -offset, 0.5 * offset};
            uv::project(moved, options, "moved");
            ASSERT_EQ(moved.face_vertices, reference.face_vertices);
            double worst = 0;
            for (size_t f = 0; f < moved.face_count(); ++f) {
                std::vector<Vec2> a = face_uvs(moved, f), b = face_uvs(reference, f);
                const double turn = std::round(a[0].x - b[0].x);
                for (size_t k = 0; k < a.size(); ++k)
                    worst = std::max({worst, std::abs(a[k].x - turn - b[k].x), std::abs(a[k].y - b[k].y)});
            }
            EXPECT_LT(worst, 1e-9) << "projection " << int(projection) << " scale " << scale << " offset " << offset;
        }
    }
}

TEST(Projection, ExistingUVsNeedReplace) {
    Mesh m = uv_sphere(4, 6);
    m.uv.values = {0.5, 0.5};
    m.uv.indices.assign(m.corner_count(), 0);
    try {
        uv::project(m, map(uv::Projection::Sphere), "with-uv.obj");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::Usage);
        EXPECT_EQ(e.file(), "with-uv.obj");
        EXPECT_STREQ(e.what(), "the mesh already has UVs; pass uv::ProjectionOptions::replace to overwrite them");
        EXPECT_EQ(e.parameters(), std::vector<std::string>{"uv::ProjectionOptions::replace"});
    }
    EXPECT_EQ(m.uv.value_count(), 1u);   // untouched
    uv::ProjectionOptions options = map(uv::Projection::Sphere);
    options.replace = true;
    uv::project(m, options, "with-uv.obj");
    EXPECT_GT(m.uv.value_count(), 1u);
}

TEST(Projection, KeepsOtherAttributes) {
    Mesh m = uv_sphere(5, 8);
    m.normal.values = {0, 1, 0};
    m.normal.indices.assign(m.corner_count(), 0);
    m.creases = {{1, 2, 3.5}};
    const Mesh before = m;
    uv::project(m, map(uv::Projection::Sphere), "sphere");
    EXPECT_EQ(m.positions, before.positions);
    EXPECT_EQ(m.face_vertices, before.face_vertices);
    EXPECT_EQ(m.normal.values, before.normal.values);
    EXPECT_EQ(m.normal.indices, before.normal.indices);
    ASSERT_EQ(m.creases.size(), 1u);
    EXPECT_EQ(m.creases[0].sharpness, 3.5);
}

TEST(Projection, RejectsWhatCannotBeMapped) {
    auto status_of = [](Mesh m, uv::ProjectionOptions options) {
        try {
            uv::project(m, options, "bad.obj");
        } catch (const Error& e) {
            EXPECT_EQ(e.file(), "bad.obj");
            return e.status();
        }
        return ExitStatus::Success;
    };
    Mesh nan = uv_sphere(4, 6);
    nan.positions[3].y = std::nan("");
    EXPECT_EQ(status_of(nan, map(uv::Projection::Sphere)), ExitStatus::InvalidInput);
    EXPECT_EQ(status_of(Mesh{}, map(uv::Projection::Box)), ExitStatus::InvalidInput);
    Mesh point;
    point.positions = {{2, 2, 2}, {2, 2, 2}, {2, 2, 2}};
    point.add_face({0, 1, 2});
    EXPECT_EQ(status_of(point, map(uv::Projection::Planar)), ExitStatus::InvalidInput);
    uv::ProjectionOptions zero_axis = map(uv::Projection::Cylinder);
    zero_axis.axis = Vec3{0, 0, 0};
    EXPECT_EQ(status_of(uv_sphere(4, 6), zero_axis), ExitStatus::Usage);
    Mesh flat = cylinder(6, {0, 0}, false);   // no extent along z
    uv::ProjectionOptions along_z = map(uv::Projection::Cylinder);
    along_z.axis = Vec3{0, 0, 1};
    EXPECT_EQ(status_of(flat, along_z), ExitStatus::InvalidInput);
}

TEST(Projection, NonManifoldEdgeMaps) {
    Mesh m;
    m.positions = {{0, -1, 1}, {0, 1, 1}, {1, 0, 1.5}, {-1, 0, 1.5}, {0.2, 0, 2}};
    m.add_face({0, 1, 2});
    m.add_face({1, 0, 3});
    m.add_face({0, 1, 4});   // a third face on edge 0-1
    for (auto projection : {uv::Projection::Sphere, uv::Projection::Cylinder, uv::Projection::Planar,
                            uv::Projection::Box}) {
        Mesh copy = m;
        uv::project(copy, map(projection), "fin");
        expect_valid_uvs(copy);
        EXPECT_EQ(spanning_faces(copy), 0u);
    }
}

// Spanning is a wrapping projection's failure; a planar projection's faces
// seen edge-on may cross the whole texture at zero area, and box cells are
// a third of it wide.
TEST(Projection, SharedRealMeshesMapWithoutSpanningFaces) {
    const std::filesystem::path data = MESHTEX_SHARED_DATA;
    if (!std::filesystem::exists(data / "meshes")) GTEST_SKIP() << "no shared data at " << data;
    // Every mesh there: bunny, spot, teapot, kitten, ... and OpenSubdiv's shapes.
    std::vector<std::filesystem::path> files;
    for (const char* folder : {"meshes", "osd-shapes"})
        for (const auto& entry : std::filesystem::directory_iterator(data / folder))
            if (entry.path().extension() == ".obj") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    ASSERT_GT(files.size(), 10u);
    for (const std::filesystem::path& path : files) {
        const std::string file = path.filename().string();
        std::ifstream in(path, std::ios::binary);
        std::stringstream bytes;
        bytes << in.rdbuf();
        Diagnostics diag;
        Mesh original = read_mesh(bytes.str(), MeshFormat::Obj, {file, {}}, diag);
        for (auto projection : {uv::Projection::Sphere, uv::Projection::Cylinder, uv::Projection::Planar,
                                uv::Projection::Box}) {
            Mesh m = original;
            uv::ProjectionOptions options = map(projection);
            options.replace = true;
            uv::project(m, options, file);
            expect_valid_uvs(m);
            if (projection == uv::Projection::Sphere || projection == uv::Projection::Cylinder) {
                EXPECT_EQ(spanning_faces(m), 0u) << file << " projection " << int(projection);
            }
        }
    }
}

// Coordinates whose squares overflow (1e200) give the same axis as the same
// shape at unit size, and a cylinder projection of them has finite UVs.
TEST(Projection, PrincipalAxisAndCylinderOfHugeCoordinates) {
    std::vector<Vec3> points;
    for (int i = 0; i < 8; ++i) points.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 0.5 : -0.5, i & 4 ? 7.0 : -3.0});
    const Vec3 small = uv::detail::principal_axis(points, {0, 0, 2});
    for (Vec3& p : points) p = p * 1e200;
    const Vec3 huge = uv::detail::principal_axis(points, {0, 0, 2e200});
    EXPECT_NEAR(huge.x, small.x, 1e-12);
    EXPECT_NEAR(huge.y, small.y, 1e-12);
    EXPECT_NEAR(huge.z, small.z, 1e-12);

    Mesh mesh = uv_sphere(6, 8, 1e200);
    uv::ProjectionOptions options;
    options.map = uv::Projection::Cylinder;
    ASSERT_NO_THROW(uv::project(mesh, options, "huge.obj"));
    for (double v : mesh.uv.values) ASSERT_TRUE(std::isfinite(v));
}

// What the computation cannot handle is the input's fault (exit 3, the
// file named), never a usage error: an extent beyond double's range, and
// faces that all lack area.
TEST(Projection, InputsTheComputationCannotHandleAreInvalidInput) {
    Mesh far;
    far.positions = {{1e308, 0, 0}, {-1e308, 1e308, 0}, {0, 0, 1e308}};
    far.add_face({0, 1, 2});
    Mesh collinear;
    collinear.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
    collinear.add_face({0, 1, 2});
    collinear.add_face({1, 2, 3});
    for (uv::Projection map : {uv::Projection::Sphere, uv::Projection::Cylinder, uv::Projection::Planar, uv::Projection::Box})
        for (const Mesh* input : {&far, &collinear}) {
            Mesh mesh = *input;
            uv::ProjectionOptions options;
            options.map = map;
            try {
                uv::project(mesh, options, "in.obj");
                ADD_FAILURE() << "projected";
            } catch (const Error& e) {
                EXPECT_EQ(e.status(), ExitStatus::InvalidInput) << e.what();
                EXPECT_EQ(e.file(), "in.obj");
            }
        }
}

namespace meshtex {
namespace {

// The split faces' parts keep their face's material: materials by the sign
// of each face's centroid y, checked again on every part after the split.
TEST(Projection, PiercedFacesKeepTheirMaterials) {
    Mesh m = face_up_icosahedron();
    auto centroid_y = [&](size_t f) {
        double y = 0;
        for (uint32_t c = m.face_begin(f); c < m.face_offsets[f + 1]; ++c) y += m.positions[m.face_vertices[c]].y;
        return y / m.face_size(f);
    };
    m.materials.resize(2);
    for (size_t f = 0; f < m.face_count(); ++f) m.face_material.push_back(centroid_y(f) > 0);
    uv::ProjectionOptions options = map(uv::Projection::Sphere);
    options.center = Vec3{0, 0, 0};
    uv::ProjectionResult r = uv::project(m, options, "icosahedron");
    ASSERT_EQ(r.pierced_faces, 2u);
    ASSERT_EQ(m.face_material.size(), m.face_count());
    EXPECT_EQ(find_mesh_defect(m), "");
    for (size_t f = 0; f < m.face_count(); ++f) EXPECT_EQ(m.face_material[f], uint32_t(centroid_y(f) > 0)) << f;
}

}  // namespace
}  // namespace meshtex
