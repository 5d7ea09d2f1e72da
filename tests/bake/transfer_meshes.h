// Meshes with known answers for the transfer-bake tests, built in code:
// height-field grids (a plane with a bump field over it), closed boxes, and
// the texel-centre UVs the answers are evaluated at.
#pragma once

#include <meshtex/core.h>

#include <functional>
#include <numbers>

namespace meshtex::testing {

// The grid z = f(x, y) over [x0, x1] x [y0, y1], n x n quads split into
// triangles, UV (x - x0) / (x1 - x0), (y - y0) / (y1 - y0), faces up (+z).
inline Mesh height_field(int n, double x0, double x1, double y0, double y1,
                         const std::function<double(double, double)>& f) {
    Mesh m;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const double u = double(i) / n, v = double(j) / n;
            const double x = x0 + (x1 - x0) * u, y = y0 + (y1 - y0) * v;
            m.positions.push_back({x, y, f(x, y)});
            m.uv.values.insert(m.uv.values.end(), {u, v});
        }
    auto id = [n](int i, int j) { return uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
            m.add_face({a, b, c});
            m.add_face({a, c, d});
            m.uv.indices.insert(m.uv.indices.end(), {a, b, c, a, c, d});
        }
    return m;
}

// Appends the closed box [lo, hi] (12 outward triangles, no UVs) to `m`.
inline void add_box(Mesh& m, Vec3 lo, Vec3 hi) {
    const uint32_t base = uint32_t(m.positions.size());
    for (int v = 0; v < 8; ++v) m.positions.push_back({v & 1 ? hi.x : lo.x, v & 2 ? hi.y : lo.y, v & 4 ? hi.z : lo.z});
    const uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        m.add_face({base + q[0], base + q[1], base + q[2]});
        m.add_face({base + q[0], base + q[2], base + q[3]});
    }
}

// Appends every face of `b` to `a` (positions re-indexed; channels dropped).
inline Mesh merged_positions(const Mesh& a, const Mesh& b) {
    Mesh m;
    m.positions = a.positions;
    m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
    for (const Mesh* part : {&a, &b}) {
        const uint32_t base = part == &a ? 0 : uint32_t(a.positions.size());
        for (size_t f = 0; f < part->face_count(); ++f) {
            m.face_vertices.reserve(m.face_vertices.size() + part->face_size(f));
            for (uint32_t c = part->face_begin(f); c < part->face_begin(f + 1); ++c)
                m.face_vertices.push_back(base + part->face_vertices[c]);
            m.face_offsets.push_back(uint32_t(m.face_vertices.size()));
        }
    }
    return m;
}

// The lower half (y <= 0) of the sphere of `radius` about the origin, faces
// turned inward (its inside is its front), u around y and v from the rim
// (v = 1) to the pole (v = 0).
inline Mesh hemisphere_bowl(int columns, int rows, double radius) {
    Mesh m;
    for (int i = 0; i <= rows; ++i)
        for (int j = 0; j <= columns; ++j) {
            const double theta = std::numbers::pi / 2 * (1 + double(i) / rows), phi = 2 * std::numbers::pi * j / columns;
            m.positions.push_back(
                Vec3{std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)} * radius);
            m.uv.values.insert(m.uv.values.end(), {double(j) / columns, 1 - double(i) / rows});
        }
    auto id = [columns](int i, int j) { return uint32_t(i * (columns + 1) + j); };
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < columns; ++j) {
            const uint32_t q[4] = {id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j)};
            m.add_face({q[0], q[1], q[2], q[3]});
            m.uv.indices.insert(m.uv.indices.end(), q, q + 4);
        }
    return m;
}

// The UV of texel (x, y)'s centre in a W x H image (v up, row 0 at the top).
inline Vec2 texel_centre_uv(int x, int y, int width, int height) {
    return {(x + 0.5) / width, 1 - (y + 0.5) / height};
}

}  // namespace meshtex::testing
