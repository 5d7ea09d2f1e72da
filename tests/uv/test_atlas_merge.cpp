// Chart merging, the ARAP relaxation and the seam length of the atlas
// (atlas_merge.cpp, atlas_flatten_arap.cpp, atlas_seam_length.cpp). The
// stretch and orientation checks here are computed in the test, from the
// mesh and the UVs, sharing no code with lib/uv.
#include "../../lib/uv/atlas_internal.h"
#include "atlas_checks.h"

#include <meshtex/uv.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

using namespace meshtex;
using namespace meshtex::testing;

namespace {

uv::AtlasResult atlas(Mesh& m, uv::AtlasOptions options = {}) { return uv::make_atlas(m, options, "test"); }

// Sander et al. 2001 L2 stretch of a triangle list, normalised so that a
// layout of the same total area as the surface scores 1 when isometric:
// sqrt(sum (Gamma^2 + gamma^2) / 2 * A3 / sum A3 * sum A2 / sum A3).
double l2_stretch(const std::vector<std::array<Vec3, 3>>& q, const std::vector<std::array<Vec2, 3>>& p) {
    double weighted = 0, area3 = 0, area2 = 0;
    for (size_t t = 0; t < q.size(); ++t) {
        const double a2 = 0.5 * ((p[t][1].x - p[t][0].x) * (p[t][2].y - p[t][0].y) -
                                 (p[t][2].x - p[t][0].x) * (p[t][1].y - p[t][0].y));
        const double a3 = 0.5 * length(cross(q[t][1] - q[t][0], q[t][2] - q[t][0]));
        // dq/ds and dq/dt from the 2D barycentric formula.
        const Vec3 ss = (q[t][0] * (p[t][1].y - p[t][2].y) + q[t][1] * (p[t][2].y - p[t][0].y) +
                         q[t][2] * (p[t][0].y - p[t][1].y)) * (1 / (2 * a2));
        const Vec3 st = (q[t][0] * (p[t][2].x - p[t][1].x) + q[t][1] * (p[t][0].x - p[t][2].x) +
                         q[t][2] * (p[t][1].x - p[t][0].x)) * (1 / (2 * a2));
        weighted += 0.5 * (dot(ss, ss) + dot(st, st)) * a3;
        area3 += a3, area2 += std::abs(a2);
    }
    return std::sqrt(weighted / area3 * area2 / area3);
}

// The lower half of a unit sphere (y <= 0): a curved disk, about 2 pi in
// area, whose every flattening stretches it.
Mesh hemisphere() {
    const Mesh sphere = atlas_sphere(16, 32);
    Mesh m;
    m.positions = sphere.positions;
    for (size_t f = 0; f < sphere.face_count(); ++f) {
        const uint32_t b = sphere.face_begin(f), n = sphere.face_size(f);
        bool lower = true;
        for (uint32_t k = 0; k < n; ++k) lower &= sphere.positions[sphere.face_vertices[b + k]].y <= 1e-12;
        if (!lower) continue;
        m.face_vertices.insert(m.face_vertices.end(), sphere.face_vertices.begin() + b, sphere.face_vertices.begin() + b + n);
        m.face_offsets.push_back(uint32_t(m.face_vertices.size()));
    }
    return m;
}

struct Layout {
    std::vector<std::array<Vec3, 3>> q;
    std::vector<std::array<Vec2, 3>> p;
};

Layout layout(const uv::ChartMesh& cm, const std::vector<Vec2>& uv) {
    Layout l;
    for (const auto& t : cm.triangles) {
        l.q.push_back({cm.position[t[0]], cm.position[t[1]], cm.position[t[2]]});
        l.p.push_back({uv[t[0]], uv[t[1]], uv[t[2]]});
    }
    return l;
}

// Triangles whose UV orientation differs from the first's.
size_t flipped(const Layout& l) {
    auto sign = [&](size_t t) {
        const auto& p = l.p[t];
        return (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y) > 0;
    };
    size_t count = 0;
    for (size_t t = 1; t < l.p.size(); ++t) count += sign(t) != sign(0);
    return count;
}

TEST(AtlasArap, LowersTheStretchOfAHemisphereWithoutFlips) {
    const Mesh m = hemisphere();
    const uv::AtlasSurface s = uv::make_atlas_surface(m, "hemisphere");
    uv::AtlasChart chart;
    chart.faces.resize(m.face_count());
    std::iota(chart.faces.begin(), chart.faces.end(), 0u);
    const uv::ChartMesh cm = uv::make_chart_mesh(s, chart);
    ASSERT_TRUE(uv::is_disk(cm));
    const std::optional<std::vector<Vec2>> lscm = uv::flatten_lscm(cm);
    ASSERT_TRUE(lscm);
    std::vector<Vec2> arap = *lscm;
    ASSERT_TRUE(uv::relax_arap(cm, arap, 10));
    const Layout before = layout(cm, *lscm), after = layout(cm, arap);
    EXPECT_EQ(flipped(after), 0u);
    const double l2_lscm = l2_stretch(before.q, before.p), l2_arap = l2_stretch(after.q, after.p);
    // LSCM, conformal, shrinks the rim against the pole by about the ratio
    // of the stereographic scale (a factor 2 in length at the equator), so
    // its L2 stretch is well above 1; ARAP trades angle for area.
    EXPECT_GT(l2_lscm, 1.05);
    EXPECT_LT(l2_arap, l2_lscm - 0.02) << "LSCM " << l2_lscm;
}

TEST(AtlasArap, FlatGridStaysIsometric) {
    const Mesh m = atlas_grid(6);
    const uv::AtlasSurface s = uv::make_atlas_surface(m, "grid");
    uv::AtlasChart chart;
    chart.faces.resize(m.face_count());
    std::iota(chart.faces.begin(), chart.faces.end(), 0u);
    const uv::ChartMesh cm = uv::make_chart_mesh(s, chart);
    std::vector<Vec2> uv = *uv::flatten_lscm(cm);
    // LSCM of a flat chart is a similarity; ARAP makes it an isometry:
    // every side as long in UV as in 3D.
    ASSERT_TRUE(uv::relax_arap(cm, uv, 10));
    for (const auto& t : cm.triangles)
        for (int k = 0; k < 3; ++k) {
            const Vec2 d = uv[t[(k + 1) % 3]] - uv[t[k]];
            EXPECT_NEAR(std::hypot(d.x, d.y), length(cm.position[t[(k + 1) % 3]] - cm.position[t[k]]), 1e-9);
        }
}

TEST(AtlasMerge, SphereGetsFewerChartsAndStaysValid) {
    // A narrow cone gives many small caps for merging to join.
    Mesh unmerged = atlas_sphere(16, 32), merged = unmerged;
    const uv::AtlasResult r0 = atlas(unmerged, {.cone_degrees = 20, .merge_stretch = 0, .arap_iterations = 10});
    const uv::AtlasResult r1 = atlas(merged, {.cone_degrees = 20, .merge_stretch = 1.02, .arap_iterations = 10});
    expect_valid_atlas(merged, r1);
    EXPECT_GT(r1.merges, 0u);
    EXPECT_EQ(r1.charts + r1.merges, r0.charts);
    EXPECT_LT(r1.charts, r0.charts);
    // No merged chart takes more than a fifth of the surface, and the
    // unmerged ones are caps of at most 20 degrees: at least 5 charts.
    EXPECT_GE(r1.charts, 5u);
    EXPECT_LE(r1.l2_stretch, 1.02);
}

TEST(AtlasMerge, DisabledWithZeroBound) {
    Mesh m = atlas_sphere(16, 32);
    const uv::AtlasResult r = atlas(m, {.cone_degrees = 20, .merge_stretch = 0});
    EXPECT_EQ(r.merges, 0u);
}

// The cube's six sides are six charts (90 degrees apart); 12 edges of
// length 1, each cut, on both of its sides.
TEST(AtlasSeams, CubeSeamsAreEveryEdgeOnBothSides) {
    const double density = 40;   // texels per unit: each edge 40 texels long
    Mesh m = atlas_cube();
    const uv::AtlasResult r = atlas(m, {.resolution = 512, .texel_density = density, .merge_stretch = 0});
    expect_valid_atlas(m, r);
    ASSERT_EQ(r.charts, 6u);
    EXPECT_NEAR(r.seam_texels, 24 * density, 1e-6 * density);
}

// A strip of 12 unit squares, each turned 15 degrees from the last about
// their shared edge (a polygonal arc of 165 degrees): with a 5 degree cone
// every square is a chart. Two neighbours unfold isometrically into a 2 x 1
// rectangle, but no merged chart may take over a fifth of the surface, so
// merging leaves charts of at most 2 squares. A strip of k charts has k - 1
// cut edges of length 1, counted on both sides.
Mesh bent_strip() {
    Mesh m;
    double x = 0, z = 0;
    for (int i = 0; i <= 12; ++i) {
        m.positions.push_back({x, 0, z}), m.positions.push_back({x, 1, z});
        const double angle = i * 15 * std::numbers::pi / 180;
        x += std::cos(angle), z += std::sin(angle);
    }
    for (uint32_t i = 0; i < 12; ++i) m.add_face({2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1});
    return m;
}

TEST(AtlasSeams, MergingABentStripRemovesItsSeams) {
    const double density = 20;
    Mesh unmerged = bent_strip(), merged = bent_strip();
    const uv::AtlasResult r0 = atlas(unmerged, {.resolution = 512, .texel_density = density, .cone_degrees = 5, .merge_stretch = 0, .arap_iterations = 10});
    ASSERT_EQ(r0.charts, 12u);
    EXPECT_NEAR(r0.seam_texels, 2 * 11 * density, 1e-6 * density);
    const uv::AtlasResult r = atlas(merged, {.resolution = 512, .texel_density = density, .cone_degrees = 5, .merge_stretch = 1.02, .arap_iterations = 10});
    expect_valid_atlas(merged, r);
    EXPECT_GE(r.charts, 6u);
    EXPECT_LT(r.charts, 12u);
    EXPECT_NEAR(r.l2_stretch, 1, 1e-9);
    EXPECT_NEAR(r.seam_texels, 2 * (double(r.charts) - 1) * density, 1e-6 * density);
}

TEST(AtlasSeams, FlatGridHasNone) {
    Mesh m = atlas_grid(4);
    const uv::AtlasResult r = atlas(m);
    ASSERT_EQ(r.charts, 1u);
    EXPECT_EQ(r.seam_texels, 0);
}

TEST(AtlasMerge, SameBytesForAnyThreadCount) {
    Mesh reference = hemisphere();
    for (Vec3& p : reference.positions) p = p * (1 + 0.1 * std::sin(6 * p.x + 2 * p.z));
    Mesh one = reference, many = reference;
    set_thread_count(1);
    const uv::AtlasResult r1 = atlas(one);
    set_thread_count(4);
    const uv::AtlasResult r4 = atlas(many);
    set_thread_count(0);
    EXPECT_EQ(r1.charts, r4.charts);
    EXPECT_EQ(one.uv.indices, many.uv.indices);
    EXPECT_EQ(one.uv.values, many.uv.values);
}

}  // namespace
