// SPDX-License-Identifier: Apache-2.0
// Broken glTF files through the real command line: one line `FILE: error: ... at /pointer`
// naming the offending element, exit status 2, no crash, an existing output file untouched.
#include "gltf_writer.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>

namespace {

namespace fs = std::filesystem;
using glint::test::GltfWriter;

class GltfBadInput : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = glint::test::makeTempDir();
        output_ = dir_ + "/existing.png";
        glint::test::writeFile(output_, "precious bytes that must survive");
    }
    void TearDown() override { fs::remove_all(dir_); }

    glint::test::CommandResult render(const std::string& file, const std::string& extra = "") {
        return glint::test::runGlint("render " + file + " -o " + output_ + " --quiet " + extra);
    }

    // Renders `file` and checks for exactly one line, "FILE: error: ...MESSAGE...".
    void expectError(const std::string& file, const std::string& message,
                     const std::string& extra = "") {
        glint::test::CommandResult r = render(file, extra);
        EXPECT_EQ(r.status, 2) << r.output;
        std::string prefix = file + ": error: ";
        EXPECT_EQ(r.output.rfind(prefix, 0), 0u) << r.output;
        EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
        EXPECT_EQ(glint::test::readFile(output_), "precious bytes that must survive");
    }

    // The one-triangle model, broken by `edit`, must fail at `pointer` with `message`.
    void expectBroken(const std::function<void(GltfWriter&)>& edit, const std::string& message,
                      const std::string& pointer) {
        GltfWriter w = GltfWriter::triangle();
        edit(w);
        std::string file = dir_ + "/broken.gltf";
        w.writeGltf(file);
        expectError(file, message + " at " + pointer + "\n");
    }

    std::string dir_, output_;
};

TEST_F(GltfBadInput, TheUnbrokenModelRenders) {
    GltfWriter w = GltfWriter::triangle();
    w.writeGltf(dir_ + "/good.gltf");
    glint::test::CommandResult r = render(dir_ + "/good.gltf", "--resolution 4x4");
    EXPECT_EQ(r.status, 0) << r.output;
}

TEST_F(GltfBadInput, TruncatedGlb) {
    std::string bytes = GltfWriter::triangle().glb();
    std::string file = dir_ + "/cut.glb";
    glint::test::writeFile(file, bytes.substr(0, bytes.size() / 2));
    expectError(file, "truncated: the header says " + std::to_string(bytes.size()) +
                          " bytes, the file has " + std::to_string(bytes.size() / 2) + "\n");
}

TEST_F(GltfBadInput, GlbBufferLongerThanItsChunk) {
    GltfWriter w = GltfWriter::triangle();
    w.json["buffers"] = {{{"byteLength", 4096}}};
    std::string file = dir_ + "/long.glb";
    w.writeGlb(file);
    expectError(file, "the BIN chunk has 48 bytes at /buffers/0/byteLength\n");
}

TEST_F(GltfBadInput, AccessorPastItsBufferView) {
    expectBroken([](GltfWriter& w) { w.json["accessors"][0]["count"] = 4; },
                 "4 elements of 12 bytes, 12 apart from byte 0, do not fit in buffer view 0 "
                 "(36 bytes)",
                 "/accessors/0");
}

TEST_F(GltfBadInput, BufferViewPastItsBuffer) {
    expectBroken([](GltfWriter& w) { w.json["bufferViews"][1]["byteOffset"] = 40; },
                 "bytes 40 to 52 lie outside buffer 0 (48 bytes)", "/bufferViews/1");
}

TEST_F(GltfBadInput, IndexOutOfRange) {
    expectBroken(
        [](GltfWriter& w) {
            w.json["meshes"][0]["primitives"][0]["indices"] = w.indices({0, 1, 3});
        },
        "index 3 (entry 2) is out of range for 3 vertices (read by "
        "/meshes/0/primitives/0/indices)",
        "/accessors/2");
}

TEST_F(GltfBadInput, NanPosition) {
    float nan = std::numeric_limits<float>::quiet_NaN();
    expectBroken(
        [&](GltfWriter& w) {
            w.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"] =
                w.positions({0, 0, 0, 1, nan, 0, 0, 1, 0});
        },
        "element 1 (read by /meshes/0/primitives/0/attributes/POSITION) is not finite (nan)",
        "/accessors/2");
}

TEST_F(GltfBadInput, CyclicNodes) {
    expectBroken(
        [](GltfWriter& w) {
            w.node({{"children", {0, 2}}});
            w.node({{"children", {1}}});
            w.scene({1});
        },
        "node 1 is its own ancestor: the node graph has a cycle", "/nodes/2/children/0");
}

TEST_F(GltfBadInput, NodeWithTwoParents) {
    expectBroken(
        [](GltfWriter& w) {
            w.node({{"children", {0}}});
            w.node({{"children", {0}}});
            w.scene({1, 2});
        },
        "node 0 has more than one parent", "/nodes/2/children/0");
}

TEST_F(GltfBadInput, WorldTransformOverflows) {
    expectBroken(
        [](GltfWriter& w) {
            w.json["nodes"][0]["scale"] = {1e200, 1, 1};
            w.node({{"scale", {1e200, 1, 1}}, {"children", {0}}});
            w.scene({1});
        },
        "the node's world transform is not finite", "/nodes/0");
}

TEST_F(GltfBadInput, MisalignedAccessor) {
    expectBroken([](GltfWriter& w) { w.json["accessors"][0]["byteOffset"] = 2; },
                 "byteOffset 2 (byte 2 of the buffer) is not a multiple of the 4-byte component "
                 "size",
                 "/accessors/0/byteOffset");
}

TEST_F(GltfBadInput, PlacementBeyondSinglePrecision) {
    expectBroken(
        [](GltfWriter& w) {
            w.json["nodes"][0]["scale"] = {1e39, 1, 1};
        },
        "the node's world transform is out of single-precision range", "/nodes/0");
}

TEST_F(GltfBadInput, NothingToRender) {
    GltfWriter w = GltfWriter::triangle();
    w.json["meshes"][0]["primitives"][0]["mode"] = 1;  // LINES
    std::string file = dir_ + "/lines.gltf";
    w.writeGltf(file);
    glint::test::CommandResult r = render(file);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_EQ(r.output, file +
                            ": error: nothing to render: no node of the scene places a "
                            "TRIANGLES primitive (skipped: primitives of mode LINES)\n");
}

TEST_F(GltfBadInput, AccessorOfTheWrongType) {
    expectBroken([](GltfWriter& w) { w.json["accessors"][0]["type"] = "VEC2"; },
                 "is VEC2, but /meshes/0/primitives/0/attributes/POSITION needs VEC3",
                 "/accessors/0/type");
}

TEST_F(GltfBadInput, MissingMesh) {
    expectBroken([](GltfWriter& w) { w.json["nodes"][0]["mesh"] = 5; }, "mesh 5 does not exist",
                 "/nodes/0/mesh");
}

TEST_F(GltfBadInput, RequiredExtensionNotSupported) {
    expectBroken(
        [](GltfWriter& w) {
            w.json["extensionsUsed"] = {"KHR_draco_mesh_compression"};
            w.json["extensionsRequired"] = {"KHR_draco_mesh_compression"};
        },
        "the file requires extension 'KHR_draco_mesh_compression', which Glint does not support",
        "/extensionsRequired/0");
}

TEST_F(GltfBadInput, FactorOutOfRange) {
    expectBroken(
        [](GltfWriter& w) {
            w.json["materials"] = {{{"pbrMetallicRoughness", {{"metallicFactor", 2}}}}};
            w.json["meshes"][0]["primitives"][0]["material"] = 0;
        },
        "must be from 0 to 1, not 2", "/materials/0/pbrMetallicRoughness/metallicFactor");
}

TEST_F(GltfBadInput, ClearcoatFactorsOutOfRange) {
    for (const char* key : {"clearcoatFactor", "clearcoatRoughnessFactor"})
        expectBroken(
            [&](GltfWriter& w) {
                w.json["extensionsUsed"] = {"KHR_materials_clearcoat"};
                w.json["materials"] = {
                    {{"extensions", {{"KHR_materials_clearcoat", {{key, 1.5}}}}}}};
                w.json["meshes"][0]["primitives"][0]["material"] = 0;
            },
            "must be from 0 to 1, not 1.5",
            std::string("/materials/0/extensions/KHR_materials_clearcoat/") + key);
}

TEST_F(GltfBadInput, ClearcoatTextureThatDoesNotExist) {
    expectBroken(
        [](GltfWriter& w) {
            w.json["extensionsUsed"] = {"KHR_materials_clearcoat"};
            w.json["materials"] = {
                {{"extensions",
                  {{"KHR_materials_clearcoat",
                    {{"clearcoatFactor", 1}, {"clearcoatNormalTexture", {{"index", 3}}}}}}}}};
            w.json["meshes"][0]["primitives"][0]["material"] = 0;
        },
        "texture 3 does not exist",
        "/materials/0/extensions/KHR_materials_clearcoat/clearcoatNormalTexture/index");
    expectBroken(
        [](GltfWriter& w) {
            w.json["extensionsUsed"] = {"KHR_materials_clearcoat"};
            w.json["materials"] = {
                {{"extensions",
                  {{"KHR_materials_clearcoat", {{"clearcoatTexture", {{"index", -1}}}}}}}}};
            w.json["meshes"][0]["primitives"][0]["material"] = 0;
        },
        "must be a non-negative integer",
        "/materials/0/extensions/KHR_materials_clearcoat/clearcoatTexture/index");
}

// A URI may not leave the model's folder unless the command line allows it.
TEST_F(GltfBadInput, UriOutsideTheModelsFolder) {
    fs::create_directory(dir_ + "/model");
    GltfWriter w = GltfWriter::triangle();
    w.writeGltf(dir_ + "/outside.gltf");  // writes outside.gltf.bin into dir_
    w.json["buffers"] = {{{"byteLength", w.bin.size()}, {"uri", "../outside.gltf.bin"}}};
    std::string file = dir_ + "/model/climbs.gltf";
    w.writeGltf(file);
    expectError(file,
                "URI '../outside.gltf.bin' names a file outside the model's folder "
                "(--allow-external-files reads it) at /buffers/0/uri\n");
    glint::test::CommandResult r = render(file, "--allow-external-files --resolution 4x4");
    EXPECT_EQ(r.status, 0) << r.output;
    glint::test::writeFile(output_, "precious bytes that must survive");

    w.json["buffers"][0]["uri"] = dir_ + "/outside.gltf.bin";
    w.writeGltf(file);
    expectError(file,
                "names a file outside the model's folder (--allow-external-files reads it) "
                "at /buffers/0/uri\n");
    w.json["buffers"][0]["uri"] = "https://example.com/outside.bin";
    w.writeGltf(file);
    expectError(file,
                "URI 'https://example.com/outside.bin' is not a relative file name or a "
                "data: URI at /buffers/0/uri\n");
}

TEST_F(GltfBadInput, InvalidJson) {
    std::string file = dir_ + "/syntax.gltf";
    glint::test::writeFile(file, R"({"asset": {"version": "2.0"}, )");
    expectError(file, "invalid JSON: ");
}

// What tinygltf itself refuses (an accessor without its required count) is its message, one line
// naming the file.
TEST_F(GltfBadInput, TinygltfErrorsNameTheFile) {
    GltfWriter w = GltfWriter::triangle();
    w.json["accessors"][0].erase("count");
    std::string file = dir_ + "/nocount.gltf";
    w.writeGltf(file);
    expectError(file, "error: 'count' property is missing in Accessor.\n");
}

}  // namespace
