// Format names, extension lookup, content sniffing and the write dispatch's
// capability handling (dropping and triangulating with warnings).
#include <meshtex/io.h>

#include <gtest/gtest.h>

#include <cstring>

using namespace meshtex;

TEST(MeshFormat, NamesAndExtensions) {
    EXPECT_EQ(mesh_format_from_name("OBJ"), MeshFormat::Obj);
    EXPECT_EQ(mesh_format_from_name("stla"), MeshFormat::Stl);
    EXPECT_EQ(mesh_format_from_name("xyz"), std::nullopt);
    EXPECT_EQ(mesh_format_from_path("dir.v2/model.GLB"), MeshFormat::Glb);
    EXPECT_EQ(mesh_format_from_path("dir.obj/model"), std::nullopt);
    EXPECT_EQ(mesh_format_from_path(".obj"), std::nullopt);
    for (const MeshFormatInfo& f : mesh_formats()) EXPECT_EQ(mesh_format_from_name(mesh_format_name(f.format)), f.format);
}

TEST(MeshFormat, SniffsContent) {
    EXPECT_EQ(sniff_mesh_format("ply\nformat ascii 1.0\n"), MeshFormat::Ply);
    EXPECT_EQ(sniff_mesh_format("# comment\nOFF\n3 1 0\n"), MeshFormat::Off);
    EXPECT_EQ(sniff_mesh_format("OFFICE party"), std::nullopt);
    EXPECT_EQ(sniff_mesh_format("# exported\nv 1 2 3\n"), MeshFormat::Obj);
    EXPECT_EQ(sniff_mesh_format("solid x\n facet normal 0 0 1\n"), MeshFormat::Stl);
    EXPECT_EQ(sniff_mesh_format("DRACO\x02\x02"), MeshFormat::Drc);
    EXPECT_EQ(sniff_mesh_format(std::string_view("glTF\x02\0\0\0", 8)), MeshFormat::Glb);
    EXPECT_EQ(sniff_mesh_format(" {\"asset\": {\"version\": \"2.0\"}}"), MeshFormat::Gltf);
    EXPECT_EQ(sniff_mesh_format("hello world"), std::nullopt);
    // A binary STL whose header starts with "solid" is still binary: the
    // size matches 84 + 50 n.
    std::string stl(84 + 50, '\0');
    std::memcpy(stl.data(), "solid but binary", 16);
    stl[80] = 1;
    EXPECT_EQ(sniff_mesh_format(stl), MeshFormat::Stl);
}

TEST(MeshFormat, DetectPrefersDeclaredThenContentThenName) {
    EXPECT_EQ(detect_mesh_format("ply\n", "x.obj", MeshFormat::Off), MeshFormat::Off);
    EXPECT_EQ(detect_mesh_format("ply\n", "x.obj", std::nullopt), MeshFormat::Ply);
    EXPECT_EQ(detect_mesh_format("????", "x.obj", std::nullopt), MeshFormat::Obj);
    try {
        detect_mesh_format("????", "x.unknown", std::nullopt);
        FAIL() << "no format detected, yet no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::Unsupported);
        EXPECT_EQ(e.file(), "x.unknown");
    }
}

TEST(MeshFormat, WriteDropsWhatTheFormatCannotHoldWithWarnings) {
    Mesh quad;
    quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    quad.add_face({0, 1, 2, 3});
    quad.uv.values = {0, 0, 1, 0, 1, 1, 0, 1};
    quad.uv.indices = {0, 1, 2, 3};
    quad.creases.push_back({0, 1, 2.0});
    Diagnostics diag;
    std::string off = write_mesh(quad, MeshFormat::Off, {}, diag);
    ASSERT_EQ(diag.warnings.size(), 2u);
    EXPECT_EQ(diag.warnings[0], "off cannot hold UVs: dropped");
    EXPECT_EQ(diag.warnings[1], "off cannot hold creases or corners: 1 dropped");
    Diagnostics read_diag;
    Mesh back = read_mesh(off, MeshFormat::Off, {"x.off", {}}, read_diag);
    EXPECT_EQ(back.face_count(), 1u);
    EXPECT_FALSE(back.uv.present());
}

TEST(MeshFormat, ReadRejectsEmptyInput) {
    Diagnostics diag;
    try {
        read_mesh("", MeshFormat::Obj, {"empty.obj", {}}, diag);
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.status(), ExitStatus::InvalidInput);
        EXPECT_STREQ(e.what(), "file is empty");
    }
}

// One check before any float32 writer: a value beyond float's range is
// Unsupported (the format cannot hold it), naming the vertex or value; the
// float64 formats write it.
TEST(MeshFormat, Float32FormatsRefuseValuesBeyondFloat) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1e300, 0}};
    mesh.add_face({0, 1, 2});
    for (const MeshFormatInfo& f : mesh_formats()) {
        Diagnostics diag;
        if (f.holds.float64) {
            EXPECT_NO_THROW(write_mesh(mesh, f.format, {}, diag)) << f.name;
            continue;
        }
        try {
            write_mesh(mesh, f.format, {}, diag);
            ADD_FAILURE() << f.name << " wrote 1e300";
        } catch (const Error& e) {
            EXPECT_EQ(e.status(), ExitStatus::Unsupported) << f.name;
            EXPECT_NE(std::string(e.what()).find("vertex 2's y = 1e+300"), std::string::npos) << e.what();
        }
    }
    // The largest float is held; a UV beyond it is named as a UV value.
    mesh.positions[2].y = 3.4e38;
    mesh.uv = {2, {0, 0, 1, 0, 0, -1e39}, {0, 1, 2}};
    Diagnostics diag;
    try {
        write_mesh(mesh, MeshFormat::Glb, {}, diag);
        ADD_FAILURE() << "wrote a UV of -1e39";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("UV value 2's component 1 = -1e+39"), std::string::npos) << e.what();
    }
}
