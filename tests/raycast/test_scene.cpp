// raycast::Scene against a brute-force reference written here (every
// triangle tested in double with the inside test; no code shared with the
// scene's Embree traversal or its refinement), on closed and open meshes,
// far from the origin, across shared edges, and for any thread count.
#include <meshtex/raycast.h>

#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <map>
#include <random>

namespace meshtex {
namespace {

// An icosphere of radius 1 (outward faces), `levels` times split 1:4.
Mesh icosphere(int levels) {
    const double t = (1 + std::sqrt(5.0)) / 2;
    Mesh m;
    const Vec3 corners[12] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                              {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (Vec3 c : corners) m.positions.push_back(normalized(c));
    std::vector<std::array<uint32_t, 3>> faces = {
        {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
        {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> middle;
        auto mid = [&](uint32_t a, uint32_t b) {
            auto key = std::minmax(a, b);
            auto [it, added] = middle.try_emplace({key.first, key.second}, uint32_t(m.positions.size()));
            if (added) m.positions.push_back(normalized((m.positions[a] + m.positions[b]) * 0.5));
            return it->second;
        };
        std::vector<std::array<uint32_t, 3>> next;
        for (auto [a, b, c] : faces) {
            const uint32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
            next.insert(next.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
        }
        faces.swap(next);
    }
    for (auto [a, b, c] : faces) m.add_face({a, b, c});
    return m;
}

struct Reference {
    double t = HUGE_VAL;
    int triangle = -1;
};

// Every triangle, in double, inside test included.
Reference brute_force(const Mesh& m, const raycast::Ray& r) {
    Reference best;
    for (size_t f = 0; f < m.face_count(); ++f) {
        const Vec3 a = m.positions[m.face_vertices[3 * f]], b = m.positions[m.face_vertices[3 * f + 1]],
                   c = m.positions[m.face_vertices[3 * f + 2]];
        const Vec3 n = cross(b - a, c - a);
        const double denominator = dot(n, r.direction);
        if (denominator == 0) continue;
        const double t = dot(n, a - r.origin) / denominator;
        if (!(t >= r.t_min && t <= r.t_max) || t >= best.t) continue;
        const Vec3 p = r.origin + r.direction * t;
        if (dot(cross(b - a, p - a), n) < 0 || dot(cross(c - b, p - b), n) < 0 || dot(cross(a - c, p - c), n) < 0)
            continue;
        best = {t, int(f)};
    }
    return best;
}

raycast::Ray random_ray(std::mt19937_64& random, double spread) {
    std::uniform_real_distribution<double> u(-1, 1);
    const Vec3 origin{u(random) * spread, u(random) * spread, u(random) * spread};
    const Vec3 target{u(random) * 0.5, u(random) * 0.5, u(random) * 0.5};
    return {origin, normalized(target - origin)};
}

TEST(RaycastScene, NearestHitsEqualBruteForceOnASphere) {
    const Mesh sphere = icosphere(3);
    const raycast::Scene scene(sphere);
    EXPECT_EQ(scene.triangle_count(), sphere.face_count());
    std::mt19937_64 random(7);
    int hits = 0;
    for (int i = 0; i < 2000; ++i) {
        const raycast::Ray ray = random_ray(random, i % 2 ? 3.0 : 0.3);   // from outside, and from inside
        const Reference expected = brute_force(sphere, ray);
        const raycast::Hit hit = scene.intersect(ray);
        ASSERT_EQ(hit.hit(), expected.triangle >= 0) << "ray " << i;
        if (!hit.hit()) continue;
        ++hits;
        EXPECT_NEAR(hit.t, expected.t, 1e-12) << "ray " << i;
        // The point the barycentric weights name is the point at t.
        const uint32_t* v = &sphere.face_vertices[3 * hit.triangle];
        const Vec3 p = sphere.positions[v[0]] * (1 - hit.b1 - hit.b2) + sphere.positions[v[1]] * hit.b1 +
                       sphere.positions[v[2]] * hit.b2;
        EXPECT_LT(length(p - (ray.origin + ray.direction * hit.t)), 1e-12);
        EXPECT_LE(hit.refinement, 1e-5);
    }
    EXPECT_GT(hits, 1500);
}

TEST(RaycastScene, StreamsAndOcclusionAgreeWithSingleRays) {
    const Mesh sphere = icosphere(2);
    const raycast::Scene scene(sphere);
    std::mt19937_64 random(11);
    std::vector<raycast::Ray> rays;
    for (int i = 0; i < 500; ++i) {
        raycast::Ray r = random_ray(random, 2.0);
        r.t_max = i % 3 == 0 ? 0.5 : HUGE_VAL;   // some stop short of the sphere
        rays.push_back(r);
    }
    std::vector<raycast::Hit> hits(rays.size());
    std::vector<uint8_t> blocked(rays.size());
    scene.intersect(rays, hits);
    scene.occluded(rays, blocked);
    for (size_t i = 0; i < rays.size(); ++i) {
        const raycast::Hit one = scene.intersect(rays[i]);
        EXPECT_EQ(one.triangle, hits[i].triangle);
        EXPECT_EQ(one.t, hits[i].t);
        EXPECT_EQ(bool(blocked[i]), one.hit()) << i;
        EXPECT_EQ(scene.occluded(rays[i]), one.hit()) << i;
        EXPECT_EQ(brute_force(sphere, rays[i]).triangle >= 0, one.hit()) << i;
    }
}

// Rays through the sphere's vertices and edge midpoints from its centre:
// each lands where triangles meet, and a watertight build lets none through.
TEST(RaycastScene, NoRayPassesBetweenTrianglesThatMeet) {
    const Mesh sphere = icosphere(3);
    const raycast::Scene scene(sphere);
    int misses = 0, rays = 0;
    for (size_t f = 0; f < sphere.face_count(); ++f)
        for (int k = 0; k < 3; ++k) {
            const Vec3 a = sphere.positions[sphere.face_vertices[3 * f + size_t(k)]];
            const Vec3 b = sphere.positions[sphere.face_vertices[3 * f + size_t(k + 1) % 3]];
            for (Vec3 target : {a, (a + b) * 0.5}) {
                ++rays;
                misses += !scene.intersect({{0, 0, 0}, normalized(target)}).hit();
                misses += !scene.intersect({target * 2.0, normalized(target * -1.0)}).hit();
            }
        }
    EXPECT_EQ(misses, 0) << "of " << 2 * rays;
}

// A model a million units from the origin: Embree's float coordinates alone
// would put hits some 0.03 off; the scene is centred and refined in double.
TEST(RaycastScene, KeepsDoublePrecisionFarFromTheOrigin) {
    Mesh sphere = icosphere(2);
    const Vec3 offset{1e6, -2e6, 3e6};
    for (Vec3& p : sphere.positions) p = p + offset;
    const raycast::Scene scene(sphere);
    EXPECT_LT(scene.float_spacing(), 1e-7);
    std::mt19937_64 random(3);
    for (int i = 0; i < 300; ++i) {
        raycast::Ray ray = random_ray(random, 3.0);
        ray.origin = ray.origin + offset;
        const Reference expected = brute_force(sphere, ray);
        const raycast::Hit hit = scene.intersect(ray);
        ASSERT_EQ(hit.hit(), expected.triangle >= 0);
        if (hit.hit()) {
            EXPECT_NEAR(hit.t, expected.t, 1e-9);
        }
    }
}

TEST(RaycastScene, SameHitsForAnyThreadCount) {
    const Mesh sphere = icosphere(4);
    std::vector<raycast::Ray> rays;
    std::mt19937_64 random(5);
    for (int i = 0; i < 4000; ++i) rays.push_back(random_ray(random, 2.0));
    std::vector<raycast::Hit> one(rays.size()), two(rays.size());
    set_thread_count(1);
    raycast::Scene(sphere).intersect(rays, one);
    set_thread_count(2);
    raycast::Scene(sphere).intersect(rays, two);
    set_thread_count(0);
    for (size_t i = 0; i < rays.size(); ++i) {
        EXPECT_EQ(one[i].triangle, two[i].triangle);
        EXPECT_EQ(one[i].t, two[i].t);
    }
}

TEST(RaycastScene, RejectsMeshesItCannotCastAt) {
    auto status = [](const Mesh& m) {
        try {
            raycast::Scene scene(m, "m.obj");
        } catch (const Error& e) {
            EXPECT_EQ(e.file(), "m.obj");
            return e.status();
        }
        return ExitStatus::Success;
    };
    EXPECT_EQ(status(Mesh{}), ExitStatus::InvalidInput);
    Mesh quad;
    quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    quad.add_face({0, 1, 2, 3});
    EXPECT_EQ(status(quad), ExitStatus::InvalidInput);
    Mesh bad = icosphere(0);
    bad.positions[3].y = std::nan("");
    EXPECT_EQ(status(bad), ExitStatus::InvalidInput);
}

TEST(RaycastPlane, ExactIntersectionOffTheTriangle) {
    const auto hit = raycast::intersect_plane({{3, 4, 5}, {0, 0, -1}}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1});
    ASSERT_TRUE(hit);
    EXPECT_DOUBLE_EQ(hit->t, 4);
    EXPECT_DOUBLE_EQ(hit->b1, 3);
    EXPECT_DOUBLE_EQ(hit->b2, 4);
    EXPECT_FALSE(raycast::intersect_plane({{0, 0, 0}, {1, 0, 0}}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}));
}

}  // namespace
}  // namespace meshtex
