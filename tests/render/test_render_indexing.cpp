// The preview renderer reads each attribute through its own indices: a
// polygon mesh with seams (UVs, normals, tangents indexed apart from the
// positions) renders exactly like the same mesh triangulated beforehand with
// one value per corner, where no two corners share a value and no index can
// be confused with another channel's. Both paths (indices shared with the
// positions, indices of their own) are compared pixel for pixel.
#include "fixtures/meshes.h"

#include <meshtex/render.h>
#include <meshtex/texture.h>

#include <gtest/gtest.h>

#include <random>

using namespace meshtex;

namespace {

// Every corner gets its own copy of its value.
void one_value_per_corner(Channel& channel) {
    if (!channel.present()) return;
    std::vector<double> values;
    for (uint32_t i : channel.indices) values.insert(values.end(), channel.value(i), channel.value(i) + channel.dimension);
    channel.values = std::move(values);
    for (size_t c = 0; c < channel.indices.size(); ++c) channel.indices[c] = uint32_t(c);
}

Mesh deindexed_triangles(Mesh m) {
    triangulate(m);
    one_value_per_corner(m.uv);
    one_value_per_corner(m.normal);
    one_value_per_corner(m.tangent);
    return m;
}

// The seamed cube with a tangent per face whose sign alternates, so a wrong
// tangent or sign index shows in the normal-mapped image.
Mesh cube_with_tangents() {
    Mesh m = meshtex::testing::seamed_quad_cube();
    const double tangents[6][4] = {{1, 0, 0, 1}, {1, 0, 0, -1}, {1, 0, 0, 1}, {0, 1, 0, -1}, {-1, 0, 0, 1}, {0, -1, 0, -1}};
    for (int f = 0; f < 6; ++f) {
        m.tangent.values.insert(m.tangent.values.end(), tangents[f], tangents[f] + 4);
        for (int k = 0; k < 4; ++k) m.tangent.indices.push_back(uint32_t(f));
    }
    return m;
}

Image random_texture(int size, uint32_t seed) {
    std::mt19937 engine(seed);
    Image t(size, size, 3);
    for (float& v : t.pixels) v = float(engine() % 256) / 255.0f;
    return t;
}

render::RenderOptions cube_view(const texture::MipMap& albedo) {
    render::RenderOptions o;
    o.width = 96, o.height = 80;
    o.framing.azimuth = 35, o.framing.elevation = 25;
    o.albedo = &albedo;
    return o;
}

void expect_same_image(const Image& expected, const Image& actual) {
    ASSERT_EQ(expected.pixels.size(), actual.pixels.size());
    size_t differing = 0;
    for (size_t i = 0; i < expected.pixels.size(); ++i) differing += expected.pixels[i] != actual.pixels[i];
    EXPECT_EQ(differing, 0u);
}

const texture::MipMap& albedo() {
    static const texture::MipMap map = texture::build_mipmap(random_texture(64, 3), {.srgb = true});
    return map;
}

}  // namespace

TEST(RenderIndexing, SeamedPolygonsRenderLikeDeindexedTriangles) {
    const Mesh cube = meshtex::testing::seamed_quad_cube();
    const render::RenderOptions o = cube_view(albedo());
    const render::RenderResult polygons = render::render(cube, o);
    const render::RenderResult triangles = render::render(deindexed_triangles(cube), o);
    EXPECT_EQ(polygons.triangles, 12u);
    expect_same_image(triangles.image, polygons.image);
    // The picture is not flat: a wrong UV or normal index would change it.
    EXPECT_GT(polygons.stats.fragments, 1000u);
}

TEST(RenderIndexing, SmoothNormalsOfPolygonsMatchThoseOfTheirFans) {
    Mesh cube = meshtex::testing::seamed_quad_cube();
    cube.normal = Channel{3, {}, {}};   // smooth normals, indexed like the positions
    render::RenderOptions o = cube_view(albedo());
    const render::RenderResult polygons = render::render(cube, o);
    const render::RenderResult triangles = render::render(deindexed_triangles(cube), o);
    expect_same_image(triangles.image, polygons.image);
}

TEST(RenderIndexing, TangentsAndTheirSignsFollowTheirOwnIndices) {
    const Mesh cube = cube_with_tangents();
    const texture::MipMap normal_map = texture::build_mipmap(random_texture(32, 5));
    render::RenderOptions o = cube_view(albedo());
    o.normal_map = &normal_map;
    const render::RenderResult polygons = render::render(cube, o);
    const render::RenderResult triangles = render::render(deindexed_triangles(cube), o);
    expect_same_image(triangles.image, polygons.image);
}
