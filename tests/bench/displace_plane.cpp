// The analytic case of tests/bench/displace.sh: a plane and two height
// fields written as float EXR, and the measured error of a displaced plane
// against the analytic displaced surface.
//
// Usage: meshtex-bench-displace-plane generate DIR
//          writes DIR/plane.obj (8 x 8 quads over [0,1]^2, UV = xy),
//          DIR/waves.exr (h = 0.05 sin(4 pi u) sin(4 pi v), everywhere) and
//          DIR/bump.exr (one Gaussian bump, sigma 0.025, height 0.08),
//          each 1024 x 1024
//        meshtex-bench-displace-plane measure MESH waves|bump
//          prints "faces error": the largest vertical distance between the
//          mesh's facets and z = h(x, y) at every facet's corners, edge
//          midpoints and centre (both diagonals' midpoints for quads)
#include <meshtex/io.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <numbers>
#include <string>

using namespace meshtex;

namespace {

constexpr int kTexels = 1024;

double waves(double u, double v) {
    return 0.05 * std::sin(4 * std::numbers::pi * u) * std::sin(4 * std::numbers::pi * v);
}

double bump(double u, double v) {
    double r2 = (u - 0.3) * (u - 0.3) + (v - 0.7) * (v - 0.7);
    return 0.08 * std::exp(-r2 / (2 * 0.025 * 0.025));
}

void save(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

void generate(const std::string& dir) {
    Mesh plane;
    const uint32_t n = 8;
    for (uint32_t j = 0; j <= n; ++j)
        for (uint32_t i = 0; i <= n; ++i) {
            plane.positions.push_back({double(i) / n, double(j) / n, 0});
            plane.uv.values.insert(plane.uv.values.end(), {double(i) / n, double(j) / n});
        }
    auto id = [&](uint32_t i, uint32_t j) { return j * (n + 1) + i; };
    for (uint32_t j = 0; j < n; ++j)
        for (uint32_t i = 0; i < n; ++i) plane.add_face({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    plane.uv.indices = plane.face_vertices;
    Diagnostics diag;
    save(dir + "/plane.obj", write_mesh(plane, MeshFormat::Obj, {}, diag));
    for (auto [name, field] : {std::pair{"waves", &waves}, std::pair{"bump", &bump}}) {
        Image image(kTexels, kTexels, 1);
        for (int y = 0; y < kTexels; ++y)
            for (int x = 0; x < kTexels; ++x)
                image.at(x, y, 0) = float(field((x + 0.5) / kTexels, 1 - (y + 0.5) / kTexels));
        ImageWriteOptions options;
        options.type = PixelType::Float;
        save(dir + "/" + name + ".exr", write_image(image, std::string(name) + ".exr", options));
    }
}

int measure(const std::string& path, const std::string& field_name) {
    std::ifstream file(path, std::ios::binary);
    std::string bytes{std::istreambuf_iterator<char>(file), {}};
    Diagnostics diag;
    Mesh mesh = read_mesh(bytes, MeshFormat::Obj, {path, {}}, diag);
    std::function<double(double, double)> field = field_name == "bump" ? bump : waves;
    double worst = 0;
    auto check = [&](Vec3 p) { worst = std::max(worst, std::abs(p.z - field(p.x, p.y))); };
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        uint32_t n = mesh.face_size(f);
        const uint32_t* v = &mesh.face_vertices[mesh.face_begin(f)];
        Vec3 sum;
        for (uint32_t k = 0; k < n; ++k) {
            check(mesh.positions[v[k]]);
            check((mesh.positions[v[k]] + mesh.positions[v[(k + 1) % n]]) * 0.5);
            sum = sum + mesh.positions[v[k]];
        }
        if (n == 4) {
            check((mesh.positions[v[0]] + mesh.positions[v[2]]) * 0.5);
            check((mesh.positions[v[1]] + mesh.positions[v[3]]) * 0.5);
        } else {
            check(sum * (1.0 / n));
        }
    }
    std::printf("%zu %.6g\n", mesh.face_count(), worst);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::string mode = argc > 1 ? argv[1] : "";
    try {
        if (mode == "generate" && argc == 3) {
            generate(argv[2]);
            return 0;
        }
        if (mode == "measure" && argc == 4) return measure(argv[2], argv[3]);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "meshtex-bench-displace-plane: %s\n", e.what());
        return 1;
    }
    std::fprintf(stderr, "usage: meshtex-bench-displace-plane generate DIR | measure MESH waves|bump\n");
    return 2;
}
