// The limit surface through Bfr::RefinerSurfaceFactory. Its cache shares one
// irregular patch between faces of the same neighbourhood topology, which is
// most of the work on a mesh of triangles (every face next to an
// extraordinary vertex); it is left off for meshes with a valence-2 interior
// vertex, where OpenSubdiv 3.5.0 can share a cached patch wrongly (upstream
// PR #1353).
#include "limit_surface.h"

#include <algorithm>
#include <cmath>

namespace meshtex::subdiv {

namespace {

bool has_interior_valence_two(const Far::TopologyLevel& level) {
    for (Far::Index v = 0; v < level.GetNumVertices(); ++v)
        if (level.GetVertexFaces(v).size() == 2 && !level.IsVertexBoundary(v)) return true;
    return false;
}

using PointDescriptor = Bfr::Surface<double>::PointDescriptor;

Vec3 to_vec(const double* p) { return {p[0], p[1], p[2]}; }

}  // namespace

LimitSurface::LimitSurface(const Mesh& mesh, const SubdivideOptions& options, const std::string& name)
    : topology_(describe_topology(mesh, options, name, angle_creases_)),
      refiner_(create_refiner(topology_, options, name)) {
    int crease_level = std::min(max_level, int(std::ceil(topology_.max_finite_sharpness)));
    bool cache = !has_interior_valence_two(refiner_->GetLevel(0));
    for (int level = 1; level <= max_level; ++level) {
        Bfr::SurfaceFactory::Options factory_options;
        factory_options.EnableCaching(cache);
        factory_options.SetApproxLevelSmooth(level);
        factory_options.SetApproxLevelSharp(std::max(level, crease_level));
        factory_options.SetDefaultFVarID(std::max(topology_.uv_channel, 0));
        factories_.push_back(std::make_unique<SurfaceFactory>(*refiner_, factory_options));
    }
    positions_.reserve(mesh.positions.size() * 3);
    for (Vec3 p : mesh.positions) positions_.insert(positions_.end(), {p.x, p.y, p.z});
    if (has_uv()) uvs_ = mesh.uv.values;
}

bool LimitSurface::prepare(Far::Index face, int rate, Face& out) const {
    // Samples lie at least 1/(2 rate) from a corner; keep the approximated
    // region, 2^-level wide, inside a quarter of that.
    int level = 3;
    while ((1 << (level - 3)) < rate && level < max_level) ++level;
    if (out.face_ == face && out.level_ >= level) return true;
    out.face_ = -1;
    const SurfaceFactory& factory = *factories_[size_t(level - 1)];
    if (!factory.InitVertexSurface(face, &out.vertex_)) return false;
    PointDescriptor xyz(3);
    out.vertex_points_.resize(size_t(out.vertex_.GetNumPatchPoints()) * 3);
    out.vertex_.PreparePatchPoints(positions_.data(), xyz, out.vertex_points_.data(), xyz);
    out.has_uv_ = has_uv() && factory.InitFaceVaryingSurface(face, &out.uv_);
    if (out.has_uv_) {
        PointDescriptor st(2);
        out.uv_points_.resize(size_t(out.uv_.GetNumPatchPoints()) * 2);
        out.uv_.PreparePatchPoints(uvs_.data(), st, out.uv_points_.data(), st);
    }
    out.face_ = face;
    out.level_ = level;
    return true;
}

LimitPoint LimitSurface::Face::evaluate(const double st[2]) const {
    PointDescriptor xyz(3);
    double p[3], du[3], dv[3];
    vertex_.Evaluate(st, vertex_points_.data(), xyz, p, du, dv);
    LimitPoint point;
    point.position = to_vec(p);
    point.normal = normalized(cross(to_vec(du), to_vec(dv)));
    if (point.normal == Vec3{}) {
        // A degenerate tangent plane (a collapsed corner): take the normal a
        // hair inside the face, where the derivatives are independent.
        double centre[2], nudged[2];
        parameterization().GetCenterCoord(centre);
        for (int i = 0; i < 2; ++i) nudged[i] = st[i] + 1e-7 * (centre[i] - st[i]);
        vertex_.Evaluate(nudged, vertex_points_.data(), xyz, p, du, dv);
        point.normal = normalized(cross(to_vec(du), to_vec(dv)));
    }
    if (has_uv_) uv_.Evaluate(st, uv_points_.data(), PointDescriptor(2), point.uv);
    return point;
}

}  // namespace meshtex::subdiv
