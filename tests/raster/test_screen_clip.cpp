// Clipping: near-plane crossings draw exactly the pixels whose ray meets
// the visible part of the triangle (w >= near_w), found analytically without
// any clipping; triangles far beyond the guard band cover the right pixels
// once; clipped meshes have no cracks; outcodes reject what is outside.
#include "screen_scenes.h"

#include "../../lib/raster/homogeneous_clip.h"

#include <gtest/gtest.h>

#include <array>

using namespace meshtex;
using namespace screen_test;
using raster::ClipPosition;

namespace {

using Vec4 = std::array<double, 4>;   // x, y, z, w

Vec4 v4(const ClipPosition& p) { return {p.x, p.y, p.z, p.w}; }

// The affine patch P(s, t) = o + s u + t v of clip space that the pixel ray
// through NDC (nx, ny) meets: x - nx w = 0 and y - ny w = 0, two linear
// equations in s and t. A ray meets a flat patch once, so this decides
// coverage without clipping anything.
struct PatchHit {
    bool hit = false;
    double s = 0, t = 0, w = 0;
};

PatchHit intersect(const Vec4& o, const Vec4& u, const Vec4& v, double nx, double ny) {
    auto fx = [&](const Vec4& p) { return p[0] - nx * p[3]; };
    auto fy = [&](const Vec4& p) { return p[1] - ny * p[3]; };
    double a = fx(u), b = fx(v), c = fy(u), d = fy(v), e = -fx(o), g = -fy(o);
    double det = a * d - b * c;
    if (det == 0) return {};
    PatchHit h{true, (e * d - b * g) / det, (a * g - e * c) / det, 0};
    h.w = o[3] + h.s * u[3] + h.t * v[3];
    return h;
}

enum class Domain { Triangle, Square };

struct Patch {
    Vec4 o, u, v;
    Domain domain;
    double near_w;

    // Covered at NDC (nx, ny): inside the domain and in front of the near plane.
    bool covers(double nx, double ny, bool clip_near = true) const {
        PatchHit h = intersect(o, u, v, nx, ny);
        if (!h.hit || (clip_near ? h.w < near_w : h.w <= 0)) return false;
        if (domain == Domain::Triangle) return h.s >= 0 && h.t >= 0 && h.s + h.t <= 1;
        return h.s >= 0 && h.t >= 0 && h.s <= 1 && h.t <= 1;
    }
};

// 1 covered, 0 not, -1 within 0.01 px of the boundary (vertex snapping
// moves edges by up to 1/512 px, so such pixels may go either way).
int expected(const Patch& p, int x, int y, int width, int height) {
    const double d = 0.01;
    bool centre = p.covers(ndc_x(x, width), ndc_y(y, height));
    for (auto [dx, dy] : {std::pair{d, 0.0}, {-d, 0.0}, {0.0, d}, {0.0, -d}})
        if (p.covers(ndc_x(x + dx, width), ndc_y(y + dy, height)) != centre) return -1;
    return centre;
}

Vec4 sub(const Vec4& a, const Vec4& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]}; }

constexpr int kWidth = 160, kHeight = 120;

}  // namespace

// A floor triangle with one corner behind the camera; the near plane cuts
// it inside the viewport.
TEST(ScreenClip, NearPlaneCrossingDrawsExactlyTheAnalyticPixels) {
    Camera camera{1.7, double(kWidth) / kHeight, 0.1, 100};
    const double near_w = 0.3;
    Triangles m;
    m.positions = {camera.clip({-0.6, -0.1, -3}), camera.clip({0.8, -0.1, -2.5}), camera.clip({0.1, -0.1, 1})};
    m.add(0, 1, 2);
    Vec4 a = v4(m.positions[0]), b = v4(m.positions[1]), c = v4(m.positions[2]);
    Patch patch{a, sub(b, a), sub(c, a), Domain::Triangle, near_w};

    raster::Framebuffer fb(kWidth, kHeight, 3);
    raster::DrawOptions options;
    options.near_w = near_w;
    options.depth_test = raster::DepthTest::Off;
    raster::DrawStats stats = raster::draw(fb, m.positions, m.indices, options, [](const raster::Fragment& f, float* c) {
        c[0] += 1;
        c[1] = float(f.b1);
        c[2] = float(f.b2);
    });
    EXPECT_EQ(stats.clipped, 1u);
    size_t covered = 0, ambiguous = 0, cut_by_near = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            int e = expected(patch, x, y, kWidth, kHeight);
            const float* px = &fb.colour.pixels[size_t(y * kWidth + x) * 3];
            cut_by_near += !patch.covers(ndc_x(x, kWidth), ndc_y(y, kHeight)) &&
                           patch.covers(ndc_x(x, kWidth), ndc_y(y, kHeight), false);
            EXPECT_LE(px[0], 1.0f);
            if (e < 0) {
                ++ambiguous;
                continue;
            }
            ASSERT_EQ(int(px[0]), e) << x << "," << y;
            if (!e) continue;
            ++covered;
            // The clipped pieces interpolate the submitted triangle's weights.
            PatchHit h = intersect(patch.o, patch.u, patch.v, ndc_x(x, kWidth), ndc_y(y, kHeight));
            EXPECT_NEAR(px[1], h.s, 2e-6);
            EXPECT_NEAR(px[2], h.t, 2e-6);
        }
    EXPECT_GT(covered, 2000u);
    EXPECT_GT(cut_by_near, 1000u);   // the near plane, not the viewport, bounds much of it
    EXPECT_LT(ambiguous, 40u);
}

// A tessellated floor reaching behind the camera: every shared edge the near
// plane cuts is cut the same way from both sides.
TEST(ScreenClip, ClippedMeshHasNoCracksOrOverlaps) {
    Camera camera{1.7, double(kWidth) / kHeight, 0.1, 100};
    const double near_w = 0.3;
    Vec4 o = v4(camera.clip({-2, -0.1, 2})), ex = v4(camera.clip({2, -0.1, 2})), ez = v4(camera.clip({-2, -0.1, -6}));
    Patch patch{o, sub(ex, o), sub(ez, o), Domain::Square, near_w};
    for (uint32_t seed = 1; seed <= 6; ++seed) {
        Random random(seed);
        const int n = 6 + int(random.below(10));
        Triangles m;
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) {
                double s = double(i) / n, t = double(j) / n;
                if (i > 0 && i < n && j > 0 && j < n) s += random.uniform(-0.14, 0.14) / n, t += random.uniform(-0.14, 0.14) / n;
                m.positions.push_back({o[0] + s * patch.u[0] + t * patch.v[0], o[1] + s * patch.u[1] + t * patch.v[1],
                                       o[2] + s * patch.u[2] + t * patch.v[2], o[3] + s * patch.u[3] + t * patch.v[3]});
            }
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                uint32_t a = uint32_t(j * (n + 1) + i), b = a + 1, c = a + uint32_t(n) + 2, d = a + uint32_t(n) + 1;
                auto add = [&](uint32_t p, uint32_t q, uint32_t r) { random.below(2) ? m.add(p, q, r) : m.add(p, r, q); };
                if (random.below(2)) add(a, b, c), add(a, c, d);
                else add(a, b, d), add(b, c, d);
            }
        raster::DrawOptions options;
        options.near_w = near_w;
        raster::DrawStats stats;
        std::vector<int> counts = coverage_counts(m, kWidth, kHeight, options, &stats);
        EXPECT_GT(stats.clipped, 0u);
        size_t covered = 0;
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                int c = counts[size_t(y * kWidth + x)];
                ASSERT_LE(c, 1) << "seed " << seed << " at " << x << "," << y;
                int e = expected(patch, x, y, kWidth, kHeight);
                if (e >= 0) {
                    ASSERT_EQ(c, e) << "seed " << seed << " at " << x << "," << y;
                }
                covered += c;
            }
        EXPECT_GT(covered, size_t(kWidth * kHeight / 4));
    }
}

// Vertices 10^8 viewports away (far past the 2^20 px guard band): two
// triangles sharing a slanted edge through the viewport split it along that
// line, each pixel once.
TEST(ScreenClip, GiantTrianglesBeyondTheGuardBandSplitTheScreenOnce) {
    const double L = 1e8, angle = 0.3;
    const double dx = std::cos(angle), dy = std::sin(angle), ox = 0.1, oy = -0.05;
    Triangles m;
    m.positions = {{ox - L * dx, oy - L * dy, 0.5, 1}, {ox + L * dx, oy + L * dy, 0.5, 1},
                   {ox - L * dy, oy + L * dx, 0.5, 1}, {ox + L * dy, oy - L * dx, 0.5, 1}};
    m.add(0, 1, 2);   // the two windings
    m.add(0, 1, 3);
    raster::Framebuffer fb(kWidth, kHeight, 2);
    raster::DrawOptions options;
    options.depth_test = raster::DepthTest::Off;
    raster::DrawStats stats = raster::draw(fb, m.positions, m.indices, options, [](const raster::Fragment& f, float* c) {
        c[0] += 1;
        c[1] = float(f.triangle);
    });
    EXPECT_EQ(stats.clipped, 2u);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const float* px = &fb.colour.pixels[size_t(y * kWidth + x) * 2];
            ASSERT_EQ(px[0], 1.0f) << x << "," << y;
            // Which side of the line through o along (dx, dy), in pixels.
            double nx = ndc_x(x, kWidth) - ox, ny = ndc_y(y, kHeight) - oy;
            double side = (dx * ny - dy * nx) * kHeight / 2;
            if (std::abs(side) > 0.01) {
                EXPECT_EQ(px[1], side > 0 ? 0.0f : 1.0f) << x << "," << y;
            }
        }
}

TEST(ScreenClip, OneGiantTriangleCoversTheViewportOnce) {
    Triangles m;
    m.positions = {{-3e9, -1e9, 0, 1}, {3e9, -1e9, 0, 1}, {0, 2e9, 0, 1}};
    m.add(0, 2, 1);
    raster::DrawStats stats;
    CoverageSummary s = summarise(coverage_counts(m, kWidth, kHeight, {}, &stats));
    EXPECT_EQ(s.once, size_t(kWidth * kHeight));
    EXPECT_EQ(stats.clipped, 1u);
}

// Wholly beyond one frustum plane, behind the camera or not finite: rejected
// by outcodes, no pixel drawn. A triangle across the viewport edge but inside
// the guard band is drawn unclipped.
TEST(ScreenClip, OutcodesRejectAndGuardBandAvoidsClipping) {
    Triangles m;
    m.positions = {{1.5, 0, 0, 1},   {3, 1, 0, 1},    {2, -1, 0, 1},     // right of x = w
                   {-1, -1, 0, -1},  {1, -1, 0, -2},  {0, 1, 0, -0.5},   // behind: w < 0
                   {0, 0, 0, 1},     {NAN, 0, 0, 1},  {0.5, 0.5, 0, 1},  // not finite
                   {-0.5, -0.5, 0, 1}, {40, -0.5, 0, 1}, {-0.5, 40, 0, 1}};   // past the right and top edges
    for (uint32_t t = 0; t < 4; ++t) m.add(3 * t, 3 * t + 1, 3 * t + 2);
    raster::DrawStats stats;
    std::vector<int> counts = coverage_counts(m, kWidth, kHeight, {}, &stats);
    EXPECT_EQ(stats.rejected, 3u);
    EXPECT_EQ(stats.clipped, 0u);
    // Only the last triangle draws: NDC x, y >= -0.5 (its hypotenuse is far
    // outside), i.e. columns from W / 4 and rows down to 3 H / 4.
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
            ASSERT_EQ(counts[size_t(y * kWidth + x)], x >= kWidth / 4 && y < kHeight * 3 / 4 ? 1 : 0) << x << "," << y;
}

// The clipper's crack-freedom, bit for bit: an edge clipped as AB in one
// triangle and as BA in its neighbour yields identical new vertices, across
// the near plane and the guard band (Giesen, pipeline part 5). Snapping hides
// last-bit differences almost always, so this checks the clipper directly.
TEST(ScreenClip, SharedEdgesClipToIdenticalBits) {
    Random random(77);
    const raster::detail::Viewport viewport(kWidth, kHeight, 1e-3);
    auto random_point = [&](double w_lo, double w_hi) {
        double w = random.uniform(w_lo, w_hi), reach = random.below(2) ? 3 : 3e5;   // reach: past the guard band
        return ClipPosition{random.uniform(-reach, reach) * w, random.uniform(-reach, reach) * w, random.uniform(), w};
    };
    size_t shared_vertices = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        ClipPosition a = random_point(-2, 0.5), b = random_point(0.01, 3), c = random_point(-1, 3), d = random_point(-1, 3);
        const ClipPosition first[3] = {a, b, c}, second[3] = {b, a, d};
        ClipPosition p[raster::detail::kMaxClipVertices], q[raster::detail::kMaxClipVertices];
        int n = raster::detail::clip_triangle(first, viewport, p), m = raster::detail::clip_triangle(second, viewport, q);
        for (int i = 0; i < n; ++i) {
            // New vertices on segment AB: A + t (B - A) with 0 < t < 1.
            double t = (p[i].w - a.w) / (b.w - a.w);
            if (!(t > 1e-12 && t < 1 - 1e-12)) continue;
            auto off = [&](double pa, double pb, double v) { return std::abs(pa + t * (pb - pa) - v) > 1e-9 * (std::abs(pa) + std::abs(pb)); };
            if (off(a.x, b.x, p[i].x) || off(a.y, b.y, p[i].y) || off(a.z, b.z, p[i].z)) continue;
            bool found = false;
            for (int j = 0; j < m; ++j)
                found = found || (q[j].x == p[i].x && q[j].y == p[i].y && q[j].z == p[i].z && q[j].w == p[i].w);
            EXPECT_TRUE(found) << "trial " << trial << " vertex " << i;
            ++shared_vertices;
        }
    }
    EXPECT_GT(shared_vertices, 1000u);
}
