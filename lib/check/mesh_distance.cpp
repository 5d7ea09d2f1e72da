// Surface distances: the one-sided Hausdorff distance both ways by bounded
// refinement (hausdorff.h), and the mean of the vertices' distances; and UVs
// compared at the closest surface point, through CGAL's AABB tree of the
// reference's triangles (CGAL stays in this and few other translation units).
#include <meshtex/adapters/cgal.h>
#include <meshtex/diff.h>

#include "closest_point.h"
#include "hausdorff.h"

#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <vector>
#include <cmath>

namespace meshtex::diff {

namespace {

// `mesh` triangulated, its positions divided by `unit`.
TriangleSoup triangle_soup(const Mesh& mesh, double unit, const std::string& name) {
    if (mesh.face_count() == 0) throw Error(ExitStatus::InvalidInput, name, "mesh has no faces to compare");
    TriangleSoup soup;
    soup.positions.reserve(mesh.positions.size());
    for (const Vec3& p : mesh.positions) soup.positions.push_back(p * (1 / unit));
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t c0 = mesh.face_begin(f);
        for (uint32_t k = 1; k + 1 < mesh.face_size(f); ++k)
            soup.triangles.push_back(
                {mesh.face_vertices[c0], mesh.face_vertices[c0 + k], mesh.face_vertices[c0 + k + 1]});
    }
    const bool has_area = std::any_of(soup.triangles.begin(), soup.triangles.end(), [&](const auto& t) {
        const Vec3 a = soup.positions[t[0]], b = soup.positions[t[1]], c = soup.positions[t[2]];
        return length(cross(b - a, c - a)) > 0;
    });
    if (!has_area) throw Error(ExitStatus::InvalidInput, name, "no face of the mesh has area to compare");
    return soup;
}

// Where the surfaces are apart, refining to an absolute 1e-9 on surfaces a
// unit apart costs far more than the answer needs: each direction's error
// is the one asked for or this fraction of its distance, whichever is larger.
constexpr double kRelativeErrorBound = 1e-4;

// The power of two nearest the largest coordinate magnitude of both meshes
// (1 for meshes at the origin). Distances square coordinate differences,
// which overflow from about 1e154 on; in units of this scale nothing
// overflows, and since the scale is a power of two every coordinate and
// distance is the unscaled one exactly, times it.
double common_unit(const Mesh& a, const Mesh& b) {
    return power_of_two_unit(std::max(largest_coordinate(a.positions), largest_coordinate(b.positions)));
}

// Distances are squared: in units of the common scale, a mesh smaller than
// this (a unit cube beside a vertex at 1e300) has squared distances that
// underflow, and the bounds cross. Such a pair is input double precision
// cannot compare.
constexpr double kSmallestScaledExtent = 0x1p-480;   // squares stay above 1e-289

void check_dynamic_range(const Mesh& a, const Mesh& b, double unit, const std::string& name_a,
                         const std::string& name_b) {
    const double extent_a = diagonal_length(bounding_box(a.positions)) / unit;
    const double extent_b = diagonal_length(bounding_box(b.positions)) / unit;
    const double smaller = std::min(extent_a, extent_b);
    if (smaller > 0 && smaller < kSmallestScaledExtent)
        throw Error(ExitStatus::InvalidInput, extent_a > extent_b ? name_a : name_b,
                    fmt::format("the meshes' sizes differ by a factor of {:.3g} (over 1e144): their squared distances "
                                "underflow double precision",
                                std::max(extent_a, extent_b) / smaller));
}

}  // namespace

MeshDistance compare_surfaces(const Mesh& a, const Mesh& b, double error_bound, const std::string& name_a,
                              const std::string& name_b, Diagnostics& diag, const ProgressSink& progress_sink) {
    if (!(error_bound > 0 && std::isfinite(error_bound)))
        throw Error(ExitStatus::Usage, "", "the Hausdorff error bound must be a finite positive number");
    const double unit = common_unit(a, b);
    check_dynamic_range(a, b, unit, name_a, name_b);
    const TriangleSoup sa = triangle_soup(a, unit, name_a), sb = triangle_soup(b, unit, name_b);
    ProgressCounter progress(progress_sink, sa.triangles.size() + sb.triangles.size());
    const OneSidedHausdorff from_a = one_sided_hausdorff(sa, sb, error_bound / unit, kRelativeErrorBound, progress);
    const OneSidedHausdorff from_b = one_sided_hausdorff(sb, sa, error_bound / unit, kRelativeErrorBound, progress);
    for (const auto& [side, name] : {std::pair{&from_a, &name_a}, std::pair{&from_b, &name_b}})
        if (side->stopped)
            diag.warn(fmt::format("the Hausdorff distance from {} was bounded only within {:.3g} (the refinement "
                                  "stopped at its budget of pieces)",
                                  *name, unit * (side->upper - side->lower)));
    MeshDistance d;
    d.a_to_b = unit * from_a.lower;
    d.b_to_a = unit * from_b.lower;
    d.hausdorff = std::max(d.a_to_b, d.b_to_a);
    d.achieved_error = unit * std::max(from_a.upper - from_a.lower, from_b.upper - from_b.lower);
    const double bound_used = std::max(error_bound / unit, kRelativeErrorBound * std::max(from_a.lower, from_b.lower));
    d.error_bound = std::max(unit * bound_used, d.achieved_error);
    d.mean = unit * ((from_a.vertex_sum + from_b.vertex_sum) / double(sa.positions.size() + sb.positions.size()));
    d.diagonal = diagonal_length(bounding_box(a.positions));
    d.attributes = compare_meshes(a, b);
    d.vertices_a = a.vertex_count(), d.vertices_b = b.vertex_count();
    d.faces_a = a.face_count(), d.faces_b = b.face_count();
    return d;
}

// ---------------------------------------------------------------------------
// UVs at the same surface point

namespace {

using Triangle = CgalKernel::Triangle_3;
using TriangleList = std::vector<Triangle>;
using TrianglePrimitive = CGAL::AABB_triangle_primitive<CgalKernel, TriangleList::const_iterator>;
using TriangleTree = CGAL::AABB_tree<CGAL::AABB_traits<CgalKernel, TrianglePrimitive>>;

Vec3 vec(const CgalKernel::Point_3& p) { return {p.x(), p.y(), p.z()}; }

// The reference's fan triangles, with each corner's UV.
struct UvTriangles {
    TriangleList triangles;
    std::vector<std::array<Vec2, 3>> uvs;
};

Vec2 corner_uv(const Mesh& mesh, uint32_t c) {
    const double* t = mesh.uv.value(mesh.uv.indices[c]);
    return {t[0], t[1]};
}

UvTriangles uv_triangles(const Mesh& mesh) {
    UvTriangles out;
    auto point = [&](uint32_t c) {
        const Vec3 p = mesh.positions[mesh.face_vertices[c]];
        return CgalKernel::Point_3(p.x, p.y, p.z);
    };
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t c0 = mesh.face_begin(f);
        for (uint32_t k = 1; k + 1 < mesh.face_size(f); ++k) {
            const Triangle t(point(c0), point(c0 + k), point(c0 + k + 1));
            if (t.is_degenerate()) continue;
            out.triangles.push_back(t);
            out.uvs.push_back({corner_uv(mesh, c0), corner_uv(mesh, c0 + k), corner_uv(mesh, c0 + k + 1)});
        }
    }
    return out;
}

// The largest singular value of the map from triangle t's plane to its UVs:
// how far its UVs move per unit moved along it.
double uv_stretch(const Triangle& t, const std::array<Vec2, 3>& uv) {
    const Vec3 e1 = vec(t[1]) - vec(t[0]), e2 = vec(t[2]) - vec(t[0]);
    const double l1 = length(e1);
    const Vec3 x = e1 * (1 / l1);
    const double e2x = dot(e2, x), e2y = length(e2 - x * e2x);
    if (!(l1 > 0) || !(e2y > 0)) return 0;
    // J = T P^-1 with P = [[l1, e2x], [0, e2y]] and T = [uv1 - uv0, uv2 - uv0].
    const Vec2 t1 = uv[1] - uv[0], t2 = uv[2] - uv[0];
    const double j00 = t1.x / l1, j10 = t1.y / l1;
    const double j01 = (t2.x - j00 * e2x) / e2y, j11 = (t2.y - j10 * e2x) / e2y;
    const double frobenius = j00 * j00 + j01 * j01 + j10 * j10 + j11 * j11, det = j00 * j11 - j01 * j10;
    return std::sqrt(0.5 * (frobenius + std::sqrt(std::max(0.0, frobenius * frobenius - 4 * det * det))));
}

struct UvMatch {
    double distance = HUGE_VAL;   // in the unit square
    double stretch = 0;           // of the reference triangle matched
};

// Triangle t's UV map, affine in its plane, extended to p (projected onto
// the plane): unclamped barycentric weights.
Vec2 extended_uv(const Triangle& t, const std::array<Vec2, 3>& uv, Vec3 p) {
    const Vec3 a = vec(t[0]), e1 = vec(t[1]) - a, e2 = vec(t[2]) - a, d = p - a;
    const double d00 = dot(e1, e1), d01 = dot(e1, e2), d11 = dot(e2, e2), d20 = dot(d, e1), d21 = dot(d, e2);
    const double denom = d00 * d11 - d01 * d01;
    if (!(denom > 0)) return uv[0];
    const double v = (d11 * d20 - d01 * d21) / denom, w = (d00 * d21 - d01 * d20) / denom;
    return uv[0] * (1 - v - w) + uv[1] * v + uv[2] * w;
}

double distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Of the triangles closest to p (within `tie` of the closest distance), the
// one whose UV there best fits `predicted` (the UV the face's own chart has
// there, so a corner on a seam takes the side its face lies on) and `uv`;
// its UV distance to `uv` and its stretch. A seam's jump J against the
// prediction's error e (the chart's non-affinity across the face): a right
// corner wins with 2e < 3J, a corner from the far side fails with e < J/2.
UvMatch match_corner(const TriangleTree& tree, const UvTriangles& reference, Vec3 p, Vec2 uv, Vec2 predicted,
                     double tie) {
    const CgalKernel::Point_3 query(p.x, p.y, p.z);
    const double nearest = std::sqrt(tree.squared_distance(query)) + tie;
    const CGAL::Bbox_3 box(p.x - nearest, p.y - nearest, p.z - nearest, p.x + nearest, p.y + nearest, p.z + nearest);
    std::vector<TriangleTree::Primitive_id> candidates;
    tree.all_intersected_primitives(box, std::back_inserter(candidates));
    UvMatch best;
    double best_fit = HUGE_VAL;
    for (TriangleTree::Primitive_id id : candidates) {
        const Triangle& t = *id;
        const size_t i = size_t(id - reference.triangles.begin());
        const Vec3 a = vec(t[0]), b = vec(t[1]), c = vec(t[2]);
        const auto w = closest_weights(p, a, b, c);
        const Vec3 q = a * w[0] + b * w[1] + c * w[2];
        if (length(q - p) > nearest) continue;
        const std::array<Vec2, 3>& t_uv = reference.uvs[i];
        const Vec2 at = t_uv[0] * w[0] + t_uv[1] * w[1] + t_uv[2] * w[2];
        // The corner's own UV breaks ties between the sides of a seam only
        // as far as the face's chart allows: the prediction weighs double.
        const double fit = distance(at, uv) + 2 * distance(at, predicted);
        if (fit < best_fit) {
            best_fit = fit;
            best = {distance(at, uv), uv_stretch(t, t_uv)};
        }
    }
    return best;
}

}  // namespace

UvDistance compare_uvs(const Mesh& reference, const Mesh& other, double tolerance, double allowed) {
    UvDistance d;
    if (!reference.uv.present() || !other.uv.present()) return d;
    const UvTriangles triangles = uv_triangles(reference);
    if (triangles.triangles.empty()) return d;
    TriangleTree tree(triangles.triangles.begin(), triangles.triangles.end());
    tree.accelerate_distance_queries();
    // Candidates: every triangle within float32 rounding (1e-6 of the
    // diagonal) and the allowed distance of the closest, so a corner on a
    // seam whose position a float32 round trip moved still finds its chart.
    const double tie = 1e-6 * diagonal_length(bounding_box(reference.positions)) + allowed;
    d.measured = true;
    double sum = 0;
    for (size_t f = 0; f < other.face_count(); ++f) {
        // The reference triangle under the face's centroid (inside the face,
        // away from the seams its corners may sit on), whose UV map extended
        // to each corner says which side of a seam the corner belongs to.
        Vec3 centroid;
        for (uint32_t c = other.face_begin(f); c < other.face_begin(f + 1); ++c)
            centroid = centroid + other.positions[other.face_vertices[c]];
        centroid = centroid * (1.0 / other.face_size(f));
        const auto under = tree.closest_point_and_primitive(CgalKernel::Point_3(centroid.x, centroid.y, centroid.z));
        const size_t chart_triangle = size_t(under.second - triangles.triangles.begin());
        for (uint32_t c = other.face_begin(f); c < other.face_begin(f + 1); ++c) {
            const Vec3 p = other.positions[other.face_vertices[c]];
            const Vec2 predicted =
                extended_uv(triangles.triangles[chart_triangle], triangles.uvs[chart_triangle], p);
            const UvMatch m = match_corner(tree, triangles, p, corner_uv(other, c), predicted, tie);
            if (!std::isfinite(m.distance)) continue;
            ++d.corners;
            sum += m.distance;
            if (m.distance > d.max) d.max = m.distance, d.worst_face = f;
            if (m.distance > tolerance + allowed * m.stretch) ++d.over;
        }
    }
    d.mean = d.corners ? sum / double(d.corners) : 0;
    return d;
}

}  // namespace meshtex::diff
