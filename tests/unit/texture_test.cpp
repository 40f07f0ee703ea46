// SPDX-License-Identifier: Apache-2.0
// Textures: footprints from ray cones, the filtered checkerboard, image textures through
// OpenImageIO's TextureSystem (colour spaces, wrap modes, KHR_texture_transform), and the
// footprint's effect on a rendered image.
#include "temp_dir.h"
#include "test_support.h"

#include <glint/glint.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

namespace {

using glint::Colour;
using glint::Rgba;
using glint::TextureQuery;
using glint::Vec2f;
using glint::Vec3f;

std::shared_ptr<glint::Texture> texture(const std::string& type, const std::string& params) {
    auto obj = glint::test::createObject(glint::Kind::Texture, type, params);
    auto t = std::dynamic_pointer_cast<glint::Texture>(obj);
    EXPECT_TRUE(t) << type;
    return t;
}

Rgba at(const glint::Texture& t, float u, float v, Vec2f dx = {}, Vec2f dy = {}) {
    TextureQuery q;
    q.uv = {u, v};
    q.duvdx = dx;
    q.duvdy = dy;
    return t.eval(q);
}

// ---- Footprints -----------------------------------------------------------------------------

TEST(Footprint, HeadOnProjectsThePixelOntoTheTangents) {
    // A plane z = 0 with u along x (2 units per u) and v along y (3 per v), seen straight on by
    // a cone 0.1 wide: the footprint is 0.1 x 0.1, so 0.05 of u and 0.1/3 of v.
    Vec2f dx, dy;
    glint::footprintDerivatives({0, 0, -1}, {0, 0, 1}, {2, 0, 0}, {0, 3, 0}, 0.1f, &dx, &dy);
    EXPECT_FLOAT_EQ(dx.x, 0.05f);
    EXPECT_NEAR(dx.y, 0, 1e-7);
    EXPECT_NEAR(dy.x, 0, 1e-7);
    EXPECT_FLOAT_EQ(std::abs(dy.y), 0.1f / 3);
}

TEST(Footprint, ObliqueIncidenceStretchesAlongTheRay) {
    // At 60 degrees from the normal the footprint is 1 / cos 60 = 2 times longer along the
    // projection of the ray, here the u axis; across it (v) it keeps the cone's width.
    float s = std::sqrt(3.f) / 2;
    Vec2f dx, dy;
    glint::footprintDerivatives({s, 0, -0.5f}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, 0.1f, &dx, &dy);
    float along = std::abs(dx.x) + std::abs(dy.x), across = std::abs(dx.y) + std::abs(dy.y);
    EXPECT_NEAR(along, 0.2f, 1e-6);
    EXPECT_NEAR(across, 0.1f, 1e-6);
}

TEST(Footprint, GrazingRaysStayFinite) {
    Vec2f dx, dy;
    glint::footprintDerivatives({1, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, 0.1f, &dx, &dy);
    float along = std::abs(dx.x) + std::abs(dy.x);
    EXPECT_TRUE(std::isfinite(along));
    EXPECT_NEAR(along, 0.1f * glint::kMaxFootprintAnisotropy, 1e-5);
}

TEST(Footprint, DegenerateTangentsGiveAPointLookup) {
    Vec2f dx{1, 1}, dy{1, 1};
    glint::footprintDerivatives({0, 0, -1}, {0, 0, 1}, {0, 0, 0}, {0, 1, 0}, 0.1f, &dx, &dy);
    EXPECT_EQ(dx.x, 0);
    EXPECT_EQ(dx.y, 0);
    EXPECT_EQ(dy.x, 0);
    EXPECT_EQ(dy.y, 0);
}

// ---- Checkerboard ---------------------------------------------------------------------------

TEST(Checker, PointLookupsAlternate) {
    auto t = texture("checker", R"({"scale": 4, "colour_a": [1, 1, 1], "colour_b": [0, 0, 0]})");
    EXPECT_FLOAT_EQ(at(*t, 0.1f, 0.1f).rgb.r, 1);
    EXPECT_FLOAT_EQ(at(*t, 0.3f, 0.1f).rgb.r, 0);
    EXPECT_FLOAT_EQ(at(*t, 0.3f, 0.3f).rgb.r, 1);
    EXPECT_FLOAT_EQ(at(*t, -0.1f, 0.1f).rgb.r, 0);  // negative coordinates keep the parity
}

TEST(Checker, FilteringAveragesTheSquaresTheFootprintCovers) {
    auto t = texture("checker", R"({"scale": 4, "colour_a": [1, 1, 1], "colour_b": [0, 0, 0]})");
    // A footprint of many squares each way: the board's mean.
    EXPECT_NEAR(at(*t, 0.4f, 0.4f, {3, 0}, {0, 3}).rgb.r, 0.5, 0.02);
    // Half a square wide, centred on the edge between an a and a b square (s = 1 there): half
    // of each.
    EXPECT_NEAR(at(*t, 0.25f, 0.1f, {0.0625f, 0}, {0, 0.01f}).rgb.r, 0.5, 1e-5);
    // A quarter of it reaching over the edge: three quarters a.
    EXPECT_NEAR(at(*t, 0.25f - 0.03125f, 0.1f, {0.0625f, 0}, {0, 0.01f}).rgb.r, 0.75, 1e-5);
}

// ---- Image textures -------------------------------------------------------------------------

class ImageTexture : public ::testing::Test {
  protected:
    // The image tests' 4x2 PNG (glint::test::writeTestPng), row 0 the top.
    std::string writePng(const std::string& name, int channels) {
        return glint::test::writeTestPng(dir_ + "/" + name, channels);
    }

    // A lookup at image coordinates (s, t), origin top left: Glint's uv is (s, 1 - t).
    static Rgba atImage(const glint::Texture& t, float s, float tImage) {
        return at(t, s, 1 - tImage);
    }

    static double srgbToLinear(double encoded) {
        double c = encoded / 255;
        return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    }

    std::shared_ptr<glint::Texture> image(const std::string& file, const std::string& extra) {
        return texture("image", R"({"file": ")" + file + R"(", "filter": "closest")" + extra + "}");
    }

    glint::test::TempDirWithOwnCache temp_;
    std::string dir_ = temp_.path();
};

TEST_F(ImageTexture, RawValuesAtTexelCentres) {
    auto t = image(writePng("data.png", 3), R"(, "colour_space": "raw")");
    // Texel (1, 0) is centred at image coordinates (0.375, 0.25).
    Rgba v = atImage(*t, 0.375f, 0.25f);
    EXPECT_NEAR(v.rgb.r, 96 / 255.0, 1e-6);
    EXPECT_NEAR(v.rgb.g, 200 / 255.0, 1e-6);
    EXPECT_NEAR(v.rgb.b, 128 / 255.0, 1e-6);
    EXPECT_EQ(v.a, 1);  // no alpha channel: opaque
    EXPECT_NEAR(atImage(*t, 0.875f, 0.75f).rgb.g, 50 / 255.0, 1e-6);
}

TEST_F(ImageTexture, SrgbFilesAreDecodedToLinear) {
    std::string file = writePng("colour.png", 3);
    auto srgb = image(file, R"(, "colour_space": "sRGB")");
    auto automatic = image(file, "");  // 8-bit: sRGB
    for (const auto& t : {srgb, automatic}) {
        Rgba v = atImage(*t, 0.375f, 0.25f);
        // Half float holds the decoded value to about 1e-3 relative.
        EXPECT_NEAR(v.rgb.r, srgbToLinear(96), 1e-3 * srgbToLinear(96));
        EXPECT_NEAR(v.rgb.g, srgbToLinear(200), 1e-3 * srgbToLinear(200));
        EXPECT_NEAR(v.rgb.b, srgbToLinear(128), 1e-3 * srgbToLinear(128));
    }
}

TEST_F(ImageTexture, AlphaIsKeptUnassociated) {
    auto t = image(writePng("alpha.png", 4), R"(, "colour_space": "raw")");
    Rgba transparent = atImage(*t, 0.375f, 0.75f);
    EXPECT_EQ(transparent.a, 0);
    // Colour under zero alpha is kept as written, not premultiplied to black.
    EXPECT_NEAR(transparent.rgb.r, 96 / 255.0, 1e-6);
    EXPECT_EQ(atImage(*t, 0.375f, 0.25f).a, 1);
}

TEST_F(ImageTexture, WrapModes) {
    std::string file = writePng("wrap.png", 3);
    auto red = [&](const std::string& wrap, float u) {
        auto t = image(file, R"(, "colour_space": "raw", "wrap_u": ")" + wrap + R"(")");
        return atImage(*t, u, 0.25f).rgb.r * 255;
    };
    // u = 1.125 is texel 0 repeated, texel 3 mirrored, texel 3 clamped, nothing outside.
    EXPECT_NEAR(red("repeat", 1.125f), 32, 1e-4);
    EXPECT_NEAR(red("mirror", 1.125f), 224, 1e-4);
    EXPECT_NEAR(red("clamp", 1.125f), 224, 1e-4);
    EXPECT_NEAR(red("black", 1.125f), 0, 1e-4);
    EXPECT_NEAR(red("repeat", -0.125f), 224, 1e-4);
    EXPECT_NEAR(red("mirror", -0.125f), 32, 1e-4);
}

TEST_F(ImageTexture, TextureTransformIsKhrTextureTransforms) {
    std::string file = writePng("transform.png", 3);
    auto red = [&](const std::string& transform, float u, float v) {
        auto t = image(file, R"(, "colour_space": "raw")" + transform);
        return atImage(*t, u, v).rgb.r * 255;
    };
    // offset moves the lookup: uv 0.125 + 0.5 is texel 2.
    EXPECT_NEAR(red(R"(, "uv_offset": [0.5, 0])", 0.125f, 0.25f), 160, 1e-4);
    // scale 2 in u: uv 0.3 reads 0.6, texel 2.
    EXPECT_NEAR(red(R"(, "uv_scale": [2, 1])", 0.3f, 0.25f), 160, 1e-4);
    // KHR_texture_transform's rotation by 90 degrees maps (s, t) to (t, -s): (0.25, 0.4)
    // reads (0.4, -0.25), which repeats to (0.4, 0.75), texel (1, 1).
    EXPECT_NEAR(red(R"(, "uv_rotation": 90)", 0.25f, 0.4f), 96, 1e-3);
}

TEST_F(ImageTexture, ConvertedFilesAreCachedAndReused) {
    std::string file = writePng("cached.png", 3);
    image(file, "");
    size_t files = 0;
    for ([[maybe_unused]] auto& e : std::filesystem::directory_iterator(dir_ + "/cache/textures"))
        ++files;
    EXPECT_EQ(files, 1u);
    image(file, "");
    size_t again = 0;
    for ([[maybe_unused]] auto& e : std::filesystem::directory_iterator(dir_ + "/cache/textures"))
        ++again;
    EXPECT_EQ(again, 1u);
}

TEST_F(ImageTexture, BadInputIsAnErrorAtTheParameter) {
    std::string missing = glint::test::errorOf([&] { image(dir_ + "/missing.png", ""); });
    EXPECT_NE(missing.find("parameter 'file'"), std::string::npos) << missing;
    EXPECT_NE(missing.find("missing.png"), std::string::npos) << missing;
    std::string corrupt = dir_ + "/corrupt.png";
    glint::test::writeFile(corrupt, "not a png");
    std::string bad = glint::test::errorOf([&] { image(corrupt, ""); });
    EXPECT_NE(bad.find("parameter 'file'"), std::string::npos) << bad;
    std::string space =
        glint::test::errorOf([&] { image(writePng("space.png", 3), R"(, "colour_space": "P3")"); });
    EXPECT_NE(space.find("parameter 'colour_space'"), std::string::npos) << space;
    std::string wrap =
        glint::test::errorOf([&] { image(writePng("wrapbad.png", 3), R"(, "wrap_u": "tile")"); });
    EXPECT_NE(wrap.find("parameter 'wrap_u'"), std::string::npos) << wrap;
}

// ---- Footprints in a render -----------------------------------------------------------------

// A checkerboard floor receding to the horizon under a directional light, one sample per pixel
// at the pixel centre, rendered by Whitted (no noise of its own). Far away each pixel covers
// many squares: filtered over its footprint it is the board's mean; point-sampled it would be
// one square's colour, black or white, in a moire pattern.
TEST(TextureFootprint, DistantCheckersFilterToTheirMean) {
    glint::SceneDescription scene = glint::test::loadScene(R"({
      "render": {"resolution": [96, 64], "spp": 1},
      "camera": {"type": "perspective", "position": [0, 1, 0], "look_at": [0, 0.9, -10],
                 "fov": 40},
      "lights": [{"type": "directional", "direction": [0, -1, 0], "colour": [1, 1, 1]}],
      "materials": [{"name": "board", "type": "diffuse", "reflectance": [1, 1, 1],
                     "reflectance_texture": {"type": "checker", "scale": 400,
                                             "colour_a": [1, 1, 1], "colour_b": [0, 0, 0]}}],
      "shapes": [{"type": "mesh", "material": "board",
                  "positions": [[-100, 0, 0], [100, 0, 0], [100, 0, -200], [-100, 0, -200]],
                  "uvs": [0, 0, 1, 0, 1, 1, 0, 1], "indices": [0, 1, 2, 0, 2, 3]}]
    })");
    glint::RenderResult r = glint::test::render(scene);
    // Rows just under the horizon: the floor 20 to 200 units away, squares of 0.5 units, a pixel
    // covering several of them.
    double sum = 0, sumSq = 0;
    int n = 0;
    for (int y = 34; y < 40; ++y)
        for (int x = 0; x < 96; ++x) {
            double v = glint::test::pixel(r.image, x, y).r;
            sum += v;
            sumSq += v * v;
            ++n;
        }
    double mean = sum / n, sd = std::sqrt(std::max(0.0, sumSq / n - mean * mean));
    // A directional light of colour 1 makes a white surface facing it 1 (its convention): half
    // the board is white.
    EXPECT_NEAR(mean, 0.5, 0.05);
    EXPECT_LT(sd, 0.1) << "distant checkers alias: their footprint was not filtered over";
}

// ---- Alpha cut-outs -------------------------------------------------------------------------

// A pbr quad in front of an emissive backdrop, seen by the camera and lighting a floor: under
// "mask" it is there where alpha >= alpha_cutoff and absent elsewhere, for camera and shadow
// rays; under "blend" a ray passes with probability 1 - alpha.
std::string cutoutScene(const std::string& alphaParams, int spp) {
    return R"({"render": {"resolution": [1, 1], "spp": )" + std::to_string(spp) + R"(},
      "camera": {"type": "orthographic", "position": [0, 0, 5], "look_at": [0, 0, 0],
                 "height": 0.01},
      "integrator": {"type": "path", "max_depth": 1},
      "materials": [{"name": "leaf", "type": "pbr", "base_colour": [0, 0, 0], "roughness": 1,
                     "metallic": 0, "specular": 0, )" +
           alphaParams + R"(},
                    {"name": "sky", "type": "emissive", "radiance": 2}],
      "shapes": [{"type": "mesh", "material": "leaf",
                  "positions": [[-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]],
                  "indices": [0, 1, 2, 0, 2, 3]},
                 {"type": "mesh", "material": "sky",
                  "positions": [[-9, -9, 0], [9, -9, 0], [9, 9, 0], [-9, 9, 0]],
                  "indices": [0, 1, 2, 0, 2, 3]}]})";
}

TEST(AlphaCutout, MaskRemovesTheSurfaceBelowTheCutoff) {
    auto seen = [](const std::string& params) {
        return glint::test::pixel(
                   glint::test::render(glint::test::loadScene(cutoutScene(params, 1))).image, 0, 0)
            .r;
    };
    // The black quad hides the backdrop (radiance 2) unless it is cut out.
    EXPECT_EQ(seen(R"("alpha": 0.2, "alpha_mode": "mask")"), 2);
    EXPECT_EQ(seen(R"("alpha": 0.8, "alpha_mode": "mask")"), 0);
    EXPECT_EQ(seen(R"("alpha": 0.2, "alpha_mode": "mask", "alpha_cutoff": 0.1)"), 0);
    EXPECT_EQ(seen(R"("alpha": 0.2, "alpha_mode": "opaque")"), 0);
    // The texture's alpha multiplies the factor.
    EXPECT_EQ(seen(R"("alpha": 1, "alpha_mode": "mask",
                      "base_colour_texture": {"type": "constant", "alpha": 0.3})"),
              2);
}

TEST(AlphaCutout, BlendLetsThroughTheTransparentShare) {
    Colour c = glint::test::pixel(
        glint::test::render(
            glint::test::loadScene(cutoutScene(R"("alpha": 0.25, "alpha_mode": "blend")", 4096)))
            .image,
        0, 0);
    // Three quarters of the rays pass and see radiance 2: 1.5, give or take the binomial
    // noise of 4096 rays (a standard deviation of 0.014).
    EXPECT_NEAR(c.r, 1.5, 0.06);
}

TEST(AlphaCutout, ShadowRaysPassCutOutSurfaces) {
    // A point light above a floor, a quad between them: the floor is lit only when the quad is
    // cut out.
    auto floor = [](const char* mode) {
        std::string scene = std::string(R"({"render": {"resolution": [1, 1]},
          "camera": {"type": "orthographic", "position": [3, 0.5, 0.3], "look_at": [0, 0, 0.3],
                     "height": 0.001},
          "integrator": {"type": "path", "max_depth": 1},
          "lights": [{"type": "point", "position": [0.2, 4, 0.3]}],
          "materials": [{"name": "leaf", "type": "pbr", "alpha": 0.1, "alpha_mode": ")") +
                            mode + R"("},
                        {"name": "m", "type": "diffuse", "reflectance": 0.5}],
          "shapes": [{"type": "mesh", "material": "leaf",
                      "positions": [[-1, 2, -1], [1, 2, -1], [1, 2, 1], [-1, 2, 1]],
                      "indices": [0, 1, 2, 0, 2, 3]},
                     {"type": "mesh", "material": "m",
                      "positions": [[-9, 0, -9], [9, 0, -9], [9, 0, 9], [-9, 0, 9]],
                      "indices": [0, 2, 1, 0, 3, 2]}]})";
        return glint::test::pixel(glint::test::render(glint::test::loadScene(scene)).image, 0, 0).r;
    };
    EXPECT_GT(floor("mask"), 0.1f);
    EXPECT_EQ(floor("opaque"), 0);
}

}  // namespace
