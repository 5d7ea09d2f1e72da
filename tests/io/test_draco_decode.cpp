// Bounded Draco decoding (lib/io/draco_decode.cpp, draco_header.cpp; issue
// 21): the header checks, the time and memory budgets, and that a good file
// decodes in the child process to what libdraco gives in this one.
//
// The damaged file is issue 21's: box.obj written by our writer with its
// defaults (what `meshtex-convert box.obj -o box.drc` writes), with the
// int32 count of UV orientations that libdraco's portable texture-coordinate
// predictor reads and trusts set to 2^31 - 1. libdraco then allocates 256
// MiB for the orientations and runs its rANS bit decoder 2^31 times over an
// exhausted buffer (seconds of CPU time: far beyond the 0.5 s budget) before failing.
#include "../../lib/io/draco_decode.h"

#include <meshtex/io.h>

#include "fixtures/meshes.h"

#include <draco/compression/decode.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace meshtex {
namespace {

using io::DracoBudget;

// Where the orientation count sits in the Draco data of box.obj as our
// writer encodes it with libdraco 1.5.5, and the count it holds there.
constexpr size_t kOrientationCountOffset = 297;
constexpr int32_t kBoxOrientationCount = 42;

const MeshReadOptions kOptions{"test.drc", {}};

std::optional<std::string> box_drc() {
    const std::filesystem::path path = std::filesystem::path(MESHTEX_SHARED_DATA) / "meshes/box.obj";
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::stringstream text;
    text << in.rdbuf();
    const Mesh box = testing::read_bytes(text.str(), MeshFormat::Obj);
    return testing::write_bytes(box, MeshFormat::Drc);
}

int32_t int32_at(const std::string& bytes, size_t offset) {
    int32_t value;
    std::memcpy(&value, bytes.data() + offset, 4);
    return value;
}

// box.obj's .drc with the orientation count set to 2^31 - 1, or "" (with a
// test failure) when the writer no longer puts the count where it did.
std::string with_huge_orientation_count(const std::string& good) {
    if (good.size() < kOrientationCountOffset + 4 || int32_at(good, kOrientationCountOffset) != kBoxOrientationCount) {
        ADD_FAILURE() << "box.drc's layout changed (" << good.size()
                      << " bytes): find the UV orientation count again";
        return "";
    }
    std::string bad = good;
    const int32_t huge = INT32_MAX;
    std::memcpy(bad.data() + kOrientationCountOffset, &huge, 4);
    return bad;
}

io::DracoAttributes positions_only(const draco::Mesh& mesh, std::vector<std::string>&) {
    return {mesh.GetNamedAttribute(draco::GeometryAttribute::POSITION), nullptr, nullptr, nullptr, {}};
}

io::DracoAttributes positions_and_uvs(const draco::Mesh& mesh, std::vector<std::string>& dropped) {
    dropped.push_back("a line from the child");
    return {mesh.GetNamedAttribute(draco::GeometryAttribute::POSITION),
            mesh.GetNamedAttribute(draco::GeometryAttribute::TEX_COORD), nullptr, nullptr, {}};
}

// The error decode_draco throws, or Error(Success) when it decodes.
Error decode_error(const std::string& bytes, const DracoBudget& budget, io::DracoSelector select = positions_only) {
    try {
        io::decode_draco(bytes, select, kOptions, "", budget);
    } catch (const Error& e) {
        return e;
    }
    return Error(ExitStatus::Success, "", "no error");
}

// The seamed cube without its tangents, which would add metadata (and the
// connectivity checks skip data with metadata).
std::string good_drc() {
    Mesh cube = testing::seamed_triangle_cube();
    cube.tangent = {};
    return testing::write_bytes(cube, MeshFormat::Drc);
}

TEST(DracoBudgetTest, GrowsWithTheDataFromHalfASecond) {
    EXPECT_EQ(io::draco_budget_for(0).seconds, 0.5);
    EXPECT_EQ(io::draco_budget_for(1 << 20).seconds, 10.5);
    EXPECT_EQ(io::draco_budget_for(350).memory_bytes, (uint64_t(1) << 30) + 1024 * 350);
}

TEST(DracoBudgetTest, HugePredictionCountExceedsTheDefaultBudget) {
    const std::optional<std::string> good = box_drc();
    if (!good) GTEST_SKIP() << MESHTEX_SHARED_DATA "/meshes/box.obj does not exist";
    EXPECT_EQ(testing::read_status(*good, MeshFormat::Drc), ExitStatus::Success);
    const std::string bad = with_huge_orientation_count(*good);
    ASSERT_FALSE(bad.empty());
    const Error e = testing::read_error(bad, MeshFormat::Drc);
    EXPECT_EQ(e.status(), ExitStatus::InvalidInput) << e.what();
    EXPECT_EQ(e.file(), "test.drc");
    EXPECT_EQ(std::string(e.what()), "Draco: decoding exceeded its budget of 0.5 s of CPU time for a file of " +
                                         std::to_string(bad.size()) + " bytes: the file is damaged");
}

// The allocation of 2^31 orientation bits fails under a 64 MiB limit: the
// memory budget stops the decode before its time does, whatever the load.
TEST(DracoBudgetTest, MemoryBudgetStopsTheOrientationAllocation) {
    if (!io::draco_memory_limit_applies()) GTEST_SKIP() << "no address-space limit under the sanitizers";
    const std::optional<std::string> good = box_drc();
    if (!good) GTEST_SKIP() << MESHTEX_SHARED_DATA "/meshes/box.obj does not exist";
    const std::string bad = with_huge_orientation_count(*good);
    ASSERT_FALSE(bad.empty());
    const Error e = decode_error(bad, {600, uint64_t(64) << 20});
    EXPECT_EQ(e.status(), ExitStatus::InvalidInput) << e.what();
    EXPECT_EQ(std::string(e.what()), "Draco: decoding exceeded its memory budget of 64 MiB for a file of " +
                                         std::to_string(bad.size()) + " bytes: the file is damaged");
}

// A budget already spent when the child starts: the child is killed and
// reaped and the budget is reported, for data that would decode.
TEST(DracoBudgetTest, SpentBudgetStopsEvenAGoodDecode) {
    const std::string good = good_drc();
    const Error e = decode_error(good, {0, 0});
    EXPECT_EQ(e.status(), ExitStatus::InvalidInput) << e.what();
    EXPECT_EQ(e.file(), "test.drc");
    EXPECT_EQ(std::string(e.what()), "Draco: decoding exceeded its budget of 0.0 s of CPU time for a file of " +
                                         std::to_string(good.size()) + " bytes: the file is damaged");
}

// The child's Errors come back whole: status, message and location.
TEST(DracoBudgetTest, ErrorsInTheChildReachTheCaller) {
    const std::string good = good_drc();
    auto no_position = [](const draco::Mesh&, std::vector<std::string>&) { return io::DracoAttributes{}; };
    try {
        io::decode_draco(good, no_position, kOptions, "/meshes/0", io::draco_budget_for(good.size()));
        ADD_FAILURE() << "decoded without positions";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
        EXPECT_EQ(e.file(), "test.drc");
        EXPECT_EQ(e.where(), "/meshes/0");
        EXPECT_EQ(std::string(e.what()), "Draco mesh has no POSITION attribute");
    }
}

// What the child hands back is what libdraco decodes here, value for value.
TEST(DracoBudgetTest, ChildDecodesWhatLibdracoDecodesInProcess) {
    Mesh patch = testing::uv_grid(30, [](int i, int j) { return Vec3{i * 0.1, j * 0.1, std::sin(i * 0.3) * j}; });
    const std::string bytes = testing::write_bytes(patch, MeshFormat::Drc);
    const io::DecodedDraco decoded =
        io::decode_draco(bytes, positions_and_uvs, kOptions, "", io::draco_budget_for(bytes.size()));
    EXPECT_EQ(decoded.dropped, std::vector<std::string>{"a line from the child"});

    draco::DecoderBuffer buffer;
    buffer.Init(bytes.data(), bytes.size());
    auto reference = draco::Decoder().DecodeMeshFromBuffer(&buffer);
    ASSERT_TRUE(reference.ok());
    const draco::Mesh& mesh = *reference.value();
    ASSERT_EQ(decoded.arrays.vertex_count(), mesh.num_points());
    ASSERT_EQ(decoded.arrays.uvs.size(), 2 * mesh.num_points());
    const draco::PointAttribute* position = mesh.GetNamedAttribute(draco::GeometryAttribute::POSITION);
    const draco::PointAttribute* uv = mesh.GetNamedAttribute(draco::GeometryAttribute::TEX_COORD);
    for (uint32_t p = 0; p < mesh.num_points(); ++p) {
        float xyz[3], st[2];
        position->GetMappedValue(draco::PointIndex(p), xyz);
        uv->GetMappedValue(draco::PointIndex(p), st);
        for (int k = 0; k < 3; ++k) ASSERT_EQ(decoded.arrays.positions[3 * p + k], double(xyz[k])) << p;
        for (int k = 0; k < 2; ++k) ASSERT_EQ(decoded.arrays.uvs[2 * p + k], double(st[k])) << p;
    }
    ASSERT_EQ(decoded.arrays.triangles.size(), 3 * size_t(mesh.num_faces()));
    for (uint32_t f = 0; f < mesh.num_faces(); ++f)
        for (int k = 0; k < 3; ++k)
            ASSERT_EQ(decoded.arrays.triangles[3 * f + k], mesh.face(draco::FaceIndex(f))[k].value()) << f;
}

// ---------------------------------------------------------------------------
// The header, checked before any process starts.

std::string header_error(const std::string& bytes) {
    try {
        io::check_draco_header(bytes, kOptions, "");
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
        EXPECT_EQ(e.file(), "test.drc");
        return e.what();
    }
    return "no error";
}

// Draco's varint (7 bits a byte, least significant first), written here
// independently of the checker's reader.
std::string varint(uint64_t value) {
    std::string out;
    do {
        out += char((value & 0x7f) | (value > 0x7f ? 0x80 : 0));
        value >>= 7;
    } while (value);
    return out;
}

TEST(DracoHeaderTest, WritersOutputPassesForEveryMethod) {
    const Mesh cube = testing::seamed_triangle_cube();
    MeshWriteOptions sequential;
    sequential.draco.preserve_order = true;
    MeshWriteOptions lossless;
    lossless.draco = {0, 0, 0, 0, 10, true};
    for (const MeshWriteOptions& options : {MeshWriteOptions{}, sequential, lossless})
        EXPECT_EQ(header_error(testing::write_bytes(cube, MeshFormat::Drc, options)), "no error");
}

TEST(DracoHeaderTest, FieldsOutOfRangeAreNamed) {
    const std::string good = good_drc();
    // 2.2, mesh, edgebreaker, no flags, standard traversal
    ASSERT_EQ(good.substr(0, 12), std::string("DRACO\x02\x02\x01\x01\x00\x00\x00", 12));
    auto with = [&](size_t at, std::string bytes) { return good.substr(0, at) + bytes + good.substr(at + bytes.size()); };
    EXPECT_EQ(header_error("DRAC"), "Draco: not Draco data (no \"DRACO\" magic)");
    EXPECT_EQ(header_error(good.substr(0, 6)), "Draco: the data ends inside its header (minor version)");
    EXPECT_EQ(header_error(with(5, "\x03")),
              "Draco: bitstream version 3.2 is not one this decoder reads (1.0 to 2.2)");
    EXPECT_EQ(header_error(with(6, "\x03")),
              "Draco: bitstream version 2.3 is not one this decoder reads (1.0 to 2.2)");
    EXPECT_EQ(header_error(with(7, std::string(1, '\0'))), "Draco: the data is a point cloud, not a triangle mesh");
    EXPECT_EQ(header_error(with(7, "\x07")), "Draco: unknown encoder type 7");
    EXPECT_EQ(header_error(with(8, "\x05")), "Draco: unknown mesh encoding method 5");
    EXPECT_EQ(header_error(with(9, "\x01")), "Draco: unknown header flags 0x0001");
    EXPECT_EQ(header_error(with(11, "\x09")), "Draco: unknown edgebreaker traversal 9");
}

// Edgebreaker counts (bitstream 2.2): the symbols are the faces' (at most
// one a face), the standard traversal's take a bit each at least.
TEST(DracoHeaderTest, EdgebreakerCountsMustFitTheData) {
    const std::string head = std::string("DRACO\x02\x02\x01\x01\x00\x00", 11) + std::string(1, '\0');  // standard
    const std::string body(100, '\0');
    auto counts = [&](uint64_t faces, uint64_t symbols, uint64_t splits) {
        return head + varint(8) + varint(faces) + std::string(1, '\x02') + varint(symbols) + varint(splits) + body;
    };
    EXPECT_EQ(header_error(counts(12, 12, 0)), "no error");
    EXPECT_EQ(header_error(counts(12, 13, 0)), "Draco: symbol count 13 cannot fit: there are 12 faces");
    EXPECT_EQ(header_error(counts(12, 4, 5)), "Draco: split symbol count 5 cannot fit: there are 4 symbols");
    EXPECT_EQ(header_error(counts(uint64_t(1) << 31, uint64_t(1) << 31, 0)),
              "Draco: symbol count 2147483648 cannot fit: each takes at least a bit, 100 bytes are left");
}

TEST(DracoHeaderTest, UncompressedSequentialIndicesMustFitTheData) {
    const std::string head("DRACO\x02\x02\x01\x00\x00\x00", 11);  // sequential
    const std::string raw = std::string(1, '\x01');
    EXPECT_EQ(header_error(head + varint(10) + varint(8) + raw + std::string(30, '\0')), "no error");
    EXPECT_EQ(header_error(head + varint(11) + varint(8) + raw + std::string(30, '\0')),
              "Draco: face count 11 cannot fit: uncompressed indices take at least 3 bytes a face, 30 are left");
    EXPECT_EQ(header_error(head + varint(10) + varint(8) + "\x02"), "Draco: unknown sequential index coding 2");
}

// Every damaged header is refused by read_mesh as the header check words it.
TEST(DracoHeaderTest, ReadMeshRefusesBeforeDecoding) {
    std::string bad = good_drc();
    bad[8] = 5;
    testing::expect_read_error(bad, MeshFormat::Drc, "Draco: unknown mesh encoding method 5");
}

}  // namespace
}  // namespace meshtex
