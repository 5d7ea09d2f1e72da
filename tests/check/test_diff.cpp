// meshtex-diff's measures against known answers: identical inputs give 0,
// one texel changed by k gives max k at that texel, a mesh moved by d gives
// the Hausdorff distance d.
#include <meshtex/diff.h>

#include "fixtures/meshes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace meshtex;

TEST(ImageDifference, IdenticalAndOneTexelChanged) {
    Image a(7, 5, 3);
    for (size_t i = 0; i < a.pixels.size(); ++i) a.pixels[i] = float(i % 11) / 11;
    diff::ImageDifference same = diff::compare_images(a, a, 1e-6, "a.png", "b.png");
    EXPECT_EQ(same.max, 0);
    EXPECT_EQ(same.over_threshold, 0u);
    EXPECT_TRUE(std::isinf(same.psnr));
    Image b = a;
    b.at(4, 2, 1) += 0.25f;
    diff::ImageDifference d = diff::compare_images(a, b, 1e-6, "a.png", "b.png");
    EXPECT_NEAR(d.max, 0.25, 1e-7);
    EXPECT_EQ(d.max_x, 4);
    EXPECT_EQ(d.max_y, 2);
    EXPECT_EQ(d.max_channel, 1);
    EXPECT_EQ(d.over_threshold, 1u);
    EXPECT_NEAR(d.percent_over, 100.0 / 35, 1e-12);
    EXPECT_NEAR(d.mean, 0.25 / 105, 1e-9);
    EXPECT_NEAR(d.rms, 0.25 / std::sqrt(105.0), 1e-9);
    EXPECT_NEAR(d.psnr, 10 * std::log10(105 / 0.0625), 1e-6);
}

TEST(ImageDifference, SizesMustMatchAndTexelsBeFinite) {
    Image a(4, 4, 1), b(4, 3, 1);
    try {
        diff::compare_images(a, b, 0, "a.png", "b.png");
        ADD_FAILURE() << "different sizes compared";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
        EXPECT_EQ(e.file(), "b.png");
    }
    Image c = a;
    c.at(1, 2, 0) = NAN;
    EXPECT_THROW(diff::compare_images(a, c, 0, "a.png", "c.png"), Error);
}

TEST(MeshDistance, IdenticalAndMovedMeshes) {
    Mesh cube = meshtex::testing::seamed_quad_cube();
    Diagnostics diag;
    diff::MeshDistance same = diff::compare_surfaces(cube, cube, 1e-9, "a.obj", "a.obj", diag);
    EXPECT_EQ(same.hausdorff, 0);
    EXPECT_EQ(same.mean, 0);
    EXPECT_TRUE(same.attributes.topology_matches);
    for (double d : {1e-3, 0.25}) {
        Mesh moved = cube;
        for (Vec3& p : moved.positions) p.x += d;
        diff::MeshDistance r = diff::compare_surfaces(cube, moved, 1e-12, "a.obj", "b.obj", diag);
        EXPECT_NEAR(r.hausdorff, d, 1e-9 * d) << d;
        EXPECT_NEAR(r.a_to_b, d, 1e-9 * d) << d;
        EXPECT_NEAR(r.b_to_a, d, 1e-9 * d) << d;
        EXPECT_GT(r.mean, 0);
        EXPECT_LE(r.mean, d + 1e-12);
        EXPECT_NEAR(r.attributes.max_position_error, d, 1e-12);
    }
    // One-sided: a cube against itself with a far-away extra triangle.
    Mesh extra = cube;
    uint32_t base = uint32_t(extra.positions.size());
    extra.positions.insert(extra.positions.end(), {{5, 0, 0}, {6, 0, 0}, {5, 1, 0}});
    extra.face_vertices.insert(extra.face_vertices.end(), {base, base + 1, base + 2});
    extra.face_offsets.push_back(uint32_t(extra.face_vertices.size()));
    extra.uv = {2, {}, {}};
    extra.normal = {3, {}, {}};
    diff::MeshDistance one = diff::compare_surfaces(cube, extra, 1e-9, "a.obj", "b.obj", diag);
    EXPECT_NEAR(one.a_to_b, 0, 1e-9);
    EXPECT_GT(one.b_to_a, 4);
    EXPECT_EQ(one.hausdorff, one.b_to_a);
    Mesh empty;
    EXPECT_THROW(diff::compare_surfaces(cube, empty, 1e-9, "a.obj", "e.obj", diag), Error);
}

// CGAL squares coordinate differences; meshes near 1e200 would overflow and
// its refinement never end. The distances scale exactly with the meshes.
TEST(MeshDistance, HugeCoordinatesScaleExactly) {
    Mesh cube = meshtex::testing::seamed_quad_cube(), moved = cube;
    for (Vec3& p : moved.positions) p.x += 0.25;
    Diagnostics diag;
    const diff::MeshDistance unit = diff::compare_surfaces(cube, moved, 1e-12, "a.obj", "b.obj", diag);
    const double scale = std::ldexp(1.0, 660);   // about 1e199: squares overflow double
    Mesh big = cube, big_moved = moved;
    for (Vec3& p : big.positions) p = p * scale;
    for (Vec3& p : big_moved.positions) p = p * scale;
    const diff::MeshDistance huge = diff::compare_surfaces(big, big_moved, 1e-12 * scale, "a.obj", "b.obj", diag);
    EXPECT_EQ(huge.hausdorff, unit.hausdorff * scale);
    EXPECT_EQ(huge.mean, unit.mean * scale);
    EXPECT_NEAR(huge.hausdorff / scale, 0.25, 1e-9);
}

// An absolute bound of 1e-9 on surfaces a unit apart would refine for
// hours: the bound is raised to 1e-4 of that direction's distance, and
// the direction that coincides keeps the bound asked for.
TEST(MeshDistance, BoundIsRelativeForFarSurfaces) {
    Mesh cube = meshtex::testing::seamed_quad_cube();
    Mesh triangle;
    triangle.positions = {{0.1, 0.1, 0}, {0.9, 0.1, 0}, {0.1, 0.9, 0}};   // on the cube's z = 0 face
    triangle.add_face({0, 1, 2});
    Diagnostics diag;
    const diff::MeshDistance d = diff::compare_surfaces(cube, triangle, 1e-5, "cube.obj", "tri.obj", diag);
    // The cube's farthest point from the triangle: corner (1, 1, 1) to the
    // hypotenuse's midpoint (0.5, 0.5, 0).
    const double exact = std::sqrt(0.25 + 0.25 + 1);
    EXPECT_NEAR(d.a_to_b, exact, d.error_bound);
    EXPECT_NEAR(d.error_bound, 1e-4 * exact, 1e-4 * exact * 0.2);
    EXPECT_NEAR(d.b_to_a, 0, 1e-5);
}

// A unit cube against a mesh reaching 1e300: in any common unit one of them
// has squared distances below double's range (CGAL's bounds then cross),
// so the pair is invalid input, named by the mesh that is out of scale.
TEST(MeshDistance, SizesTooFarApartAreInvalidInput) {
    Mesh cube = meshtex::testing::seamed_quad_cube(), huge = cube;
    huge.positions[0] = {1e300, 0, 0};
    Diagnostics diag;
    for (bool huge_first : {true, false}) {
        try {
            huge_first ? diff::compare_surfaces(huge, cube, 1e-5, "huge.obj", "cube.obj", diag)
                       : diff::compare_surfaces(cube, huge, 1e-5, "cube.obj", "huge.obj", diag);
            ADD_FAILURE() << "compared";
        } catch (const Error& e) {
            EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
            EXPECT_EQ(e.file(), "huge.obj");
        }
    }
}
