// Stretch-minimising relaxation of a flattened chart: the local/global
// as-rigid-as-possible parameterisation of Liu, Zhang, Xu, Gotsman and
// Gortler, "A Local/Global Approach to Mesh Parameterization" (SGP 2008),
// started from the chart's LSCM layout (atlas_internal.h).
//
// Written by hand rather than with CGAL's ARAP_parameterizer_3: CGAL's
// re-solves its own LSCM start and refactors its matrix every iteration, and
// has no guard against a step that flips a triangle; here the cotangent
// matrix is factored once per chart (Eigen's SimplicialLDLT, as LSCM's) and
// each iteration costs two back-substitutions.
#include "atlas_internal.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>

namespace meshtex::uv {

namespace {

// Cotangents of needle triangles are clamped: beyond this their weight only
// makes the matrix ill-conditioned without changing the layout visibly.
constexpr double kCotLimit = 1e4;
// A step whose layout flips a triangle is halved this many times before the
// relaxation stops at the last layout without flips.
constexpr int kStepHalvings = 4;

// A fan triangle in its own plane, true to size and counter-clockwise
// (corner 0 at the origin, corner 1 on +x), with the cotangent weight of the
// side opposite each corner.
struct RestTriangle {
    std::array<uint32_t, 3> v;
    std::array<Vec2, 3> x;
    std::array<double, 3> cot;
};

double clamped_cot(Vec3 a, Vec3 b) {
    const double sine = length(cross(a, b));
    if (!(sine > 0)) return 0;
    return std::clamp(dot(a, b) / sine, -kCotLimit, kCotLimit);
}

std::vector<RestTriangle> rest_triangles(const ChartMesh& cm) {
    std::vector<RestTriangle> rest;
    rest.reserve(cm.triangles.size());
    for (const auto& t : cm.triangles) {
        const Vec3 p0 = cm.position[t[0]], p1 = cm.position[t[1]], p2 = cm.position[t[2]];
        const Vec3 e1 = p1 - p0, e2 = p2 - p0;
        const double l1 = length(e1);
        if (!(l1 > 0)) continue;   // contributes nothing; the chart check judges the result
        RestTriangle r{t, {}, {}};
        r.x[1] = {l1, 0};
        r.x[2] = {dot(e2, e1) / l1, length(cross(e1, e2)) / l1};
        r.cot[0] = clamped_cot(e1, e2);
        r.cot[1] = clamped_cot(p0 - p1, p2 - p1);
        r.cot[2] = clamped_cot(p0 - p2, p1 - p2);
        rest.push_back(r);
    }
    return rest;
}

double signed_area2(const std::vector<Vec2>& uv, const std::array<uint32_t, 3>& t) {
    return cross2(uv[t[1]] - uv[t[0]], uv[t[2]] - uv[t[0]]);
}

bool any_flipped(const std::vector<RestTriangle>& rest, const std::vector<Vec2>& uv) {
    for (const RestTriangle& r : rest)
        if (!(signed_area2(uv, r.v) > 0)) return true;
    return false;
}

// The side opposite corner k runs from corner k + 1 to corner k + 2.
constexpr int kFrom[3] = {1, 2, 0}, kTo[3] = {2, 0, 1};

// The local step: per triangle, the rotation closest to the map from its rest
// shape to its current layout (the polar rotation of the 2x2 cross-covariance
// S, angle atan2(S10 - S01, S00 + S11); Liu et al. section 3.2, with no
// reflection since det R = 1 by construction). Then the right-hand side of
// the global step, sum over sides of cot * R (x_i - x_j), into bx, by.
void local_step(const std::vector<RestTriangle>& rest, const std::vector<Vec2>& uv, Eigen::VectorXd& bx,
                Eigen::VectorXd& by) {
    bx.setZero(), by.setZero();
    for (const RestTriangle& r : rest) {
        double s00 = 0, s01 = 0, s10 = 0, s11 = 0;
        for (int k = 0; k < 3; ++k) {
            const Vec2 du = uv[r.v[kFrom[k]]] - uv[r.v[kTo[k]]], dx = r.x[kFrom[k]] - r.x[kTo[k]];
            s00 += r.cot[k] * du.x * dx.x, s01 += r.cot[k] * du.x * dx.y;
            s10 += r.cot[k] * du.y * dx.x, s11 += r.cot[k] * du.y * dx.y;
        }
        const double angle = std::atan2(s10 - s01, s00 + s11), c = std::cos(angle), s = std::sin(angle);
        for (int k = 0; k < 3; ++k) {
            const Vec2 dx = r.x[kFrom[k]] - r.x[kTo[k]];
            const double rx = r.cot[k] * (c * dx.x - s * dx.y), ry = r.cot[k] * (s * dx.x + c * dx.y);
            bx[r.v[kFrom[k]]] += rx, by[r.v[kFrom[k]]] += ry;
            bx[r.v[kTo[k]]] -= rx, by[r.v[kTo[k]]] -= ry;
        }
    }
}

}  // namespace

// Vertex 0 is pinned where the start put it (the energy is invariant under
// translation, and the cotangent Laplacian of a connected chart is positive
// definite once one vertex is fixed); its row and column leave the system
// and its weights move to the right-hand side.
bool relax_arap(const ChartMesh& cm, std::vector<Vec2>& uv, int iterations) {
    const size_t n = cm.position.size();
    if (iterations <= 0 || n < 3) return false;
    std::vector<Vec2> current = uv;
    double area = 0;
    for (const auto& t : cm.triangles) area += signed_area2(current, t);
    const bool mirrored = area < 0;   // the rest shapes are counter-clockwise
    if (mirrored)
        for (Vec2& p : current) p.x = -p.x;
    const std::vector<RestTriangle> rest = rest_triangles(cm);
    if (any_flipped(rest, current)) return false;   // only a start without flips is relaxed

    auto unknown = [](uint32_t v) { return int(v) - 1; };   // vertex 0 pinned
    std::vector<Eigen::Triplet<double>> entries;
    std::vector<double> pinned_weight(n, 0);   // per vertex: its weight to vertex 0
    for (const RestTriangle& r : rest)
        for (int k = 0; k < 3; ++k) {
            const uint32_t i = r.v[kFrom[k]], j = r.v[kTo[k]];
            const double w = r.cot[k];
            if (i != 0) entries.emplace_back(unknown(i), unknown(i), w);
            if (j != 0) entries.emplace_back(unknown(j), unknown(j), w);
            if (i != 0 && j != 0) {
                entries.emplace_back(unknown(i), unknown(j), -w);
                entries.emplace_back(unknown(j), unknown(i), -w);
            } else if (i != j) {
                pinned_weight[i == 0 ? j : i] += w;
            }
        }
    Eigen::SparseMatrix<double> matrix(Eigen::Index(n - 1), Eigen::Index(n - 1));
    matrix.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(matrix);
    if (solver.info() != Eigen::Success) return false;

    Eigen::VectorXd bx(n), by(n), rx(n - 1), ry(n - 1);
    bool moved = false;
    for (int iteration = 0; iteration < iterations; ++iteration) {
        local_step(rest, current, bx, by);
        for (size_t v = 1; v < n; ++v) {
            rx[unknown(uint32_t(v))] = bx[v] + pinned_weight[v] * current[0].x;
            ry[unknown(uint32_t(v))] = by[v] + pinned_weight[v] * current[0].y;
        }
        const Eigen::VectorXd sx = solver.solve(rx), sy = solver.solve(ry);
        if (solver.info() != Eigen::Success) break;
        std::vector<Vec2> next = current;
        for (size_t v = 1; v < n; ++v) next[v] = {sx[unknown(uint32_t(v))], sy[unknown(uint32_t(v))]};
        // A flipping step is shortened toward the last good layout: the
        // layouts in between are no solution of anything, but for a short
        // enough step they keep every triangle's orientation.
        bool accepted = false;
        for (int halving = 0; halving <= kStepHalvings && !accepted; ++halving) {
            accepted = !any_flipped(rest, next);
            if (!accepted)
                for (size_t v = 0; v < n; ++v) next[v] = (current[v] + next[v]) * 0.5;
        }
        if (!accepted) break;
        current = std::move(next);
        moved = true;
    }
    if (!moved) return false;
    if (mirrored)
        for (Vec2& p : current) p.x = -p.x;
    uv = std::move(current);
    return true;
}

}  // namespace meshtex::uv
