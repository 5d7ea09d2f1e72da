// Internal: the limit surface of a mesh, evaluated face by face through
// OpenSubdiv's Bfr (its "BFR Overview"), with positions, unit normals and
// UVs in double.
#pragma once

#include "topology.h"

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/surface.h>
#include <opensubdiv/bfr/surfaceFactoryCache.h>

#include <memory>
#include <mutex>
#include <shared_mutex>
#include <vector>

namespace meshtex::subdiv {

namespace Bfr = OpenSubdiv::Bfr;

// Bfr's cache of irregular patches, safe to share between threads.
using ThreadSafeCache = Bfr::SurfaceFactoryCacheThreaded<std::shared_mutex, std::shared_lock<std::shared_mutex>,
                                                         std::unique_lock<std::shared_mutex>>;
using SurfaceFactory = Bfr::RefinerSurfaceFactory<ThreadSafeCache>;

// Bfr's limit surface is exact wherever its patches are regular and
// approximated by Gregory patches in a region of parametric size 2^-level
// around each extraordinary vertex (docs/subdivision.md), and near a
// semi-sharp crease until the level reaches its sharpness. So a face is
// prepared for the finest rate it will be sampled at: the level is chosen so
// that every sample but the extraordinary vertex itself (where the Gregory
// patch interpolates the exact limit) lies outside that region, and every
// semi-sharp crease is resolved.
class LimitSurface {
public:
    // The limit surface of `mesh` under `options` (levels and limit ignored).
    // Throws as describe_topology and create_refiner.
    LimitSurface(const Mesh& mesh, const SubdivideOptions& options, const std::string& name);

    const Far::TopologyLevel& base() const { return refiner_->GetLevel(0); }
    bool has_uv() const { return topology_.uv_channel >= 0; }
    int uv_channel() const { return topology_.uv_channel; }
    size_t angle_creases() const { return angle_creases_; }

    // One face's surfaces with their patch points, ready to evaluate.
    // Evaluation is const and needs no locks: faces may be prepared and
    // evaluated on several threads, each with its own Face.
    class Face {
    public:
        Bfr::Parameterization parameterization() const { return vertex_.GetParameterization(); }
        LimitPoint evaluate(const double st[2]) const;

    private:
        friend class LimitSurface;
        Bfr::Surface<double> vertex_, uv_;
        std::vector<double> vertex_points_, uv_points_;
        bool has_uv_ = false;
        Far::Index face_ = -1;   // what was prepared, and at which level
        int level_ = 0;
    };

    // Prepares `face` for sampling at up to `rate` segments per edge (a no-op
    // when `out` already holds it at that rate or finer). False for a face
    // without a limit surface (a hole, or a boundary face under
    // Boundary::None).
    bool prepare(Far::Index face, int rate, Face& out) const;

    static constexpr int max_level = 10;   // Bfr's deepest approximation level here

private:
    Topology topology_;
    size_t angle_creases_ = 0;
    std::unique_ptr<Far::TopologyRefiner> refiner_;
    // factories_[level - 1] approximates irregular regions at that level.
    std::vector<std::unique_ptr<SurfaceFactory>> factories_;
    std::vector<double> positions_, uvs_;
};

}  // namespace meshtex::subdiv
