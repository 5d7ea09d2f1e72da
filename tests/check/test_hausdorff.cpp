// The one-sided Hausdorff refinement against analytic distances and against
// CGAL's own bounded-error Hausdorff distance (Polygon Mesh Processing),
// which shares no code with it.
#include <meshtex/adapters/cgal.h>
#include <meshtex/diff.h>

#include "../../lib/check/hausdorff.h"
#include "fixtures/meshes.h"

#include <CGAL/Polygon_mesh_processing/distance.h>
#include <gtest/gtest.h>

#include <cmath>

namespace meshtex {
namespace {

diff::TriangleSoup soup_of(const Mesh& mesh) {
    diff::TriangleSoup soup;
    soup.positions = mesh.positions;
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t c0 = mesh.face_begin(f);
        for (uint32_t k = 1; k + 1 < mesh.face_size(f); ++k)
            soup.triangles.push_back(
                {mesh.face_vertices[c0], mesh.face_vertices[c0 + k], mesh.face_vertices[c0 + k + 1]});
    }
    return soup;
}

diff::OneSidedHausdorff one_sided(const Mesh& from, const Mesh& to, double error, size_t budget = size_t(1) << 22) {
    ProgressCounter progress({}, 0);
    return diff::one_sided_hausdorff(soup_of(from), soup_of(to), error, 0, progress, budget);
}

// The square [-1, 1]^2 at z = 0 as two triangles, and a tent over it with
// its ridge at x = 0, height c: the square's farthest points from the tent
// lie along x = 0, inside both triangles and at none of their corners.
Mesh square() {
    Mesh m;
    m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    m.add_face({0, 1, 2});
    m.add_face({0, 2, 3});
    return m;
}

Mesh tent(double c) {
    Mesh m;
    m.positions = {{-1, -1, 0}, {0, -1, c}, {1, -1, 0}, {-1, 1, 0}, {0, 1, c}, {1, 1, 0}};
    m.add_face({0, 1, 4, 3});
    m.add_face({1, 2, 5, 4});
    return m;
}

TEST(Hausdorff, FarthestPointInsideATriangle) {
    const double c = 0.5;
    Diagnostics diag;
    const diff::MeshDistance d = diff::compare_surfaces(square(), tent(c), 1e-9, "square.obj", "tent.obj", diag);
    // The square's points on x = 0 lie c / sqrt(1 + c^2) from the tent's
    // faces; the ridge is c above the square.
    const double square_to_tent = c / std::sqrt(1 + c * c);
    EXPECT_LE(d.a_to_b, square_to_tent + 1e-12);
    EXPECT_GE(d.a_to_b + d.achieved_error, square_to_tent - 1e-12);
    EXPECT_LE(d.achieved_error, 1e-4 * square_to_tent + 1e-12);
    EXPECT_NEAR(d.b_to_a, c, 1e-12);
    EXPECT_EQ(d.hausdorff, d.b_to_a);
}

// A plane of quads against the same plane with every quad split along its
// other diagonal: each triangle lies across two of the other's, and only
// the pair bound (the two flattened into one convex quadrilateral) closes
// it without refining down to the error.
TEST(Hausdorff, SameSurfaceSplitTheOtherWayNeedsNoRefinement) {
    const Mesh quads = testing::height_grid(20, [](int i, int j) { return 0.25 * i - 0.5 * j; });
    Mesh other;
    other.positions = quads.positions;
    for (size_t f = 0; f < quads.face_count(); ++f) {
        const uint32_t* v = &quads.face_vertices[quads.face_begin(f)];
        other.add_face({v[0], v[1], v[3]});
        other.add_face({v[1], v[2], v[3]});
    }
    for (bool forward : {true, false}) {
        const diff::OneSidedHausdorff h = forward ? one_sided(quads, other, 1e-12) : one_sided(other, quads, 1e-12);
        EXPECT_LE(h.upper, 1e-12) << forward;
        EXPECT_FALSE(h.stopped);
        EXPECT_LE(h.pieces, 4 * 800u) << forward;   // a round or two, not one per 1e-12 of the diagonals
    }
}

// A latitude-longitude sphere: rings x segments quads (triangles at the poles).
Mesh sphere(int rings, int segments, double radius, double wobble, double turn) {
    Mesh m;
    m.positions.push_back({0, 0, radius});
    for (int r = 1; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const double theta = M_PI * r / rings, phi = 2 * M_PI * s / segments + turn;
            const double rho = radius * (1 + wobble * std::sin(3 * phi) * std::sin(2 * theta));
            m.positions.push_back({rho * std::sin(theta) * std::cos(phi), rho * std::sin(theta) * std::sin(phi),
                                   rho * std::cos(theta)});
        }
    m.positions.push_back({0, 0, -radius});
    const uint32_t south = uint32_t(m.positions.size() - 1);
    auto at = [&](int r, int s) { return uint32_t(1 + (r - 1) * segments + (s % segments)); };
    for (int s = 0; s < segments; ++s) {
        m.add_face({0, at(1, s), at(1, s + 1)});
        for (int r = 1; r + 1 < rings; ++r) m.add_face({at(r, s), at(r + 1, s), at(r + 1, s + 1), at(r, s + 1)});
        m.add_face({at(rings - 1, s), south, at(rings - 1, s + 1)});
    }
    return m;
}

double cgal_hausdorff(const Mesh& from, const Mesh& to, double error) {
    Mesh a = from, b = to;
    triangulate(a);
    triangulate(b);
    Diagnostics diag;
    const CgalMesh sa = to_cgal(a, diag), sb = to_cgal(b, diag);
    return CGAL::Polygon_mesh_processing::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(sa, sb, error);
}

// Apart (a sphere against a wobbling one turned and tessellated otherwise)
// and nearly coincident (wobble 1e-3): both directions within the two
// methods' errors of CGAL's.
TEST(Hausdorff, AgreesWithCgal) {
    const double error = 1e-6;
    const Mesh round = sphere(12, 24, 1, 0, 0);
    for (double wobble : {0.05, 1e-3}) {
        const Mesh other = sphere(9, 17, 1.001, wobble, 0.1);
        for (bool forward : {true, false}) {
            const Mesh &from = forward ? round : other, &to = forward ? other : round;
            const diff::OneSidedHausdorff h = one_sided(from, to, error);
            const double cgal = cgal_hausdorff(from, to, error);
            EXPECT_LE(h.lower, h.upper);
            EXPECT_LE(h.upper - h.lower, error * (1 + 1e-9));
            EXPECT_GE(cgal, h.lower - error) << wobble << " " << forward;
            EXPECT_LE(cgal, h.upper + error) << wobble << " " << forward;
            EXPECT_GT(h.lower, 0);
        }
    }
}

// The square against tents whose ridge no midpoint refinement of the
// square lands on: the farthest points lie in pieces across the ridge,
// where the bound of the two faces flattened into one must count the
// fold's height.
TEST(Hausdorff, AcrossAFoldAgreesWithCgal) {
    const double error = 1e-5;
    for (double ridge : {1.0 / 3, -0.6})
        for (double c : {1e-3, 0.05, 0.5}) {
            Mesh folded = tent(c);
            for (Vec3& p : folded.positions)
                if (p.x == 0) p.x = ridge;
            for (bool forward : {true, false}) {
                const Mesh &from = forward ? square() : folded, &to = forward ? folded : square();
                const diff::OneSidedHausdorff h = one_sided(from, to, error);
                const double cgal = cgal_hausdorff(from, to, error);
                EXPECT_NEAR(h.lower, cgal, 2 * error) << ridge << " " << c << " " << forward;
                EXPECT_GE(h.upper, cgal - error) << ridge << " " << c << " " << forward;
            }
        }
}

// Past its budget the refinement stops, and what it returns still
// brackets the distance (CGAL's, to its error).
TEST(Hausdorff, BudgetStopsWithTheGapReached) {
    const Mesh round = sphere(12, 24, 1, 0, 0), other = sphere(9, 17, 1.001, 1e-3, 0.1);
    const double cgal = cgal_hausdorff(round, other, 1e-7);
    const diff::OneSidedHausdorff h = one_sided(round, other, 1e-12, 256);
    EXPECT_TRUE(h.stopped);
    EXPECT_LE(h.lower, cgal + 1e-7);
    EXPECT_GE(h.upper, cgal - 1e-7);
    EXPECT_GT(h.upper - h.lower, 1e-12);
    // Within the budget compare_surfaces uses, the same pair closes to the
    // error asked for (or 1e-4 of the distance) with no warning.
    Diagnostics diag;
    const diff::MeshDistance full = diff::compare_surfaces(round, other, 1e-12, "a.obj", "b.obj", diag);
    EXPECT_TRUE(diag.warnings.empty());
    EXPECT_LE(full.achieved_error, 1e-4 * full.hausdorff);
    EXPECT_NEAR(full.a_to_b, cgal, full.achieved_error + 1e-7);
}

TEST(Hausdorff, SameForAnyThreadCount) {
    const Mesh round = sphere(16, 32, 1, 0, 0), other = sphere(11, 19, 1.0005, 1e-3, 0.2);
    set_thread_count(1);
    const diff::OneSidedHausdorff one = one_sided(round, other, 1e-7);
    set_thread_count(2);
    const diff::OneSidedHausdorff two = one_sided(round, other, 1e-7);
    set_thread_count(0);
    EXPECT_EQ(one.lower, two.lower);
    EXPECT_EQ(one.upper, two.upper);
    EXPECT_EQ(one.pieces, two.pieces);
}

}  // namespace
}  // namespace meshtex
