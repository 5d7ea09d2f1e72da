// Internal to the uv module: what the parts of revolve() share. revolve.cpp
// checks the options and the profile and merges repeated points,
// revolve_sampling.cpp turns the profile into ring points, revolve_mesh.cpp
// turns ring points into the mesh, and revolve_tolerance.cpp measures a mesh
// against the true surface and searches for the cheapest one within a
// tolerance.
#pragma once

#include <meshtex/uv.h>

#include "profile_curve.h"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace meshtex::uv {

constexpr double kPi = 3.14159265358979323846;
// Points closer than this times the profile length are one point; radii
// below it are on the axis (relative, so the mesh does not depend on scale).
constexpr double kRelativeEpsilon = 1e-12;
constexpr int kMaxSegments = 1 << 20;
constexpr size_t kMaxRings = size_t(1) << 22;
constexpr double kMaxFaces = 1e8;

[[noreturn]] inline void revolve_usage_error(const std::string& what) { throw Error(ExitStatus::Usage, "", what); }

inline double norm(Vec2 v) { return std::hypot(v.x, v.y); }

// A profile point to revolve, with the unit tangents of the profile just
// below and just above it (equal where the profile is smooth), its parameter
// on the profile (the point index for a polyline, span + s on a smooth
// curve), which tells the measurement where to look, and the profile's arc
// length from its start to here, which gives v.
struct RingPoint {
    Vec2 p;
    Vec2 below, above;
    double parameter = 0;
    double arc = 0;
};

// revolve_sampling.cpp. The rings of a polyline are its points. Those of a
// smooth curve are uniform in each span's parameter (budget 0) or adaptive,
// within `budget` of the curve; samples within `epsilon` are one ring.
std::vector<RingPoint> polyline_rings(const std::vector<Vec2>& points);
std::vector<RingPoint> curve_rings(const ProfileCurve& curve, int samples_per_span, double budget, double epsilon);

// revolve_mesh.cpp. The mesh of `points` swept in N steps, with what its
// measurement needs: the faces of column 0, which by symmetry stand for all,
// and for each of them the parameters of the profile part it may be nearest
// to (its own band and the ones next to it).
struct RevolvedMesh {
    RevolveResult result;   // max_distance not yet measured
    std::vector<size_t> measured_faces;
    std::vector<std::pair<double, double>> face_parameters;
};
RevolvedMesh build_mesh(const std::vector<RingPoint>& points, int n, const RevolveOptions& options,
                        const Frame& frame, double epsilon, const std::string& name, Diagnostics& diag);

// revolve_tolerance.cpp. `distance(q, from, to)` is the distance in the
// profile plane from q to the part of the profile between parameters from
// and to.
using ProfileDistance = std::function<double(Vec2, double, double)>;

// The largest distance from the faces to the true surface, measured at
// sample points; stops early, with a result above `give_up`, once the
// answer is known to exceed it.
double measure_distance(const RevolvedMesh& revolved, const Frame& frame, const ProfileDistance& distance,
                        double give_up = HUGE_VAL);

// The smallest N (3 or more for a full turn) whose rotation error at radius
// r_max is within budget.
int segments_for(double r_max, double sweep, double budget, bool full_turn);
double max_radius(const std::vector<RingPoint>& points);

// A mesh of a smooth profile within options.tolerance, the cheapest of the
// candidates tried. `make(rings, n, give_up)` builds and measures one.
using MakeMesh = std::function<RevolveResult(const std::vector<RingPoint>&, int, double)>;
RevolveResult revolve_within_tolerance(const ProfileCurve& curve, const RevolveOptions& options, double epsilon,
                                       double sweep, const MakeMesh& make);

}  // namespace meshtex::uv
