// MikkTSpace tangents: against the reference implementation (the npm
// package mikktspace, run with Node.js when scripts/install-deps has
// installed it) on real meshes and mirrored layouts, and against analytic
// tangent directions and handedness.
#include <meshtex/io.h>
#include <meshtex/normalmap.h>
#include <meshtex/uv.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>

using namespace meshtex;

namespace {

constexpr double kPi = std::numbers::pi;

// The mesh with every value rounded to float, as the oracle sees it.
Mesh as_floats(Mesh mesh) {
    auto f = [](double v) { return double(float(v)); };
    for (Vec3& p : mesh.positions) p = {f(p.x), f(p.y), f(p.z)};
    for (double& v : mesh.normal.values) v = f(v);
    for (double& v : mesh.uv.values) v = f(v);
    return mesh;
}

std::string oracle_dir() { return std::string(MESHTEX_SOURCE_DIR) + "/.oracle"; }

bool oracle_available() {
    return std::filesystem::exists(oracle_dir() + "/node_modules/mikktspace/package.json") &&
           std::system("node --version > /dev/null 2>&1") == 0;
}

// The reference's tangents, 4 floats per corner.
std::vector<float> oracle_tangents(const Mesh& mesh, const std::string& tag) {
    std::string in = ::testing::TempDir() + "/mikk-" + tag + ".in", out = ::testing::TempDir() + "/mikk-" + tag + ".out";
    {
        std::ofstream file(in, std::ios::binary);
        uint32_t corners = uint32_t(mesh.corner_count());
        file.write(reinterpret_cast<const char*>(&corners), 4);
        for (size_t c = 0; c < mesh.corner_count(); ++c) {
            Vec3 p = mesh.positions[mesh.face_vertices[c]];
            const double* n = mesh.normal.value(mesh.normal.indices[c]);
            const double* t = mesh.uv.value(mesh.uv.indices[c]);
            float values[8] = {float(p.x), float(p.y), float(p.z), float(n[0]), float(n[1]), float(n[2]),
                               float(t[0]), float(t[1])};
            file.write(reinterpret_cast<const char*>(values), sizeof values);
        }
    }
    std::string command = "NODE_PATH=" + oracle_dir() + "/node_modules node " + std::string(MESHTEX_SOURCE_DIR) +
                          "/tests/oracle/mikktspace.js " + in + " " + out;
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    std::ifstream file(out, std::ios::binary);
    std::vector<char> bytes{std::istreambuf_iterator<char>(file), {}};
    std::vector<float> tangents(bytes.size() / 4);
    std::memcpy(tangents.data(), bytes.data(), tangents.size() * 4);
    return tangents;
}

struct Agreement {
    double worst_direction = 0;
    size_t sign_mismatches = 0, corners = 0;
};

Agreement compare_with_oracle(const Mesh& input, const std::string& tag) {
    Mesh mesh = as_floats(input);
    Channel ours = normalmap::mikktspace_tangents(mesh, tag);
    std::vector<float> theirs = oracle_tangents(mesh, tag);
    Agreement a;
    EXPECT_EQ(theirs.size(), mesh.corner_count() * 4) << tag;
    if (theirs.size() != mesh.corner_count() * 4) return a;
    for (size_t c = 0; c < mesh.corner_count(); ++c) {
        const double* t = ours.value(ours.indices[c]);
        Vec3 d{t[0] - theirs[4 * c], t[1] - theirs[4 * c + 1], t[2] - theirs[4 * c + 2]};
        a.worst_direction = std::max(a.worst_direction, length(d));
        a.sign_mismatches += (t[3] > 0) != (theirs[4 * c + 3] > 0);
        ++a.corners;
    }
    return a;
}

Mesh load(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    std::string bytes{std::istreambuf_iterator<char>(file), {}};
    Diagnostics diag;
    Mesh mesh = read_mesh(bytes, MeshFormat::Obj, {path.string(), {}}, diag);
    triangulate(mesh);
    if (!mesh.normal.present()) set_smooth_normals(mesh);
    return mesh;
}

Mesh revolved_sphere() {
    std::vector<Vec2> profile;
    for (int j = 0; j <= 12; ++j) profile.push_back({std::sin(kPi * j / 12), -std::cos(kPi * j / 12)});
    Diagnostics diag;
    uv::RevolveOptions options;
    options.segments = 24;
    Mesh sphere = uv::revolve(profile, options, "sphere", diag).mesh;
    triangulate(sphere);
    return sphere;
}

// The sphere with u mirrored on the faces of its first half turn, as an
// artist mirrors one half of a symmetric model's layout.
Mesh mirrored(Mesh mesh) {
    std::vector<double> values = mesh.uv.values;
    std::vector<uint32_t> indices = mesh.uv.indices;
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        bool first_half = true;
        for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c)
            first_half &= mesh.uv.value(mesh.uv.indices[c])[0] <= 0.5;
        if (!first_half) continue;
        for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c) {
            const double* t = mesh.uv.value(mesh.uv.indices[c]);
            indices[c] = uint32_t(values.size() / 2);
            values.insert(values.end(), {1 - t[0], t[1]});
        }
    }
    mesh.uv.values = values;
    mesh.uv.indices = indices;
    return mesh;
}

}  // namespace

TEST(MikkTSpace, AgreesWithTheReferenceImplementation) {
    if (!oracle_available()) GTEST_SKIP() << "node or the mikktspace package is absent (scripts/install-deps installs it)";
    std::vector<std::pair<std::string, Mesh>> meshes{{"sphere", revolved_sphere()}, {"mirrored", mirrored(revolved_sphere())}};
    std::filesystem::path data = std::filesystem::path(MESHTEX_SHARED_DATA) / "meshes";
    for (const char* name : {"spot_triangulated.obj", "punctured-torus.obj", "fish.obj", "box.obj"})
        if (std::filesystem::exists(data / name)) meshes.push_back({name, load(data / name)});
    for (auto& [name, mesh] : meshes) {
        Agreement a = compare_with_oracle(mesh, name);
        std::printf("%s: %zu corners, largest tangent difference %.3g\n", name.c_str(), a.corners, a.worst_direction);
        EXPECT_LT(a.worst_direction, 1e-4) << name;
        EXPECT_EQ(a.sign_mismatches, 0u) << name;
        EXPECT_GT(a.corners, 0u) << name;
    }
}

// On a revolved sphere, u runs around the axis: the tangent is the
// direction of increasing theta, (-sin, 0, cos) about y... whichever way
// the revolve turns, it is horizontal and perpendicular to the radius.
TEST(MikkTSpace, RevolvedSphereTangentsRunAroundTheAxis) {
    Mesh sphere = revolved_sphere();
    Channel t = normalmap::mikktspace_tangents(sphere, "sphere");
    size_t checked = 0;
    for (size_t c = 0; c < sphere.corner_count(); ++c) {
        Vec3 p = sphere.positions[sphere.face_vertices[c]];
        double radius = std::hypot(p.x, p.z);
        if (radius < 0.3) continue;   // near the poles the fan's tangents average
        const double* v = t.value(t.indices[c]);
        Vec3 tangent{v[0], v[1], v[2]};
        Vec3 around = Vec3{-p.z, 0, p.x} * (1 / radius);
        EXPECT_NEAR(std::abs(dot(tangent, around)), 1, 0.02) << c;
        EXPECT_EQ(v[3], 1.0) << c;
        ++checked;
    }
    EXPECT_GT(checked, 100u);
}

// Mirroring u flips the handedness sign exactly on the mirrored faces and
// reverses the tangent there.
TEST(MikkTSpace, MirroredFacesFlipTheSign) {
    Mesh plain = revolved_sphere(), flipped = mirrored(plain);
    Channel a = normalmap::mikktspace_tangents(plain, "sphere"), b = normalmap::mikktspace_tangents(flipped, "mirrored");
    size_t flips = 0;
    for (size_t c = 0; c < plain.corner_count(); ++c) {
        bool mirrored_corner = flipped.uv.indices[c] != plain.uv.indices[c];
        const double *ta = a.value(a.indices[c]), *tb = b.value(b.indices[c]);
        if (!mirrored_corner) continue;
        EXPECT_EQ(tb[3], -ta[3]) << c;
        flips += tb[3] < 0;
    }
    EXPECT_GT(flips, 100u);
}

TEST(MikkTSpace, Errors) {
    Mesh quad;
    quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    quad.add_face({0, 1, 2, 3});
    EXPECT_THROW(normalmap::mikktspace_tangents(quad, "quad"), Error);
    Mesh sphere = revolved_sphere();
    sphere.uv = {2, {}, {}};
    EXPECT_THROW(normalmap::mikktspace_tangents(sphere, "sphere"), Error);
}
