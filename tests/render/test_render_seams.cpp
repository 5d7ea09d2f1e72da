// The UV seam overlay on a cube whose faces share UVs along some edges and
// not others: magenta on exactly the seam edges' pixels.
#include "fixtures/meshes.h"
#include "render_scenes.h"

#include <meshtex/render.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

using namespace meshtex;
using namespace render_test;

namespace {

struct Edge {
    uint32_t a, b;
    bool seam;
    std::vector<size_t> faces;
};

// The cube's edges, each a seam unless its two faces give both ends the
// same UV indices: pairs of faces compared directly.
std::vector<Edge> classify_edges(const Mesh& m) {
    std::vector<Edge> edges;
    for (size_t f = 0; f < m.face_count(); ++f)
        for (uint32_t k = 0; k < m.face_size(f); ++k) {
            const uint32_t ca = m.face_begin(f) + k, cb = m.face_begin(f) + (k + 1) % m.face_size(f);
            const uint32_t a = m.face_vertices[ca], b = m.face_vertices[cb];
            auto same = [&](const Edge& e) { return std::minmax(a, b) == std::minmax(e.a, e.b); };
            auto it = std::find_if(edges.begin(), edges.end(), same);
            if (it == edges.end()) {
                edges.push_back({a, b, true, {f}});
                continue;
            }
            it->faces.push_back(f);
            // The other face's UV index at each end of this edge.
            const size_t g = it->faces[0];
            auto uv_at = [&](size_t face, uint32_t vertex) {
                for (uint32_t c = m.face_begin(face); c < m.face_begin(face) + m.face_size(face); ++c)
                    if (m.face_vertices[c] == vertex) return m.uv.indices[c];
                return UINT32_MAX;
            };
            it->seam = uv_at(g, a) != m.uv.indices[ca] || uv_at(g, b) != m.uv.indices[cb];
        }
    return edges;
}

// Distance from point p to segment [a, b] in the image plane, and whether
// p's projection falls at least `inset` from both ends.
double segment_distance(Vec2 p, Vec2 a, Vec2 b, double inset, bool& inside) {
    const Vec2 d = b - a;
    const double len = std::hypot(d.x, d.y), t = ((p.x - a.x) * d.x + (p.y - a.y) * d.y) / (len * len);
    inside = t * len > inset && (1 - t) * len > inset;
    const Vec2 q = a + d * std::clamp(t, 0.0, 1.0);
    return std::hypot(p.x - q.x, p.y - q.y);
}

double magenta(const Image& image, int x, int y) {
    return std::min(image.at(x, y, 0), image.at(x, y, 2)) - image.at(x, y, 1);
}

TEST(RenderSeams, SeamColourLiesOnExactlyTheSeamEdges) {
    const Mesh cube = meshtex::testing::seamed_quad_cube();
    const std::vector<Edge> edges = classify_edges(cube);
    ASSERT_EQ(edges.size(), 12u);
    render::RenderOptions o;
    o.width = o.height = 160;
    o.specular = 0;
    o.show_seams = true;
    // Tight framing puts a corner 10 pixels from the border, where a face
    // seen nearly edge-on covers pixels within 0.4 of a seam that its
    // neighbour draws; a little margin keeps this test about seams.
    o.framing.distance = 1.25;
    const render::RenderResult r = render::render(cube, o);
    const render::Camera& cam = r.camera;
    auto screen = [&](Vec3 p) {
        const raster::ClipPosition c = cam.clip(p);
        return Vec2{(c.x / c.w + 1) * 0.5 * o.width, (1 - c.y / c.w) * 0.5 * o.height};
    };
    // An edge shows when one of its faces faces the eye (a convex solid).
    auto visible = [&](const Edge& e) {
        for (size_t f : e.faces) {
            const double* n = cube.normal.value(cube.normal.indices[cube.face_begin(f)]);
            if (dot(Vec3{n[0], n[1], n[2]}, cam.eye - cube.positions[e.a]) > 0) return true;
        }
        return false;
    };
    int seams = 0, interiors = 0, on_seam = 0, on_interior = 0, wrong = 0;
    for (const Edge& e : edges) (e.seam ? seams : interiors) += visible(e);
    ASSERT_GE(seams, 3);
    ASSERT_GE(interiors, 2);
    const Vec3 bg = o.background;
    for (int y = 0; y < o.height; ++y)
        for (int x = 0; x < o.width; ++x) {
            const Vec2 p{x + 0.5, y + 0.5};
            if (std::abs(r.image.at(x, y, 1) - bg.y) < 1e-6 && std::abs(r.image.at(x, y, 0) - bg.x) < 1e-6) continue;
            double seam_distance = HUGE_VAL, interior_distance = HUGE_VAL;
            bool seam_inside = false, interior_inside = false;
            for (const Edge& e : edges) {
                if (!visible(e)) continue;
                bool inside = false;
                const double d = segment_distance(p, screen(cube.positions[e.a]), screen(cube.positions[e.b]), 3, inside);
                if (e.seam && d < seam_distance) seam_distance = d, seam_inside = inside;
                if (!e.seam && d < interior_distance) interior_distance = d, interior_inside = inside;
            }
            if (seam_distance < 0.4 && seam_inside) {
                ++on_seam;
                wrong += magenta(r.image, x, y) < 0.5;
            } else if (interior_distance < 0.5 && interior_inside && seam_distance > 1.5) {
                ++on_interior;
                wrong += magenta(r.image, x, y) > 1e-6;
            } else if (seam_distance > 1.5) {
                wrong += magenta(r.image, x, y) > 1e-6;   // faces away from any seam
            }
        }
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(on_seam, 60);
    EXPECT_GT(on_interior, 20);
}

TEST(RenderSeams, BoundaryEdgesAreSeamsAndSharedUvsAreNot) {
    // Two quads side by side facing the camera, sharing the edge x = 0 and
    // its UVs: the outline is a seam, the middle is not; split the middle's
    // UVs and it is.
    Mesh m;
    m.positions = {{-2, -1, 0}, {0, -1, 0}, {0, 1, 0}, {-2, 1, 0}, {2, -1, 0}, {2, 1, 0}};
    m.add_face({0, 1, 2, 3});
    m.add_face({1, 4, 5, 2});
    m.uv.values = {0, 0, 0.5, 0, 0.5, 1, 0, 1, 1, 0, 1, 1, 0.5, 0, 0.5, 1};
    m.uv.indices = {0, 1, 2, 3, 1, 4, 5, 2};
    render::RenderOptions o;
    o.width = o.height = 64;   // 16 px per unit: x = 0 is pixel column boundary 32
    o.camera = front_camera(2);
    o.specular = 0;
    o.show_seams = true;
    const render::RenderResult shared = render::render(m, o);
    EXPECT_LT(magenta(shared.image, 32, 32), 1e-6);
    EXPECT_GT(magenta(shared.image, 32, 16), 0.4);   // the top edge y = 1, half a pixel above row 16's centre
    EXPECT_GT(magenta(shared.image, 0, 32), 0.4);        // the left edge x = -2 at column 0
    // Split at either end alone, or at both: a seam.
    for (std::vector<uint32_t> indices : {std::vector<uint32_t>{0, 1, 2, 3, 6, 4, 5, 2}, {0, 1, 2, 3, 1, 4, 5, 7},
                                          {0, 1, 2, 3, 6, 4, 5, 7}}) {
        m.uv.indices = indices;
        const render::RenderResult split = render::render(m, o);
        EXPECT_GT(magenta(split.image, 32, 32), 0.4) << indices[4] << indices[7];
        EXPECT_GT(magenta(split.image, 31, 32), 0.4) << indices[4] << indices[7];
    }
    o.show_seams = false;
    EXPECT_LT(magenta(render::render(m, o).image, 32, 32), 1e-6);
}

TEST(RenderSeams, SeamsNeedUvs) {
    Mesh m = quad(-1, -1, 1, 1);
    m.uv.indices.clear();
    render::RenderOptions o;
    o.show_seams = true;
    EXPECT_THROW(render::render(m, o), Error);
}

}  // namespace
