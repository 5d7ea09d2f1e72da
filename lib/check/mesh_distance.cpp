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

// Sum of the distances of `from`'s vertices to the surface `to`.
double vertex_distance_sum(const CgalMesh& from, const CgalMesh& to) {
    Tree tree(faces(to).first, faces(to).second, to);
    tree.accelerate_distance_queries();
    double sum = 0;
    for (auto v : from.vertices()) sum += std::sqrt(tree.squared_distance(from.point(v)));
    return sum;
}

}  // namespace

MeshDistance compare_surfaces(const Mesh& a, const Mesh& b, double error_bound, const std::string& name_a,
                              const std::string& name_b, Diagnostics& diag) {
    if (!(error_bound > 0 && std::isfinite(error_bound)))
        throw Error(ExitStatus::Usage, "", "the Hausdorff error bound must be a finite positive number");
    CgalMesh sa = triangulated_surface(a, name_a, diag), sb = triangulated_surface(b, name_b, diag);
    MeshDistance d;
    d.error_bound = error_bound;
    d.a_to_b = PMP::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(sa, sb, error_bound);
    d.b_to_a = PMP::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(sb, sa, error_bound);
    d.hausdorff = std::max(d.a_to_b, d.b_to_a);
    double vertices = double(sa.number_of_vertices() + sb.number_of_vertices());
    d.mean = (vertex_distance_sum(sa, sb) + vertex_distance_sum(sb, sa)) / vertices;
    d.diagonal = length(bounding_box(a.positions).size());
    d.attributes = compare_meshes(a, b);
    d.vertices_a = a.vertex_count(), d.vertices_b = b.vertex_count();
    d.faces_a = a.face_count(), d.faces_b = b.face_count();
    return d;
}

}  // namespace meshtex::diff
