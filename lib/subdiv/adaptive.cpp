// Adaptive tessellation of a limit surface. Each base face gets the smallest
// rate (segments per edge) at which every facet of its uniform tessellation
// meets the tolerance; each base edge takes the larger rate of its faces, so
// the two faces put the same points on it and the output is watertight.
// A quad or triangle face that no rate up to the cap meets is cut into
// cells of its domain instead (domain_quadtree.h); the edges it shares are
// then cut as its cells' sides ask. Points on shared edges and corners are evaluated once,
// by the first face in face order, so the result does not depend on the
// thread count.
#include "adaptive.h"

#include "domain_quadtree.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace meshtex::subdiv {

namespace {

using Far::Index;

FacePatch tessellate(const LimitSurface::Face& face, std::vector<int> rates, const FacetError& measure) {
    FacePatch patch = tessellation_pattern(face, std::move(rates));
    measure_patch(face, patch, measure);
    return patch;
}

// The error of face f's uniform tessellation at `rate`; `face` is scratch.
double uniform_error(const LimitSurface& surface, Index f, int rate, LimitSurface::Face& face,
                     const FacetError& measure) {
    surface.prepare(f, rate, face);
    int edges = face.parameterization().GetFaceSize();
    return tessellate(face, std::vector<int>(size_t(edges) + 1, rate), measure).error;
}

// A face's rate for the tolerance and the uniform level it needs.
struct FaceNeed {
    bool has_limit = false;
    int rate = 1;
    bool met = true;
    int dyadic_level = 0;   // 2^level segments per edge: the coarsest power of two not known to fail
    // Set when no rate up to the cap met the tolerance on a quad or triangle
    // face: its domain cut into cells (domain_quadtree.h); rate is then the
    // finest spacing's.
    std::shared_ptr<const DomainQuadtree> tree;
};

// Splits the domain of a face whose best uniform rate failed. Below the
// rate cap, Bfr's Gregory patches near an extraordinary vertex are of the
// deepest level, 2^-10 of the face: the distance measured there is to that
// approximation, which the 1/lambda law puts near 1e-6 of the diagonal on a
// valence-3 cube (docs/subdivision.md), well below any tolerance one asks.
void split_domain(const LimitSurface& surface, Index f, const AdaptiveOptions& options, const FacetError& measure,
                  FacetBudget& budget, FaceNeed& need) {
    LimitSurface::Face face;
    surface.prepare(f, 1 << DomainQuadtree::max_depth, face);
    auto tree = std::make_shared<DomainQuadtree>();
    if (!build_quadtree(face, options.tolerance, measure, budget, *tree)) return;   // over budget: the run is redone
    need.met = tree->met;
    need.dyadic_level = tree->finest_level();
    need.rate = 1 << need.dyadic_level;
    need.tree = std::move(tree);
}

// A split face whose facets beside finer neighbours fail: its cells that
// hold them are refined.
void refine_failing_leaves(const LimitSurface& surface, Index f, const FacePatch& patch,
                           const AdaptiveOptions& options, const FacetError& measure, FacetBudget& budget,
                           FaceNeed& need) {
    LimitSurface::Face face;
    surface.prepare(f, 1 << DomainQuadtree::max_depth, face);
    std::vector<uint32_t> failing;
    for (size_t k = 0; k < patch.facets.size(); k += 4)
        if (facet_error(face, patch, &patch.facets[k], measure) > options.tolerance)
            failing.push_back(patch.pieces[k / 4]);
    auto tree = std::make_shared<DomainQuadtree>(*need.tree);
    refine_leaves(face, options.tolerance, measure, failing, budget, *tree);
    need.met = tree->met;
    need.dyadic_level = tree->finest_level();
    need.rate = 1 << need.dyadic_level;
    need.tree = std::move(tree);
}

FaceNeed find_need(const LimitSurface& surface, Index f, const AdaptiveOptions& options,
                   const FacetError& measure, FacetBudget& budget) {
    FaceNeed need;
    LimitSurface::Face face;
    if (!surface.prepare(f, 1, face)) return need;
    need.has_limit = true;
    auto error_at = [&](int rate) { return uniform_error(surface, f, rate, face, measure); };
    double error = error_at(1);
    // Away from features the error falls as the square of the rate, so each
    // step jumps to the rate that law predicts, and at least one further;
    // then bisection finds the smallest passing rate above the last failure.
    int failed = 0;
    while (error > options.tolerance && need.rate < options.max_rate) {
        failed = need.rate;
        int next = int(std::ceil(need.rate * std::sqrt(error / options.tolerance)));
        need.rate = std::min(options.max_rate, std::max(need.rate + 1, next));
        error = error_at(need.rate);
    }
    if (error <= options.tolerance) {
        while (need.rate - failed > 1) {
            int middle = (failed + need.rate) / 2;
            if (error_at(middle) <= options.tolerance)
                need.rate = middle;
            else
                failed = middle;
        }
        error = 0;   // need.rate passed
    }
    need.met = error <= options.tolerance;
    while ((1 << need.dyadic_level) < need.rate) ++need.dyadic_level;
    // The rate search can overshoot a power of two: come down while the
    // smaller one also passes, so the uniform figure is not overstated.
    while (need.dyadic_level > 0 &&
           error_at(1 << (need.dyadic_level - 1)) <= options.tolerance)
        --need.dyadic_level;
    if (!need.met && options.split && splittable(face)) {
        split_domain(surface, f, options, measure, budget, need);
        return need;
    }
    budget.spend(size_t(need.rate) * size_t(need.rate));
    return need;
}

// Output indices of the points shared between faces: base corners, and the
// points inside base edges (stored from the edge's first vertex to its second).
class SharedPoints {
public:
    explicit SharedPoints(const Far::TopologyLevel& base)
        : corner_(size_t(base.GetNumVertices()), unset), edge_first_(size_t(base.GetNumEdges()), unset) {}

    static constexpr uint32_t unset = UINT32_MAX;

    uint32_t& corner(Index v) { return corner_[size_t(v)]; }
    // The first output index of edge e's inner points, reserving `count` of them.
    uint32_t edge_points(Index e, uint32_t count, uint32_t& next) {
        uint32_t& first = edge_first_[size_t(e)];
        if (first == unset) {
            first = next;
            next += count;
        }
        return first;
    }
    bool edge_known(Index e) const { return edge_first_[size_t(e)] != unset; }

private:
    std::vector<uint32_t> corner_, edge_first_;
};

// Builds the output mesh from every face's patch.
class Assembler {
public:
    Assembler(const LimitSurface& surface, const AdaptiveOptions& options, Mesh& out)
        : surface_(surface), base_(surface.base()), options_(options), out_(out), shared_(base_),
          uv_corner_(options.uvs && surface.has_uv() ? size_t(base_.GetNumFVarValues(surface.uv_channel())) : 0,
                     SharedPoints::unset) {}

    void add(Index f, const FacePatch& patch) {
        std::vector<uint32_t> vertex = vertex_indices(f, patch);
        std::vector<uint32_t> uv = uv_indices(f, patch);
        for (size_t k = 0; k < patch.facets.size(); k += 4) {
            const int* facet = &patch.facets[k];
            int n = is_triangle(facet) ? 3 : 4;
            bool repeated = false;
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < i; ++j) repeated |= vertex[size_t(facet[i])] == vertex[size_t(facet[j])];
            if (repeated) continue;   // a collapsed facet (a face with a repeated vertex)
            for (int i = 0; i < n; ++i) {
                size_t p = size_t(facet[i]);
                out_.face_vertices.push_back(vertex[p]);
                if (!uv.empty()) out_.uv.indices.push_back(uv[p]);
                if (options_.normals) out_.normal.indices.push_back(normal_index(vertex[p], patch.points[p].normal));
            }
            out_.face_offsets.push_back(uint32_t(out_.face_vertices.size()));
        }
    }

private:
    // For each patch point its output vertex, creating the vertices this face
    // is the first to reach.
    std::vector<uint32_t> vertex_indices(Index f, const FacePatch& patch) {
        std::vector<uint32_t> vertex(patch.points.size());
        Far::ConstIndexArray corners = base_.GetFaceVertices(f), edges = base_.GetFaceEdges(f);
        size_t boundary = 0;
        for (int i = 0; i < corners.size(); ++i) {
            uint32_t& corner = shared_.corner(corners[i]);
            if (corner == SharedPoints::unset) corner = new_vertex(patch.points[boundary]);
            vertex[boundary++] = corner;
            uint32_t inner = uint32_t(patch.rates[size_t(i)] - 1);
            bool fresh = !shared_.edge_known(edges[i]);
            uint32_t first = shared_.edge_points(edges[i], inner, next_vertex_);
            bool forward = base_.GetEdgeVertices(edges[i])[0] == corners[i];
            for (uint32_t j = 1; j <= inner; ++j, ++boundary) {
                vertex[boundary] = first + (forward ? j - 1 : inner - j);
                if (fresh) set_vertex(vertex[boundary], patch.points[boundary]);
            }
        }
        for (; boundary < patch.points.size(); ++boundary) vertex[boundary] = new_vertex(patch.points[boundary]);
        return vertex;
    }

    // For each patch point its UV value: shared with the neighbour across an
    // edge or around a corner only where the base mesh shares the UV value.
    std::vector<uint32_t> uv_indices(Index f, const FacePatch& patch) {
        if (uv_corner_.empty()) return {};
        std::vector<uint32_t> uv(patch.points.size());
        Far::ConstIndexArray values = base_.GetFaceFVarValues(f, surface_.uv_channel());
        Far::ConstIndexArray corners = base_.GetFaceVertices(f), edges = base_.GetFaceEdges(f);
        size_t boundary = 0;
        int n = corners.size();
        for (int i = 0; i < n; ++i) {
            uint32_t& corner = uv_corner_[size_t(values[i])];
            if (corner == SharedPoints::unset) corner = new_uv(patch.points[boundary]);
            uv[boundary++] = corner;
            uint32_t inner = uint32_t(patch.rates[size_t(i)] - 1);
            bool forward = base_.GetEdgeVertices(edges[i])[0] == corners[i];
            Index a = values[i], b = values[(i + 1) % n];
            if (!forward) std::swap(a, b);
            uint32_t first = edge_uvs(edges[i], a, b, inner, patch, boundary, forward);
            for (uint32_t j = 1; j <= inner; ++j, ++boundary) uv[boundary] = first + (forward ? j - 1 : inner - j);
        }
        for (; boundary < patch.points.size(); ++boundary) uv[boundary] = new_uv(patch.points[boundary]);
        return uv;
    }

    // The first UV index of an edge's inner points for the UV values (a, b) at
    // its ends, creating them from this patch when no face had that pair.
    uint32_t edge_uvs(Index e, Index a, Index b, uint32_t inner, const FacePatch& patch, size_t boundary,
                      bool forward) {
        auto& known = uv_edges_[e];
        for (const auto& [ends, first] : known)
            if (ends == std::make_pair(a, b)) return first;
        uint32_t first = uint32_t(out_.uv.value_count());
        out_.uv.values.resize(out_.uv.values.size() + 2 * size_t(inner));
        for (uint32_t j = 1; j <= inner; ++j) {
            uint32_t k = forward ? j - 1 : inner - j;
            const double* st = patch.points[boundary + j - 1].uv;
            std::copy_n(st, 2, &out_.uv.values[2 * (size_t(first) + k)]);
        }
        known.push_back({{a, b}, first});
        return first;
    }

    uint32_t new_vertex(const LimitPoint& point) {
        uint32_t v = next_vertex_++;
        set_vertex(v, point);
        return v;
    }
    void set_vertex(uint32_t v, const LimitPoint& point) {
        if (out_.positions.size() <= v) out_.positions.resize(size_t(v) + 1);
        out_.positions[v] = point.position;
    }
    uint32_t new_uv(const LimitPoint& point) {
        out_.uv.values.insert(out_.uv.values.end(), point.uv, point.uv + 2);
        return uint32_t(out_.uv.value_count() - 1);
    }

    // A vertex's normal value: the first one within round-off of this normal,
    // or a new one (on a sharp crease the faces' normals differ).
    uint32_t normal_index(uint32_t vertex, Vec3 normal) {
        if (first_normal_.size() <= vertex) first_normal_.resize(size_t(vertex) + 1, SharedPoints::unset);
        auto close = [&](uint32_t i) {
            const double* n = out_.normal.value(i);
            return length(Vec3{n[0], n[1], n[2]} - normal) < 1e-9;
        };
        uint32_t& first = first_normal_[vertex];
        if (first != SharedPoints::unset && close(first)) return first;
        if (first != SharedPoints::unset)
            for (uint32_t i : more_normals_[vertex])
                if (close(i)) return i;
        uint32_t i = uint32_t(out_.normal.value_count());
        out_.normal.values.insert(out_.normal.values.end(), {normal.x, normal.y, normal.z});
        if (first == SharedPoints::unset)
            first = i;
        else
            more_normals_[vertex].push_back(i);
        return i;
    }

    const LimitSurface& surface_;
    const Far::TopologyLevel& base_;
    const AdaptiveOptions& options_;
    Mesh& out_;
    SharedPoints shared_;
    uint32_t next_vertex_ = 0;
    std::vector<uint32_t> uv_corner_;
    std::unordered_map<Index, std::vector<std::pair<std::pair<Index, Index>, uint32_t>>> uv_edges_;
    std::vector<uint32_t> first_normal_;
    std::unordered_map<uint32_t, std::vector<uint32_t>> more_normals_;   // crease vertices' other normals
};

// How a base edge is cut. Between faces of one rate each: uniformly, at the
// larger rate. Where a split face meets it: the segments its cells' sides
// (and those of the split faces across) ask for, in the edge's parameter
// from its first vertex; where a split face meets an unsplit one, uniformly
// at a power of two no coarser than either asks, so the split face's cells
// along it get whole rates.
struct EdgePlan {
    int rate = 1;                        // segments along the edge
    std::vector<LineSegment> segments;   // empty: uniform
};

bool forward(const Far::TopologyLevel& base, Index f, int k) {
    return base.GetEdgeVertices(base.GetFaceEdges(f)[k])[0] == base.GetFaceVertices(f)[k];
}

std::vector<LineSegment> reversed(std::vector<LineSegment> segments) {
    for (LineSegment& s : segments) s = {kDomainUnit - s.end, kDomainUnit - s.begin, s.level};
    std::reverse(segments.begin(), segments.end());
    return segments;
}

int ceil_log2(int n) {
    int level = 0;
    while ((1 << level) < n) ++level;
    return level;
}

EdgePlan plan_edge(const Far::TopologyLevel& base, Index e, const std::vector<FaceNeed>& needs) {
    EdgePlan plan;
    std::vector<LineSegment> sides;
    bool split = false, unsplit = false;
    for (Index f : base.GetEdgeFaces(e)) {
        const FaceNeed& need = needs[size_t(f)];
        if (!need.has_limit) continue;
        if (!need.tree) {
            plan.rate = std::max(plan.rate, need.rate);
            unsplit = true;
            continue;
        }
        split = true;
        Far::ConstIndexArray edges = base.GetFaceEdges(f);
        for (int k = 0; k < edges.size(); ++k) {
            if (edges[k] != e) continue;
            std::vector<LineSegment> local = edge_sides(*need.tree, k);
            if (!forward(base, f, k)) local = reversed(std::move(local));
            sides.insert(sides.end(), local.begin(), local.end());
        }
    }
    if (!split) return plan;
    if (unsplit) {
        int level = ceil_log2(plan.rate);
        for (const LineSegment& side : sides) level = std::max(level, side.level);
        plan.segments = {LineSegment{0, kDomainUnit, level}};
    } else {
        plan.segments = merge_sides(std::move(sides));
    }
    plan.rate = int(segment_count(plan.segments));
    return plan;
}

std::vector<EdgePlan> plan_edges(const Far::TopologyLevel& base, const std::vector<FaceNeed>& needs) {
    std::vector<EdgePlan> plans(size_t(base.GetNumEdges()));
    parallel_for(plans.size(), 256, [&](size_t begin, size_t end) {
        for (size_t e = begin; e < end; ++e) plans[e] = plan_edge(base, Index(e), needs);
    });
    return plans;
}

// A split face's tessellation along its edges' plans.
FacePatch tessellate_split(const LimitSurface& surface, Index f, const FaceNeed& need,
                           const std::vector<EdgePlan>& plans, const FacetError& measure, LimitSurface::Face& face) {
    const Far::TopologyLevel& base = surface.base();
    Far::ConstIndexArray edges = base.GetFaceEdges(f);
    std::vector<LineSegment> local[4];
    for (int k = 0; k < edges.size(); ++k) {
        const EdgePlan& plan = plans[size_t(edges[k])];
        local[k] = forward(base, f, k) ? plan.segments : reversed(plan.segments);
    }
    surface.prepare(f, 1 << DomainQuadtree::max_depth, face);
    FacePatch patch = quadtree_pattern(face, *need.tree, local);
    measure_patch(face, patch, measure);
    return patch;
}

// Whether a split face's edges changed since its patch was made (an unsplit
// neighbour refined in the last round).
bool redo_split(const Far::TopologyLevel& base, Index f, const std::vector<EdgePlan>& plans, const FacePatch& patch) {
    Far::ConstIndexArray edges = base.GetFaceEdges(f);
    for (int k = 0; k < edges.size(); ++k)
        if (plans[size_t(edges[k])].rate != patch.rates[size_t(k)]) return true;
    return false;
}

}  // namespace

TessellationResult tessellate_surface(const LimitSurface& surface, const AdaptiveOptions& options,
                                      const FacetError& measure) {
    const Far::TopologyLevel& base = surface.base();
    const size_t face_count = size_t(base.GetNumFaces());
    std::vector<FaceNeed> needs(face_count);
    TessellationResult result;
    // Measuring each face's need, then the first tessellation round, are
    // nearly all the time; later rounds redo a few faces.
    ProgressCounter progress(options.progress, 2 * face_count);
    FacetBudget budget(options.max_facets);
    parallel_for(face_count, 16, [&](size_t begin, size_t end) {
        for (size_t f = begin; f < end && !budget.exceeded(); ++f)
            needs[f] = find_need(surface, Index(f), options, measure, budget);
    }, progress);
    // Whether the faces' own needs pass the budget does not depend on which
    // thread stopped first: the total is the same.
    if (budget.exceeded()) {
        result.budget_exceeded = true;
        return result;
    }

    // Tessellate with the shared edge rates. A face whose slivers between a
    // finer edge and its coarser inside exceed the tolerance takes its finest
    // edge's rate, which makes it uniform at a rate it meets; the round
    // repeats for the neighbours whose edges that refined.
    std::vector<FacePatch> patches(face_count);
    std::vector<EdgePlan> plans;
    std::vector<char> changed(face_count, 1);   // the faces whose need changed in the last round
    for (int round = 0; round < 8; ++round) {
        plans = plan_edges(base, needs);
        std::vector<char> redo(face_count, 0);
        ProgressCounter none(ProgressSink{}, 0);
        parallel_for(face_count, 16, [&](size_t begin, size_t end) {
            LimitSurface::Face face;
            for (size_t f = begin; f < end; ++f) {
                FaceNeed& need = needs[f];
                if (!need.has_limit) continue;
                if (need.tree) {
                    if (changed[f] || redo_split(base, Index(f), plans, patches[f]))
                        patches[f] = tessellate_split(surface, Index(f), need, plans, measure, face);
                    if (need.met && patches[f].error > options.tolerance) {
                        refine_failing_leaves(surface, Index(f), patches[f], options, measure, budget, need);
                        redo[f] = 1;
                    }
                    continue;
                }
                std::vector<int> face_rates;
                for (Index e : base.GetFaceEdges(Index(f))) face_rates.push_back(plans[size_t(e)].rate);
                face_rates.push_back(need.rate);
                surface.prepare(Index(f), *std::max_element(face_rates.begin(), face_rates.end()), face);
                patches[f] = tessellate(face, std::move(face_rates), measure);
                if (!need.met || patches[f].error <= options.tolerance) continue;
                if (need.rate < options.max_rate) {
                    int finest = *std::max_element(patches[f].rates.begin(), patches[f].rates.end() - 1);
                    need.rate = std::min(options.max_rate, std::max(need.rate + 1, (need.rate + finest) / 2));
                    redo[f] = 1;
                } else if (options.split && splittable(face)) {
                    // Its edges beside split faces are finer than any rate
                    // can follow: split it too, so they can be matched.
                    split_domain(surface, Index(f), options, measure, budget, need);
                    redo[f] = 1;
                }
            }
        }, round == 0 ? progress : none);
        if (budget.exceeded()) {
            result.budget_exceeded = true;
            return result;
        }
        if (std::find(redo.begin(), redo.end(), 1) == redo.end()) break;
        changed = std::move(redo);
    }

    size_t facets = 0;
    for (const FacePatch& patch : patches) facets += patch.facets.size() / 4;
    if (facets > options.max_facets) {
        result.budget_exceeded = true;
        return result;
    }
    Assembler assembler(surface, options, result.mesh);
    int uniform_level = 0;
    for (size_t f = 0; f < face_count; ++f) {
        const FaceNeed& need = needs[f];
        if (!need.has_limit) {
            ++result.faces_without_limit;
            continue;
        }
        assembler.add(Index(f), patches[f]);
        if (options.face_material && !options.face_material->empty())
            result.mesh.face_material.resize(result.mesh.face_count(), (*options.face_material)[f]);
        result.max_error = std::max(result.max_error, patches[f].error);
        result.met &= need.met;
        result.split_faces += need.tree != nullptr;
        uniform_level = std::max(uniform_level, need.dyadic_level);
    }
    for (const EdgePlan& plan : plans) result.max_rate = std::max(result.max_rate, plan.rate);
    result.met &= result.max_error <= options.tolerance;
    result.uniform_levels = options.level_offset + uniform_level;
    // Uniform rate r cuts a quad or triangle parameterization into r^2 facets.
    size_t per_face = size_t(1) << (2 * uniform_level);
    result.uniform_faces = (face_count - result.faces_without_limit) * per_face;
    return result;
}

}  // namespace meshtex::subdiv
