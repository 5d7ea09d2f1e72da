// The Mesh described to OpenSubdiv (Far::TopologyDescriptor) and the
// refiner built from it, with every Sdc option set explicitly.
#include "topology.h"

#include <meshtex/edge_map.h>

#include <opensubdiv/far/error.h>
#include <opensubdiv/far/topologyRefinerFactory.h>
#include <opensubdiv/sdc/crease.h>

#include <fmt/format.h>

#include <mutex>
#include <numbers>

namespace meshtex::subdiv {

namespace {

namespace Sdc = OpenSubdiv::Sdc;

// OpenSubdiv reports why it rejects a topology through a process-wide
// callback (printf by default); keep the last message for our error line.
thread_local std::string last_far_error;

void remember_far_error(Far::ErrorType, const char* message) { last_far_error = message ? message : ""; }

void install_error_callback() {
    static std::once_flag once;
    std::call_once(once, [] { Far::SetErrorCallback(remember_far_error); });
}

void check_scheme_accepts(const Mesh& mesh, Scheme scheme, const std::string& name) {
    if (scheme != Scheme::Loop) return;
    for (size_t f = 0; f < mesh.face_count(); ++f)
        if (mesh.face_size(f) != 3)
            throw Error(ExitStatus::InvalidInput, name,
                        fmt::format("the loop scheme needs triangles, but this face has {} corners (triangulate first, "
                                    "or use catmull-clark)", mesh.face_size(f)),
                        fmt::format("face {}", f));
}

Vec3 face_normal(const Mesh& mesh, size_t f) {
    // Newell's method: robust for non-planar polygons.
    Vec3 n;
    uint32_t begin = mesh.face_begin(f), size = mesh.face_size(f);
    for (uint32_t i = 0; i < size; ++i) {
        Vec3 a = mesh.positions[mesh.face_vertices[begin + i]];
        Vec3 b = mesh.positions[mesh.face_vertices[begin + (i + 1) % size]];
        n = n + cross(a, b);
    }
    return n;
}

// Edges used by exactly two faces whose normals differ by more than the
// angle become infinitely sharp creases.
std::vector<EdgeCrease> angle_creases(const Mesh& mesh, double degrees) {
    std::vector<EdgeCrease> creases;
    if (degrees <= 0) return creases;
    double cos_limit = std::cos(degrees * std::numbers::pi / 180);
    EdgeMap edges = build_edge_map(mesh);
    for (size_t e = 0; e < edges.edge_count(); ++e) {
        if (edges.use_count(e) != 2) continue;
        Vec3 a = face_normal(mesh, edges.sides[edges.side_offsets[e]].face);
        Vec3 b = face_normal(mesh, edges.sides[edges.side_offsets[e] + 1].face);
        double la = length(a), lb = length(b);
        if (la > 0 && lb > 0 && dot(a, b) < cos_limit * la * lb)
            creases.push_back({edges.edges[e].v0, edges.edges[e].v1, Sdc::Crease::SHARPNESS_INFINITE});
    }
    return creases;
}

Far::TopologyDescriptor::FVarChannel fvar_channel(const Channel& channel, std::vector<Far::Index>& indices) {
    indices.assign(channel.indices.begin(), channel.indices.end());
    Far::TopologyDescriptor::FVarChannel fvar;
    fvar.numValues = int(channel.value_count());
    fvar.valueIndices = indices.data();
    return fvar;
}

Sdc::Options sdc_options(const SubdivideOptions& options) {
    Sdc::Options sdc;
    sdc.SetVtxBoundaryInterpolation(options.boundary == Boundary::None ? Sdc::Options::VTX_BOUNDARY_NONE
                                    : options.boundary == Boundary::Edge ? Sdc::Options::VTX_BOUNDARY_EDGE_ONLY
                                                                         : Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
    // UvInterpolation lists the modes in OpenSubdiv's own order.
    sdc.SetFVarLinearInterpolation(Sdc::Options::FVarLinearInterpolation(int(options.uv_interpolation)));
    sdc.SetCreasingMethod(Sdc::Options::CREASE_UNIFORM);
    sdc.SetTriangleSubdivision(options.triangle_rule == TriangleRule::Smooth ? Sdc::Options::TRI_SUB_SMOOTH
                                                                             : Sdc::Options::TRI_SUB_CATMARK);
    return sdc;
}

Sdc::SchemeType scheme_type(Scheme scheme) {
    switch (scheme) {
    case Scheme::Loop: return Sdc::SCHEME_LOOP;
    case Scheme::Bilinear: return Sdc::SCHEME_BILINEAR;
    case Scheme::CatmullClark: break;
    }
    return Sdc::SCHEME_CATMARK;
}

double finite_part(double sharpness) { return sharpness < Sdc::Crease::SHARPNESS_INFINITE ? sharpness : 0; }

}  // namespace

Topology describe_topology(const Mesh& mesh, const SubdivideOptions& options, const std::string& name,
                           size_t& angle_crease_count) {
    check_scheme_accepts(mesh, options.scheme, name);
    Topology t;
    t.face_sizes.resize(mesh.face_count());
    for (size_t f = 0; f < mesh.face_count(); ++f) t.face_sizes[f] = int(mesh.face_size(f));
    t.face_vertices.assign(mesh.face_vertices.begin(), mesh.face_vertices.end());

    std::vector<EdgeCrease> creases = mesh.creases;
    std::vector<EdgeCrease> by_angle = angle_creases(mesh, options.crease_angle_degrees);
    angle_crease_count = by_angle.size();
    creases.insert(creases.end(), by_angle.begin(), by_angle.end());
    for (const EdgeCrease& c : creases) {
        t.crease_pairs.push_back(Far::Index(c.v0));
        t.crease_pairs.push_back(Far::Index(c.v1));
        t.crease_weights.push_back(float(c.sharpness));
        t.max_finite_sharpness = std::max(t.max_finite_sharpness, finite_part(c.sharpness));
    }
    for (const VertexCorner& c : mesh.corners) {
        t.corner_vertices.push_back(Far::Index(c.vertex));
        t.corner_weights.push_back(float(c.sharpness));
        t.max_finite_sharpness = std::max(t.max_finite_sharpness, finite_part(c.sharpness));
    }
    if (mesh.uv.present()) {
        t.uv_channel = int(t.channels.size());
        t.channels.push_back(fvar_channel(mesh.uv, t.uv_indices));
    }
    if (mesh.normal.present()) {
        t.normal_channel = int(t.channels.size());
        t.channels.push_back(fvar_channel(mesh.normal, t.normal_indices));
    }
    // Each set's indices are a vector of their own, which keeps its buffer
    // (that the channel points at) when the outer vector grows.
    t.extra_uv_indices.resize(mesh.extra_uvs.size());
    for (size_t n = 0; n < mesh.extra_uvs.size(); ++n) {
        t.extra_uv_channels.push_back(int(t.channels.size()));
        t.channels.push_back(fvar_channel(mesh.extra_uvs[n], t.extra_uv_indices[n]));
    }

    Far::TopologyDescriptor& d = t.descriptor;
    d.numVertices = int(mesh.vertex_count());
    d.numFaces = int(mesh.face_count());
    d.numVertsPerFace = t.face_sizes.data();
    d.vertIndicesPerFace = t.face_vertices.data();
    d.numCreases = int(t.crease_weights.size());
    d.creaseVertexIndexPairs = t.crease_pairs.data();
    d.creaseWeights = t.crease_weights.data();
    d.numCorners = int(t.corner_weights.size());
    d.cornerVertexIndices = t.corner_vertices.data();
    d.cornerWeights = t.corner_weights.data();
    d.numFVarChannels = int(t.channels.size());
    d.fvarChannels = t.channels.data();
    return t;
}

std::unique_ptr<Far::TopologyRefiner> create_refiner(const Topology& topology, const SubdivideOptions& options,
                                                     const std::string& name) {
    install_error_callback();
    last_far_error.clear();
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    Factory::Options factory_options(scheme_type(options.scheme), sdc_options(options));
    std::unique_ptr<Far::TopologyRefiner> refiner(Factory::Create(topology.descriptor, factory_options));
    if (!refiner)
        throw Error(ExitStatus::InvalidInput, name,
                    "OpenSubdiv rejected the mesh: " + (last_far_error.empty() ? std::string("invalid topology")
                                                                               : last_far_error));
    return refiner;
}

}  // namespace meshtex::subdiv
