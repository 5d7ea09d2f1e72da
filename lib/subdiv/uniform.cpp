// Uniform refinement through OpenSubdiv's Far: positions and face-varying
// channels interpolated in double, and the exact limit of the output
// vertices (docs/subdivision.md: Limit() applies the last level's
// vertex rule, so refine past every semi-sharp crease first).
#include "topology.h"

#include <opensubdiv/far/primvarRefiner.h>

#include <fmt/format.h>

#include <algorithm>

namespace meshtex::subdiv {

namespace {

using Far::Index;
using Refiner = Far::TopologyRefiner;
using PrimvarRefiner = Far::PrimvarRefinerReal<double>;

// The fields the messages name (core.h, above Error).
constexpr const char* kLevels = "subdiv::SubdivideOptions::levels";
constexpr const char* kLimit = "subdiv::SubdivideOptions::limit";
constexpr const char* kTolerance = "subdiv::SubdivideOptions::tolerance";
constexpr const char* kToleranceRelative = "subdiv::SubdivideOptions::tolerance_relative";

// A primvar of N doubles, in the shape PrimvarRefiner interpolates.
template <int N>
struct Value {
    double v[N];
    void Clear() { std::fill(v, v + N, 0.0); }
    void AddWithWeight(const Value& src, double weight) {
        for (int i = 0; i < N; ++i) v[i] += weight * src.v[i];
    }
};

// The values at level `keep` and at level `levels` (>= keep), each level
// refined from the one before; only two levels are alive at a time. When
// keep == levels the second is empty (the first holds them).
template <int N>
std::pair<std::vector<Value<N>>, std::vector<Value<N>>> refine_values(const Refiner& refiner, int keep, int levels,
                                                                      std::vector<Value<N>> base, int fvar_channel) {
    PrimvarRefiner primvars(refiner);
    std::vector<Value<N>> kept, current = std::move(base);
    if (keep == 0) kept = current;
    for (int level = 1; level <= levels; ++level) {
        const Far::TopologyLevel& child = refiner.GetLevel(level);
        size_t count = fvar_channel < 0 ? child.GetNumVertices() : child.GetNumFVarValues(fvar_channel);
        std::vector<Value<N>> next(count);
        const Value<N>* src = current.data();
        Value<N>* dst = next.data();   // Far takes the destination by reference
        if (fvar_channel < 0)
            primvars.Interpolate(level, src, dst);
        else
            primvars.InterpolateFaceVarying(level, src, dst, fvar_channel);
        current = std::move(next);
        if (level == keep && level < levels) kept = current;
    }
    if (keep == levels) return {std::move(current), {}};   // one level: no copy (.second empty)
    return {std::move(kept), std::move(current)};
}

// Positions refined straight from and into Vec3 storage, with no copy
// into Value<3> on either side: Far indexes these views and calls
// Clear/AddWithWeight on what they return.
struct PointRef {
    Vec3* p;
    void Clear() { *p = {}; }
    template <class Source>
    void AddWithWeight(const Source& s, double weight) {
        const Vec3& q = s.value();
        p->x += weight * q.x, p->y += weight * q.y, p->z += weight * q.z;
    }
    const Vec3& value() const { return *p; }
};
struct ConstPointRef {
    const Vec3* p;
    const Vec3& value() const { return *p; }
};
struct PointView {
    Vec3* points;
    PointRef operator[](Index i) const { return {points + i}; }
};
struct ConstPointView {
    const Vec3* points;
    ConstPointRef operator[](Index i) const { return {points + i}; }
};

// The positions at level `levels` (>= 1), each level refined from the one
// before; only two levels are alive at a time.
std::vector<Vec3> refine_positions(const Refiner& refiner, int levels, const std::vector<Vec3>& base) {
    PrimvarRefiner primvars(refiner);
    std::vector<Vec3> current;
    for (int level = 1; level <= levels; ++level) {
        std::vector<Vec3> next(size_t(refiner.GetLevel(level).GetNumVertices()));
        PointView dst{next.data()};
        primvars.Interpolate(level, ConstPointView{level == 1 ? base.data() : current.data()}, dst);
        current = std::move(next);
    }
    return current;
}

template <int N>
std::vector<Value<N>> channel_values(const Channel& channel) {
    std::vector<Value<N>> values(channel.value_count());
    for (size_t i = 0; i < values.size(); ++i) std::copy_n(channel.value(i), N, values[i].v);
    return values;
}

std::vector<Value<3>> position_values(const std::vector<Vec3>& positions) {
    std::vector<Value<3>> values(positions.size());
    for (size_t i = 0; i < positions.size(); ++i) values[i] = {{positions[i].x, positions[i].y, positions[i].z}};
    return values;
}

// The level-`to` vertex each level-`from` vertex becomes (a vertex's child
// vertex keeps its parametric location, so its limit is the parent's).
std::vector<Index> descendants(const Refiner& refiner, int from, int to) {
    std::vector<Index> vertex(refiner.GetLevel(from).GetNumVertices());
    for (size_t v = 0; v < vertex.size(); ++v) vertex[v] = Index(v);
    for (int level = from; level < to; ++level)
        for (Index& v : vertex) v = refiner.GetLevel(level).GetVertexChildVertex(v);
    return vertex;
}

void copy_faces(const Far::TopologyLevel& level, Mesh& out) {
    const size_t faces = size_t(level.GetNumFaces());
    out.face_offsets.resize(faces + 1);
    out.face_vertices.resize(size_t(level.GetNumFaceVertices()));
    uint32_t* to = out.face_vertices.data();
    out.face_offsets[0] = 0;
    for (size_t f = 0; f < faces; ++f) {
        const Far::ConstIndexArray vertices = level.GetFaceVertices(Index(f));
        for (int k = 0; k < vertices.size(); ++k) *to++ = uint32_t(vertices[k]);
        out.face_offsets[f + 1] = uint32_t(to - out.face_vertices.data());
    }
}

template <int N>
void copy_channel(const Far::TopologyLevel& level, int fvar_channel, const std::vector<Value<N>>& values,
                  Channel& out) {
    out.values.resize(values.size() * N);
    for (size_t i = 0; i < values.size(); ++i) std::copy_n(values[i].v, N, out.values.data() + i * N);
    out.indices.clear();
    out.indices.reserve(size_t(level.GetNumFaceVertices()));
    for (Index f = 0; f < level.GetNumFaces(); ++f)
        for (Index value : level.GetFaceFVarValues(f, fvar_channel)) out.indices.push_back(uint32_t(value));
}

// Sharpness that survives refinement, so the output can be refined again
// with the same look. Boundary and non-manifold edges are left out: their
// sharpness is what OpenSubdiv infers from the boundary options, not the
// user's. Corners are kept for the vertices that descend from the user's.
void copy_sharpness(const Refiner& refiner, int levels, const Mesh& base, Mesh& out) {
    const Far::TopologyLevel& level = refiner.GetLevel(levels);
    for (Index e = 0; e < level.GetNumEdges(); ++e) {
        float sharpness = level.GetEdgeSharpness(e);
        if (sharpness > 0 && level.GetEdgeFaces(e).size() == 2) {
            Far::ConstIndexArray ends = level.GetEdgeVertices(e);
            out.creases.push_back({uint32_t(ends[0]), uint32_t(ends[1]), double(sharpness)});
        }
    }
    std::vector<Index> child = descendants(refiner, 0, levels);
    for (const VertexCorner& corner : base.corners) {
        float sharpness = level.GetVertexSharpness(child[corner.vertex]);
        if (sharpness > 0) out.corners.push_back({uint32_t(child[corner.vertex]), double(sharpness)});
    }
}

// Limit evaluation refines uniformly to the level where every semi-sharp
// crease has decayed; past a budget that is too slow to be what the user
// wanted, so say so instead of running for minutes.
void check_limit_budget(const Mesh& mesh, const SubdivideResult& result, const std::string& name) {
    constexpr double max_faces = 16e6;
    double faces = double(mesh.face_count()) * std::pow(4.0, result.limit_levels);
    if (result.limit_levels > result.levels && faces > max_faces)
        throw Error(ExitStatus::Unsupported, name,
                    fmt::format("{0} needs {1} levels to get past crease sharpness {2:g}, about {3:.3g} faces; "
                                "lower the sharpness or drop {0}",
                                kLimit, result.limit_levels, result.max_sharpness, faces))
            .naming({kLimit});
}

// OpenSubdiv 3.5's Limit() sizes its mask buffers by the largest vertex
// valence in edges, so a vertex with more faces than edges (a non-manifold
// edge shared by more than two faces) overruns them. Refuse such meshes.
void check_limit_masks_fit(const Far::TopologyLevel& level, const std::string& name) {
    for (Index v = 0; v < level.GetNumVertices(); ++v)
        if (level.GetVertexFaces(v).size() > level.GetVertexEdges(v).size())
            throw Error(ExitStatus::Unsupported, name,
                        fmt::format("{0} is not supported on edges shared by more than two faces "
                                    "(OpenSubdiv 3.5's limit masks overflow there); subdivide without {0}",
                                    kLimit))
                .naming({kLimit});
}

}  // namespace

bool has_non_quads(const Mesh& mesh) {
    for (size_t f = 0; f < mesh.face_count(); ++f)
        if (mesh.face_size(f) != 4) return true;
    return false;
}

void check_subdivide_options(const SubdivideOptions& options) {
    if (options.levels < 0 || options.levels > 10)
        throw Error(ExitStatus::Usage, "", fmt::format("{} must be 0 to 10, not {}", kLevels, options.levels))
            .naming({kLevels});
    if (options.limit_normals && !options.limit && options.tolerance == 0)
        throw Error(ExitStatus::Usage, "", fmt::format("limit normals need {} or {}", kLimit, kTolerance))
            .naming({kLimit, kTolerance});
    if (!(options.tolerance >= 0 && options.tolerance < HUGE_VAL))
        throw Error(ExitStatus::Usage, "", "the tolerance must be a finite positive number");
    if (options.tolerance > 0 && options.max_faces == 0)
        throw Error(ExitStatus::Usage, "", "subdiv::SubdivideOptions::max_faces must be at least 1")
            .naming({"subdiv::SubdivideOptions::max_faces"});
    if (options.tolerance_relative && options.tolerance == 0)
        throw Error(ExitStatus::Usage, "", fmt::format("{} needs {}", kToleranceRelative, kTolerance))
            .naming({kToleranceRelative, kTolerance});
    if (options.tolerance > 0 && options.limit)
        throw Error(ExitStatus::Usage, "",
                    fmt::format("{} output already lies on the limit surface; drop {}", kTolerance, kLimit))
            .naming({kTolerance, kLimit});
    if (!(options.crease_angle_degrees >= 0 && options.crease_angle_degrees <= 180))
        throw Error(ExitStatus::Usage, "", "the crease angle must be 0 to 180 degrees");
}

SubdivideResult subdivide(const Mesh& mesh, const SubdivideOptions& options, const std::string& name,
                          Diagnostics& diag) {
    check_subdivide_options(options);

    if (mesh.face_count() == 0) throw Error(ExitStatus::InvalidInput, name, "the mesh has no faces to subdivide");
    if (options.tolerance > 0) return subdivide_to_tolerance(mesh, options, name, diag);

    SubdivideResult result;
    Topology topology = describe_topology(mesh, options, name, result.angle_creases);
    std::unique_ptr<Refiner> refiner = create_refiner(topology, options, name);

    result.levels = options.levels;
    result.max_sharpness = topology.max_finite_sharpness;
    // A vertex's limit is exact only once its neighbourhood has refined past
    // every semi-sharp crease (the sharpness decays by one per level), and
    // Catmull-Clark's limit masks hold only around quads, so a mesh with
    // other faces needs one level first.
    int mask_level = options.scheme == Scheme::CatmullClark && has_non_quads(mesh) ? 1 : 0;
    result.limit_levels = options.limit
        ? std::min(10, std::max({options.levels, mask_level, int(std::ceil(topology.max_finite_sharpness))}))
        : options.levels;
    check_limit_budget(mesh, result, name);
    // OpenSubdiv's refinement calls are single steps: the topology, the
    // positions, each further channel, then copying out.
    const size_t steps = 3 + (topology.uv_channel >= 0) + mesh.extra_uvs.size() +
                         (topology.normal_channel >= 0 && !options.limit_normals);
    ProgressCounter progress(options.progress, steps);
    Refiner::UniformOptions uniform(result.limit_levels);
    // Edges of the last level are needed for Limit() and to copy creases.
    uniform.fullTopologyInLastLevel = options.limit || !mesh.creases.empty() || !mesh.corners.empty() ||
                                      result.angle_creases > 0;
    refiner->RefineUniform(uniform);
    progress.add(1);

    // Without the limit only the output level's positions are needed, refined
    // straight into the output mesh; with it, that level's and the limit
    // level's.
    std::vector<Value<3>> positions, limit_positions;
    if (options.limit)
        std::tie(positions, limit_positions) =
            refine_values<3>(*refiner, result.levels, result.limit_levels, position_values(mesh.positions), -1);
    const Far::TopologyLevel& out_level = refiner->GetLevel(result.levels);
    progress.add(1);

    Mesh& out = result.mesh;
    copy_faces(out_level, out);
    if (!mesh.face_material.empty()) {
        // Child faces inherit their parent's material, level by level.
        out.materials = mesh.materials;
        out.face_material = mesh.face_material;
        for (int level = 1; level <= result.levels; ++level) {
            std::vector<uint32_t> children(size_t(refiner->GetLevel(level).GetNumFaces()));
            PrimvarRefiner(*refiner).InterpolateFaceUniform(level, out.face_material, children);
            out.face_material = std::move(children);
        }
    }
    if (options.limit) {
        out.positions.resize(size_t(out_level.GetNumVertices()));
        check_limit_masks_fit(refiner->GetLevel(result.limit_levels), name);
        const std::vector<Value<3>>& last = limit_positions.empty() ? positions : limit_positions;
        std::vector<Value<3>> limit(last.size()), du(last.size()), dv(last.size());
        Value<3>* p = limit.data();
        Value<3>* pu = du.data();
        Value<3>* pv = dv.data();
        PrimvarRefiner(*refiner).Limit(last.data(), p, pu, pv);
        std::vector<Index> child = descendants(*refiner, result.levels, result.limit_levels);
        for (size_t v = 0; v < out.positions.size(); ++v) {
            const double* p = limit[child[v]].v;
            out.positions[v] = {p[0], p[1], p[2]};
        }
        if (options.limit_normals) {
            out.normal.values.resize(out.positions.size() * 3);
            for (size_t v = 0; v < out.positions.size(); ++v) {
                const double *a = du[child[v]].v, *b = dv[child[v]].v;
                const Vec3 c = cross({a[0], a[1], a[2]}, {b[0], b[1], b[2]}), n = normalized(c, c);
                std::copy_n(&n.x, 3, out.normal.values.data() + v * 3);
            }
            out.normal.indices.assign(out.face_vertices.begin(), out.face_vertices.end());
        }
    } else {
        out.positions = result.levels == 0 ? mesh.positions : refine_positions(*refiner, result.levels, mesh.positions);
    }

    if (topology.uv_channel >= 0) {
        auto uv = refine_values<2>(*refiner, result.levels, result.levels, channel_values<2>(mesh.uv),
                                   topology.uv_channel).first;
        copy_channel(out_level, topology.uv_channel, uv, out.uv);
        progress.add(1);
    }
    out.extra_uvs.assign(mesh.extra_uvs.size(), Channel{2, {}, {}});
    for (size_t n = 0; n < mesh.extra_uvs.size(); ++n) {
        auto uv = refine_values<2>(*refiner, result.levels, result.levels, channel_values<2>(mesh.extra_uvs[n]),
                                   topology.extra_uv_channels[n]).first;
        copy_channel(out_level, topology.extra_uv_channels[n], uv, out.extra_uvs[n]);
        progress.add(1);
    }
    if (topology.normal_channel >= 0 && !options.limit_normals) {
        auto normals = refine_values<3>(*refiner, result.levels, result.levels, channel_values<3>(mesh.normal),
                                        topology.normal_channel).first;
        for (Value<3>& n : normals) {
            const Vec3 refined{n.v[0], n.v[1], n.v[2]}, u = normalized(refined, refined);
            n = {{u.x, u.y, u.z}};
        }
        copy_channel(out_level, topology.normal_channel, normals, out.normal);
        progress.add(1);
    }
    if (mesh.tangent.present())
        diag.warn("tangents were dropped: they do not fit the subdivided surface (recompute them)");
    if (!mesh.creases.empty() || !mesh.corners.empty() || result.angle_creases > 0)
        copy_sharpness(*refiner, result.levels, mesh, out);
    return result;
}

}  // namespace meshtex::subdiv
