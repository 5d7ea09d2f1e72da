// Writes a wavy grid of 2 * N * N triangles with UVs and normals as OBJ, the
// input of the conversion and check benchmarks. Usage: meshtex-bench-grid N OUT.obj
#include <meshtex/io.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

using namespace meshtex;

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s N OUT.obj\n", argv[0]);
        return 2;
    }
    const uint32_t n = uint32_t(std::atoi(argv[1]));
    Mesh mesh;
    for (uint32_t j = 0; j <= n; ++j)
        for (uint32_t i = 0; i <= n; ++i) {
            double u = double(i) / n, v = double(j) / n;
            mesh.positions.push_back({u, v, 0.05 * std::sin(12.9 * u) * std::cos(7.3 * v)});
            mesh.uv.values.insert(mesh.uv.values.end(), {u, v});
            // The surface's exact unit normal, (-dz/du, -dz/dv, 1) normalised.
            double du = 0.05 * 12.9 * std::cos(12.9 * u) * std::cos(7.3 * v);
            double dv = -0.05 * 7.3 * std::sin(12.9 * u) * std::sin(7.3 * v);
            double k = 1 / std::sqrt(du * du + dv * dv + 1);
            mesh.normal.values.insert(mesh.normal.values.end(), {-du * k, -dv * k, k});
        }
    auto id = [&](uint32_t i, uint32_t j) { return j * (n + 1) + i; };
    for (uint32_t j = 0; j < n; ++j)
        for (uint32_t i = 0; i < n; ++i) {
            mesh.add_face({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            mesh.add_face({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    mesh.uv.indices = mesh.face_vertices;
    mesh.normal.indices = mesh.face_vertices;
    Diagnostics diag;
    std::string bytes = write_mesh(mesh, MeshFormat::Obj, {}, diag);
    std::ofstream(argv[2], std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
    return 0;
}
