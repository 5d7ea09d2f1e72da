// The distance of a uniform refinement to the limit surface, measured the
// way meshtex-subdivide --tolerance measures its own output: each level-L
// facet against the exact limit at its edge midpoints and (quads) its
// centre, those being level-(L+1) vertices whose limit Far evaluates exactly
// (tests/bench/subdivide.sh). Vertices alone would understate it: they
// converge faster than the surface between them.
//
// Usage: meshtex-bench-limit-distance MESH SCHEME LEVELS [limit]
//   SCHEME: catmull-clark, loop or bilinear; "limit" measures the level-L
//   mesh with its vertices on the limit (--limit) instead.
// Prints: faces distance/bbox_diagonal
#include <meshtex/io.h>
#include <meshtex/subdiv.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

using namespace meshtex;

static Mesh load(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw std::runtime_error("cannot open " + path);
    std::string bytes{std::istreambuf_iterator<char>(file), {}};
    Diagnostics diag;
    return read_mesh(bytes, detect_mesh_format(bytes, path, std::nullopt), {path, {}}, diag);
}

// Sorted neighbour lists of every vertex (CSR).
struct Neighbours {
    std::vector<uint32_t> offsets, ids;
    explicit Neighbours(const Mesh& mesh) {
        std::vector<std::pair<uint32_t, uint32_t>> pairs;
        for (size_t f = 0; f < mesh.face_count(); ++f)
            for (uint32_t k = 0, n = mesh.face_size(f); k < n; ++k) {
                uint32_t a = mesh.face_vertices[mesh.face_begin(f) + k];
                uint32_t b = mesh.face_vertices[mesh.face_begin(f) + (k + 1) % n];
                pairs.push_back({a, b});
                pairs.push_back({b, a});
            }
        std::sort(pairs.begin(), pairs.end());
        pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
        offsets.assign(mesh.vertex_count() + 1, 0);
        for (auto [a, b] : pairs) ++offsets[a + 1], ids.push_back(b);
        for (size_t v = 0; v < mesh.vertex_count(); ++v) offsets[v + 1] += offsets[v];
    }
    // The one vertex adjacent to both, or UINT32_MAX.
    uint32_t common(uint32_t a, uint32_t b) const {
        const uint32_t *i = &ids[offsets[a]], *ie = &ids[offsets[a + 1]];
        const uint32_t *j = &ids[offsets[b]], *je = &ids[offsets[b + 1]];
        uint32_t found = UINT32_MAX;
        int count = 0;
        while (i < ie && j < je) {
            if (*i < *j) ++i;
            else if (*j < *i) ++j;
            else found = *i, ++count, ++i, ++j;
        }
        return count == 1 ? found : UINT32_MAX;
    }
};

int main(int argc, char** argv) {
    if (argc < 4) {
        std::fprintf(stderr, "usage: meshtex-bench-limit-distance MESH SCHEME LEVELS [limit]\n");
        return 2;
    }
    try {
        Mesh mesh = load(argv[1]);
        mesh.uv = {2, {}, {}};
        mesh.normal = {3, {}, {}};
        std::string scheme = argv[2];
        subdiv::SubdivideOptions coarse_options;
        coarse_options.scheme = scheme == "loop" ? subdiv::Scheme::Loop
                              : scheme == "bilinear" ? subdiv::Scheme::Bilinear
                                                     : subdiv::Scheme::CatmullClark;
        coarse_options.levels = std::stoi(argv[3]);
        coarse_options.limit = argc > 4 && std::string(argv[4]) == "limit";
        subdiv::SubdivideOptions fine_options = coarse_options;
        fine_options.levels += 1;
        fine_options.limit = true;
        Diagnostics diag;
        Mesh coarse = subdiv::subdivide(mesh, coarse_options, argv[1], diag).mesh;
        Mesh fine = subdiv::subdivide(mesh, fine_options, argv[1], diag).mesh;
        Neighbours near(fine);
        double worst = 0;
        size_t unmatched = 0;
        for (size_t f = 0; f < coarse.face_count(); ++f) {
            uint32_t n = coarse.face_size(f);
            const uint32_t* v = &coarse.face_vertices[coarse.face_begin(f)];
            for (uint32_t k = 0; k < n; ++k) {
                uint32_t middle = near.common(v[k], v[(k + 1) % n]);
                if (middle == UINT32_MAX) {
                    ++unmatched;
                    continue;
                }
                Vec3 chord = (coarse.positions[v[k]] + coarse.positions[v[(k + 1) % n]]) * 0.5;
                worst = std::max(worst, length(chord - fine.positions[middle]));
            }
            if (n == 4 && coarse_options.scheme != subdiv::Scheme::Loop) {
                // Far numbers the children of vertices first, then of faces.
                Vec3 centre = fine.positions[coarse.vertex_count() + f];
                for (int d = 0; d < 2; ++d)
                    worst = std::max(worst, length((coarse.positions[v[d]] + coarse.positions[v[d + 2]]) * 0.5 - centre));
            }
        }
        if (unmatched > 0) std::fprintf(stderr, "%zu edges without one midpoint vertex skipped\n", unmatched);
        std::printf("%zu %.6g\n", coarse.face_count(), worst / length(bounding_box(mesh.positions).size()));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "meshtex-bench-limit-distance: %s\n", e.what());
        return 1;
    }
}
