// Internal to the projections (uv.h, "Projections"): the pieces project()
// in projection.cpp puts together. Not installed.
#pragma once

#include <meshtex/uv.h>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace meshtex::uv::detail {

// The eigenvector of the largest eigenvalue of the covariance of `positions`
// (taken relative to `center` in double, so far-away meshes lose nothing),
// signed so that its largest-magnitude component is positive. O(vertices).
Vec3 principal_axis(const std::vector<Vec3>& positions, Vec3 center);

// The four projections, called by project() on a mesh it has checked
// (faces, finite positions, non-zero extent) and cleared of UVs; each sets
// mesh.uv and fills `result` (whose center is set). `diagonal` is the
// bounding box's diagonal, the scale of every tolerance.
void project_sphere_or_cylinder(Mesh& mesh, const ProjectionOptions& options, const std::string& name,
                                double diagonal, ProjectionResult& result);
void project_planar(Mesh& mesh, const ProjectionOptions& options, const std::string& name, ProjectionResult& result);
void project_box(Mesh& mesh, ProjectionResult& result);

// Newell's normal of face f (not normalised; its length is twice the area
// of a planar face). Robust for non-planar and non-convex polygons.
Vec3 newell_normal(const Mesh& mesh, size_t f);

// What the sphere or cylinder formula gives each vertex: u wrapped to
// [0, 1), v, and whether the vertex is a pole (on the axis, so its u is
// undefined) and, for the sphere's centre, whether v is undefined too.
struct AngularVertices {
    std::vector<Vec2> uv;
    std::vector<uint8_t> pole;       // bit 0: u undefined, bit 1: v undefined
};

// Sphere and cylinder corner UVs with seams unwrapped and poles resolved
// (seams.cpp). `mapped[f]` false leaves face f's corners to the caller.
// Writes corner_uv for the mapped faces' corners; counts into `result`.
void unwrap_faces(const Mesh& mesh, const AngularVertices& vertices, const std::vector<uint8_t>& mapped,
                  std::vector<Vec2>& corner_uv, ProjectionResult& result);

// How face f must be split before its corners can be given u (seams.cpp):
// not at all, around a new vertex where the axis pierces it (its regular
// corners wind around the axis), or, when one corner is on the axis and
// the others still spread over more than half a turn, as a fan from that
// corner. Any other face whose corners spread over more than half a turn
// (a non-planar or non-convex face the axis passes through twice) is split
// around the pierce point too: a triangle with one pole corner always fits.
constexpr uint32_t no_split = UINT32_MAX;
constexpr uint32_t split_at_pierce_point = UINT32_MAX - 1;
// Returns no_split, split_at_pierce_point, or the face-local index of the
// pole corner to fan from.
uint32_t split_needed(const Mesh& mesh, const AngularVertices& vertices, size_t f);

// Splits every face with `split[f]` other than no_split (values from
// split_needed) into a fan of triangles: around a new vertex where the
// axis (through `center`) meets the face's plane, or from the given pole
// corner. The other face-varying channels are carried along; a new
// vertex's corner gets the normalised mean of the face's values. Fan
// triangles without area (an edge through the fan's centre) are left out.
// `face_flags` is carried along to the new faces. Returns the number of
// faces split.
size_t split_faces_at_axis(Mesh& mesh, const std::vector<uint32_t>& split, Vec3 center, Vec3 axis,
                           std::vector<uint8_t>& face_flags);

// Collects corner UVs into a deduplicated channel in corner order, so the
// result is deterministic. Corners given the same dense key share a value
// (the first one given); others share a value only when equal bit for bit.
class UvChannelBuilder {
public:
    UvChannelBuilder(size_t dense_keys, size_t corners);
    void set_keyed(size_t corner, size_t key, Vec2 uv);
    void set_exact(size_t corner, Vec2 uv);
    Channel finish() { return std::move(channel_); }

private:
    uint32_t add(Vec2 uv);
    struct BitsHash {
        size_t operator()(const std::pair<uint64_t, uint64_t>& k) const {
            return std::hash<uint64_t>()(k.first * 0x9E3779B97F4A7C15ull ^ k.second);
        }
    };
    Channel channel_{2, {}, {}};
    std::vector<uint32_t> keyed_;
    std::unordered_map<std::pair<uint64_t, uint64_t>, uint32_t, BitsHash> exact_;
};

}  // namespace meshtex::uv::detail
