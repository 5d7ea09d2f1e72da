// Scenes and helpers for the screen-space rasterizer tests, built in code:
// a seeded generator with hand-written distributions (so results do not
// depend on the standard library's), screen-to-clip conversion, jittered
// grids and fans, and draws that count coverage per pixel.
#pragma once

#include <meshtex/raster.h>

#include <cmath>
#include <numbers>
#include <cstdint>
#include <random>
#include <vector>

namespace screen_test {

using meshtex::raster::ClipPosition;

// std::mt19937's output sequence is fixed by the standard; its
// distributions are not, so these are written out.
struct Random {
    std::mt19937 engine;
    explicit Random(uint32_t seed) : engine(seed) {}
    double uniform() { return double(engine()) * (1.0 / 4294967296.0); }   // [0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    uint32_t below(uint32_t n) { return uint32_t(uniform() * n); }
};

// The clip position that lands on screen point (x, y) of a width x height
// viewport (y down), scaled by w as a projection would.
inline ClipPosition at_screen(double x, double y, int width, int height, double w = 1, double z = 0.5) {
    double nx = 2 * x / width - 1, ny = 1 - 2 * y / height;
    return {nx * w, ny * w, z * w, w};
}

// GL's perspective projection of an eye-space point (camera at the origin
// looking down -z, y up): f = 1 / tan(fovy / 2), w = -z.
struct Camera {
    double f = 1.7, aspect = 1, near = 0.1, far = 100;
    ClipPosition clip(meshtex::Vec3 p) const {
        double a = (far + near) / (near - far), b = 2 * far * near / (near - far);
        return {f / aspect * p.x, f * p.y, a * p.z + b, -p.z};
    }
    // The eye-space direction through NDC point (nx, ny), at z = -1.
    meshtex::Vec3 ray(double nx, double ny) const { return {nx * aspect / f, ny / f, -1}; }
};

// NDC of pixel (x, y)'s centre.
inline double ndc_x(double x, int width) { return 2 * (x + 0.5) / width - 1; }
inline double ndc_y(double y, int height) { return 1 - 2 * (y + 0.5) / height; }

struct Triangles {
    std::vector<ClipPosition> positions;
    std::vector<uint32_t> indices;
    void add(uint32_t a, uint32_t b, uint32_t c) { indices.insert(indices.end(), {a, b, c}); }
    size_t count() const { return indices.size() / 3; }
};

// Signed area of triangle t in y-down pixel coordinates, from the clip
// positions (< 0: counter-clockwise in NDC, a front face).
inline double screen_area(const Triangles& m, size_t t, int width, int height) {
    auto screen = [&](uint32_t i) {
        const ClipPosition& p = m.positions[i];
        return std::pair{(p.x / p.w + 1) * width / 2, (1 - p.y / p.w) * height / 2};
    };
    auto [ax, ay] = screen(m.indices[3 * t]);
    auto [bx, by] = screen(m.indices[3 * t + 1]);
    auto [cx, cy] = screen(m.indices[3 * t + 2]);
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

struct GridOptions {
    int cells_x = 8, cells_y = 8;
    double x0 = 0, y0 = 0, x1 = 64, y1 = 64;   // screen rectangle the grid spans
    double jitter = 0;                         // of interior vertices, in cells (< 0.15 cannot fold)
    bool random_diagonals = false;
    bool random_windings = false;
    bool random_w = false;                     // w in [0.1, 4] per vertex (dEQP PROJECTED)
};

// A grid of cells over a screen rectangle, two triangles per cell: every
// interior edge is shared by exactly two triangles.
inline Triangles grid(int width, int height, const GridOptions& o, Random& random) {
    Triangles m;
    const double cw = (o.x1 - o.x0) / o.cells_x, ch = (o.y1 - o.y0) / o.cells_y;
    for (int j = 0; j <= o.cells_y; ++j)
        for (int i = 0; i <= o.cells_x; ++i) {
            double x = o.x0 + i * cw, y = o.y0 + j * ch;
            if (i > 0 && i < o.cells_x && j > 0 && j < o.cells_y && o.jitter > 0) {
                x += random.uniform(-o.jitter, o.jitter) * cw;
                y += random.uniform(-o.jitter, o.jitter) * ch;
            }
            double w = o.random_w ? random.uniform(0.1, 4) : 1;
            m.positions.push_back(at_screen(x, y, width, height, w));
        }
    auto at = [&](int i, int j) { return uint32_t(j * (o.cells_x + 1) + i); };
    auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
        if (o.random_windings && random.below(2)) std::swap(b, c);
        m.add(a, b, c);
    };
    for (int j = 0; j < o.cells_y; ++j)
        for (int i = 0; i < o.cells_x; ++i) {
            uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            if (o.random_diagonals && random.below(2)) {
                add(a, b, d);
                add(b, c, d);
            } else {
                add(a, b, c);
                add(a, c, d);
            }
        }
    return m;
}

// A fan of `spokes` triangles around centre (cx, cy), its rim a polygon of
// radius `radius` turned by `phase` radians.
inline Triangles fan(int width, int height, double cx, double cy, int spokes, double radius, double phase) {
    Triangles m;
    m.positions.push_back(at_screen(cx, cy, width, height));
    for (int k = 0; k < spokes; ++k) {
        double a = phase + 2 * std::numbers::pi * k / spokes;
        m.positions.push_back(at_screen(cx + radius * std::cos(a), cy + radius * std::sin(a), width, height));
    }
    for (int k = 0; k < spokes; ++k) m.add(0, uint32_t(1 + k), uint32_t(1 + (k + 1) % spokes));
    return m;
}

// How many triangles cover each pixel centre (depth test off, additive).
inline std::vector<int> coverage_counts(const Triangles& m, int width, int height,
                                        meshtex::raster::DrawOptions options = {},
                                        meshtex::raster::DrawStats* stats = nullptr) {
    meshtex::raster::Framebuffer fb(width, height, 1);
    options.depth_test = meshtex::raster::DepthTest::Off;
    auto s = meshtex::raster::draw(fb, m.positions, m.indices, options,
                                   [](const meshtex::raster::Fragment&, float* colour) { colour[0] += 1; });
    if (stats) *stats = s;
    std::vector<int> counts(fb.colour.pixels.size());
    for (size_t i = 0; i < counts.size(); ++i) counts[i] = int(fb.colour.pixels[i]);
    return counts;
}

// Pixels covered 0, 1 and more times.
struct CoverageSummary {
    size_t empty = 0, once = 0, more = 0;
};
inline CoverageSummary summarise(const std::vector<int>& counts) {
    CoverageSummary s;
    for (int c : counts) (c == 0 ? s.empty : c == 1 ? s.once : s.more)++;
    return s;
}

}  // namespace screen_test
