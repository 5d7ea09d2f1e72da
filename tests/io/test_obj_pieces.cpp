// The OBJ reader on files of many pieces (lib/io/text_chunks.h): the
// pieces are parsed on all threads and joined in file order, so relative
// indices reach across pieces, errors name the file's first bad line, and
// the mesh is the same for any thread count. The files are built here
// statement by statement beside the mesh they describe, a reference that
// shares no code with the reader.
#include <meshtex/io.h>

#include "../../lib/io/text_chunks.h"
#include "fixtures/meshes.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <string>

namespace meshtex {
namespace {

using ::testing::ElementsAre;

constexpr size_t kPiece = io::kTextChunkBytes;

// Restores all cores for the tests after this one.
struct ThreadCount {
    explicit ThreadCount(int n) { set_thread_count(n); }
    ~ThreadCount() { set_thread_count(0); }
};

// An OBJ file and the mesh it describes, grown together.
struct ObjFile {
    std::string text;
    Mesh mesh;
    std::vector<std::string> used_materials;   // by first usemtl
    uint32_t current_material = UINT32_MAX;

    size_t next_line() const { return size_t(std::count(text.begin(), text.end(), '\n')) + 1; }
    void line(const std::string& statement, const char* end = "\n") {
        text += statement;
        text += end;
    }
    void use_material(const std::string& name) {
        auto it = std::find(used_materials.begin(), used_materials.end(), name);
        current_material = uint32_t(it - used_materials.begin());
        if (it == used_materials.end()) used_materials.push_back(name);
        line("usemtl " + name);
    }
    // Comment lines that bring the text to exactly `size` bytes.
    void pad_to(size_t size) {
        EXPECT_GE(size, text.size() + 2);
        while (text.size() + 2 < size) {
            std::string comment(std::min<size_t>(size - text.size() - 1, 61), '-');
            comment[0] = '#';
            line(comment);
        }
        if (text.size() < size) line("#");
        ASSERT_EQ(text.size(), size);
    }
};

// Rows of `width` vertices, each row written (v, vt, vn) before the quads
// that join it to the row before, so the quads' relative indices count back
// over two rows, across piece boundaries wherever those fall. Positions and
// UVs are relative (-1 is the last written), normals absolute; CRLF rows,
// continued face lines, skipped groups and a usemtl every 37 rows mix in.
// Each row's first quad also names the very first vertex relatively, which
// reaches back over every piece before it. `after_row(file, j)` may add
// lines after row j.
ObjFile grid_file(uint32_t width, uint32_t rows, const std::function<void(ObjFile&, uint32_t)>& after_row = {}) {
    ObjFile file;
    Mesh& mesh = file.mesh;
    file.line("# a grid of " + std::to_string(width) + " x " + std::to_string(rows));
    for (uint32_t j = 0; j < rows; ++j) {
        const char* end = j % 3 == 1 ? "\r\n" : "\n";
        if (j % 37 == 0) file.use_material(j % 74 == 0 ? "even" : "odd");
        if (j % 50 == 0) file.line("g row" + std::to_string(j));
        for (uint32_t i = 0; i < width; ++i) {
            const double x = i * 0.25, y = j * 0.5, z = double((i * 7 + j * 3) % 11) / 8;
            mesh.positions.push_back({x, y, z});
            file.line(fmt::format("v {} {} {}", x, y, z), end);
            mesh.uv.values.insert(mesh.uv.values.end(), {double(i) / width, double(j) / rows});
            file.line(fmt::format("vt {} {}", double(i) / width, double(j) / rows), end);
            mesh.normal.values.insert(mesh.normal.values.end(), {0, 0, j % 2 ? 1.0 : -1.0});
            file.line(j % 2 ? "vn 0 0 1" : "vn 0 0 -1", end);
        }
        const int64_t count = int64_t(mesh.positions.size());
        for (uint32_t i = 0; j > 0 && i + 1 < width; ++i) {
            const uint32_t a = (j - 1) * width + i, corners[4] = {a, a + 1, a + 1 + width, a + width};
            const uint32_t first[4] = {0, corners[1], corners[2], corners[3]};
            const uint32_t* face = i == 0 ? first : corners;
            std::string statement = "f";
            for (int k = 0; k < 4; ++k) {
                const int64_t relative = int64_t(face[k]) - count;
                statement += fmt::format("{}{}/{}/{}", k == 2 && i % 5 == 0 ? " \\\n  " : " ", relative, relative,
                                         face[k] + 1);
            }
            file.line(statement, end);
            mesh.face_vertices.insert(mesh.face_vertices.end(), face, face + 4);
            mesh.face_offsets.push_back(uint32_t(mesh.face_vertices.size()));
            mesh.face_material.push_back(file.current_material);
        }
        if (after_row) after_row(file, j);
    }
    mesh.uv.indices = mesh.face_vertices;
    mesh.normal.indices = mesh.face_vertices;
    for (const std::string& name : file.used_materials) mesh.materials.emplace_back().name = name;
    return file;
}

Mesh read_obj(std::string_view text, Diagnostics& diag) { return testing::read_bytes(text, MeshFormat::Obj, diag); }

std::string obj_error(std::string_view text) { return testing::read_error_text(text, MeshFormat::Obj); }

void expect_same_mesh(const Mesh& expected, const Mesh& actual) {
    testing::expect_same_arrays(expected, actual);
    EXPECT_EQ(actual.face_material, expected.face_material);
    EXPECT_TRUE(actual.materials == expected.materials);
}

TEST(ObjPieces, ReadsAFileOfManyPiecesAsWrittenForAnyThreadCount) {
    const ObjFile file = grid_file(100, 300);
    ASSERT_GT(file.text.size(), 10 * kPiece);
    for (int threads : {1, 2, 3}) {
        SCOPED_TRACE(threads);
        ThreadCount count(threads);
        Diagnostics diag;
        expect_same_mesh(file.mesh, read_obj(file.text, diag));
        EXPECT_THAT(diag.warnings, ElementsAre("skipped 6 'g' statements"));
    }
}

TEST(ObjPieces, ReportsTheLineOfAnErrorInALatePiece) {
    size_t line = 0;
    const ObjFile file = grid_file(100, 300, [&](ObjFile& f, uint32_t j) {
        if (j != 280) return;
        line = f.next_line();
        f.line("v 1 x 3");
    });
    ASSERT_GT(file.text.find("v 1 x 3"), 10 * kPiece);
    for (int threads : {1, 2, 3}) {
        ThreadCount count(threads);
        EXPECT_EQ(obj_error(file.text), fmt::format("3|malformed number 'x'|line {}", line)) << threads << " threads";
    }
}

// A relative index that reaches before the file's first vertex is seen
// only once the pieces before are counted; it must still win over a later
// error, even one on its own line, and lose to an earlier one.
TEST(ObjPieces, ReportsTheFirstErrorWhenARelativeIndexReachesBeforeTheFile) {
    size_t vertices = 0, line = 0;
    auto reach_before = [&](uint32_t row, const char* rest) {
        return [&, row, rest](ObjFile& f, uint32_t j) {
            if (j == row) {
                vertices = f.mesh.positions.size();
                line = f.next_line();
                f.line(fmt::format("f -1 -2 -{}{}", vertices + 1, rest));
            }
            if (j == 290) f.line("f 1 2 x");
        };
    };
    for (int threads : {1, 2, 3}) {
        ThreadCount count(threads);
        const ObjFile late = grid_file(100, 300, reach_before(250, " y"));
        EXPECT_EQ(obj_error(late.text),
                  fmt::format("3|relative vertex index -{} reaches before the first of {}|line {}", vertices + 1,
                              vertices, line))
            << threads;
        size_t bad_line = 0;
        const ObjFile after_bad_line = grid_file(100, 300, [&](ObjFile& f, uint32_t j) {
            if (j == 100) {
                bad_line = f.next_line();
                f.line("vn 0 0");
            }
            reach_before(250, "")(f, j);
        });
        EXPECT_EQ(obj_error(after_bad_line.text), fmt::format("3|normal has too few values|line {}", bad_line))
            << threads;
    }
}

TEST(ObjPieces, ChecksForwardIndicesAgainstTheWholeFile) {
    size_t first = 0;
    const ObjFile legal = grid_file(100, 300, [&](ObjFile& f, uint32_t j) {
        if (j == 5) f.line("f 1 2 30000");   // the last vertex, written later
    });
    Diagnostics diag;
    EXPECT_EQ(read_obj(legal.text, diag).face_count(), legal.mesh.face_count() + 1);
    const ObjFile beyond = grid_file(100, 300, [&](ObjFile& f, uint32_t j) {
        if (j == 20 || j == 260) {
            if (j == 20) first = f.next_line();
            f.line("f 1 2 30001");
        }
        if (j == 200) f.line("f 1 2 30000");
    });
    for (int threads : {1, 2}) {
        ThreadCount count(threads);
        EXPECT_EQ(obj_error(beyond.text),
                  fmt::format("3|vertex index 30001 out of range (30000 in the file)|line {}", first));
    }
}

// A library is read where mtllib names it: its error wins over a later
// error of the OBJ, and loses to an earlier one.
TEST(ObjPieces, ReadsMaterialLibrariesInFileOrder) {
    MeshReadOptions options{"test.obj", [](const std::string& uri) -> std::string {
                                if (uri == "bad.mtl") return "newmtl even\nKd 2 zz\n";
                                return "newmtl even\nKd 1 0 0\n";
                            }};
    auto error_of = [&](uint32_t library_row, uint32_t error_row) {
        const ObjFile file = grid_file(100, 300, [&](ObjFile& f, uint32_t j) {
            if (j == library_row) f.line("mtllib bad.mtl");
            if (j == error_row) f.line("vt 0 0 0 0");
        });
        Error e = testing::read_error(file.text, MeshFormat::Obj, options);
        return e.file() + "|" + e.what();
    };
    for (int threads : {1, 2}) {
        ThreadCount count(threads);
        EXPECT_EQ(error_of(250, 280), "bad.mtl|malformed number 'zz' in 'Kd'");
        EXPECT_EQ(error_of(250, 20), "test.obj|texture coordinate has more than 3 values");
    }
}

// Cuts land right after the first line end kPiece bytes or more into a
// piece: here between '\r' and '\n', after a backslash that continues a
// face line, and after a comment ending in a backslash (which continues
// nothing). The mesh and a later error's line must not notice.
TEST(ObjPieces, CutsInsideCrlfAndContinuedLinesChangeNothing) {
    ObjFile file;
    Mesh& mesh = file.mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    file.line("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0");
    file.pad_to(kPiece - 8);
    file.line("f 1 2 3", "\r\n");   // '\r' is byte kPiece - 1
    size_t first_cut = file.text.size();
    file.pad_to(first_cut + kPiece - 8);
    file.line("f 2 4 \\", "\r\n");   // the continuation's '\n' is byte kPiece of the piece
    file.line("3");
    size_t second_cut = file.text.size();
    file.pad_to(second_cut + kPiece - 11);
    file.line("# C:\\path\\");   // its '\n' is byte kPiece - 1 of the piece
    file.line("f 3 4 1");
    for (uint32_t v : {0, 1, 2, 1, 3, 2, 2, 3, 0}) mesh.face_vertices.push_back(v);
    mesh.face_offsets = {0, 3, 6, 9};

    const std::vector<std::string_view> pieces = io::split_at_line_ends(file.text);
    ASSERT_EQ(pieces.size(), 3u);
    EXPECT_EQ(pieces[0].size(), first_cut);
    EXPECT_EQ(pieces[1].size(), second_cut - first_cut);
    EXPECT_EQ(pieces[2].substr(pieces[2].size() - 19), "# C:\\path\\\nf 3 4 1\n");
    for (int threads : {1, 2}) {
        ThreadCount count(threads);
        Diagnostics diag;
        expect_same_mesh(mesh, read_obj(file.text, diag));
        EXPECT_TRUE(diag.warnings.empty());
        EXPECT_EQ(obj_error(file.text + "f 1 2 5\n"),
                  fmt::format("3|vertex index 5 out of range (4 in the file)|line {}", file.next_line()));
    }
}

// Reading in one pass, a dropped face (fewer than 3 corners) that names vt
// starts the per-corner UV array when kept corners come before it, so
// every corner gets UVs, (0,0) where none is named; before any kept corner
// it starts nothing. A piece starting with such a face must know which.
TEST(ObjPieces, AShortFaceWithUvsAtAPieceStartActsAsInOnePass) {
    auto file_with = [](const char* first_face) {
        ObjFile file;
        file.line("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.5 0.5");
        file.pad_to(kPiece - 8);
        file.line(first_face);   // its '\n' is byte kPiece - 1: the cut comes after it
        file.line("f 1/1 2/1");
        file.line("f 3 2 1");
        EXPECT_EQ(io::split_at_line_ends(file.text).at(1).substr(0, 10), "f 1/1 2/1\n");
        return file.text;
    };
    for (int threads : {1, 2}) {
        ThreadCount count(threads);
        Diagnostics after_kept;
        const Mesh mesh = read_obj(file_with("f 1 2 3"), after_kept);
        EXPECT_THAT(mesh.uv.values, ElementsAre(0.5, 0.5, 0, 0));
        EXPECT_THAT(mesh.uv.indices, ElementsAre(1, 1, 1, 1, 1, 1));
        EXPECT_THAT(after_kept.warnings, ElementsAre("6 face corners without texture coordinates given UV (0,0)",
                                                     "skipped 1 faces with fewer than 3 vertices"));
        Diagnostics first;
        EXPECT_FALSE(read_obj(file_with("#------"), first).uv.present());
        EXPECT_THAT(first.warnings, ElementsAre("1 texture coordinates not used by any face: dropped",
                                                "skipped 1 faces with fewer than 3 vertices"));
    }
}

TEST(ObjPieces, ReadsSharedMeshesAlikeOnOneAndSeveralThreads) {
    const std::filesystem::path spot = std::filesystem::path(MESHTEX_SHARED_DATA) / "meshes/spot_triangulated.obj";
    if (!std::filesystem::exists(spot)) GTEST_SKIP() << spot << " does not exist";
    const std::string text = testing::slurp(spot);
    ASSERT_GT(text.size(), 4 * kPiece);
    Diagnostics one_diag;
    Mesh one;
    {
        ThreadCount count(1);
        one = read_obj(text, one_diag);
    }
    for (int threads : {2, 3}) {
        ThreadCount count(threads);
        Diagnostics diag;
        expect_same_mesh(one, read_obj(text, diag));
        EXPECT_EQ(diag.warnings, one_diag.warnings);
    }
}

}  // namespace
}  // namespace meshtex
