// Surfaces of revolution (uv.h and docs/uv-mapping.md, both under that
// heading): a profile of (radius, height) points is sampled into rings,
// each ring is swept about the axis in N steps, and the mesh is measured
// against the true surface afterwards.
#include "revolve_internal.h"

#include <fmt/format.h>

#include <algorithm>

namespace meshtex::uv {

void check_revolve_options(const RevolveOptions& options) {
    make_frame(options.axis);   // rejects a zero axis
    bool full_turn = options.sweep_degrees == 360;
    if (!(options.sweep_degrees > 0 && options.sweep_degrees <= 360))
        revolve_usage_error(fmt::format("the sweep must be in (0, 360] degrees, not {}", options.sweep_degrees));
    if (!(options.tolerance >= 0) || !std::isfinite(options.tolerance))
        revolve_usage_error(fmt::format("the tolerance must be a finite number >= 0, not {}", options.tolerance));
    if (options.tolerance == 0) {
        int least = full_turn ? 3 : 1;
        if (options.segments < least || options.segments > kMaxSegments)
            revolve_usage_error(fmt::format("{} needs {} to {} segments, not {}",
                                            full_turn ? "a full turn" : "a partial sweep", least, kMaxSegments,
                                            options.segments));
    }
    if (options.samples_per_span < 1 || size_t(options.samples_per_span) > kMaxRings)
        revolve_usage_error(
            fmt::format("samples per span must be 1 to {}, not {}", kMaxRings, options.samples_per_span));
    if (!(options.crease_angle_degrees >= 0 && options.crease_angle_degrees <= 180))
        revolve_usage_error(
            fmt::format("the crease angle must be in [0, 180] degrees, not {}", options.crease_angle_degrees));
}

// Range checks the reader leaves to us (io.h, read_profile). Points are
// numbered from 1 as the user counts them.
static double checked_length(const std::vector<Vec2>& profile, const std::string& name) {
    if (profile.size() < 2)
        throw Error(ExitStatus::InvalidInput, name,
                    fmt::format("a profile needs at least 2 points, this one has {}", profile.size()));
    for (size_t k = 0; k < profile.size(); ++k) {
        if (!std::isfinite(profile[k].x) || !std::isfinite(profile[k].y))
            throw Error(ExitStatus::InvalidInput, name, fmt::format("point {} has a non-finite coordinate", k + 1));
        if (profile[k].x < 0)
            throw Error(ExitStatus::InvalidInput, name,
                        fmt::format("point {} has radius {}: a profile must not cross the axis", k + 1, profile[k].x));
    }
    double length = 0;
    for (size_t k = 1; k < profile.size(); ++k) length += norm(profile[k] - profile[k - 1]);
    if (!(length > 0)) throw Error(ExitStatus::InvalidInput, name, "the profile has total length 0");
    if (!std::isfinite(length)) throw Error(ExitStatus::InvalidInput, name, "the profile's length overflows");
    return length;
}

// Drops points within `epsilon` of the previous kept point (zero-length
// segments would give duplicate v and undefined normals).
static std::vector<Vec2> merge_repeated(const std::vector<Vec2>& profile, double epsilon, const std::string& name,
                                        size_t& merged, Diagnostics& diag) {
    std::vector<Vec2> kept{profile.front()};
    size_t first_merged = 0;
    for (size_t k = 1; k < profile.size(); ++k) {
        if (norm(profile[k] - kept.back()) > epsilon) {
            kept.push_back(profile[k]);
        } else if (merged++ == 0) {
            first_merged = k + 1;
        }
    }
    if (merged)
        diag.warn(fmt::format("merged {} repeated profile point{} into their predecessors (the first is point {})",
                              merged, merged == 1 ? "" : "s", first_merged));
    if (kept.size() < 2)
        throw Error(ExitStatus::InvalidInput, name, "the profile has fewer than 2 distinct points");
    return kept;
}

static void check_above_axis(const std::vector<RingPoint>& points, double min_radius, double epsilon,
                             const std::string& name) {
    for (const RingPoint& p : points) min_radius = std::min(min_radius, p.p.x);
    if (min_radius < -epsilon)
        throw Error(ExitStatus::InvalidInput, name,
                    fmt::format("the smoothed profile dips below the axis (radius {}); add points near the axis "
                                "or use a B-spline, which stays inside its control polygon",
                                min_radius));
}

RevolveResult revolve(const std::vector<Vec2>& profile, const RevolveOptions& options, const std::string& profile_name,
                      Diagnostics& diag) {
    check_revolve_options(options);
    Frame frame = make_frame(options.axis);
    double epsilon = kRelativeEpsilon * checked_length(profile, profile_name);
    size_t merged = 0;
    std::vector<Vec2> points = merge_repeated(profile, epsilon, profile_name, merged, diag);
    bool full_turn = options.sweep_degrees == 360;
    double sweep = full_turn ? 2 * kPi : options.sweep_degrees * (kPi / 180);
    Diagnostics build_diag;
    // Builds the mesh for one choice of rings and N, and measures it (up to
    // `give_up`, see measure_distance).
    auto build = [&](const std::vector<RingPoint>& rings, int n, const ProfileDistance& distance, double give_up) {
        build_diag = {};
        RevolvedMesh revolved = build_mesh(rings, n, options, frame, epsilon, profile_name, build_diag);
        revolved.result.max_distance = measure_distance(revolved, frame, distance, give_up);
        return std::move(revolved.result);
    };
    RevolveResult result;

    if (options.smoothing == ProfileSmoothing::None) {
        std::vector<RingPoint> rings = polyline_rings(points);
        auto distance = [&](Vec2 q, double from, double to) {
            double d = HUGE_VAL;
            for (size_t k = size_t(from); k < size_t(to); ++k) d = std::min(d, segment_distance(q, points[k], points[k + 1]));
            return d;
        };
        // Without smoothing the profile is exact: all of the tolerance goes to the rotation.
        int n = options.tolerance > 0 ? segments_for(max_radius(rings), sweep, options.tolerance, full_turn)
                                      : options.segments;
        result = build(rings, n, distance, HUGE_VAL);
    } else {
        ProfileCurve curve(points, options.smoothing);
        CurveDistance curve_distance(curve);
        auto make = [&](const std::vector<RingPoint>& rings, int n, double give_up) {
            check_above_axis(rings, curve_distance.min_radius(), epsilon, profile_name);
            return build(rings, n, [&](Vec2 q, double from, double to) { return curve_distance(q, from, to); },
                         give_up);
        };
        if (options.tolerance == 0)
            result = make(curve_rings(curve, options.samples_per_span, 0, epsilon), options.segments, HUGE_VAL);
        else
            result = revolve_within_tolerance(curve, options, epsilon, sweep, make);
    }
    for (auto& w : build_diag.warnings) diag.warn(std::move(w));
    result.merged_points = merged;
    return result;
}

}  // namespace meshtex::uv
