// Times CGAL's Subdivision_method_3 and OpenMesh's uniform subdividers
// against meshtex's subdiv::subdivide on one mesh, and measures how far each
// result lies from meshtex's (the input of tests/bench/subdivide.sh).
//
// Usage: meshtex-bench-subdivide-peers MESH LEVELS SCHEME OUT_PREFIX [NAME=MESH...]
//   SCHEME: catmull-clark or loop. Each NAME=MESH is another tool's result
//   (e.g. Blender's export), read and compared without timing.
// Prints, and writes to OUT_PREFIX.tsv, one tab-separated line per tool
// (meshtex, meshtex --limit, CGAL, OpenMesh, then each NAME):
//   tool seconds vertices faces distance distance_to_limit
// where distance is the largest distance from a vertex of the tool's result
// to the nearest vertex of meshtex's uniform result, and distance_to_limit
// the same against meshtex's --limit result, both divided by the bounding
// box diagonal. Vertex orders differ between tools, so this is a point-set
// distance; it is meaningful only where the tools apply the same rules:
// closed, crease-free manifolds (docs/subdivision.md: CGAL has no creases,
// OpenMesh's Catmull-Clark boundary rule differs). UVs and normals are
// dropped from the input first, because the peers do not carry them.
#include <meshtex/adapters/cgal.h>
#include <meshtex/adapters/openmesh.h>
#include <meshtex/cli.h>
#include <meshtex/io.h>
#include <meshtex/subdiv.h>

#include <CGAL/subdivision_method_3.h>
#include <OpenMesh/Tools/Subdivider/Uniform/CatmullClarkT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <unordered_map>

using namespace meshtex;

static constexpr int kRuns = 3;  // timed runs per tool; the median is reported

struct ToolResult {
    std::string tool;
    double seconds = -1;  // < 0: not timed here
    std::vector<Vec3> vertices;
    size_t faces = 0;
};

static Mesh load(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw std::runtime_error("cannot open " + path);
    std::string bytes{std::istreambuf_iterator<char>(file), {}};
    Diagnostics diag;
    return read_mesh(bytes, detect_mesh_format(bytes, path, std::nullopt), {path, {}}, diag);
}

// Median wall time of `runs` calls of run(). Peers subdivide in place, so
// their runs include copying the (small, unrefined) input.
template <class Run>
static double median_seconds(Run run, int runs = kRuns) {
    std::vector<double> seconds;
    for (int i = 0; i < runs; ++i) {
        auto start = std::chrono::steady_clock::now();
        run();
        seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(seconds.begin(), seconds.end());
    return seconds[seconds.size() / 2];
}

static double mean_edge_length(const Mesh& mesh) {
    double sum = 0;
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const uint32_t begin = mesh.face_begin(f), end = mesh.face_offsets[f + 1];
        for (uint32_t c = begin; c < end; ++c) {
            const uint32_t next = c + 1 == end ? begin : c + 1;
            sum += length(mesh.positions[mesh.face_vertices[next]] - mesh.positions[mesh.face_vertices[c]]);
        }
    }
    return mesh.corner_count() ? sum / double(mesh.corner_count()) : 1;
}

// Nearest-point queries on a fixed point set through a hash grid: points are
// sorted by cell, and each query scans rings of cells outwards until no
// unvisited cell can hold a closer point. With cells about one edge long a
// query touches a few dozen points, so a million queries take about a second.
class PointGrid {
public:
    PointGrid(const std::vector<Vec3>& points, double cell) : points_(points), cell_(cell) {
        origin_ = bounding_box(points).min;
        std::vector<std::pair<uint64_t, uint32_t>> keyed(points.size());
        for (size_t i = 0; i < points.size(); ++i) keyed[i] = {key(cell_of(points[i])), uint32_t(i)};
        std::sort(keyed.begin(), keyed.end());
        order_.resize(keyed.size());
        for (size_t i = 0; i < keyed.size(); ++i) {
            order_[i] = keyed[i].second;
            auto [range, fresh] = cells_.try_emplace(keyed[i].first, uint32_t(i), uint32_t(i));
            range->second.second = uint32_t(i + 1);
        }
        const Vec3 extent = bounding_box(points).size();
        max_ring_ = int(std::max({extent.x, extent.y, extent.z}) / cell_) + 2;
    }

    double nearest_distance(Vec3 q) const {
        const std::array<int64_t, 3> home = cell_of(q);
        double best = HUGE_VAL;
        // How far q is from the nearest face of its own cell: every cell
        // outside the first `ring` rings is at least ring cells further.
        const Vec3 local = q - origin_;
        double margin = HUGE_VAL;
        for (int axis = 0; axis < 3; ++axis) {
            const double t = (&local.x)[axis] - double(home[axis]) * cell_;
            margin = std::min({margin, t, cell_ - t});
        }
        for (int ring = 0; ring <= max_ring_; ++ring) {
            scan_ring(home, ring, q, best);
            if (std::sqrt(best) <= ring * cell_ + margin) break;
        }
        return std::sqrt(best);
    }

private:
    std::array<int64_t, 3> cell_of(Vec3 p) const {
        return {int64_t(std::floor((p.x - origin_.x) / cell_)), int64_t(std::floor((p.y - origin_.y) / cell_)),
                int64_t(std::floor((p.z - origin_.z) / cell_))};
    }
    // 21 bits per axis; queries outside the grid wrap harmlessly (they only
    // visit more cells, the distances stay exact).
    static uint64_t key(std::array<int64_t, 3> c) {
        constexpr uint64_t mask = (1u << 21) - 1;
        return (uint64_t(c[0]) & mask) | (uint64_t(c[1]) & mask) << 21 | (uint64_t(c[2]) & mask) << 42;
    }
    void scan_cell(std::array<int64_t, 3> c, Vec3 q, double& best) const {
        auto found = cells_.find(key(c));
        if (found == cells_.end()) return;
        for (uint32_t i = found->second.first; i < found->second.second; ++i) {
            const Vec3 d = points_[order_[i]] - q;
            best = std::min(best, dot(d, d));
        }
    }
    // The cells at Chebyshev distance exactly `ring` from `home`.
    void scan_ring(std::array<int64_t, 3> home, int ring, Vec3 q, double& best) const {
        for (int dz = -ring; dz <= ring; ++dz)
            for (int dy = -ring; dy <= ring; ++dy) {
                const bool face = std::abs(dz) == ring || std::abs(dy) == ring;
                for (int dx = -ring; dx <= ring; dx += face ? 1 : 2 * std::max(ring, 1))
                    scan_cell({home[0] + dx, home[1] + dy, home[2] + dz}, q, best);
            }
    }

    const std::vector<Vec3>& points_;
    double cell_;
    Vec3 origin_;
    int max_ring_ = 0;
    std::vector<uint32_t> order_;
    std::unordered_map<uint64_t, std::pair<uint32_t, uint32_t>> cells_;
};

static double max_distance(const std::vector<Vec3>& from, const PointGrid& to) {
    double worst = 0;
    for (const Vec3& p : from) worst = std::max(worst, to.nearest_distance(p));
    return worst;
}

static ToolResult run_meshtex(const Mesh& mesh, int levels, subdiv::Scheme scheme, bool limit) {
    subdiv::SubdivideOptions options;
    options.scheme = scheme;
    options.levels = levels;
    options.limit = limit;
    options.boundary = subdiv::Boundary::Edge;  // CGAL's border rule, (1, 6, 1) / 8
    Diagnostics diag;
    Mesh result;
    ToolResult out;
    out.tool = limit ? "meshtex --limit" : "meshtex";
    out.seconds = median_seconds([&] { result = subdiv::subdivide(mesh, options, "input", diag).mesh; });
    out.vertices = result.positions;
    out.faces = result.face_count();
    return out;
}

static ToolResult run_cgal(const Mesh& mesh, int levels, subdiv::Scheme scheme) {
    Diagnostics diag;
    const CgalMesh input = to_cgal(mesh, diag);
    for (const auto& warning : diag.warnings) std::fprintf(stderr, "cgal: %s\n", warning.c_str());
    CgalMesh result;
    ToolResult out;
    out.tool = "CGAL";
    out.seconds = median_seconds([&] {
        result = input;
        const auto iterations = CGAL::parameters::number_of_iterations(levels);
        if (scheme == subdiv::Scheme::Loop)
            CGAL::Subdivision_method_3::Loop_subdivision(result, iterations);
        else
            CGAL::Subdivision_method_3::CatmullClark_subdivision(result, iterations);
    });
    for (auto v : result.vertices()) {
        const auto& p = result.point(v);
        out.vertices.push_back({p.x(), p.y(), p.z()});
    }
    out.faces = result.number_of_faces();
    return out;
}

static ToolResult run_openmesh(const Mesh& mesh, int levels, subdiv::Scheme scheme) {
    Diagnostics diag;
    const PolyMesh input = to_openmesh(mesh, diag);
    for (const auto& warning : diag.warnings) std::fprintf(stderr, "openmesh: %s\n", warning.c_str());
    PolyMesh result;
    ToolResult out;
    out.tool = "OpenMesh";
    out.seconds = median_seconds([&] {
        result = input;
        if (scheme == subdiv::Scheme::Loop) {
            OpenMesh::Subdivider::Uniform::LoopT<PolyMesh, double> loop;
            loop.attach(result);
            loop(size_t(levels));
            loop.detach();
        } else {
            OpenMesh::Subdivider::Uniform::CatmullClarkT<PolyMesh, double> catmull_clark;
            catmull_clark.attach(result);
            catmull_clark(size_t(levels));
            catmull_clark.detach();
        }
    });
    for (auto v : result.vertices()) {
        const auto& p = result.point(v);
        out.vertices.push_back({p[0], p[1], p[2]});
    }
    out.faces = result.n_faces();
    return out;
}

// "NAME=PATH": another tool's result, compared but not timed.
static ToolResult load_result(const std::string& argument) {
    const size_t equals = argument.find('=');
    if (equals == std::string::npos) throw std::runtime_error("expected NAME=MESH, got " + argument);
    Mesh mesh = load(argument.substr(equals + 1));
    return {argument.substr(0, equals), -1, std::move(mesh.positions), mesh.face_count()};
}

int main(int argc, char** argv) {
    cli::enable_huge_pages(argv);  // as the meshtex programs do, so page faults do not dominate
    if (argc < 5) {
        std::fprintf(stderr, "usage: %s MESH LEVELS catmull-clark|loop OUT_PREFIX [NAME=MESH...]\n", argv[0]);
        return 2;
    }
    const std::string scheme_name = argv[3];
    if (scheme_name != "catmull-clark" && scheme_name != "loop") {
        std::fprintf(stderr, "%s: unknown scheme %s\n", argv[0], argv[3]);
        return 2;
    }
    const subdiv::Scheme scheme = scheme_name == "loop" ? subdiv::Scheme::Loop : subdiv::Scheme::CatmullClark;
    const int levels = std::atoi(argv[2]);
    if (levels < 1 || levels > 10) {
        std::fprintf(stderr, "%s: LEVELS must be 1..10, got %s\n", argv[0], argv[2]);
        return 2;
    }
    try {
        Mesh mesh = load(argv[1]);
        mesh.uv.indices.clear();
        mesh.normal.indices.clear();
        mesh.tangent.indices.clear();
        if (!mesh.creases.empty() || !mesh.corners.empty())
            std::fprintf(stderr, "note: %zu creases and %zu corners, which CGAL and OpenMesh ignore\n",
                         mesh.creases.size(), mesh.corners.size());

        std::vector<ToolResult> results;
        results.push_back(run_meshtex(mesh, levels, scheme, false));
        results.push_back(run_meshtex(mesh, levels, scheme, true));
        results.push_back(run_cgal(mesh, levels, scheme));
        results.push_back(run_openmesh(mesh, levels, scheme));
        for (int i = 5; i < argc; ++i) results.push_back(load_result(argv[i]));

        const double diagonal = length(bounding_box(results[0].vertices).size());
        // Cells about one output edge long: the input's mean edge halves per level.
        const double cell = std::max(mean_edge_length(mesh) / std::ldexp(1.0, levels), diagonal * 1e-6);
        const PointGrid uniform_grid(results[0].vertices, cell), limit_grid(results[1].vertices, cell);

        std::ostringstream table;
        for (const ToolResult& r : results) {
            char line[256];
            std::snprintf(line, sizeof line, "%s\t%s\t%zu\t%zu\t%.3g\t%.3g\n", r.tool.c_str(),
                          r.seconds < 0 ? "-" : std::to_string(r.seconds).c_str(), r.vertices.size(), r.faces,
                          max_distance(r.vertices, uniform_grid) / diagonal,
                          max_distance(r.vertices, limit_grid) / diagonal);
            table << line;
        }
        std::fputs(table.str().c_str(), stdout);
        std::ofstream(std::string(argv[4]) + ".tsv") << table.str();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
        return 1;
    }
    return 0;
}
