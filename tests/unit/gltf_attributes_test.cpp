// SPDX-License-Identifier: Apache-2.0
// glTF vertex colours (COLOR_0) and the second uv set (TEXCOORD_1): carried by the mesh shape,
// interpolated at hits; colours multiplied into the pbr material's base colour and coverage,
// textures with texCoord 1 looked up with the second set. Rendered by Whitted with a setup whose
// pixel is exactly the base colour at the point seen: ior 1 (f0 = 0: no reflection, no
// highlight), diffuse 1, ambient 0, one white directional light straight onto the triangle.
#include "gltf_writer.h"
#include "temp_dir.h"
#include "test_support.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using glint::Colour;
using glint::test::GltfWriter;

// A white pbr material with ior 1, `alphaMode` and `pbr`'s extra entries.
nlohmann::json whiteMaterial(const std::string& alphaMode,
                             const nlohmann::json& pbr = nlohmann::json::object()) {
    nlohmann::json factors = {
        {"baseColorFactor", {1, 1, 1, 1}}, {"metallicFactor", 0}, {"roughnessFactor", 1}};
    factors.update(pbr);
    return {{"pbrMetallicRoughness", factors},
            {"alphaMode", alphaMode},
            {"extensions", {{"KHR_materials_ior", {{"ior", 1}}}}}};
}

// The triangle (0,0,0), (1,0,0), (0,1,0) with `attributes` beside POSITION and `material`.
GltfWriter triangle(const nlohmann::json& attributes, const nlohmann::json& material,
                    GltfWriter w = {}) {
    int p = w.positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    int i = w.indices({0, 1, 2});
    w.json["materials"] = nlohmann::json::array({material});
    w.json["extensionsUsed"] = {"KHR_materials_ior"};
    nlohmann::json all = attributes;
    all["POSITION"] = p;
    w.node({{"mesh", w.mesh(p, i, {{"attributes", all}, {"material", 0}})}});
    w.scene({0});
    return w;
}

// The triangle with COLOR_0 accessor `colour` and `alphaMode`.
GltfWriter colouredTriangle(int colourAccessorOf(GltfWriter&), const std::string& alphaMode) {
    GltfWriter w;
    int c = colourAccessorOf(w);
    return triangle({{"COLOR_0", c}}, whiteMaterial(alphaMode), std::move(w));
}

// Vertex 0 red, 1 green, 2 blue.
int floatRgb(GltfWriter& w) {
    return w.data(std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1}, GltfWriter::kFloat, "VEC3", 3);
}
int byteRgb(GltfWriter& w) {
    return w.data(std::vector<uint8_t>{255, 0, 0, 0, 255, 0, 0, 0, 255}, GltfWriter::kUnsignedByte,
                  "VEC3", 3, true);
}
// As byteRgb, with alpha 1, 1 and 0.
int byteRgba(GltfWriter& w) {
    return w.data(std::vector<uint8_t>{255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 0},
                  GltfWriter::kUnsignedByte, "VEC4", 4, true);
}
// A non-normalised byte accessor, which COLOR_0 may not be.
int rawBytes(GltfWriter& w) {
    return w.data(std::vector<uint8_t>{255, 0, 0, 0, 255, 0, 0, 0, 255}, GltfWriter::kUnsignedByte,
                  "VEC3", 3, false);
}

// The orthographic pixel's width: the colour is linear over the triangle with gradient at most
// sqrt(2) per unit, so anywhere in the pixel it is within kPixel of its value at the centre.
constexpr float kPixel = 1e-4f;

class GltfAttributes : public ::testing::Test {
  protected:
    // The one pixel seen straight down at (x, y) on the triangle.
    Colour at(GltfWriter w, float x, float y) {
        w.writeGltf(dir_ + "/tri.gltf");
        char camera[256];
        std::snprintf(camera, sizeof camera,
                      R"("camera": {"type": "orthographic", "position": [%.9g, %.9g, 5],
                         "look_at": [%.9g, %.9g, 0], "height": %.9g},)",
                      double(x), double(y), double(x), double(y), double(kPixel));
        glint::SceneDescription scene = glint::test::loadScene(
            std::string(R"({"render": {"resolution": [1, 1], "threads": 1},
              "integrator": {"type": "whitted"},
              "lights": [{"type": "directional", "direction": [0, 0, -1]}],)") +
                camera + R"("shapes": [{"type": "gltf", "file": "tri.gltf"}]})",
            dir_);
        return glint::test::pixel(glint::test::render(scene).image, 0, 0);
    }

    glint::test::TempDirWithOwnCache temp_;
    std::string dir_ = temp_.path();
};

void expectNear(const Colour& got, const Colour& expected, const std::string& what) {
    EXPECT_NEAR(got.r, expected.r, kPixel) << what;
    EXPECT_NEAR(got.g, expected.g, kPixel) << what;
    EXPECT_NEAR(got.b, expected.b, kPixel) << what;
}

TEST_F(GltfAttributes, FloatAndNormalisedByteColoursMixBarycentrically) {
    for (auto accessor : {floatRgb, byteRgb, byteRgba}) {
        // At (x, y) the barycentrics are (1 - x - y, x, y): the colour itself.
        expectNear(at(colouredTriangle(accessor, "OPAQUE"), 1.f / 3, 1.f / 3), Colour(1.f / 3),
                   "centroid");
        expectNear(at(colouredTriangle(accessor, "OPAQUE"), 0.01f, 0.02f),
                   Colour(0.97f, 0.01f, 0.02f), "beside the red vertex");
        expectNear(at(colouredTriangle(accessor, "OPAQUE"), 0.25f, 0.7f),
                   Colour(0.05f, 0.25f, 0.7f), "beside the blue vertex");
    }
}

TEST_F(GltfAttributes, Vec4AlphaMultipliesCoverage) {
    // Alpha is 1 - y over the triangle: MASK at 0.5 keeps y < 0.5 and cuts away the rest,
    // showing the black background.
    expectNear(at(colouredTriangle(byteRgba, "MASK"), 0.2f, 0.3f), Colour(0.5f, 0.2f, 0.3f),
               "alpha 0.7");
    expectNear(at(colouredTriangle(byteRgba, "MASK"), 0.2f, 0.6f), Colour(0), "alpha 0.4");
}

TEST_F(GltfAttributes, NonNormalisedIntegersAreAnErrorAtTheAttribute) {
    std::string e = glint::test::errorOf([&] { at(colouredTriangle(rawBytes, "OPAQUE"), 0, 0); });
    EXPECT_NE(e.find("/meshes/0/primitives/0/attributes/COLOR_0"), std::string::npos) << e;
    EXPECT_NE(e.find("outside 0..1"), std::string::npos) << e;
}

// A 2x1 sRGB PNG beside the model: the left texel red, the right one blue (0 and 255 decode
// exactly to 0 and 1).
void writeRedBluePng(const std::string& path) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(2, 1, 3, OIIO::TypeDesc::UINT8);
    const unsigned char px[6] = {255, 0, 0, 0, 0, 255};
    ASSERT_TRUE(out->open(path, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px));
    out->close();
}

// The triangle with TEXCOORD_0 at the red texel everywhere and TEXCOORD_1 = (x, y), so the
// image splits at x = 0.5; its base colour texture (NEAREST) names `textureInfo`.
GltfWriter texturedTriangle(const nlohmann::json& textureInfo, bool withSecondSet = true) {
    GltfWriter w;
    int uv0 = w.data(std::vector<float>{0.25f, 0.5f, 0.25f, 0.5f, 0.25f, 0.5f}, GltfWriter::kFloat,
                     "VEC2", 2);
    int uv1 = w.data(std::vector<float>{0, 0, 1, 0, 0, 1}, GltfWriter::kFloat, "VEC2", 2);
    w.json["images"] = {{{"uri", "redblue.png"}}};
    w.json["samplers"] = {{{"magFilter", 9728}, {"minFilter", 9728}}};
    w.json["textures"] = {{{"source", 0}, {"sampler", 0}}};
    nlohmann::json attributes = {{"TEXCOORD_0", uv0}};
    if (withSecondSet) attributes["TEXCOORD_1"] = uv1;
    return triangle(attributes, whiteMaterial("OPAQUE", {{"baseColorTexture", textureInfo}}),
                    std::move(w));
}

TEST_F(GltfAttributes, TexCoord1TexturesAreLookedUpWithTheSecondSet) {
    writeRedBluePng(dir_ + "/redblue.png");
    const Colour red(1, 0, 0), blue(0, 0, 1);
    nlohmann::json second = {{"index", 0}, {"texCoord", 1}};
    expectNear(at(texturedTriangle(second), 0.25f, 0.1f), red, "second set, left half");
    expectNear(at(texturedTriangle(second), 0.75f, 0.1f), blue, "second set, right half");
    // KHR_texture_transform's texCoord overrides the textureInfo's.
    nlohmann::json overridden = {{"index", 0},
                                 {"extensions", {{"KHR_texture_transform", {{"texCoord", 1}}}}}};
    GltfWriter w = texturedTriangle(overridden);
    w.json["extensionsUsed"].push_back("KHR_texture_transform");
    expectNear(at(w, 0.75f, 0.1f), blue, "KHR_texture_transform texCoord 1");
    // The first set sees red everywhere.
    expectNear(at(texturedTriangle({{"index", 0}}), 0.75f, 0.1f), red, "first set");
}

TEST_F(GltfAttributes, UnreadSetsAreErrorsAtTheirPointers) {
    writeRedBluePng(dir_ + "/redblue.png");
    std::string e = glint::test::errorOf([&] {
        at(texturedTriangle({{"index", 0}, {"texCoord", 2}}), 0.5f, 0.1f);
    });
    EXPECT_NE(e.find("/materials/0/pbrMetallicRoughness/baseColorTexture/texCoord"),
              std::string::npos)
        << e;
    EXPECT_NE(e.find("only TEXCOORD_0 and TEXCOORD_1"), std::string::npos) << e;
    e = glint::test::errorOf([&] {
        at(texturedTriangle({{"index", 0}, {"texCoord", 1}}, false), 0.5f, 0.1f);
    });
    EXPECT_NE(e.find("/meshes/0/primitives/0/attributes"), std::string::npos) << e;
    EXPECT_NE(e.find("no TEXCOORD_1"), std::string::npos) << e;
}

TEST(MeshShape, ColoursNeedOnePerVertex) {
    std::string e = glint::test::errorOf([] {
        glint::test::loadScene(R"({"camera": {"type": "perspective"}, "shapes": [{"type": "mesh",
            "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [0, 1, 2],
            "colours": [[1, 0, 0]]}]})");
    });
    EXPECT_NE(e.find("colours"), std::string::npos) << e;
    EXPECT_NE(e.find("one colour per vertex"), std::string::npos) << e;
}

}  // namespace
