// Surface distances through CGAL's Polygon Mesh Processing: the one-sided
// bounded-error Hausdorff distance both ways, and each vertex's distance to
// the other surface from an AABB tree for the mean. CGAL stays in this one
// translation unit (built with -frounding-math).
#include <meshtex/adapters/cgal.h>
#include <meshtex/diff.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <fmt/format.h>

#include <algorithm>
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
VertexDistances vertex_distances(const CgalMesh& from, const CgalMesh& to) {
    Tree tree(faces(to).first, faces(to).second, to);
    tree.accelerate_distance_queries();
    VertexDistances d;
    for (auto v : from.vertices()) {
        const double distance = std::sqrt(tree.squared_distance(from.point(v)));
        d.sum += distance;
        d.max = std::max(d.max, distance);
    }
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
    double largest = 0;
    for (const Mesh* mesh : {&a, &b})
        for (Vec3 p : mesh->positions) largest = std::max({largest, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    return largest > 0 && std::isfinite(largest) ? std::ldexp(1.0, std::ilogb(largest)) : 1;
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
                              const std::string& name_b, Diagnostics& diag) {
    if (!(error_bound > 0 && std::isfinite(error_bound)))
        throw Error(ExitStatus::Usage, "", "the Hausdorff error bound must be a finite positive number");
    CgalMesh sa = triangulated_surface(a, name_a, diag), sb = triangulated_surface(b, name_b, diag);
    const double unit = common_unit(a, b);
    check_dynamic_range(a, b, unit, name_a, name_b);
    if (unit != 1) {
        scale_points(sa, 1 / unit);
        scale_points(sb, 1 / unit);
    }
    const VertexDistances from_a = vertex_distances(sa, sb), from_b = vertex_distances(sb, sa);
    // Each direction's bound from its own lower bound, so a surface close to
    // the other keeps the bound asked for even when the other is far away.
    const double bound_a = std::max(error_bound / unit, kRelativeErrorBound * from_a.max);
    const double bound_b = std::max(error_bound / unit, kRelativeErrorBound * from_b.max);
    MeshDistance d;
    d.error_bound = unit * std::max(bound_a, bound_b);
    d.a_to_b = unit * PMP::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(sa, sb, bound_a);
    d.b_to_a = unit * PMP::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(sb, sa, bound_b);
    d.hausdorff = std::max(d.a_to_b, d.b_to_a);
    double vertices = double(sa.number_of_vertices() + sb.number_of_vertices());
    d.mean = unit * ((from_a.sum + from_b.sum) / vertices);
    d.diagonal = diagonal_length(bounding_box(a.positions));
    d.attributes = compare_meshes(a, b);
    d.vertices_a = a.vertex_count(), d.vertices_b = b.vertex_count();
    d.faces_a = a.face_count(), d.faces_b = b.face_count();
    return d;
}

}  // namespace meshtex::diff
