// build_edge_map: the sides of every face grouped by vertex pair, in the
// order the header promises, the same for any thread count. The mesh spans
// many chunks of the parallel bucket sorts (edge_map.cpp), with boundaries,
// non-manifold edges, quads and sides whose corners name one vertex.
#include <meshtex/edge_map.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>

namespace meshtex {
namespace {

// A 300 x 300 grid of quads split into triangles at random, vertices numbered
// in a shuffled order, with extra faces on existing edges and degenerate
// sides.
Mesh awkward_grid() {
    const int n = 300;
    std::mt19937 random(11);
    std::vector<uint32_t> name((n + 1) * (n + 1));
    for (uint32_t v = 0; v < name.size(); ++v) name[v] = v;
    std::shuffle(name.begin(), name.end(), random);
    Mesh mesh;
    mesh.positions.resize(name.size());
    auto id = [&](int i, int j) { return name[size_t(j) * (n + 1) + i]; };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
            switch (random() % 3) {
                case 0: mesh.add_face({a, b, c, d}); break;
                case 1: mesh.add_face({a, b, c}), mesh.add_face({a, c, d}); break;
                default: mesh.add_face({a, b, d}), mesh.add_face({b, c, d}); break;
            }
        }
    for (int k = 0; k < 500; ++k) mesh.add_face({id(k % n, k / n), id(k % n + 1, k / n), id(k % n, k / n + 1)});
    for (int k = 0; k < 50; ++k) mesh.add_face({id(k, 0), id(k, 0), id(k + 1, 1)});
    return mesh;
}

// The same table sorted by brute force: every side as (v0, v1, face, corner).
std::vector<std::tuple<uint32_t, uint32_t, uint32_t, uint32_t>> reference_sides(const Mesh& mesh) {
    std::vector<std::tuple<uint32_t, uint32_t, uint32_t, uint32_t>> sides;
    for (uint32_t f = 0; f < mesh.face_count(); ++f)
        for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c) {
            const uint32_t a = mesh.face_vertices[c], b = mesh.face_vertices[side_end_corner(mesh, {f, c})];
            if (a != b) sides.push_back({std::min(a, b), std::max(a, b), f, c});
        }
    std::sort(sides.begin(), sides.end());
    return sides;
}

TEST(EdgeMap, MatchesASortOfEverySideForAnyThreadCount) {
    const Mesh mesh = awkward_grid();
    const auto reference = reference_sides(mesh);
    for (int threads : {1, 2, 3}) {
        SCOPED_TRACE(threads);
        set_thread_count(threads);
        const EdgeMap map = build_edge_map(mesh);
        set_thread_count(0);
        ASSERT_EQ(map.sides.size(), reference.size());
        size_t side = 0;
        for (size_t e = 0; e < map.edge_count(); ++e) {
            EXPECT_TRUE(e == 0 || std::pair(map.edges[e - 1].v0, map.edges[e - 1].v1) < std::pair(map.edges[e].v0, map.edges[e].v1));
            ASSERT_EQ(map.side_offsets[e], side);
            for (uint32_t i = map.side_offsets[e]; i < map.side_offsets[e + 1]; ++i, ++side) {
                const auto [v0, v1, face, corner] = reference[side];
                ASSERT_EQ(map.edges[e].v0, v0);
                ASSERT_EQ(map.edges[e].v1, v1);
                ASSERT_EQ(map.sides[i].face, face);
                ASSERT_EQ(map.sides[i].corner, corner);
            }
        }
        EXPECT_EQ(side, reference.size());
        EXPECT_EQ(map.side_offsets.back(), reference.size());
    }
}

TEST(EdgeMap, EmptyAndSingleFace) {
    EXPECT_EQ(build_edge_map(Mesh{}).edge_count(), 0u);
    Mesh one;
    one.positions.resize(3);
    one.add_face({2, 0, 1});
    const EdgeMap map = build_edge_map(one);
    ASSERT_EQ(map.edge_count(), 3u);
    EXPECT_EQ(map.edges[0].v0, 0u);
    EXPECT_EQ(map.edges[0].v1, 1u);
    EXPECT_EQ(map.edges[2].v0, 1u);
    EXPECT_EQ(map.edges[2].v1, 2u);
}

}  // namespace
}  // namespace meshtex
