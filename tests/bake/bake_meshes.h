// Meshes and an independent reference for the solid-bake tests: a UV sphere
// and a cube with six separate UV islands built in code, and a per-texel
// box-filter reference that finds each texel's triangle by its own search
// and integrates the unfiltered texture over the texel square.
#pragma once

#include <meshtex/bake.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

namespace meshtex::testing {

// A latitude-longitude sphere of radius 1: `columns` x `rows` quads, u along
// the longitude (a seam where u = 0 meets u = 1), v from pole to pole.
inline Mesh uv_sphere(int columns = 64, int rows = 32) {
    Mesh m;
    for (int i = 0; i <= rows; ++i)
        for (int j = 0; j <= columns; ++j) {
            const double theta = std::numbers::pi * i / rows, phi = 2 * std::numbers::pi * j / columns;
            m.positions.push_back({std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)});
            m.uv.values.insert(m.uv.values.end(), {double(j) / columns, 1 - double(i) / rows});
        }
    // Seam and pole vertices are duplicated positions; weld them so faces
    // across the seam share position indices (the seam is in the UVs only).
    auto vertex = [&](int i, int j) {
        if (i == 0) return uint32_t(0);
        if (i == rows) return uint32_t(rows * (columns + 1));
        return uint32_t(i * (columns + 1) + (j % columns));
    };
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < columns; ++j) {
            const uint32_t uv[4] = {uint32_t(i * (columns + 1) + j), uint32_t((i + 1) * (columns + 1) + j),
                                    uint32_t((i + 1) * (columns + 1) + j + 1), uint32_t(i * (columns + 1) + j + 1)};
            m.add_face({vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
            m.uv.indices.insert(m.uv.indices.end(), uv, uv + 4);
        }
    return m;
}

// A cube [-0.5, 0.5]^3 whose six faces are six UV islands, squares of side
// `side` at offsets that are not whole texels of any power-of-two atlas, each
// turned differently so seams join islands at every orientation.
inline Mesh split_cube(double side = 0.26) {
    Mesh m;
    const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
    for (int v = 0; v < 8; ++v) m.positions.push_back({(v & 1) ^ ((v >> 1) & 1) ? 0.5 : -0.5, v & 2 ? 0.5 : -0.5, v & 4 ? 0.5 : -0.5});
    const double corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int f = 0; f < 6; ++f) {
        const double ox = 0.043 + 0.317 * (f % 3), oy = 0.071 + 0.47 * (f / 3);
        m.add_face({uint32_t(faces[f][0]), uint32_t(faces[f][1]), uint32_t(faces[f][2]), uint32_t(faces[f][3])});
        for (int k = 0; k < 4; ++k) {
            const double* c = corner[(k + f) % 4];
            m.uv.values.insert(m.uv.values.end(), {ox + side * c[0], oy + side * c[1]});
            m.uv.indices.push_back(uint32_t(4 * f + k));
        }
    }
    return m;
}

// The mean of the unfiltered texture over texel (x, y)'s square, s x s
// regular sub-samples, mapped through the triangle whose UV triangle holds
// the texel centre (found by a brute-force search over `triangles`, written
// here independently of the rasterizer), extended past its edges. nullopt
// when no triangle holds the centre.
struct ReferenceTriangle {
    Vec2 uv[3];
    Vec3 p[3];
};

inline std::vector<ReferenceTriangle> reference_triangles(const Mesh& polygons) {
    Mesh mesh = polygons;
    triangulate(mesh);
    std::vector<ReferenceTriangle> out(mesh.face_count());
    for (size_t f = 0; f < mesh.face_count(); ++f)
        for (int k = 0; k < 3; ++k) {
            const double* t = mesh.uv.value(mesh.uv.indices[3 * f + size_t(k)]);
            out[f].uv[k] = {t[0], t[1]};
            out[f].p[k] = mesh.positions[mesh.face_vertices[3 * f + size_t(k)]];
        }
    return out;
}

// Barycentric weights of q in triangle (a, b, c) by signed areas.
inline std::optional<std::array<double, 3>> weights_in(const Vec2 t[3], Vec2 q) {
    const double area = cross2(t[1] - t[0], t[2] - t[0]);
    if (!(std::abs(area) > 1e-15)) return std::nullopt;
    return std::array<double, 3>{cross2(t[1] - q, t[2] - q) / area, cross2(t[2] - q, t[0] - q) / area,
                                 cross2(t[0] - q, t[1] - q) / area};
}

inline std::optional<double> reference_texel(const std::vector<ReferenceTriangle>& triangles,
                                             const texture::SolidTexture& texture, int x, int y, int width, int height,
                                             int s = 16) {
    const Vec2 centre{(x + 0.5) / width, 1 - (y + 0.5) / height};
    for (const ReferenceTriangle& t : triangles) {
        auto b = weights_in(t.uv, centre);
        if (!b || (*b)[0] < 0 || (*b)[1] < 0 || (*b)[2] < 0) continue;
        double sum = 0;
        for (int j = 0; j < s; ++j)
            for (int i = 0; i < s; ++i) {
                const Vec2 q{(x + (i + 0.5) / s) / width, 1 - (y + (j + 0.5) / s) / height};
                auto w = *weights_in(t.uv, q);
                sum += texture.value(t.p[0] * w[0] + t.p[1] * w[1] + t.p[2] * w[2], 0);
            }
        return sum / (s * s);
    }
    return std::nullopt;
}

inline double psnr(double rmse) { return 20 * std::log10(1 / rmse); }

}  // namespace meshtex::testing
