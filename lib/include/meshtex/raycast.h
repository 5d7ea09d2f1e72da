// meshtex raycast: nearest-hit and occlusion queries of rays against a
// triangle mesh, through Embree 3 (Wald et al. 2014). The bakes that
// transfer detail from one mesh to another (bake.h, bake_transfer) and
// their ambient occlusion cast every ray through here.
//
// Embree works in single precision. The scene is stored relative to the
// centre of the mesh's bounding box, so a model far from the origin keeps
// the precision of its own size, and every hit is refined afterwards in
// double precision against the mesh's own positions: the distance and the
// barycentric coordinates a caller sees are those of the exact ray-plane
// intersection of the triangle Embree found, not Embree's float estimate.
#pragma once

#include <meshtex/core.h>

#include <limits>
#include <memory>
#include <span>
#include <string>

namespace meshtex::raycast {

struct Ray {
    Vec3 origin;
    Vec3 direction;   // unit length: distances are along it in object units
    double t_min = 0;
    double t_max = std::numeric_limits<double>::infinity();
};

struct Hit {
    static constexpr uint32_t kMiss = UINT32_MAX;
    double t = std::numeric_limits<double>::infinity();   // origin + t * direction is the hit
    uint32_t triangle = kMiss;                              // the mesh's face index
    double b1 = 0, b2 = 0;   // barycentric weights of the triangle's corners 1 and 2
    double refinement = 0;   // |Embree's float distance - t|: what the double refinement moved
    bool hit() const { return triangle != kMiss; }
};

// A triangle mesh's bounding-volume hierarchy, built once (Embree's
// robust, high-quality build: watertight along shared edges, which a
// bake needs so no ray slips between two triangles). Queries are
// thread-safe and deterministic: the same ray gives the same hit whatever
// the thread count, since Embree's build does not depend on it.
class Scene {
public:
    // `mesh` must be all triangles (triangulate() first). Positions are kept
    // by copy for the double-precision refinement. Errors:
    // Error(InvalidInput, name) for a mesh without faces, with polygons, or
    // with a position that is not finite. Cost: O(n log n) on all cores;
    // about 100 bytes per triangle.
    explicit Scene(const Mesh& mesh, const std::string& name = "");
    ~Scene();
    Scene(Scene&&) noexcept;
    Scene& operator=(Scene&&) noexcept;

    // The nearest hit with t in [t_min, t_max], or a miss. Back faces
    // count: a ray leaving the inside of a closed surface hits it.
    Hit intersect(const Ray& ray) const;
    // Many rays at once (Embree's stream interface): hits[i] for rays[i].
    // Coherent rays (neighbouring texels) traverse faster this way.
    void intersect(std::span<const Ray> rays, std::span<Hit> hits) const;

    // Whether anything lies on the ray with t in [t_min, t_max]; faster than
    // intersect when the distance does not matter.
    bool occluded(const Ray& ray) const;
    void occluded(std::span<const Ray> rays, std::span<uint8_t> blocked) const;

    size_t triangle_count() const;
    // Half the spacing of single-precision numbers at the scene's largest
    // coordinate (relative to its centre): the size of the distance errors
    // Embree's traversal can make, which the double refinement removes for
    // the hits it reports (not for which triangle was hit where two meet).
    double float_spacing() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The exact intersection of a ray's line with the plane of the triangle
// (p0, p1, p2) in double precision, or nullopt for a ray parallel to it:
// t along the ray and the barycentric weights of p1 and p2 (which may lie
// outside [0, 1]: the point is on the plane, not necessarily inside).
struct PlaneHit {
    double t, b1, b2;
};
std::optional<PlaneHit> intersect_plane(const Ray& ray, Vec3 p0, Vec3 p1, Vec3 p2);

}  // namespace meshtex::raycast
