// SPDX-License-Identifier: Apache-2.0
// The image texture's POV-Ray projections (image_map's map_type): where planar, spherical and
// cylindrical put a point in the image, `once`, POV-Ray's alpha as transmit, filter all and
// transmit all, its normalized-distance and bicubic interpolations, the decoding exponent, and
// uv_mapping. Expected texels and weights are worked out by hand from POV-Ray 3.7's
// imageutil.cpp.
#include "temp_dir.h"
#include "test_support.h"

#include <glint/glint.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

namespace {

using glint::Rgba;
using glint::TextureQuery;

class ImageProjection : public ::testing::Test {
  protected:
    // The image tests' 4x2 PNG (glint::test::writeTestPng), row 0 the top.
    std::string writePng(int channels) {
        return glint::test::writeTestPng(dir_ + "/image" + std::to_string(channels) + ".png",
                                         channels);
    }

    // The image, its values as written and its nearest texel (POV-Ray's default) unless
    // `extra` names another colour space or filter.
    std::shared_ptr<glint::Texture> image(const std::string& extra, int channels = 3) {
        std::string defaults;
        if (extra.find("\"colour_space\"") == std::string::npos)
            defaults += R"(, "colour_space": "raw")";
        if (extra.find("\"filter\"") == std::string::npos) defaults += R"(, "filter": "closest")";
        auto obj = glint::test::createObject(
            glint::Kind::Texture, "image",
            R"({"file": ")" + writePng(channels) + "\"" + defaults + extra + "}");
        auto t = std::dynamic_pointer_cast<glint::Texture>(obj);
        EXPECT_TRUE(t);
        return t;
    }

    static Rgba at(const glint::Texture& t, double x, double y, double z) {
        TextureQuery q;
        q.p = glint::Vec3f(float(x), float(y), float(z));
        return t.eval(q);
    }

    static double red(const Rgba& v) { return v.rgb.r * 255; }
    static double green(const Rgba& v) { return v.rgb.g * 255; }

    glint::test::TempDirWithOwnCache temp_;
    std::string dir_ = temp_.path();
};

// Values read back from 8 bits are exact to float's rounding of k / 255.
constexpr double kByte = 1e-4;

TEST_F(ImageProjection, PlanarPutsTheImageOnTheUnitSquareWithItsTopRowAtYOne) {
    auto t = image(R"(, "projection": "planar")");
    // x = 0.375 is column 1; y = 0.75 the upper half, row 0.
    EXPECT_NEAR(red(at(*t, 0.375, 0.75, 0)), 96, kByte);
    EXPECT_NEAR(green(at(*t, 0.375, 0.75, 0)), 200, kByte);
    EXPECT_NEAR(green(at(*t, 0.375, 0.25, 0)), 50, kByte);
    // z does not matter; outside the square the image repeats.
    EXPECT_NEAR(green(at(*t, 0.375, 0.25, 7)), 50, kByte);
    EXPECT_NEAR(red(at(*t, -0.625, 1.75, 0)), 96, kByte);
    EXPECT_NEAR(green(at(*t, -0.625, 1.75, 0)), 200, kByte);
    Rgba v = at(*t, 0.375, 0.25, 0);
    EXPECT_EQ(v.transmit, 0);
    EXPECT_EQ(v.filter, 0);
}

TEST_F(ImageProjection, OnceIsClearOutsideTheImageAndClampsItsEdge) {
    auto t = image(R"(, "projection": "planar", "once": true, "filter": "bilinear")");
    Rgba outside = at(*t, 1.25, 0.5, 0);
    EXPECT_EQ(outside.rgb, glint::Colour(1));
    EXPECT_EQ(outside.transmit, 1);
    outside = at(*t, 0.5, -0.01, 0);
    EXPECT_EQ(outside.transmit, 1);
    // Inside, at the right edge, bilinear takes the last column alone (clamped), not a blend
    // with the first, as the repeating image does.
    EXPECT_NEAR(red(at(*t, 0.99, 0.75, 0)), 224, kByte);
    EXPECT_EQ(at(*t, 0.99, 0.75, 0).transmit, 0);
    auto repeating = image(R"(, "projection": "planar", "filter": "bilinear")");
    EXPECT_LT(red(at(*repeating, 0.99, 0.75, 0)), 200);
}

TEST_F(ImageProjection, SphericalAndCylindricalTakeTheLongitudeFromXTowardsZ) {
    auto sphere = image(R"(, "projection": "spherical")");
    auto cylinder = image(R"(, "projection": "cylindrical")");
    // 135 degrees from +x towards +z: s = 0.375, column 1.
    double c = std::cos(0.75 * glint::kPiD), s = std::sin(0.75 * glint::kPiD);
    // Latitude asin(0.5 / |p|) above the equator: the upper half of the image, row 0.
    EXPECT_NEAR(red(at(*sphere, c, 0.5, s)), 96, kByte);
    EXPECT_NEAR(green(at(*sphere, c, 0.5, s)), 200, kByte);
    EXPECT_NEAR(green(at(*sphere, c, -0.5, s)), 50, kByte);
    // The other way round (-z): 225 degrees, column 2.
    EXPECT_NEAR(red(at(*sphere, c, 0.5, -s)), 160, kByte);
    // The cylinder takes y in [0, 1] as the image's height, repeating, at any radius.
    EXPECT_NEAR(red(at(*cylinder, 3 * c, 0.75, 3 * s)), 96, kByte);
    EXPECT_NEAR(green(at(*cylinder, 3 * c, 0.75, 3 * s)), 200, kByte);
    EXPECT_NEAR(green(at(*cylinder, 3 * c, 1.25, 3 * s)), 50, kByte);
    // On its axis the cylinder has no direction: clear.
    EXPECT_EQ(at(*cylinder, 0, 0.5, 0).transmit, 1);
}

TEST_F(ImageProjection, AlphaIsTransmitAndFilterAllAndTransmitAllAddToIt) {
    auto t = image(R"(, "projection": "planar", "alpha": "transmit", "filter_all": 0.25,
                      "transmit_all": 0.125)",
                   4);
    Rgba top = at(*t, 0.375, 0.75, 0), bottom = at(*t, 0.375, 0.25, 0);
    EXPECT_EQ(top.a, 1);
    EXPECT_EQ(bottom.a, 1);
    EXPECT_FLOAT_EQ(top.transmit, 0.125f);
    EXPECT_FLOAT_EQ(bottom.transmit, 1.125f);
    EXPECT_FLOAT_EQ(top.filter, 0.25f);
}

TEST_F(ImageProjection, NormalizedDistanceWeighsTheFourTexelsByInverseSquaredDistance) {
    auto t = image(R"(, "projection": "planar", "filter": "normalized_distance")");
    // On texel (1, 0)'s centre: that texel alone.
    EXPECT_NEAR(red(at(*t, 0.375, 0.75, 0)), 96, kByte);
    EXPECT_NEAR(green(at(*t, 0.375, 0.75, 0)), 200, kByte);
    // Half way from texel 1's centre to texel 2's on row 0's centre line: texels 1 and 2 of
    // both rows, at squared distances 1/4 (row 0) and 5/4 (row 1), so weights 4 and 4/5: row 0
    // takes 5/6 and row 1 1/6 (POV-Ray's weights never vanish away from a centre).
    EXPECT_NEAR(red(at(*t, 0.5, 0.75, 0)), 128, 1e-3);
    EXPECT_NEAR(green(at(*t, 0.5, 0.75, 0)), 200 * 5.0 / 6 + 50 / 6.0, 1e-3);
}

TEST_F(ImageProjection, BicubicIsPovRaysCatmullRomAroundTheImage) {
    auto t = image(R"(, "projection": "planar", "filter": "catmull_rom")");
    // On a row's centre line the row alone; along it the reds are linear (32 + 64 i), which
    // Catmull-Rom reproduces: 0.3 of the way from texel 1's centre to texel 2's.
    EXPECT_NEAR(red(at(*t, 0.45, 0.75, 0)), 96 + 0.3 * 64, 1e-3);
    EXPECT_NEAR(green(at(*t, 0.45, 0.75, 0)), 200, 1e-3);
    // Near the left edge the texels wrap: 0.7 of the way from texel 3 (224, wrapped) to 0
    // (32), with texels 2 (160) and 1 (96) beyond: POV-Ray's weights at p = 0.7.
    double w[4] = {-0.0315, 0.2895, 0.8155, -0.0735};
    EXPECT_NEAR(red(at(*t, 0.05, 0.75, 0)), w[0] * 160 + w[1] * 224 + w[2] * 32 + w[3] * 96, 1e-3);
}

TEST_F(ImageProjection, TheExponentRaisesTheDecodedColourOnLoad) {
    auto t = image(R"(, "projection": "planar", "colour_space": "linear", "exponent": 2.2)");
    // Kept in half float: 2^-11 relative.
    double expected = std::pow(96 / 255.0, 2.2);
    EXPECT_NEAR(at(*t, 0.375, 0.75, 0).rgb.r, expected, expected / 2048);
}

TEST_F(ImageProjection, UvMappingProjectsTheSurfacesUv) {
    auto t = image(R"(, "projection": "planar", "uv_mapping": true,
                      "transform": {"scale": [0.5, 1, 1]})");
    TextureQuery q;
    q.p = {100, 100, 100};  // ignored
    // The image scaled to half its width in u: u = 0.1875 is column 1.
    q.uv = {0.1875f, 0.75f};
    EXPECT_NEAR(red(t->eval(q)), 96, kByte);
    q.uv = {0.6875f, 0.25f};
    EXPECT_NEAR(red(t->eval(q)), 96, kByte);
    EXPECT_NEAR(green(t->eval(q)), 50, kByte);
}

TEST_F(ImageProjection, BadProjectionParametersAreErrors) {
    std::string file = writePng(3);
    auto error = [&](const std::string& extra) {
        return glint::test::errorOf([&] {
            glint::test::createObject(glint::Kind::Texture, "image",
                                      R"({"file": ")" + file + R"(")" + extra + "}");
        });
    };
    EXPECT_NE(error(R"(, "projection": "conical")").find("projection"), std::string::npos);
    EXPECT_NE(error(R"(, "once": true)").find("is for the projections"), std::string::npos);
    EXPECT_NE(error(R"(, "projection": "planar", "once": true, "wrap_u": "clamp")").find("once"),
              std::string::npos);
    EXPECT_NE(error(R"(, "alpha": "opacity")").find("alpha"), std::string::npos);
    EXPECT_NE(error(R"(, "exponent": 0)").find("exponent"), std::string::npos);
}

}  // namespace
