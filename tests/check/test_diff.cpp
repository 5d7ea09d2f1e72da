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
    EXPECT_NEAR(d.a_to_b, exact, d.achieved_error);
    EXPECT_NEAR(d.error_bound, 1e-4 * exact, 1e-4 * exact * 0.2);
    EXPECT_LE(d.achieved_error, d.error_bound);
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

// UVs are compared at the same surface point whatever the topology: the
// cube unwrapped as a cross against itself with every triangle split in
// three (other corners, other faces) agrees; a face whose corner took the
// UV from the far side of a seam (as a reader collapsing seams does) fails.
TEST(UvDistance, SameSurfacePointAcrossTopologies) {
    const Mesh quads = meshtex::testing::seamed_triangle_cube();
    Mesh split;
    split.positions = quads.positions;
    split.uv = Channel{2, quads.uv.values, {}};
    for (size_t f = 0; f < quads.face_count(); ++f) {
        const uint32_t c = quads.face_begin(f);
        const uint32_t v[3] = {quads.face_vertices[c], quads.face_vertices[c + 1], quads.face_vertices[c + 2]};
        const double* t[3] = {quads.uv.value(quads.uv.indices[c]), quads.uv.value(quads.uv.indices[c + 1]),
                              quads.uv.value(quads.uv.indices[c + 2])};
        const uint32_t centre = uint32_t(split.positions.size()), centre_uv = uint32_t(split.uv.value_count());
        split.positions.push_back((split.positions[v[0]] + split.positions[v[1]] + split.positions[v[2]]) * (1.0 / 3));
        for (int k = 0; k < 2; ++k) split.uv.values.push_back((t[0][k] + t[1][k] + t[2][k]) / 3);
        for (int k = 0; k < 3; ++k) {
            split.add_face({v[k], v[(k + 1) % 3], centre});
            split.uv.indices.insert(split.uv.indices.end(),
                                    {quads.uv.indices[c + k], quads.uv.indices[c + (k + 1) % 3], centre_uv});
        }
    }
    diff::UvDistance same = diff::compare_uvs(quads, split, 1e-6, 0);
    ASSERT_TRUE(same.measured);
    EXPECT_EQ(same.corners, split.corner_count());
    EXPECT_LT(same.max, 1e-12);
    EXPECT_EQ(same.over, 0u);

    // Give one corner of face 0 another face's UV for the same vertex,
    // where that vertex sits on a seam: wrong for face 0's chart.
    Mesh ruined = quads;
    const uint32_t corner = ruined.face_begin(0), vertex = ruined.face_vertices[corner];
    const double* own = ruined.uv.value(ruined.uv.indices[corner]);
    for (uint32_t c = 0; c < ruined.corner_count(); ++c) {
        if (ruined.face_vertices[c] != vertex) continue;
        const double* other = ruined.uv.value(ruined.uv.indices[c]);
        if (std::hypot(other[0] - own[0], other[1] - own[1]) > 0.1) {
            ruined.uv.indices[corner] = ruined.uv.indices[c];
            break;
        }
    }
    ASSERT_NE(ruined.uv.indices[corner], quads.uv.indices[corner]) << "the fixture has no seam at that vertex";
    diff::UvDistance bad = diff::compare_uvs(quads, ruined, 1e-6, 0);
    EXPECT_GT(bad.max, 0.1);
    EXPECT_EQ(bad.over, 1u);
    EXPECT_EQ(bad.worst_face, 0u);

    // A mesh moved along a face slides its UVs by the move times the UV
    // stretch: within the allowed distance that passes, without it fails.
    Mesh moved = quads;
    for (Vec3& p : moved.positions) p.x += 1e-3;
    EXPECT_GT(diff::compare_uvs(quads, moved, 1e-9, 0).over, 0u);
    EXPECT_EQ(diff::compare_uvs(quads, moved, 1e-9, 1.01e-3).over, 0u);

    Mesh no_uv = quads;
    no_uv.uv = Channel{2, {}, {}};
    EXPECT_FALSE(diff::compare_uvs(quads, no_uv, 1e-6, 0).measured);
}

// Materials compared as data: a texture dropped, a factor changed, a
// material missing are each one line; float32 rounding of a factor and an
// invented name for an unnamed material are not differences.
TEST(MaterialDifferences, SlotsFactorsAndCounts) {
    Mesh a = meshtex::testing::seamed_triangle_cube();
    Material m;
    m.name = "marble";
    m.roughness_factor = 0.5;
    m.normal_texture = TextureRef{ImageSource{"bumps.png", "PNG bytes", "image/png"}, {}, 0};
    a.materials = {m, Material{}};
    Mesh b = a;
    EXPECT_TRUE(diff::material_differences(a, b).empty());
    b.materials[0].roughness_factor = double(float(0.5 + 1e-9));
    b.materials[1].name = "material_1";
    EXPECT_TRUE(diff::material_differences(a, b).empty());

    b.materials[0].normal_texture.reset();
    b.materials[0].metallic_factor = 0.25;
    b.materials.pop_back();
    const std::vector<std::string> d = diff::material_differences(a, b);
    ASSERT_EQ(d.size(), 3u);
    EXPECT_EQ(d[0], "material 0 (marble): normal texture missing (bumps.png)");
    EXPECT_EQ(d[1], "material 0 (marble): metallic factor 1 -> 0.25");
    EXPECT_EQ(d[2], "material 1 missing");
}
