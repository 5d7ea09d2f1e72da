// The glTF rules on hand-built GLBs: accessor bounds against the data (in
// float32, strided, integer), references that name nothing, texture bindings
// to UV sets the primitive lacks, reported at JSON pointers into the file
// whether the mesh reader accepts the file or not; and never a crash on a
// document of the wrong shape or a truncated file. The e2e script
// check_gltf.sh compares the same codes and pointers with the Khronos
// glTF-Validator itself.
#include <meshtex/check.h>

#include "fixtures/gltf_builder.h"

#include <gtest/gtest.h>

#include <set>

using namespace meshtex;
using namespace meshtex::testing::component_types;
using nlohmann::json;

namespace {

using Found = std::set<std::pair<std::string, std::string>>;   // (code, pointer)

// A triangle with positions (0,0,0) (1,0,0) (0,2,0), UVs and indices, its
// POSITION bounds exact.
meshtex::testing::GltfBuilder triangle() {
    meshtex::testing::GltfBuilder b;
    const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 0, 2, 0};
    const std::vector<float> uvs = {0, 0, 1, 0, 0, 1};
    const std::vector<uint16_t> indices = {0, 1, 2};
    b.primitive()["attributes"]["POSITION"] = b.add_accessor(b.add_plain_view(positions), kFloat, 3, "VEC3");
    b.root["accessors"][0]["min"] = {0, 0, 0};
    b.root["accessors"][0]["max"] = {1, 2, 0};
    b.primitive()["attributes"]["TEXCOORD_0"] = b.add_accessor(b.add_plain_view(uvs), kFloat, 3, "VEC2");
    b.primitive()["indices"] = b.add_accessor(b.add_plain_view(indices), kUnsignedShort, 3, "SCALAR");
    return b;
}

check::FileReport check_glb(const std::string& bytes, const check::Settings& settings = {}) {
    return check::check_mesh_file(bytes, "test.glb", settings);
}

// The glTF rules' findings of a report.
Found gltf_findings(const check::FileReport& report) {
    Found out;
    for (const check::Finding& f : report.findings)
        if (check::find_rule(f.code)->subject == check::Subject::Gltf) out.insert({f.code, f.pointer});
    return out;
}

std::string message_of(const check::FileReport& report, const std::string& code) {
    for (const check::Finding& f : report.findings)
        if (f.code == code) return f.message;
    return "";
}

}  // namespace

TEST(CheckGltfRules, ExactBoundsGiveNoFinding) {
    const check::FileReport r = check_glb(triangle().glb());
    EXPECT_TRUE(r.gltf);
    EXPECT_EQ(r.unreadable_status, 0);
    EXPECT_EQ(gltf_findings(r), Found{});
}

TEST(CheckGltfRules, ObjMeshesRunNoGltfRule) {
    const check::FileReport r = check::check_mesh_file("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "t.obj", {});
    EXPECT_FALSE(r.gltf);
    for (const check::Rule* rule : check::active_rules("mesh", {}))
        EXPECT_NE(rule->subject, check::Subject::Gltf) << rule->code;
}

TEST(CheckGltfRules, MaxBelowTheDataIsAMismatchAndElementsOutOfBound) {
    meshtex::testing::GltfBuilder b = triangle();
    b.root["accessors"][0]["max"] = {1, 1.5, 0};
    const check::FileReport r = check_glb(b.glb());
    EXPECT_EQ(gltf_findings(r), (Found{{"ACCESSOR_MAX_MISMATCH", "/accessors/0/max/1"},
                                       {"ACCESSOR_ELEMENT_OUT_OF_MAX_BOUND", "/accessors/0/max/1"}}));
    EXPECT_EQ(message_of(r, "ACCESSOR_MAX_MISMATCH"), "declared maximum 1.5 of component 1 is not the actual maximum 2");
    EXPECT_EQ(message_of(r, "ACCESSOR_ELEMENT_OUT_OF_MAX_BOUND"),
              "1 element(s) are above the declared maximum 1.5 of component 1");
}

TEST(CheckGltfRules, MinBelowTheDataIsAMismatchOnly) {
    meshtex::testing::GltfBuilder b = triangle();
    b.root["accessors"][0]["min"] = {-1, 0, 0};
    EXPECT_EQ(gltf_findings(check_glb(b.glb())), (Found{{"ACCESSOR_MIN_MISMATCH", "/accessors/0/min/0"}}));
}

TEST(CheckGltfRules, FloatBoundsCompareInFloat32) {
    meshtex::testing::GltfBuilder b;
    const std::vector<float> positions = {0.1f, 0, 0, 1, 0, 0, 0, 0.3f, 0};
    b.primitive()["attributes"]["POSITION"] = b.add_accessor(b.add_plain_view(positions), kFloat, 3, "VEC3");
    b.root["accessors"][0]["min"] = {0, 0, 0};
    b.root["accessors"][0]["max"] = {1, 0.3, 0};   // 0.3 rounds to 0.3f
    EXPECT_EQ(gltf_findings(check_glb(b.glb())), Found{});
    b.root["accessors"][0]["max"] = {1, 0.3000001, 0};   // another float32
    EXPECT_EQ(gltf_findings(check_glb(b.glb())), (Found{{"ACCESSOR_MAX_MISMATCH", "/accessors/0/max/1"}}));
}

TEST(CheckGltfRules, StridedAndIntegerAccessorsReadTheirOwnComponents) {
    meshtex::testing::GltfBuilder b;
    // POSITION and a second VEC3 interleaved; the bounds must see positions only.
    const std::vector<float> interleaved = {0, 0, 0, 9, 9, 9, 4, 0, 0, -9, -9, -9, 0, 4, 0, 9, 9, 9};
    const size_t view = b.add_plain_view(interleaved, 24);
    b.primitive()["attributes"]["POSITION"] = b.add_accessor(view, kFloat, 3, "VEC3");
    b.root["accessors"][0]["min"] = {0, 0, 0};
    b.root["accessors"][0]["max"] = {4, 4, 0};
    const std::vector<uint8_t> indices = {2, 0, 1, 0};
    b.primitive()["indices"] = b.add_accessor(b.add_plain_view(indices), kUnsignedByte, 3, "SCALAR");
    b.root["accessors"][1]["min"] = {0};
    b.root["accessors"][1]["max"] = {1};
    EXPECT_EQ(gltf_findings(check_glb(b.glb())), (Found{{"ACCESSOR_MAX_MISMATCH", "/accessors/1/max/0"},
                                                        {"ACCESSOR_ELEMENT_OUT_OF_MAX_BOUND", "/accessors/1/max/0"}}));
}

TEST(CheckGltfRules, AMissingMaterialIsReportedBesideTheReadError) {
    meshtex::testing::GltfBuilder b = triangle();
    b.primitive()["material"] = 2;
    b.root["accessors"][0]["max"] = {1, 1, 0};
    const check::FileReport r = check_glb(b.glb());
    EXPECT_EQ(r.unreadable_status, int(ExitStatus::InvalidInput));
    ASSERT_FALSE(r.findings.empty());
    EXPECT_EQ(r.findings[0].code, "MESH_UNREADABLE");
    EXPECT_EQ(gltf_findings(r), (Found{{"UNRESOLVED_REFERENCE", "/meshes/0/primitives/0/material"},
                                       {"ACCESSOR_MAX_MISMATCH", "/accessors/0/max/1"},
                                       {"ACCESSOR_ELEMENT_OUT_OF_MAX_BOUND", "/accessors/0/max/1"}}));
    EXPECT_EQ(message_of(r, "UNRESOLVED_REFERENCE"), "unresolved reference: /materials/2 does not exist");
    // JUnit lists the glTF rules of the refused file, failing where they found errors.
    const std::string junit = check::junit_report({r}, {});
    EXPECT_NE(junit.find("name=\"UNRESOLVED_REFERENCE\">\n      <failure"), std::string::npos) << junit;
    EXPECT_NE(junit.find("name=\"IMAGE_UNEXPECTED_EOS\">"), std::string::npos);
    EXPECT_EQ(junit.find("name=\"UV_OVERLAP\""), std::string::npos);
}

TEST(CheckGltfRules, TexturesOnAMissingUvSetAndUnresolvedTextures) {
    meshtex::testing::GltfBuilder b = triangle();
    b.primitive()["material"] = 0;
    b.root["materials"] = {{{"normalTexture", {{"index", 0}, {"texCoord", 1}}},
                            {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
    b.root["textures"] = {{{"source", 0}, {"sampler", 3}}};
    b.root["images"] = {{{"uri", "a.png"}}};
    b.root["samplers"] = json::array();
    const check::FileReport r = check_glb(b.glb());
    EXPECT_EQ(gltf_findings(r), (Found{{"MESH_PRIMITIVE_TOO_FEW_TEXCOORDS", "/meshes/0/primitives/0/material"},
                                       {"UNRESOLVED_REFERENCE", "/textures/0/sampler"}}));
    EXPECT_EQ(message_of(r, "MESH_PRIMITIVE_TOO_FEW_TEXCOORDS"),
              "texture binding /materials/0/normalTexture needs TEXCOORD_1, which the primitive does not have");
}

TEST(CheckGltfRules, IgnoredRulesAreNotReported) {
    meshtex::testing::GltfBuilder b = triangle();
    b.root["accessors"][0]["max"] = {1, 1, 0};
    check::Settings s;
    s.ignore = {"ACCESSOR_ELEMENT_OUT_OF_MAX_BOUND"};
    EXPECT_EQ(gltf_findings(check_glb(b.glb(), s)), (Found{{"ACCESSOR_MAX_MISMATCH", "/accessors/0/max/1"}}));
}

// Every value of the document replaced, one at a time, by values of every
// other JSON type: the rules must neither throw nor crash.
static void replace_each(json& node, const std::function<void()>& check) {
    static const json kOthers[] = {nullptr, "x", -1, 1.5, 1e300, json::array(), json::object(), true, 4000000000u};
    auto each_child = [&](json& child) {
        const json saved = child;
        for (const json& other : kOthers) {
            child = other;
            check();
        }
        child = saved;
        replace_each(child, check);
    };
    if (node.is_object())
        for (auto& [key, child] : node.items()) each_child(child);
    else if (node.is_array())
        for (json& child : node) each_child(child);
}

TEST(CheckGltfRules, DocumentsOfTheWrongShapeNeverThrow) {
    meshtex::testing::GltfBuilder b = triangle();
    b.primitive()["material"] = 0;
    b.root["materials"] = {{{"normalTexture", {{"index", 0}, {"texCoord", 1}}}}};
    b.root["textures"] = {{{"source", 0}, {"sampler", 0}}};
    b.root["images"] = {{{"bufferView", 0}, {"mimeType", "image/png"}}};
    b.root["samplers"] = {json::object()};
    size_t runs = 0;
    json& root = b.root;
    replace_each(root, [&] {
        EXPECT_NO_THROW(check_glb(b.glb()));
        ++runs;
    });
    EXPECT_GT(runs, 300u);
}

TEST(CheckGltfRules, TruncatedAndGarbageFilesAreUnreadableOnly) {
    const std::string glb = triangle().glb();
    for (size_t n = 0; n < glb.size(); n += 7) {
        const check::FileReport r = check_glb(glb.substr(0, n));
        EXPECT_EQ(r.unreadable_status, int(ExitStatus::InvalidInput)) << n;
    }
    std::string garbage = glb;
    for (size_t i = 20; i < garbage.size(); i += 3) garbage[i] = char(i * 37);
    EXPECT_NE(check_glb(garbage).unreadable_status, 0);
    const std::string text = triangle().root.dump();
    for (size_t n = 0; n < text.size(); n += 11)
        EXPECT_NO_THROW(check::check_mesh_file(text.substr(0, n), "t.gltf", {})) << n;
}
