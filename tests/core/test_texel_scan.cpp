// The texel scanner against brute force: every texel centre classified by a
// direct orientation test on random triangles (both rules), each centre of
// a tiling owned exactly once under the top-left rule and at most once
// strictly inside, the span contract, wrapping, and non-finite, huge and
// degenerate triangles.
#include <meshtex/texel_scan.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>

namespace meshtex {
namespace {

using Triangle = std::array<Vec2, 3>;

// Every span, checked against the contract as it arrives.
struct Counts {
    TexelScan scan;
    std::vector<int> count = std::vector<int>(size_t(scan.width) * size_t(scan.height), 0);
    int last_row = -1, spans = 0;
    bool rows_increase = true, in_grid = true;

    void cover_span(int row, int column, int64_t length) {
        ++spans;
        rows_increase = rows_increase && row > last_row;
        last_row = row;
        in_grid = in_grid && row >= 0 && row < scan.height && column >= 0 && column < scan.width && length >= 1 &&
                  (scan.wrap == TexelWrap::Repeat || column + length <= scan.width);
        for (int64_t k = 0; k < length; ++k) ++count[size_t(row) * scan.width + size_t((column + k) % scan.width)];
    }
    int at(int i, int j) const { return count[size_t(j) * scan.width + size_t(i)]; }
};

TexelScanResult scan(const Triangle& t, Counts& counts) {
    return scan_texel_centres(t.data(), counts.scan, counts);
}

// --- Brute force, written from the definitions, not from the scanner -----

int sign(int64_t v) { return (v > 0) - (v < 0); }

// cross(b - a, c - a), exact for the small integers used here.
int64_t orient(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t cx, int64_t cy) {
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

// Top-left: vertices snapped to 1/256 texel; a centre is inside when it is
// on the triangle's side of every edge, or on an edge that is a top edge
// (horizontal, the triangle at larger y) or a left edge (the triangle at
// larger x: a step to +x from the edge goes inwards).
bool top_left_inside(const Triangle& t, int i, int j) {
    int64_t x[3], y[3];
    for (int k = 0; k < 3; ++k) x[k] = std::llround(t[k].x * 256), y[k] = std::llround(t[k].y * 256);
    const int64_t cx = 256 * int64_t(i) + 128, cy = 256 * int64_t(j) + 128;
    const int s = sign(orient(x[0], y[0], x[1], y[1], x[2], y[2]));
    if (s == 0) return false;
    for (int k = 0; k < 3; ++k) {
        const int a = k, b = (k + 1) % 3, c = (k + 2) % 3;
        const int side = s * sign(orient(x[a], y[a], x[b], y[b], cx, cy));
        if (side > 0) continue;
        if (side < 0) return false;
        const int64_t dy = y[b] - y[a];
        const bool top = dy == 0 && y[c] > y[a];
        const bool left = dy != 0 && sign(-dy) == s;   // d/dx of orient(a, b, p) is -dy
        if (!top && !left) return false;
    }
    return true;
}

// Strictly inside, exactly: the points are multiples of 2^-20.
bool strictly_inside(const Triangle& t, double cx, double cy) {
    auto fixed = [](double v) { return int64_t(std::ldexp(v, 20)); };
    int64_t x[3], y[3];
    for (int k = 0; k < 3; ++k) x[k] = fixed(t[k].x), y[k] = fixed(t[k].y);
    const int64_t px = fixed(cx), py = fixed(cy);
    const int s = sign(orient(x[0], y[0], x[1], y[1], x[2], y[2]));
    if (s == 0) return false;
    for (int k = 0; k < 3; ++k)
        if (s * sign(orient(x[k], y[k], x[(k + 1) % 3], y[(k + 1) % 3], px, py)) <= 0) return false;
    return true;
}

// Random vertices around a 40 x 40 grid: arbitrary, on texel centres and
// edges (kind 1: ties everywhere), or on the 1/256 snapping grid (kind 2),
// and always multiples of 2^-20, so that brute force can be exact (and, for
// such small coordinates, so is the scanner's double arithmetic).
Vec2 quantized(Vec2 p, int kind) {
    if (kind == 1) p = {std::round(2 * p.x) / 2, std::round(2 * p.y) / 2};
    if (kind == 2) p = {std::round(256 * p.x) / 256, std::round(256 * p.y) / 256};
    return {std::round(std::ldexp(p.x, 20)) / 0x1p20, std::round(std::ldexp(p.y, 20)) / 0x1p20};
}

Triangle random_triangle(std::mt19937& rng, int kind, double size) {
    std::uniform_real_distribution<double> coordinate(-6, 46), offset(-size, size);
    const Vec2 a{coordinate(rng), coordinate(rng)};
    Triangle t;
    t[0] = quantized(a, kind);
    for (int k = 1; k < 3; ++k)
        t[k] = quantized({std::clamp(a.x + offset(rng), -6.0, 46.0), std::clamp(a.y + offset(rng), -6.0, 46.0)}, kind);
    return t;
}

// --- Random triangles against brute force --------------------------------

TEST(TexelScan, BothRulesMatchBruteForceOnRandomTriangles) {
    std::mt19937 rng(22);
    for (EdgeRule rule : {EdgeRule::TopLeft, EdgeRule::StrictInside})
        for (int kind = 0; kind < 3; ++kind)
            for (double size : {0.7, 4.0, 30.0})
                for (int n = 0; n < 150; ++n) {
                    const Triangle t = random_triangle(rng, kind, size);
                    Counts counts{{40, 40, rule, TexelWrap::Clip}};
                    const TexelScanResult result = scan(t, counts);
                    EXPECT_TRUE(counts.rows_increase && counts.in_grid);
                    int mismatches = 0, inside = 0;
                    for (int j = 0; j < 40; ++j)
                        for (int i = 0; i < 40; ++i) {
                            const bool expected = rule == EdgeRule::TopLeft ? top_left_inside(t, i, j)
                                                                            : strictly_inside(t, i + 0.5, j + 0.5);
                            mismatches += counts.at(i, j) != int(expected);
                            inside += expected;
                        }
                    ASSERT_EQ(mismatches, 0) << int(rule) << " kind " << kind << " triangle " << t[0].x << ","
                                             << t[0].y << " " << t[1].x << "," << t[1].y << " " << t[2].x << ","
                                             << t[2].y;
                    if (result != TexelScanResult::Scanned) {
                        EXPECT_EQ(inside, 0);
                    }
                }
}

// --- Watertightness ------------------------------------------------------

// An n x n grid of cells over [0, size]^2, each split into two triangles,
// interior vertices jittered (then put on the 1/2 lattice when `lattice`,
// so that edges run through texel centres), every other cell mirrored.
std::vector<Triangle> tiling(int n, double size, double jitter, bool lattice, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> offset(-jitter, jitter);
    std::vector<Vec2> points;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            Vec2 p{size * i / n, size * j / n};
            if (i > 0 && i < n && j > 0 && j < n) p = p + Vec2{offset(rng), offset(rng)};
            if (lattice) p = {std::round(2 * p.x) / 2, std::round(2 * p.y) / 2};
            points.push_back(p);
        }
    auto at = [&](int i, int j) { return points[size_t(j * (n + 1) + i)]; };
    std::vector<Triangle> triangles;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const Vec2 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            if ((i + j) % 2) {
                triangles.push_back({a, c, b}), triangles.push_back({a, d, c});
            } else {
                triangles.push_back({a, b, d}), triangles.push_back({b, c, d});
            }
        }
    return triangles;
}

TEST(TexelScan, TopLeftOwnsEveryCentreOfATilingExactlyOnce) {
    for (bool lattice : {false, true})
        for (unsigned seed : {1u, 2u, 3u}) {
            Counts counts{{48, 48, EdgeRule::TopLeft, TexelWrap::Clip}};
            for (const Triangle& t : tiling(8, 48, 1.5, lattice, seed)) scan(t, counts);
            for (int c : counts.count) ASSERT_EQ(c, 1) << lattice << " " << seed;
        }
}

// Whether (x, y) is inside the star polygon `rim` around `hub` (not on its
// border), exactly: all points here are multiples of 1/2.
bool inside_rim(Vec2 hub, const Vec2 (&rim)[8], double x, double y) {
    auto i2 = [](double v) { return int64_t(2 * v); };
    for (int k = 0; k < 8; ++k) {
        const Vec2 a = rim[k], b = rim[(k + 1) % 8];
        const int s = sign(orient(i2(hub.x), i2(hub.y), i2(a.x), i2(a.y), i2(b.x), i2(b.y)));
        const int d0 = s * sign(orient(i2(hub.x), i2(hub.y), i2(a.x), i2(a.y), i2(x), i2(y)));
        const int d1 = s * sign(orient(i2(a.x), i2(a.y), i2(b.x), i2(b.y), i2(x), i2(y)));
        const int d2 = s * sign(orient(i2(b.x), i2(b.y), i2(hub.x), i2(hub.y), i2(x), i2(y)));
        if (d0 >= 0 && d1 > 0 && d2 >= 0) return true;
    }
    return false;
}

// A fan around a vertex on a texel centre, its rim on centres and texel
// edges: every centre in the fan once, none outside.
TEST(TexelScan, TopLeftOwnsEveryCentreOfAFanExactlyOnce) {
    const Vec2 hub{20.5, 20.5};
    const Vec2 rim[] = {{30.5, 20.5}, {27, 27}, {20.5, 30.5}, {14.5, 26.5}, {10.5, 20.5},
                        {12, 12},     {20.5, 8.5}, {28.5, 12.5}};
    for (bool alternate : {false, true}) {
        Counts counts{{40, 40, EdgeRule::TopLeft, TexelWrap::Clip}};
        std::vector<Triangle> fan;
        for (int k = 0; k < 8; ++k) {
            Triangle t{hub, rim[k], rim[(k + 1) % 8]};
            if (alternate && k % 2) std::swap(t[1], t[2]);
            fan.push_back(t);
            scan(t, counts);
        }
        int interior = 0;
        for (int j = 0; j < 40; ++j)
            for (int i = 0; i < 40; ++i) {
                int expected = 0;
                for (const Triangle& t : fan) expected += top_left_inside(t, i, j);
                ASSERT_LE(expected, 1);   // the rule itself, by brute force
                ASSERT_EQ(counts.at(i, j), expected) << i << " " << j;
                if (inside_rim(hub, rim, i + 0.5, j + 0.5)) {
                    ASSERT_EQ(counts.at(i, j), 1) << i << " " << j;   // no gap
                    ++interior;
                }
            }
        EXPECT_GT(interior, 200);
        EXPECT_EQ(counts.at(20, 20), 1);   // the hub's centre
        EXPECT_EQ(counts.at(25, 20), 1);   // on the spoke to (30.5, 20.5)
    }
}

// Strictly inside: no centre twice; those on the edges of a lattice tiling
// in no triangle, all others in one.
TEST(TexelScan, StrictInsideCountsNoCentreOfATilingTwice) {
    for (bool lattice : {false, true})
        for (unsigned seed : {1u, 2u}) {
            const std::vector<Triangle> triangles = tiling(8, 48, 1.5, lattice, seed);
            Counts counts{{48, 48, EdgeRule::StrictInside, TexelWrap::Clip}};
            for (const Triangle& t : triangles) scan(t, counts);
            int on_edges = 0;
            for (int j = 0; j < 48; ++j)
                for (int i = 0; i < 48; ++i) {
                    int expected = 0;
                    for (const Triangle& t : triangles) expected += strictly_inside(t, i + 0.5, j + 0.5);
                    ASSERT_LE(counts.at(i, j), 1);
                    ASSERT_EQ(counts.at(i, j), expected);
                    on_edges += expected == 0;
                }
            if (lattice) {
                EXPECT_GT(on_edges, 48);   // the lattice puts many centres on edges
            }
        }
}

// --- Wrapping ------------------------------------------------------------

// Repeat: a triangle across the tile's corner and one three tiles wide
// against brute force over the shifted copies of every centre.
TEST(TexelScan, RepeatWrapsRowsAndColumnsIntoTheTile) {
    const int w = 12, h = 8;
    const Triangle across{{{10.25, 6.5}, {15.75, 7.0}, {11.0, 11.5}}};
    const Triangle wide{{{-13.0, 1.25}, {25.5, 3.0}, {2.0, 14.75}}};
    for (const Triangle& t : {across, wide}) {
        Counts counts{{w, h, EdgeRule::StrictInside, TexelWrap::Repeat}};
        ASSERT_EQ(scan(t, counts), TexelScanResult::Scanned);
        EXPECT_TRUE(counts.in_grid);
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                int expected = 0;
                for (int sy = -3; sy <= 3; ++sy)
                    for (int sx = -3; sx <= 3; ++sx)
                        expected += strictly_inside(t, i + 0.5 + sx * w, j + 0.5 + sy * h);
                ASSERT_EQ(counts.at(i, j), expected) << i << " " << j;
            }
    }
    Counts counts{{w, h, EdgeRule::StrictInside, TexelWrap::Repeat}};
    scan(across, counts);
    EXPECT_GT(counts.at(0, 7), 0);    // (12.5, 7.5): past the right edge
    EXPECT_GT(counts.at(11, 0), 0);   // (11.5, 8.5): past the last row
}

// A sink that is done with a row never hears of it again.
TEST(TexelScan, RowsTheSinkIsDoneWithAreSkipped) {
    struct EvenRowsDone : Counts {
        bool row_done(int row) const { return row % 2 == 0; }
    };
    EvenRowsDone counts{{{8, 8, EdgeRule::StrictInside, TexelWrap::Repeat}}};
    const Triangle big{{{-40.0, -40.0}, {60.0, -40.0}, {-40.0, 60.0}}};
    EXPECT_EQ(scan_texel_centres(big.data(), counts.scan, counts), TexelScanResult::Scanned);
    EXPECT_GT(counts.spans, 0);
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i) EXPECT_EQ(counts.at(i, j) == 0, j % 2 == 0) << i << " " << j;
}

// --- Degenerate, non-finite and huge -------------------------------------

TEST(TexelScan, DegenerateTrianglesHoldNoCentre) {
    for (EdgeRule rule : {EdgeRule::TopLeft, EdgeRule::StrictInside}) {
        Counts counts{{16, 16, rule, TexelWrap::Clip}};
        EXPECT_EQ(scan({{{1.5, 1.5}, {4.5, 4.5}, {9.5, 9.5}}}, counts), TexelScanResult::Degenerate);
        EXPECT_EQ(counts.spans, 0);
    }
    // Thinner than the snapping grid: nothing under TopLeft, a real
    // triangle for StrictInside (which holds no centre either).
    const Triangle sliver{{{2.0, 1.0}, {2.001, 9.0}, {2.0, 9.0}}};
    Counts top_left{{16, 16, EdgeRule::TopLeft, TexelWrap::Clip}};
    Counts strict{{16, 16, EdgeRule::StrictInside, TexelWrap::Clip}};
    EXPECT_EQ(scan(sliver, top_left), TexelScanResult::Degenerate);
    EXPECT_EQ(scan(sliver, strict), TexelScanResult::Scanned);
    EXPECT_EQ(strict.spans, 0);
    // StrictInside tests the area first: a flat triangle is degenerate
    // however far out it lies.
    EXPECT_EQ(scan({{{0.0, 0.0}, {1e300, 0.0}, {2e300, 0.0}}}, strict), TexelScanResult::Degenerate);
}

TEST(TexelScan, NonFiniteAndHugeTrianglesAreUnscannable) {
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = HUGE_VAL;
    for (EdgeRule rule : {EdgeRule::TopLeft, EdgeRule::StrictInside})
        for (TexelWrap wrap : {TexelWrap::Clip, TexelWrap::Repeat})
            for (double bad : {nan, inf, -inf, 1e300}) {
                Counts counts{{16, 16, rule, wrap}};
                EXPECT_EQ(scan({{{bad, 1.0}, {8.0, 1.0}, {1.0, 8.0}}}, counts), TexelScanResult::Unscannable);
                EXPECT_EQ(scan({{{1.0, 1.0}, {8.0, bad}, {1.0, 8.0}}}, counts), TexelScanResult::Unscannable)
                    << int(rule) << " " << int(wrap) << " " << bad;   // a NaN between finite values too
                EXPECT_EQ(counts.spans, 0);
            }
    // The limits themselves.
    Counts top_left{{16, 16, EdgeRule::TopLeft, TexelWrap::Clip}};
    EXPECT_EQ(scan({{{kTopLeftLimit, 0.0}, {8.0, 1.0}, {1.0, 8.0}}}, top_left), TexelScanResult::Unscannable);
    EXPECT_EQ(scan({{{3.9e6, 3.9e6}, {-3.9e6, 1.0}, {1.0, -3.9e6}}}, top_left), TexelScanResult::Scanned);
    EXPECT_TRUE(top_left.in_grid);   // clipped to the grid, which it covers:
    EXPECT_EQ(top_left.at(0, 0) + top_left.at(15, 15), 2);
    Counts strict{{16, 16, EdgeRule::StrictInside, TexelWrap::Clip}};
    EXPECT_EQ(scan({{{0x1p51, 0.0}, {8.0, 1.0}, {1.0, 8.0}}}, strict), TexelScanResult::Unscannable);
    EXPECT_EQ(scan({{{0x1p40, 0.5}, {8.0, 1.0}, {1.0, 8.0}}}, strict), TexelScanResult::Scanned);
    // Repeat: at most 256 tiles across.
    Counts repeat{{4, 4, EdgeRule::StrictInside, TexelWrap::Repeat}};
    EXPECT_EQ(scan({{{0.0, 0.0}, {257 * 4.0, 1.0}, {1.0, 8.0}}}, repeat), TexelScanResult::Unscannable);
    EXPECT_EQ(repeat.spans, 0);
    EXPECT_EQ(scan({{{0.0, 0.0}, {250 * 4.0, 1.0}, {1.0, 8.0}}}, repeat), TexelScanResult::Scanned);
    EXPECT_GT(repeat.spans, 0);
}

}  // namespace
}  // namespace meshtex
