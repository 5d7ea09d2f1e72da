// The atlas of a mesh moved far from the origin, scaled, or turned by quarter
// turns about an axis (issue 21): the same charts, each with the same UVs up
// to its own rigid motion in UV space; bit for bit where the motion leaves
// the normalised input unchanged. The comparison below is written here, from
// the output alone: charts are the connected components of faces sharing UV
// values, and the rigid fit is the 2D Procrustes rotation.
#include "../../lib/uv/atlas_internal.h"
#include "atlas_checks.h"
#include "fixtures/meshes.h"

#include <meshtex/io.h>
#include <meshtex/uv.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <numeric>

using namespace meshtex;
using namespace meshtex::testing;

namespace {

// A ring torus (major radius 1, minor 0.4) of `around` x `across` quads, each
// cut into two triangles: the mesh of the issue (48 x 24), symmetric enough
// that the greedy growth meets many exact ties. Its centre is at `centre`;
// `grid` > 0 rounds the positions to multiples of it.
Mesh torus(int around, int across, double grid = 0, Vec3 centre = {}) {
    Mesh m;
    for (int i = 0; i < around; ++i)
        for (int j = 0; j < across; ++j) {
            const double u = 2 * std::numbers::pi * i / around, v = 2 * std::numbers::pi * j / across;
            Vec3 p = centre + Vec3{(1 + 0.4 * std::cos(v)) * std::cos(u), (1 + 0.4 * std::cos(v)) * std::sin(u),
                                   0.4 * std::sin(v)};
            if (grid > 0) p = {std::round(p.x / grid) * grid, std::round(p.y / grid) * grid, std::round(p.z / grid) * grid};
            m.positions.push_back(p);
        }
    auto at = [&](int i, int j) { return uint32_t((i % around) * across + (j % across)); };
    for (int i = 0; i < around; ++i)
        for (int j = 0; j < across; ++j) {
            m.add_face({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            m.add_face({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return m;
}

using Motion = std::function<Vec3(Vec3)>;

Mesh moved(Mesh m, const Motion& motion) {
    for (Vec3& p : m.positions) p = motion(p);
    return m;
}

Motion translation(Vec3 t) {
    return [t](Vec3 p) { return p + t; };
}
Motion scaling(double s) {
    return [s](Vec3 p) { return p * s; };
}
// A quarter turn counter-clockwise about axis 0 (x), 1 (y) or 2 (z): exact.
Motion quarter_turn(int axis) {
    return [axis](Vec3 p) {
        if (axis == 0) return Vec3{p.x, -p.z, p.y};
        if (axis == 1) return Vec3{p.z, p.y, -p.x};
        return Vec3{-p.y, p.x, p.z};
    };
}

// Per face, the lowest face of its chart: faces are in one chart when they
// share a UV value (the atlas numbers UV values per chart).
std::vector<uint32_t> chart_of_face(const Mesh& m) {
    std::vector<uint32_t> parent(m.face_count());
    std::iota(parent.begin(), parent.end(), 0u);
    std::function<uint32_t(uint32_t)> root = [&](uint32_t f) { return parent[f] == f ? f : parent[f] = root(parent[f]); };
    std::vector<uint32_t> face_of_value(m.uv.value_count(), UINT32_MAX);
    for (uint32_t f = 0; f < m.face_count(); ++f)
        for (uint32_t c = m.face_begin(f); c < m.face_offsets[f + 1]; ++c) {
            uint32_t& owner = face_of_value[m.uv.indices[c]];
            if (owner == UINT32_MAX) owner = f;
            const uint32_t a = root(owner), b = root(f);
            parent[std::max(a, b)] = std::min(a, b);
        }
    std::vector<uint32_t> chart(m.face_count());
    for (uint32_t f = 0; f < m.face_count(); ++f) chart[f] = root(f);
    return chart;
}

size_t chart_count(const std::vector<uint32_t>& chart_of) {
    size_t n = 0;
    for (uint32_t f = 0; f < chart_of.size(); ++f) n += chart_of[f] == f;
    return n;
}

// The largest distance between b's corner UVs and a's, over the charts, after
// moving each chart of a onto b's by the rotation and translation that fit
// best in the least-squares sense (2D Procrustes, no mirror). Both meshes
// have the same faces and the same charts.
double worst_rigid_misfit(const Mesh& a, const Mesh& b, const std::vector<uint32_t>& chart_of) {
    std::vector<std::vector<uint32_t>> corners(a.face_count());
    for (uint32_t f = 0; f < a.face_count(); ++f)
        for (uint32_t c = a.face_begin(f); c < a.face_offsets[f + 1]; ++c) corners[chart_of[f]].push_back(c);
    double worst = 0;
    for (const std::vector<uint32_t>& chart : corners) {
        if (chart.empty()) continue;
        Vec2 ca{}, cb{};
        for (uint32_t c : chart) ca = ca + corner_uv(a, c), cb = cb + corner_uv(b, c);
        ca = ca * (1.0 / chart.size()), cb = cb * (1.0 / chart.size());
        double sin_sum = 0, cos_sum = 0;
        for (uint32_t c : chart) {
            const Vec2 p = corner_uv(a, c) - ca, q = corner_uv(b, c) - cb;
            cos_sum += p.x * q.x + p.y * q.y;
            sin_sum += p.x * q.y - p.y * q.x;
        }
        const double angle = std::atan2(sin_sum, cos_sum), cs = std::cos(angle), sn = std::sin(angle);
        for (uint32_t c : chart) {
            const Vec2 p = corner_uv(a, c) - ca, q = corner_uv(b, c) - cb;
            worst = std::max({worst, std::abs(cs * p.x - sn * p.y - q.x), std::abs(sn * p.x + cs * p.y - q.y)});
        }
    }
    return worst;
}

// 1e-6 of the atlas (a thousandth of a texel at 1024): far above the
// rounding of a moved input (about 1e-10 of the mesh), far below any change
// of layout or flattening.
constexpr double kUvTolerance = 1e-6;

struct Atlased {
    Mesh mesh;
    uv::AtlasResult result;
};

Atlased atlas(Mesh m, int resolution = 1024) {
    const uv::AtlasResult r = uv::make_atlas(m, {.resolution = resolution, .replace = true}, "test");
    return {std::move(m), r};
}

void expect_same_charts_up_to_rigid_motion(const Atlased& reference, const Atlased& other) {
    const std::vector<uint32_t> charts = chart_of_face(reference.mesh);
    EXPECT_EQ(other.result.charts, reference.result.charts);
    ASSERT_EQ(chart_of_face(other.mesh), charts);   // the same partition of the faces
    EXPECT_EQ(chart_count(charts), reference.result.charts);
    EXPECT_LE(worst_rigid_misfit(reference.mesh, other.mesh, charts), kUvTolerance);
}

TEST(AtlasRigidMotion, TorusMovedScaledOrTurnedGivesTheSameCharts) {
    const Atlased reference = atlas(torus(48, 24));
    expect_valid_atlas(reference.mesh, reference.result);
    const std::vector<std::pair<const char*, Motion>> motions{
        {"moved by (1e5, -1e5, 1e5)", translation({1e5, -1e5, 1e5})},
        {"moved by (1e6, 1e6, 1e6)", translation({1e6, 1e6, 1e6})},
        {"scaled by 1e-6", scaling(1e-6)},
        {"scaled by 1e6", scaling(1e6)},
        {"turned about x", quarter_turn(0)},
        {"turned about y", quarter_turn(1)},
        {"turned about z", quarter_turn(2)},
    };
    for (const auto& [name, motion] : motions) {
        SCOPED_TRACE(name);
        const Atlased other = atlas(moved(torus(48, 24), motion));
        expect_valid_atlas(other.mesh, other.result);
        expect_same_charts_up_to_rigid_motion(reference, other);
    }
}

// Off-centre and on a grid of 2^-33, the torus moves by whole numbers up
// to 2^20 and scales by powers of two without rounding. Centred at
// (0.3, -0.7, 0.17), the midpoint of its box moved by 1e6 is rounded all
// the same on every axis (it needs one bit more than the corners), which
// the grid the atlas rounds its centre to absorbs: the normalised input,
// and with it every UV, is the same to the bit.
TEST(AtlasRigidMotion, ExactMotionsGiveTheSameBytes) {
    const double grid = 0x1p-33;
    auto off_centre = [&] { return torus(48, 24, grid, {0.3, -0.7, 0.17}); };
    const Atlased reference = atlas(off_centre());
    const std::vector<std::pair<const char*, Motion>> motions{
        {"moved by (1e5, -1e5, 1e5)", translation({1e5, -1e5, 1e5})},
        {"moved by (1e6, -1e6, 1e6)", translation({1e6, -1e6, 1e6})},
        {"scaled by 2^-20", scaling(0x1p-20)},
        {"scaled by 2^20", scaling(0x1p20)},
    };
    for (const auto& [name, motion] : motions) {
        SCOPED_TRACE(name);
        const Atlased other = atlas(moved(off_centre(), motion));
        EXPECT_EQ(other.result.charts, reference.result.charts);
        EXPECT_EQ(other.mesh.uv.indices, reference.mesh.uv.indices);
        EXPECT_EQ(other.mesh.uv.values, reference.mesh.uv.values);   // bit for bit
    }
}

// The same torus, one step down: the normalised positions themselves are
// the same bits (the LSCM UVs are rounded before packing, so the bytes above
// would survive a centre off by an ulp; the normalisation should not rely
// on that).
TEST(AtlasRigidMotion, ExactMotionsGiveTheSameNormalisedPositions) {
    const double grid = 0x1p-33;
    const Mesh reference = torus(48, 24, grid, {0.3, -0.7, 0.17});
    const uv::AtlasSurface s0 = uv::make_atlas_surface(reference, "reference");
    for (const Motion& motion : {translation({1e6, -1e6, 1e6}), scaling(0x1p-20)}) {
        const Mesh other = moved(reference, motion);
        const uv::AtlasSurface s1 = uv::make_atlas_surface(other, "moved");
        ASSERT_EQ(s1.positions.size(), s0.positions.size());
        size_t differing = 0;
        for (size_t v = 0; v < s0.positions.size(); ++v)
            differing += s1.positions[v].x != s0.positions[v].x || s1.positions[v].y != s0.positions[v].y ||
                         s1.positions[v].z != s0.positions[v].z;
        EXPECT_EQ(differing, 0u);
    }
}

TEST(AtlasRigidMotion, BunnyFarAwayTinyOrHugeGivesTheSameCharts) {
    const std::filesystem::path path = std::filesystem::path(MESHTEX_SHARED_DATA) / "meshes/bunny.obj";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "no shared data at " << path;
    Diagnostics diag;
    MeshReadOptions read;
    read.name = path.string();
    const Mesh bunny = read_mesh(slurp(path), MeshFormat::Obj, read, diag);
    const Atlased reference = atlas(bunny, 512);
    expect_valid_atlas(reference.mesh, reference.result);
    const std::vector<std::pair<const char*, Motion>> motions{
        {"moved by (1e6, -1e6, 1e6)", translation({1e6, -1e6, 1e6})},
        {"scaled by 1e-6", scaling(1e-6)},
        {"scaled by 1e6", scaling(1e6)},
    };
    for (const auto& [name, motion] : motions) {
        SCOPED_TRACE(name);
        const Atlased other = atlas(moved(bunny, motion), 512);
        expect_same_charts_up_to_rigid_motion(reference, other);
    }
}

}  // namespace
