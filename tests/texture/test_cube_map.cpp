// Cube maps: face selection and (s, t) against the ARB_texture_cube_map
// table re-derived here, literal values per face, Vulkan's tie rule on
// edges and corners, a labelled cube read back texel by texel, cross
// layouts (solid faces, continuity across every edge the cross unfolds),
// footprints carried onto the face, and input errors.
#include <meshtex/texture.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace meshtex;
using texture::CubeCoordinates;
using texture::CubeFace;
using texture::MipFilter;
using texture::SampleOptions;

namespace {

// The table of ARB_texture_cube_map, row by row, with Vulkan's tie rule
// (z wins over y and x, y over x), written independently of the library.
CubeCoordinates reference_face(Vec3 r) {
    double ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
    double sc, tc, ma;
    CubeFace face;
    if (az >= ax && az >= ay) {
        ma = az;
        tc = -r.y;
        if (r.z > 0) face = CubeFace::PositiveZ, sc = r.x;
        else face = CubeFace::NegativeZ, sc = -r.x;
    } else if (ay >= ax) {
        ma = ay;
        sc = r.x;
        if (r.y > 0) face = CubeFace::PositiveY, tc = r.z;
        else face = CubeFace::NegativeY, tc = -r.z;
    } else {
        ma = ax;
        tc = -r.y;
        if (r.x > 0) face = CubeFace::PositiveX, sc = -r.z;
        else face = CubeFace::NegativeX, sc = r.z;
    }
    return {face, (sc / ma + 1) / 2, (tc / ma + 1) / 2};
}

// The inverse: the direction through (s, t) on `face`, per the same table.
Vec3 direction_on_face(CubeFace face, double s, double t) {
    double sc = 2 * s - 1, tc = 2 * t - 1;
    switch (face) {
        case CubeFace::PositiveX: return {1, -tc, -sc};
        case CubeFace::NegativeX: return {-1, -tc, sc};
        case CubeFace::PositiveY: return {sc, 1, tc};
        case CubeFace::NegativeY: return {sc, -1, -tc};
        case CubeFace::PositiveZ: return {sc, -tc, 1};
        case CubeFace::NegativeZ: return {-sc, -tc, -1};
    }
    return {};
}

double lcg(unsigned& state) {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) / double(1 << 24);
}

SampleOptions bilinear() {
    SampleOptions o;
    o.filter = MipFilter::Bilinear;
    return o;
}

void expect_coordinates(Vec3 r, CubeFace face, double s, double t) {
    CubeCoordinates c = texture::cube_face_coordinates(r);
    EXPECT_EQ(int(c.face), int(face)) << r.x << "," << r.y << "," << r.z;
    EXPECT_NEAR(c.s, s, 1e-12) << r.x << "," << r.y << "," << r.z;
    EXPECT_NEAR(c.t, t, 1e-12) << r.x << "," << r.y << "," << r.z;
}

}  // namespace

TEST(TextureCubeMap, AxesHitTheCentresOfTheirFaces) {
    expect_coordinates({1, 0, 0}, CubeFace::PositiveX, 0.5, 0.5);
    expect_coordinates({-2, 0, 0}, CubeFace::NegativeX, 0.5, 0.5);
    expect_coordinates({0, 3, 0}, CubeFace::PositiveY, 0.5, 0.5);
    expect_coordinates({0, -1, 0}, CubeFace::NegativeY, 0.5, 0.5);
    expect_coordinates({0, 0, 0.5}, CubeFace::PositiveZ, 0.5, 0.5);
    expect_coordinates({0, 0, -1}, CubeFace::NegativeZ, 0.5, 0.5);
}

TEST(TextureCubeMap, FaceOrientationFollowsTheTable) {
    // One direction per face off its centre by (0.5, 0.25) of the major axis,
    // worked out by hand from the table: s = (sc / |ma| + 1) / 2 etc.
    expect_coordinates({1, 0.5, 0.25}, CubeFace::PositiveX, 0.375, 0.25);    // sc = -z, tc = -y
    expect_coordinates({-1, 0.5, 0.25}, CubeFace::NegativeX, 0.625, 0.25);   // sc = +z, tc = -y
    expect_coordinates({0.5, 1, 0.25}, CubeFace::PositiveY, 0.75, 0.625);    // sc = +x, tc = +z
    expect_coordinates({0.5, -1, 0.25}, CubeFace::NegativeY, 0.75, 0.375);   // sc = +x, tc = -z
    expect_coordinates({0.5, 0.25, 1}, CubeFace::PositiveZ, 0.75, 0.375);    // sc = +x, tc = -y
    expect_coordinates({0.5, 0.25, -1}, CubeFace::NegativeZ, 0.25, 0.375);   // sc = -x, tc = -y
}

TEST(TextureCubeMap, ManyDirectionsMatchTheTable) {
    unsigned seed = 1;
    for (int n = 0; n < 20000; ++n) {
        Vec3 r{2 * lcg(seed) - 1, 2 * lcg(seed) - 1, 2 * lcg(seed) - 1};
        if (r.x == 0 && r.y == 0 && r.z == 0) continue;
        CubeCoordinates expected = reference_face(r), got = texture::cube_face_coordinates(r);
        ASSERT_EQ(int(got.face), int(expected.face)) << r.x << "," << r.y << "," << r.z;
        ASSERT_NEAR(got.s, expected.s, 1e-12);
        ASSERT_NEAR(got.t, expected.t, 1e-12);
        ASSERT_GE(got.s, 0);
        ASSERT_LE(got.s, 1);
        ASSERT_GE(got.t, 0);
        ASSERT_LE(got.t, 1);
    }
}

TEST(TextureCubeMap, EdgeAndCornerTiesPreferZThenY) {
    // The 12 edges: |z| ties go to z, |x| = |y| ties to y.
    expect_coordinates({1, 1, 0}, CubeFace::PositiveY, 1, 0.5);
    expect_coordinates({-1, 1, 0}, CubeFace::PositiveY, 0, 0.5);
    expect_coordinates({1, -1, 0}, CubeFace::NegativeY, 1, 0.5);
    expect_coordinates({-1, -1, 0}, CubeFace::NegativeY, 0, 0.5);
    expect_coordinates({1, 0, 1}, CubeFace::PositiveZ, 1, 0.5);
    expect_coordinates({-1, 0, 1}, CubeFace::PositiveZ, 0, 0.5);
    expect_coordinates({1, 0, -1}, CubeFace::NegativeZ, 0, 0.5);
    expect_coordinates({-1, 0, -1}, CubeFace::NegativeZ, 1, 0.5);
    expect_coordinates({0, 1, 1}, CubeFace::PositiveZ, 0.5, 0);
    expect_coordinates({0, -1, 1}, CubeFace::PositiveZ, 0.5, 1);
    expect_coordinates({0, 1, -1}, CubeFace::NegativeZ, 0.5, 0);
    expect_coordinates({0, -1, -1}, CubeFace::NegativeZ, 0.5, 1);
    // The 8 corners all go to a z face.
    for (int corner = 0; corner < 8; ++corner) {
        Vec3 r{corner & 1 ? -2.0 : 2.0, corner & 2 ? -2.0 : 2.0, corner & 4 ? -2.0 : 2.0};
        CubeCoordinates c = texture::cube_face_coordinates(r);
        EXPECT_EQ(int(c.face), int(r.z > 0 ? CubeFace::PositiveZ : CubeFace::NegativeZ)) << corner;
        EXPECT_EQ(int(c.face), int(reference_face(r).face));
        EXPECT_TRUE(c.s == 0 || c.s == 1) << corner;
        EXPECT_TRUE(c.t == 0 || c.t == 1) << corner;
    }
}

TEST(TextureCubeMap, LabelledCubeReadsBackEveryTexel) {
    const int n = 4;
    std::array<Image, 6> faces;
    for (int f = 0; f < 6; ++f) {
        faces[f] = Image(n, n, 1);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) faces[f].at(i, j, 0) = float(100 * f + 10 * j + i);
    }
    texture::CubeMap map = texture::build_cube_map(faces);
    for (int f = 0; f < 6; ++f)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                Vec3 r = direction_on_face(CubeFace(f), (i + 0.5) / n, (j + 0.5) / n);
                float out;
                texture::sample_cube(map, r, {}, {}, bilinear(), &out);
                EXPECT_EQ(out, 100 * f + 10 * j + i) << "face " << f << " texel " << i << "," << j;
            }
}

namespace {

struct CrossCell {
    CubeFace face;
    int column, row;
};

// Faces of side n placed per the documented cross layouts, each filled
// with a solid colour (face + 1) / 8 * (1, 2, 3).
Image solid_cross(int n, bool horizontal) {
    std::vector<CrossCell> cells = {{CubeFace::PositiveY, 1, 0}, {CubeFace::NegativeX, 0, 1},
                                    {CubeFace::PositiveZ, 1, 1}, {CubeFace::PositiveX, 2, 1},
                                    {CubeFace::NegativeY, 1, 2}};
    cells.push_back(horizontal ? CrossCell{CubeFace::NegativeZ, 3, 1} : CrossCell{CubeFace::NegativeZ, 1, 3});
    Image cross(horizontal ? 4 * n : 3 * n, horizontal ? 3 * n : 4 * n, 3);
    for (const CrossCell& cell : cells)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                for (int c = 0; c < 3; ++c)
                    cross.at(cell.column * n + i, cell.row * n + j, c) = float((int(cell.face) + 1) / 8.0 * (c + 1));
    return cross;
}

// A cross whose texels hold their own centre in cross pixels: channel 0 the
// column, channel 1 the row.
Image position_cross(int n, bool horizontal) {
    Image cross(horizontal ? 4 * n : 3 * n, horizontal ? 3 * n : 4 * n, 2);
    for (int y = 0; y < cross.height; ++y)
        for (int x = 0; x < cross.width; ++x) cross.at(x, y, 0) = x + 0.5f, cross.at(x, y, 1) = y + 0.5f;
    return cross;
}

}  // namespace

TEST(TextureCubeMap, CrossLayoutsPutEachFaceOnItsAxis) {
    Vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (bool horizontal : {true, false}) {
        std::array<Image, 6> faces = texture::split_cube_cross(solid_cross(8, horizontal));
        texture::CubeEnvironment env(texture::build_cube_map(faces));
        for (int f = 0; f < 6; ++f) {
            Vec3 c = env.radiance(axes[f]);
            double expected = (f + 1) / 8.0;
            EXPECT_NEAR(c.x, expected, 1e-6) << "face " << f << (horizontal ? " horizontal" : " vertical");
            EXPECT_NEAR(c.y, 2 * expected, 1e-6);
            EXPECT_NEAR(c.z, 3 * expected, 1e-6);
        }
    }
}

TEST(TextureCubeMap, CrossLayoutsAreContinuousAcrossTheirUnfoldedEdges) {
    // Directions a hair to either side of a cube edge that the cross shows as
    // a shared border must read cross positions one texel apart across the
    // border and equal along it. A face put in flipped or turned would jump
    // by up to a face width.
    const int n = 16;
    const double e = 1e-9;
    struct Edge {
        const char* name;
        Vec3 (*a)(double, double);   // on the first face, given a position along the edge
        Vec3 (*b)(double, double);
    };
    std::vector<Edge> common = {
        {"+Z|+X", [](double p, double e) { return Vec3{1 - e, p, 1}; }, [](double p, double e) { return Vec3{1, p, 1 - e}; }},
        {"-X|+Z", [](double p, double e) { return Vec3{-1, p, 1 - e}; }, [](double p, double e) { return Vec3{-1 + e, p, 1}; }},
        {"+Y/+Z", [](double p, double e) { return Vec3{p, 1, 1 - e}; }, [](double p, double e) { return Vec3{p, 1 - e, 1}; }},
        {"+Z/-Y", [](double p, double e) { return Vec3{p, -1 + e, 1}; }, [](double p, double e) { return Vec3{p, -1, 1 - e}; }},
    };
    std::vector<Edge> horizontal_only = {
        {"+X|-Z", [](double p, double e) { return Vec3{1, p, -1 + e}; }, [](double p, double e) { return Vec3{1 - e, p, -1}; }},
    };
    std::vector<Edge> vertical_only = {
        {"-Y/-Z", [](double p, double e) { return Vec3{p, -1, -1 + e}; }, [](double p, double e) { return Vec3{p, -1 + e, -1}; }},
    };
    for (bool horizontal : {true, false}) {
        texture::CubeMap map = texture::build_cube_map(texture::split_cube_cross(position_cross(n, horizontal)));
        std::vector<Edge> edges = common;
        for (const Edge& edge : horizontal ? horizontal_only : vertical_only) edges.push_back(edge);
        for (const Edge& edge : edges)
            for (double p = -0.9; p <= 0.9; p += 0.15) {
                float a[2], b[2];
                texture::sample_cube(map, edge.a(p, e), {}, {}, bilinear(), a);
                texture::sample_cube(map, edge.b(p, e), {}, {}, bilinear(), b);
                // Faces clamp at their edges: each side reads its border texels'
                // centres, half a texel from the border.
                double dx = std::abs(a[0] - b[0]), dy = std::abs(a[1] - b[1]);
                EXPECT_NEAR(std::max(dx, dy), 1, 1e-4) << edge.name << (horizontal ? " horizontal" : " vertical") << " " << p;
                EXPECT_NEAR(std::min(dx, dy), 0, 1e-4) << edge.name << (horizontal ? " horizontal" : " vertical") << " " << p;
            }
    }
}

TEST(TextureCubeMap, FootprintsAreCarriedOntoTheFace) {
    // +Z face of 64 texels with a checker of 4-texel squares: level 2 is a
    // one-texel checker of 0 and 1, level 3 is 0.5. At the face centre
    // ds/dx = dx / 2, so a direction step of 8 / 64 is a 4-texel footprint.
    std::array<Image, 6> faces;
    for (Image& face : faces) face = Image(64, 64, 1);
    for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i) faces[int(CubeFace::PositiveZ)].at(i, j, 0) = float((i / 4 + j / 4) % 2);
    texture::CubeMap map = texture::build_cube_map(faces);
    SampleOptions o;   // trilinear
    // Level-2 texel (9, 8) is white; its centre is level-0 position (38, 34),
    // inside the 4-texel square (9, 8). The direction has ma = 1 and the
    // steps leave z alone, so ds = dx / 2 exactly there too.
    Vec3 r = direction_on_face(CubeFace::PositiveZ, 9.5 / 16, 8.5 / 16);
    float out;
    texture::sample_cube(map, r, {8.0 / 64, 0, 0}, {0, 8.0 / 64, 0}, o, &out);
    EXPECT_NEAR(out, 1, 1e-5);     // lambda 2
    texture::sample_cube(map, r, {16.0 / 64, 0, 0}, {0, 16.0 / 64, 0}, o, &out);
    EXPECT_NEAR(out, 0.5, 1e-5);   // lambda 3
    texture::sample_cube(map, r, {0, 11.3 / 64, 0}, {0, 0, 0}, o, &out);
    EXPECT_NEAR(out, 1 - 0.5 * (std::log2(11.3 / 2) - 2), 1e-4);   // lambda log2(5.65): 2 + blend
    texture::sample_cube(map, r, {}, {}, o, &out);
    EXPECT_EQ(out, 1);             // level 0
}

TEST(TextureCubeMap, BadInputsAreErrors) {
    EXPECT_THROW(texture::split_cube_cross(Image(10, 6, 3)), Error);
    EXPECT_THROW(texture::split_cube_cross(Image(8, 8, 3)), Error);
    std::array<Image, 6> faces;
    for (Image& face : faces) face = Image(4, 4, 3);
    faces[3] = Image(4, 2, 3);
    EXPECT_THROW(texture::build_cube_map(faces), Error);
    faces[3] = Image(4, 4, 1);
    EXPECT_THROW(texture::build_cube_map(faces), Error);
}
