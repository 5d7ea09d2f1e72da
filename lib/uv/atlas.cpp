// make_atlas (uv.h, "Atlas"): segment, flatten with retries, pack, write the
// face-varying UVs and validate the result as written.
#include <meshtex/uv.h>

#include "atlas_internal.h"
#include "overlap.h"

#include <fmt/format.h>

#include <chrono>
#include <ctime>
#include <mutex>
#include <numbers>

namespace meshtex::uv {

namespace {

using Clock = std::chrono::steady_clock;

// Each message begins with the field it is about (core.h, above Error).
void check_options(const AtlasOptions& o) {
    auto usage = [](const std::string& field, const std::string& what) {
        const std::string parameter = "uv::AtlasOptions::" + field;
        throw Error(ExitStatus::Usage, "", parameter + " " + what).naming({parameter});
    };
    if (o.resolution < 16 || o.resolution > 16384)
        usage("resolution", fmt::format("{} is outside [16, 16384]", o.resolution));
    if (o.padding < 0 || o.padding > o.resolution / 8)
        usage("padding", fmt::format("{} is outside [0, resolution / 8 = {}]", o.padding, o.resolution / 8));
    if (!(o.texel_density >= 0) || !std::isfinite(o.texel_density)) usage("texel_density", "must be finite and >= 0");
    if (!(o.max_stretch >= 1) || !std::isfinite(o.max_stretch)) usage("max_stretch", "must be finite and >= 1");
    if (!(o.cone_degrees > 0 && o.cone_degrees <= 90)) usage("cone_degrees", "must be in (0, 90] degrees");
    if (!(o.merge_stretch == 0 || o.merge_stretch >= 1) || !std::isfinite(o.merge_stretch))
        usage("merge_stretch", "must be 0 (no merging) or finite and >= 1");
    if (o.arap_iterations < 0 || o.arap_iterations > 100)
        usage("arap_iterations", fmt::format("{} is outside [0, 100]", o.arap_iterations));
}

// A zero-area face's chart: its corners on a small regular polygon, so the
// face has a valid counter-clockwise UV shape (packing shrinks it to a texel).
AtlasChart degenerate_chart(const Mesh& mesh, uint32_t f) {
    AtlasChart chart{{f}, {}, true};
    const uint32_t n = mesh.face_size(f);
    for (uint32_t k = 0; k < n; ++k) {
        const double a = 2 * std::numbers::pi * k / n;
        chart.uv.push_back({0.5 + 0.5 * std::cos(a), 0.5 + 0.5 * std::sin(a)});
    }
    return chart;
}

// Charts that fill less of their convex hull than this are split like
// stretched ones: with ARAP, kitten kept a band around its body (its hull
// fill 0.17, its length the square's side) that LSCM's stretch had split,
// and its utilisation fell from 55 % to 41 %. A merged chart must fill more,
// or merging trades seams for packing: without that bound merging took
// spot's utilisation from 61 % to 48 %.
constexpr double kMinChartFill = 0.4;
constexpr double kMinMergedFill = 0.75;

enum class Outcome { Accepted, Failed, TooStretched };

struct Flattening {
    Outcome outcome = Outcome::Accepted;
    AtlasChart chart;
};

// Corner UVs from one UV per local vertex.
std::vector<Vec2> corner_uvs(const ChartMesh& cm, const std::vector<Vec2>& vertex_uv) {
    std::vector<Vec2> uv(cm.corner_vertex.size());
    for (size_t c = 0; c < uv.size(); ++c) uv[c] = vertex_uv[cm.corner_vertex[c]];
    return uv;
}

// Rounds the chart's UVs to 2^-24 of its extent's power of two. LSCM's UVs
// for a scaled or moved copy of the mesh differ in their last bits, and the
// packing's whole-texel decisions would amplify that into another layout;
// rounded, both copies pack from the same numbers (docs/uv-mapping.md,
// "Scale and position").
void snap(std::vector<Vec2>& uv) {
    double extent = 0;
    for (Vec2 p : uv) extent = std::max({extent, std::abs(p.x), std::abs(p.y)});
    if (!(extent > 0) || !std::isfinite(extent)) return;
    const double grid = std::ldexp(1.0, std::ilogb(extent) - 24);
    for (Vec2& p : uv) p = {std::round(p.x / grid) * grid, std::round(p.y / grid) * grid};
}

// Flattens and checks one chart; mirrors a clockwise result and scales it to
// its surface area (one texel density for all charts).
// LSCM, then ARAP where it passes the checks with a lower stretch: ARAP
// lowers the stretch of curved charts, but it may let distant parts of the
// boundary meet, and on a nearly developable chart LSCM may already be best.
Flattening flatten(const AtlasSurface& s, AtlasChart chart, double max_stretch, int arap_iterations, double min_fill) {
    const ChartMesh cm = make_chart_mesh(s, chart);
    const bool single = chart.faces.size() == 1;
    std::optional<std::vector<Vec2>> uv;
    if (single) {
        chart.uv = flatten_face(s, chart.faces[0]);
    } else {
        uv = flatten_lscm(cm);
        if (!uv) return {Outcome::Failed, std::move(chart)};
        chart.uv = corner_uvs(cm, *uv);
    }
    ChartCheck check = check_chart(s, chart, cm);
    if (!single && !check.valid()) return {Outcome::Failed, std::move(chart)};
    if (!single && relax_arap(cm, *uv, arap_iterations)) {
        AtlasChart relaxed{chart.faces, corner_uvs(cm, *uv), chart.degenerate};
        const ChartCheck relaxed_check = check_chart(s, relaxed, cm);
        if (relaxed_check.valid() && decision_key(relaxed_check.l2) < decision_key(check.l2))
            chart = std::move(relaxed), check = relaxed_check;
    }
    if (!single && decision_key(check.l2) > decision_key(max_stretch)) return {Outcome::TooStretched, std::move(chart)};
    if (!single && decision_key(check.fill) < decision_key(min_fill)) return {Outcome::TooStretched, std::move(chart)};
    const double mirror = check.area_uv < 0 ? -1 : 1;
    const double k = check.area_uv != 0 ? std::sqrt(check.area_3d / std::abs(check.area_uv)) : 1;
    for (Vec2& p : chart.uv) p = {mirror * p.x * k, p.y * k};
    snap(chart.uv);
    if (!single && !check_chart(s, chart, cm).valid()) return {Outcome::Failed, std::move(chart)};
    return {Outcome::Accepted, std::move(chart)};
}

// Flattens every chart; a chart that fails, or comes out too stretched, is
// split and its parts are flattened again, each part a task of its own, so
// that no chart waits for a round of others to finish. Each chart's fate
// depends on that chart alone, the charts are gathered sorted by their first
// face and the counters are sums, so the thread count changes nothing.
std::vector<AtlasChart> flatten_all(const AtlasSurface& s, std::vector<AtlasChart> pending, double max_stretch,
                                    int arap_iterations, AtlasResult& result,
                                    const std::function<void(size_t faces)>& accepted) {
    std::mutex mutex;   // guards done, result and accepted
    std::vector<AtlasChart> done;
    std::function<void(AtlasChart&, TaskFeed&)> flatten_or_split = [&](AtlasChart& chart, TaskFeed& feed) {
        Flattening f = flatten(s, std::move(chart), max_stretch, arap_iterations, kMinChartFill);
        if (f.outcome == Outcome::Accepted) {
            std::lock_guard lock(mutex);
            accepted(f.chart.faces.size());
            done.push_back(std::move(f.chart));
            return;
        }
        std::vector<AtlasChart> parts = split_chart(s, f.chart);
        {
            std::lock_guard lock(mutex);
            ++(f.outcome == Outcome::Failed ? result.failed_flattenings : result.stretch_splits);
        }
        for (AtlasChart& part : parts)
            feed.add([&, part = std::move(part)](TaskFeed& next) mutable { flatten_or_split(part, next); });
    };
    // Largest first: the longest solves start first and the small ones fill in.
    std::stable_sort(pending.begin(), pending.end(),
                     [](const AtlasChart& a, const AtlasChart& b) { return a.faces.size() > b.faces.size(); });
    std::vector<std::function<void(TaskFeed&)>> tasks;
    for (AtlasChart& chart : pending)
        tasks.push_back([&, chart = std::move(chart)](TaskFeed& feed) mutable { flatten_or_split(chart, feed); });
    parallel_tasks(std::move(tasks));
    std::sort(done.begin(), done.end(), [](const AtlasChart& a, const AtlasChart& b) { return a.faces[0] < b.faces[0]; });
    return done;
}

// One UV value per (chart, vertex), in chart order.
void write_uvs(const AtlasSurface& s, const std::vector<AtlasChart>& charts, Mesh& mesh) {
    mesh.uv = Channel{2, {}, std::vector<uint32_t>(mesh.corner_count(), 0)};
    for (const AtlasChart& chart : charts) {
        const ChartMesh cm = make_chart_mesh(s, chart);
        const uint32_t base = uint32_t(mesh.uv.value_count());
        mesh.uv.values.resize(mesh.uv.values.size() + 2 * cm.vertex.size());
        uint32_t corner = 0;
        for (uint32_t f : chart.faces)
            for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c, ++corner) {
                const uint32_t value = base + cm.corner_vertex[corner];
                mesh.uv.indices[c] = value;
                mesh.uv.values[2 * value] = chart.uv[corner].x;
                mesh.uv.values[2 * value + 1] = chart.uv[corner].y;
            }
    }
}

// The final UVs, read back from the mesh, checked per chart.
size_t count_bad_angles(const AtlasSurface& s, const std::vector<AtlasChart>& charts, const Mesh& mesh) {
    std::vector<size_t> bad(charts.size(), 0);
    parallel_for(charts.size(), 16, [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            AtlasChart written{charts[i].faces, {}, charts[i].degenerate};
            for (uint32_t f : written.faces)
                for (uint32_t c = mesh.face_begin(f); c < mesh.face_offsets[f + 1]; ++c) {
                    const double* uv = mesh.uv.value(mesh.uv.indices[c]);
                    written.uv.push_back({uv[0], uv[1]});
                }
            if (!written.degenerate) bad[i] = check_chart(s, written, make_chart_mesh(s, written)).bad_angle_vertices;
        }
    });
    size_t total = 0;
    for (size_t b : bad) total += b;
    return total;
}

}  // namespace

AtlasResult make_atlas(Mesh& mesh, const AtlasOptions& options, const std::string& name) {
    check_options(options);
    if (mesh.uv.present() && !options.replace)
        throw Error(ExitStatus::Usage, name,
                    "the mesh already has UVs; pass uv::AtlasOptions::replace to overwrite them")
            .naming({"uv::AtlasOptions::replace"});
    AtlasResult result;
    // Wall and process CPU time (all threads) per stage: CPU over wall is
    // the stage's parallel speed-up.
    auto lap = [&, start = Clock::now(), cpu_start = std::clock()](const char* stage) mutable {
        const auto now = Clock::now();
        const std::clock_t cpu = std::clock();
        result.stage_seconds.emplace_back(stage, std::chrono::duration<double>(now - start).count());
        result.stage_cpu_seconds.emplace_back(stage, double(cpu - cpu_start) / CLOCKS_PER_SEC);
        start = now, cpu_start = cpu;
    };
    const size_t faces = mesh.face_count();
    ProgressCounter progress(options.progress, 10 * faces);
    const AtlasSurface s = make_atlas_surface(mesh, name);
    std::vector<uint32_t> all(mesh.face_count());
    for (uint32_t f = 0; f < all.size(); ++f) all[f] = f;
    std::vector<AtlasChart> grown = grow_charts(s, all, std::cos(options.cone_degrees * std::numbers::pi / 180));
    lap("segment");
    progress.add(faces);
    size_t flattened = 0;
    std::vector<AtlasChart> charts =
        flatten_all(s, std::move(grown), options.max_stretch, options.arap_iterations, result, [&](size_t n) {
            flattened += n;
            progress.add(6 * n);
        });
    progress.add(6 * (faces - std::min(faces, flattened)));   // degenerate faces
    lap("flatten");
    if (options.merge_stretch > 0) {
        const double bound = std::min(options.merge_stretch, options.max_stretch);
        charts = merge_charts(s, std::move(charts), [&](AtlasChart chart) -> std::optional<AtlasChart> {
            Flattening f = flatten(s, std::move(chart), bound, options.arap_iterations, kMinMergedFill);
            if (f.outcome != Outcome::Accepted) return std::nullopt;
            return std::move(f.chart);
        }, result.merges);
    }
    for (uint32_t f = 0; f < mesh.face_count(); ++f)
        if (s.degenerate[f]) charts.push_back(degenerate_chart(mesh, f)), ++result.degenerate_faces;
    lap("merge");
    // Texels per normalised unit = texels per world unit * world units per normalised unit.
    const double scale = pack_charts(charts, mesh, options.resolution, options.padding, options.texel_density * s.scale);
    result.texel_density = scale / s.scale;
    result.charts = charts.size();
    result.seam_texels = seam_texels(mesh, charts, options.resolution);
    write_uvs(s, charts, mesh);
    lap("pack");
    progress.add(2 * faces);
    const OverlapTexelCounts coverage = measure_overlap(mesh, options.resolution);
    result.covered_texels = coverage.covered;
    result.overlapping_texels = coverage.overlapped;
    result.utilisation = double(coverage.covered) / (double(options.resolution) * options.resolution);
    DistortionOptions measure;
    measure.overlap_resolution = 0;
    const DistortionMetrics m = measure_distortion(mesh, measure);
    result.l2_stretch = m.l2_stretch;
    result.linf_stretch = m.linf_stretch;
    result.flipped = m.flipped;
    result.bad_angle_vertices = count_bad_angles(s, charts, mesh);
    lap("validate");
    return result;
}

}  // namespace meshtex::uv
