// The atlas on the shared test meshes and CGAL's and xatlas' degeneracy
// cases: a valid layout for each, or a clear InvalidInput error for input
// with nothing to flatten. The largest meshes are left to tests/e2e/atlas.sh
// (and the benchmark) to keep this binary fast under the sanitizers.
#include "atlas_checks.h"
#include "fixtures/meshes.h"

#include <meshtex/io.h>
#include <meshtex/uv.h>

#include <gtest/gtest.h>

#include <filesystem>

using namespace meshtex;
using namespace meshtex::testing;

namespace {

// Faces beyond which a mesh is left to the end-to-end test. The layouts are
// validated at 512 texels square, which keeps the packing fast under the
// sanitizers; the end-to-end test packs at the default 1024.
constexpr size_t kMaxFaces = 12000;

std::vector<std::filesystem::path> data_files(const char* folder) {
    const std::filesystem::path dir = std::filesystem::path(MESHTEX_SHARED_DATA) / folder;
    std::vector<std::filesystem::path> files;
    if (!std::filesystem::exists(dir)) return files;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

Mesh load(const std::filesystem::path& path) {
    Diagnostics diag;
    MeshReadOptions options;
    options.name = path.string();
    return read_mesh(slurp(path), *mesh_format_from_path(path.string()), options, diag);
}

void atlas_every_file(const char* folder, bool degenerate_allowed, const char* name_part = "") {
    const std::vector<std::filesystem::path> files = data_files(folder);
    if (files.empty()) GTEST_SKIP() << "no shared data at " << MESHTEX_SHARED_DATA;
    size_t tested = 0;
    for (const auto& path : files) {
        if (!mesh_format_from_path(path.string())) continue;
        if (path.filename().string().find(name_part) == std::string::npos) continue;
        Mesh m = load(path);
        if (m.face_count() > kMaxFaces) continue;
        SCOPED_TRACE(path.filename().string());
        try {
            const uv::AtlasResult r = uv::make_atlas(m, {.resolution = 512, .replace = true}, path.string());
            expect_valid_atlas(m, r);
            if (!degenerate_allowed) {
                EXPECT_EQ(r.degenerate_faces, 0u);
            }
            ++tested;
        } catch (const Error& e) {
            // Only a mesh of nothing but zero-area faces may be refused.
            EXPECT_TRUE(degenerate_allowed) << e.what();
            EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
            EXPECT_NE(std::string(e.what()).find("zero area"), std::string::npos) << e.what();
        }
    }
    EXPECT_GT(tested, 0u);
}

TEST(AtlasData, EverySmallSharedMesh) { atlas_every_file("meshes", true); }

TEST(AtlasData, EveryDegeneracyCase) { atlas_every_file("degenerate", true); }

// OpenSubdiv's non-manifold shapes: edges of three or more faces, bow-tie
// vertices, faces of opposite orientation side by side.
TEST(AtlasData, NonManifoldOpenSubdivShapes) { atlas_every_file("osd-shapes", true, "nonman"); }

// Spot's LSCM charts, unlike the bumpy sphere's, pack differently when
// scaled or moved unless chart UVs are rounded before packing: a guard of
// that rounding (and of the quantised ties in segmentation and packing).
TEST(AtlasData, SpotIsTheSameScaledOrMoved) {
    const std::filesystem::path path = std::filesystem::path(MESHTEX_SHARED_DATA) / "meshes/spot_triangulated.obj";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "no shared data at " << MESHTEX_SHARED_DATA;
    Mesh reference = load(path);
    uv::make_atlas(reference, {.replace = true}, "reference");
    for (auto [scale, shift] : {std::pair{1e3, 0.0}, std::pair{1e-3, 0.0}, std::pair{1.0, 1e5}}) {
        Mesh moved = load(path);
        for (Vec3& p : moved.positions) p = p * scale + Vec3{shift, shift, -shift};
        uv::make_atlas(moved, {.replace = true}, "moved");
        ASSERT_EQ(reference.uv.indices, moved.uv.indices) << scale << " " << shift;
        double worst = 0;
        for (size_t i = 0; i < reference.uv.values.size(); ++i)
            worst = std::max(worst, std::abs(reference.uv.values[i] - moved.uv.values[i]));
        EXPECT_LE(worst, 1e-6) << scale << " " << shift;
    }
}

}  // namespace
