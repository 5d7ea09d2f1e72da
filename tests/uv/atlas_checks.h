// Meshes and independent checks for the atlas tests. The checks do not share
// code with lib/uv: orientation from each face's own shoelace area, overlap
// by point-in-triangle tests at texel centres with barycentric coordinates.
#pragma once

#include <meshtex/core.h>
#include <meshtex/uv.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace meshtex::testing {

inline Mesh atlas_cube() {
    Mesh m;
    for (int i = 0; i < 8; ++i) m.positions.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
    // Counter-clockwise seen from outside.
    m.add_face({0, 2, 3, 1}), m.add_face({4, 5, 7, 6}), m.add_face({0, 1, 5, 4});
    m.add_face({2, 6, 7, 3}), m.add_face({0, 4, 6, 2}), m.add_face({1, 3, 7, 5});
    return m;
}

// A latitude-longitude sphere of radius 1, closed, triangles at the poles
// and quads between; `skip_cap` leaves out the faces of the top ring
// (a disk with a small hole: near-closed).
inline Mesh atlas_sphere(int rings, int segments, bool open_top = false) {
    Mesh m;
    m.positions.push_back({0, -1, 0});
    for (int j = 1; j < rings; ++j)
        for (int i = 0; i < segments; ++i) {
            const double phi = std::numbers::pi * j / rings, theta = 2 * std::numbers::pi * i / segments;
            m.positions.push_back({std::sin(phi) * std::cos(theta), -std::cos(phi), -std::sin(phi) * std::sin(theta)});
        }
    m.positions.push_back({0, 1, 0});
    auto ring = [&](int j, int i) { return uint32_t(1 + (j - 1) * segments + (i % segments)); };
    const uint32_t top = uint32_t(m.positions.size() - 1);
    for (int i = 0; i < segments; ++i) m.add_face({0, ring(1, i + 1), ring(1, i)});
    for (int j = 1; j + 1 < rings; ++j)
        for (int i = 0; i < segments; ++i) m.add_face({ring(j, i), ring(j, i + 1), ring(j + 1, i + 1), ring(j + 1, i)});
    if (!open_top)
        for (int i = 0; i < segments; ++i) m.add_face({top, ring(rings - 1, i), ring(rings - 1, i + 1)});
    return m;
}

// An open tube (annulus) of radius 1 and height 2 about y.
inline Mesh atlas_tube(int rings, int segments) {
    Mesh m;
    for (int j = 0; j <= rings; ++j)
        for (int i = 0; i < segments; ++i) {
            const double theta = 2 * std::numbers::pi * i / segments;
            m.positions.push_back({std::cos(theta), 2.0 * j / rings, -std::sin(theta)});
        }
    auto at = [&](int j, int i) { return uint32_t(j * segments + (i % segments)); };
    for (int j = 0; j < rings; ++j)
        for (int i = 0; i < segments; ++i) m.add_face({at(j, i), at(j, i + 1), at(j + 1, i + 1), at(j + 1, i)});
    return m;
}

// A flat n x n grid of quads in z = 0.
inline Mesh atlas_grid(int n) {
    Mesh m;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) m.positions.push_back({double(i), double(j), 0});
    auto at = [&](int j, int i) { return uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) m.add_face({at(j, i), at(j, i + 1), at(j + 1, i + 1), at(j + 1, i)});
    return m;
}

inline Vec2 corner_uv(const Mesh& m, uint32_t c) {
    const double* p = m.uv.value(m.uv.indices[c]);
    return {p[0], p[1]};
}

// Faces of non-zero 3D area whose UV polygon is not counter-clockwise: the
// atlas keeps the surface's orientation, so there must be none.
inline size_t clockwise_faces(const Mesh& m) {
    size_t count = 0;
    for (size_t f = 0; f < m.face_count(); ++f) {
        const uint32_t b = m.face_begin(f), n = m.face_size(f);
        Vec3 area3;
        double area2 = 0;
        for (uint32_t k = 0; k < n; ++k) {
            const Vec3 p = m.positions[m.face_vertices[b + k]], q = m.positions[m.face_vertices[b + (k + 1) % n]];
            area3 = area3 + cross(p, q);
            const Vec2 u = corner_uv(m, b + k), v = corner_uv(m, b + (k + 1) % n);
            area2 += u.x * v.y - u.y * v.x;
        }
        if (length(area3) > 1e-9 * 1e-9 && !(area2 > 0)) ++count;
    }
    return count;
}

// Texel centres of an R x R grid strictly inside two or more fan triangles.
inline size_t overlapping_texel_centres(const Mesh& m, int r) {
    std::vector<uint8_t> hits(size_t(r) * r, 0);
    for (size_t f = 0; f < m.face_count(); ++f) {
        const uint32_t b = m.face_begin(f), n = m.face_size(f);
        for (uint32_t k = 1; k + 1 < n; ++k) {
            const Vec2 a = corner_uv(m, b) * r, p = corner_uv(m, b + k) * r, q = corner_uv(m, b + k + 1) * r;
            const double det = (p.x - a.x) * (q.y - a.y) - (p.y - a.y) * (q.x - a.x);
            if (det == 0) continue;
            const int x0 = std::max(0, int(std::floor(std::min({a.x, p.x, q.x})))), x1 = std::min(r - 1, int(std::max({a.x, p.x, q.x})));
            const int y0 = std::max(0, int(std::floor(std::min({a.y, p.y, q.y})))), y1 = std::min(r - 1, int(std::max({a.y, p.y, q.y})));
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x) {
                    const double cx = x + 0.5, cy = y + 0.5;
                    const double l1 = ((p.x - cx) * (q.y - cy) - (p.y - cy) * (q.x - cx)) / det;
                    const double l2 = ((q.x - cx) * (a.y - cy) - (q.y - cy) * (a.x - cx)) / det;
                    const double l3 = 1 - l1 - l2;
                    if (l1 > 1e-9 && l2 > 1e-9 && l3 > 1e-9 && hits[size_t(y) * r + x] < 2) ++hits[size_t(y) * r + x];
                }
        }
    }
    size_t count = 0;
    for (uint8_t h : hits) count += h >= 2;
    return count;
}

inline bool uvs_in_unit_square(const Mesh& m) {
    for (size_t i = 0; i < m.uv.values.size(); ++i)
        if (!(m.uv.values[i] >= 0 && m.uv.values[i] <= 1)) return false;
    return true;
}

// Everything a valid atlas must satisfy, checked independently of lib/uv.
inline void expect_valid_atlas(const Mesh& m, const uv::AtlasResult& r, int resolution = 256) {
    EXPECT_TRUE(r.valid()) << r.flipped << " flipped, " << r.overlapping_texels << " overlapping, "
                           << r.bad_angle_vertices << " bad angles";
    ASSERT_TRUE(m.uv.present());
    EXPECT_TRUE(uvs_in_unit_square(m));
    EXPECT_EQ(clockwise_faces(m), 0u);
    EXPECT_EQ(overlapping_texel_centres(m, resolution), 0u);
}

}  // namespace meshtex::testing
