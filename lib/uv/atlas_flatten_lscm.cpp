// Chart flattening by CGAL's LSCM (Surface_mesh_parameterization), the one
// translation unit of the atlas that includes CGAL. Pinned on the border
// (docs/uv-mapping.md, "LSCM pinning"): CGAL's default Two_vertices_parameterizer_3
// pins the extremes of the bounding box's longest axis, which need not be
// border vertices and gives 1,856 flips on spothead; two border
// vertices far apart give none. CGAL returns OK on degenerate input, so the
// caller checks the result (check_chart) rather than trusting the code.
#include "atlas_internal.h"

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_sparse_matrix.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Two_vertices_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

namespace meshtex::uv {

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexIndex = SurfaceMesh::Vertex_index;
using HalfedgeIndex = SurfaceMesh::Halfedge_index;

// The chart as a Surface_mesh, or false when Surface_mesh refuses a face
// (the segmentation should never let that happen).
static bool build(const ChartMesh& chart, SurfaceMesh& sm) {
    for (const Vec3& p : chart.position) sm.add_vertex({p.x, p.y, p.z});
    for (const auto& t : chart.triangles)
        if (sm.add_face(VertexIndex(t[0]), VertexIndex(t[1]), VertexIndex(t[2])) == SurfaceMesh::null_face())
            return false;
    return true;
}

// The border loop's halfedges from `start`, or empty when the mesh has any
// other border loop (not a disk).
static std::vector<HalfedgeIndex> single_border(const SurfaceMesh& sm) {
    std::vector<HalfedgeIndex> loop;
    size_t border_halfedges = 0;
    for (HalfedgeIndex h : sm.halfedges())
        if (sm.is_border(h)) {
            if (loop.empty())
                for (HalfedgeIndex g = h; loop.empty() || g != h; g = sm.next(g)) loop.push_back(g);
            ++border_halfedges;
        }
    if (border_halfedges != loop.size()) loop.clear();
    return loop;
}

static double distance2(const Kernel::Point_3& a, const Kernel::Point_3& b) { return CGAL::squared_distance(a, b); }

// Two border vertices far apart: the farthest from the first, then the
// farthest from that, by rounded distances (decision_key; ties: first along
// the loop, which starts where the chart's face order puts it). The pins
// get fixed UVs, so with them the chart's UVs depend on its own shape only,
// not on how the mesh was moved or turned.
static std::pair<VertexIndex, VertexIndex> far_pins(const SurfaceMesh& sm, const std::vector<HalfedgeIndex>& loop) {
    auto farthest = [&](VertexIndex from) {
        std::vector<double> d(loop.size());
        double largest = 0;
        for (size_t i = 0; i < loop.size(); ++i)
            d[i] = distance2(sm.point(sm.target(loop[i])), sm.point(from)), largest = std::max(largest, d[i]);
        VertexIndex best = sm.target(loop[0]);
        int64_t best_key = -1;
        for (size_t i = 0; i < loop.size() && largest > 0; ++i)
            if (const int64_t key = decision_key(d[i], largest); key > best_key) best_key = key, best = sm.target(loop[i]);
        return best;
    };
    const VertexIndex a = farthest(sm.target(loop[0]));
    return {a, farthest(a)};
}

std::optional<std::vector<Vec2>> flatten_lscm(const ChartMesh& chart) {
    SurfaceMesh sm;
    if (!build(chart, sm)) return std::nullopt;
    const std::vector<HalfedgeIndex> loop = single_border(sm);
    if (loop.size() < 3) return std::nullopt;
    const auto [pin_a, pin_b] = far_pins(sm, loop);
    if (pin_a == pin_b) return std::nullopt;
    using Border = SMP::Two_vertices_parameterizer_3<SurfaceMesh>;
    // A direct sparse solver: CGAL's default without CGAL_EIGEN3_ENABLED is
    // OpenNL's conjugate gradients to a residual of 1e-6, whose iteration
    // count, and so the UVs in their sixth digit, change with the mesh's
    // scale; LDLT gives the same UVs to rounding (and is faster here).
    using Solver = CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_symmetric_matrix<double>::EigenType>>;
    using Lscm = SMP::LSCM_parameterizer_3<SurfaceMesh, Border, Solver>;
    auto uv = sm.add_property_map<VertexIndex, Kernel::Point_2>("v:uv").first;
    // The codes are compared, never printed: CGAL 5.5's message table is one
    // short and names the wrong error from code 4 on.
    if (SMP::parameterize(sm, Lscm(Border(pin_a, pin_b)), loop[0], uv) != SMP::OK) return std::nullopt;
    std::vector<Vec2> result(chart.position.size());
    for (VertexIndex v : sm.vertices()) result[v] = {uv[v].x(), uv[v].y()};
    return result;
}

}  // namespace meshtex::uv
