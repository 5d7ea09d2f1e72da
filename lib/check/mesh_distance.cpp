// Surface distances through CGAL's Polygon Mesh Processing: the one-sided
// bounded-error Hausdorff distance both ways, and each vertex's distance to
// the other surface from an AABB tree for the mean; and UVs compared at the
// closest surface point, through an AABB tree of the reference's triangles. CGAL stays in this one
// translation unit (built with -frounding-math).
#include <meshtex/adapters/cgal.h>
#include <meshtex/diff.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <vector>
#include <cmath>

namespace meshtex::diff {

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<CgalMesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<CgalKernel, Primitive>>;

CgalMesh triangulated_surface(const Mesh& mesh, const std::string& name, Diagnostics& diag) {
    if (mesh.face_count() == 0) throw Error(ExitStatus::InvalidInput, name, "mesh has no faces to compare");
    Mesh copy;
    copy.positions = mesh.positions;
    copy.face_offsets = mesh.face_offsets;
    copy.face_vertices = mesh.face_vertices;
    triangulate(copy);
    Diagnostics local;
    CgalMesh sm = to_cgal(copy, local);
    for (const std::string& w : local.warnings) diag.warn(name + ": " + w);
    if (sm.number_of_faces() == 0) throw Error(ExitStatus::InvalidInput, name, "no face of the mesh could be compared");
    return sm;
}

struct VertexDistances {
    double sum = 0, max = 0;
};

// The distances of `from`'s vertices to the surface `to`: their sum (for the
// mean) and their largest, a lower bound on the one-sided Hausdorff distance.
VertexDistances vertex_distances(const CgalMesh& from, const CgalMesh& to, ProgressCounter& progress) {
    Tree tree(faces(to).first, faces(to).second, to);
    tree.accelerate_distance_queries();
    VertexDistances d;
    size_t measured = 0;
    for (auto v : from.vertices()) {
        const double distance = std::sqrt(tree.squared_distance(from.point(v)));
        d.sum += distance;
        d.max = std::max(d.max, distance);
        if (++measured % 1024 == 0) progress.add(1024);
    }
    progress.add(measured % 1024);
    return d;
}

// CGAL's bounded-error refinement costs about distance / bound where the
// surfaces are apart: an absolute 1e-9 on surfaces a unit apart takes
// minutes. Each direction's bound is the one asked for, or this fraction of
// that direction's vertex lower bound on the distance when that is larger;
// the larger of the two is reported as the result's bound.
constexpr double kRelativeErrorBound = 1e-4;

// The power of two nearest the largest coordinate magnitude of both meshes
// (1 for meshes at the origin). CGAL's distances square coordinate
// differences, which overflow from about 1e154 on, and its bounded-error
// refinement then never ends; in units of this scale nothing overflows,
// and since the scale is a power of two every coordinate and distance is
// the unscaled one exactly, times it.
double common_unit(const Mesh& a, const Mesh& b) {
    return power_of_two_unit(std::max(largest_coordinate(a.positions), largest_coordinate(b.positions)));
}

// Distances are squared inside CGAL: in units of the common scale, a mesh
// smaller than this (a unit cube beside a vertex at 1e300) has squared
// distances that underflow, and CGAL's bounds cross. Such a pair is input
// double precision cannot compare.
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

void scale_points(CgalMesh& mesh, double factor) {
    for (auto v : mesh.vertices()) {
        const auto& p = mesh.point(v);
        mesh.point(v) = {p.x() * factor, p.y() * factor, p.z() * factor};
    }
}

}  // namespace

MeshDistance compare_surfaces(const Mesh& a, const Mesh& b, double error_bound, const std::string& name_a,
                              const std::string& name_b, Diagnostics& diag, const ProgressSink& progress_sink) {
    if (!(error_bound > 0 && std::isfinite(error_bound)))
        throw Error(ExitStatus::Usage, "", "the Hausdorff error bound must be a finite positive number");
    CgalMesh sa = triangulated_surface(a, name_a, diag), sb = triangulated_surface(b, name_b, diag);
    const double unit = common_unit(a, b);
    check_dynamic_range(a, b, unit, name_a, name_b);
    if (unit != 1) {
        scale_points(sa, 1 / unit);
        scale_points(sb, 1 / unit);
    }
    const size_t hausdorff_a = 10 * sa.number_of_faces(), hausdorff_b = 10 * sb.number_of_faces();
    ProgressCounter progress(progress_sink, sa.number_of_vertices() + sb.number_of_vertices() + hausdorff_a + hausdorff_b);
    const VertexDistances from_a = vertex_distances(sa, sb, progress), from_b = vertex_distances(sb, sa, progress);
    // Each direction's bound from its own lower bound, so a surface close to
    // the other keeps the bound asked for even when the other is far away.
    const double bound_a = std::max(error_bound / unit, kRelativeErrorBound * from_a.max);
    const double bound_b = std::max(error_bound / unit, kRelativeErrorBound * from_b.max);
    MeshDistance d;
    d.error_bound = unit * std::max(bound_a, bound_b);
    d.a_to_b = unit * PMP::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(sa, sb, bound_a);
    progress.add(hausdorff_a);
    d.b_to_a = unit * PMP::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(sb, sa, bound_b);
    progress.add(hausdorff_b);
    d.hausdorff = std::max(d.a_to_b, d.b_to_a);
    double vertices = double(sa.number_of_vertices() + sb.number_of_vertices());
    d.mean = unit * ((from_a.sum + from_b.sum) / vertices);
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

// The point of triangle abc closest to p, as barycentric weights (the
// regions of Ericson, Real-Time Collision Detection, 5.1.5).
std::array<double, 3> closest_weights(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
    const Vec3 bp = p - b;
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const double v = d1 / (d1 - d3);
        return {1 - v, v, 0};
    }
    const Vec3 cp = p - c;
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const double w = d2 / (d2 - d6);
        return {1 - w, 0, w};
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {0, 1 - w, w};
    }
    const double denom = 1 / (va + vb + vc);
    const double v = vb * denom, w = vc * denom;
    return {1 - v - w, v, w};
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
