// TANGENT_NOT_MIKKTSPACE on a curved, normal-mapped grid: MikkTSpace's own
// frames pass; one corner's frame turned about its normal fails at that
// corner's face with the angle it was turned; per-face tangents (the method
// MikkTSpace replaced) fail at the face where they differ most; without a
// normal map the rule does not run. MikkTSpace itself is compared with the
// reference implementation in tests/normalmap/test_mikktspace.cpp.
#include <meshtex/check.h>
#include <meshtex/normalmap.h>

#include "fixtures/meshes.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

using namespace meshtex;

namespace {

constexpr double kDegrees = 57.29577951308232;

// A sheared cylinder patch (the u lines climb as parabolas) with unevenly
// spaced columns, smooth normals, one normal-mapped material and MikkTSpace
// tangents.
Mesh normal_mapped_patch() {
    const int n = 8;
    auto theta = [](int i) { return 0.1 * i + 0.02 * i * i; };
    Mesh mesh = meshtex::testing::uv_grid(n, [&](int i, int j) { return Vec3{std::cos(theta(i)), std::sin(theta(i)), 0.125 * j + 0.03 * i * i}; });
    // The shear keeps the surface a cylinder: its normal is (cos t, sin t, 0).
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) mesh.normal.values.insert(mesh.normal.values.end(), {std::cos(theta(i)), std::sin(theta(i)), 0});
    mesh.normal.indices = mesh.face_vertices;
    mesh.materials.resize(1);
    mesh.materials[0].normal_texture = TextureRef{};
    mesh.face_material.assign(mesh.face_count(), 0);
    mesh.tangent = normalmap::mikktspace_tangents(mesh, "patch");
    return mesh;
}

// Gives corner `c` a tangent value of its own.
void own_tangent(Mesh& mesh, uint32_t c, const std::array<double, 4>& t) {
    mesh.tangent.indices[c] = uint32_t(mesh.tangent.value_count());
    mesh.tangent.values.insert(mesh.tangent.values.end(), t.begin(), t.end());
}

std::vector<check::Finding> findings(const Mesh& mesh, const check::Settings& settings = {}) {
    std::vector<check::Finding> out;
    for (const check::Finding& f : check::check_mesh(mesh, {}, "patch.glb", settings).findings)
        if (f.code == "TANGENT_NOT_MIKKTSPACE") out.push_back(f);
    return out;
}

Vec3 xyz(const double* v) { return {v[0], v[1], v[2]}; }

}  // namespace

TEST(CheckTangentSpace, MikkTSpaceFramesPass) { EXPECT_TRUE(findings(normal_mapped_patch()).empty()); }

TEST(CheckTangentSpace, ATurnedFrameFailsAtItsFace) {
    Mesh mesh = normal_mapped_patch();
    const uint32_t face = 37, c = mesh.face_begin(face) + 1;
    const Vec3 t = xyz(mesh.tangent.value(mesh.tangent.indices[c])), n = xyz(mesh.normal.value(mesh.normal.indices[c]));
    const double a = 12 / kDegrees;
    const Vec3 turned = t * std::cos(a) + cross(n, t) * std::sin(a);
    own_tangent(mesh, c, {turned.x, turned.y, turned.z, mesh.tangent.value(mesh.tangent.indices[c])[3]});
    const auto found = findings(mesh);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].pointer, "/faces/37");
    EXPECT_EQ(found[0].message, "1 corner(s) differ from MikkTSpace by more than 1 degrees, the most 12 degrees at face 37");
    check::Settings loose;
    loose.thresholds.tangent_angle = 15;
    EXPECT_TRUE(findings(mesh, loose).empty());
}

TEST(CheckTangentSpace, AFlippedHandednessCountsAs180Degrees) {
    Mesh mesh = normal_mapped_patch();
    const uint32_t c = mesh.face_begin(5);
    const double* t = mesh.tangent.value(mesh.tangent.indices[c]);
    own_tangent(mesh, c, {t[0], t[1], t[2], -t[3]});
    const auto found = findings(mesh);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].pointer, "/faces/5");
    EXPECT_NE(found[0].message.find("the most 180 degrees"), std::string::npos) << found[0].message;
}

TEST(CheckTangentSpace, PerFaceTangentsFailWhereTheyDifferMost) {
    Mesh mesh = normal_mapped_patch();
    const Channel mikk = mesh.tangent;
    // Each face's dP/du, made orthogonal to each corner's normal.
    Channel per_face{4, {}, {}};
    double worst = 0;
    uint32_t worst_face = 0;
    for (uint32_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t b = mesh.face_begin(f);
        const Vec3 p0 = mesh.positions[mesh.face_vertices[b]], e1 = mesh.positions[mesh.face_vertices[b + 1]] - p0,
                   e2 = mesh.positions[mesh.face_vertices[b + 2]] - p0;
        const double* uv0 = mesh.uv.value(mesh.uv.indices[b]);
        const double* uv1 = mesh.uv.value(mesh.uv.indices[b + 1]);
        const double* uv2 = mesh.uv.value(mesh.uv.indices[b + 2]);
        const double du1 = uv1[0] - uv0[0], dv1 = uv1[1] - uv0[1], du2 = uv2[0] - uv0[0], dv2 = uv2[1] - uv0[1];
        const Vec3 dpdu = (e1 * dv2 - e2 * dv1) * (1 / (du1 * dv2 - du2 * dv1));
        for (uint32_t c = b; c < b + 3; ++c) {
            const Vec3 n = xyz(mesh.normal.value(mesh.normal.indices[c]));
            const Vec3 t = normalized(dpdu - n * dot(dpdu, n));
            per_face.indices.push_back(uint32_t(per_face.value_count()));
            per_face.values.insert(per_face.values.end(), {t.x, t.y, t.z, 1});
            const double angle = std::acos(std::clamp(dot(t, xyz(mikk.value(mikk.indices[c]))), -1.0, 1.0)) * kDegrees;
            if (angle > worst) worst = angle, worst_face = f;
        }
    }
    ASSERT_GT(worst, 1);
    mesh.tangent = per_face;
    const auto found = findings(mesh);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].pointer, fmt::format("/faces/{}", worst_face));
}

TEST(CheckTangentSpace, OnlyNormalMappedFacesAreCompared) {
    Mesh mesh = normal_mapped_patch();
    const uint32_t c = mesh.face_begin(3);
    const double* t = mesh.tangent.value(mesh.tangent.indices[c]);
    own_tangent(mesh, c, {t[0], t[1], t[2], -t[3]});
    mesh.materials.push_back({});
    mesh.face_material[3] = 1;   // no normal map on face 3
    EXPECT_TRUE(findings(mesh).empty());
    mesh.materials[0].normal_texture->uv_set = 1;   // mapped by another UV set: not these frames
    mesh.face_material[3] = 0;
    EXPECT_TRUE(findings(mesh).empty());
}
