// SPDX-License-Identifier: Apache-2.0
// The POV-Ray importer's image_map and uv_mapping: where image files are found, the error for
// one that is missing or unreadable, the gammas an image is decoded by under POV-Ray 3.7's
// gamma modes, and its items' errors. tests/data/pov_shading/image_map.pov holds the
// projections to POV-Ray's own render (pov_shading_test.cpp).
#include "scene/scene.h"
#include "temp_dir.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;
using glint::test::errorOf;
using glint::test::writeFile;
using glint::test::writeTestPng;

class PovImageMap : public ::testing::Test {
  protected:
    void SetUp() override { writeTestPng(dir_ + "/img.png"); }

    glint::SceneDescription load(const std::string& text, glint::SceneOverrides o = {}) {
        writeFile(dir_ + "/scene.pov", text);
        o.renderSpace = glint::RenderSpace::World;
        return glint::loadScene(dir_ + "/scene.pov", glint::test::host(), o);
    }

    // The red of texel (1, 0) as the scene's first shape's pigment gives it: a planar image
    // on POV-Ray's z = 0 plane, at POV-Ray's (0.375, 0.75, 0).
    double redOfTexel(const std::string& header, const std::string& imageItems) {
        glint::SceneDescription s =
            load(header + "\nplane { z, 0 pigment { image_map { png \"img.png\" " + imageItems +
                 " } } }\n");
        const glint::ClassicShading* c = s.shapes.at(0).placements.at(0).material->classicShading();
        EXPECT_TRUE(c);
        if (!c) return -1;
        glint::SurfaceHit h;
        h.p = {0.375f, 0.75f, 0};
        return c->classic(h).pigment.r;
    }

    glint::test::TempDirWithOwnCache temp_;
    std::string dir_ = temp_.path();
};

double srgbDecode(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// The decoded texture is kept in half float: 2^-11 relative.
void expectHalf(double got, double expected) {
    EXPECT_NEAR(got, expected, expected / 2048);
}

TEST_F(PovImageMap, AMissingImageIsAnErrorAtItsFileLine) {
    std::string e = errorOf(
        [&] { load("sphere { 0, 1\n  pigment { image_map { png \"nowhere.png\" } } }\n"); });
    EXPECT_NE(e.find("scene.pov:2:29: error: cannot find image file \"nowhere.png\""),
              std::string::npos)
        << e;
    // Through the command line: status 2, and the output is not touched.
    writeFile(dir_ + "/out.png", "keep me");
    glint::test::CommandResult r =
        glint::test::runGlint("render '" + dir_ + "/scene.pov' -o '" + dir_ + "/out.png'");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("scene.pov:2:29: error: cannot find image file"), std::string::npos)
        << r.output;
    EXPECT_EQ(glint::test::readFile(dir_ + "/out.png"), "keep me");
}

TEST_F(PovImageMap, AnUnreadableImageIsAnErrorAtItsFileLine) {
    writeFile(dir_ + "/broken.png", "not a png");
    std::string e =
        errorOf([&] { load("sphere { 0, 1\n  pigment { image_map { png \"broken.png\" } } }\n"); });
    EXPECT_NE(e.find("scene.pov:2:29: error:"), std::string::npos) << e;
    EXPECT_NE(e.find("cannot read"), std::string::npos) << e;
}

TEST_F(PovImageMap, ImagesAreFoundAsIncludesAre) {
    // POV-Ray's include folder holds test.png (povray-includes).
    if (fs::exists("/usr/share/povray-3.7/include/test.png")) {
        EXPECT_NO_THROW(load("sphere { 0, 1 pigment { image_map { png \"test.png\" } } }\n"));
    }
    // --include-path, after the scene's folder.
    std::string other = glint::test::makeTempDir();
    writeTestPng(other + "/far.png");
    std::string scene = "sphere { 0, 1 pigment { image_map { png \"far.png\" } } }\n";
    EXPECT_NE(errorOf([&] { load(scene); }).find("cannot find image file"), std::string::npos);
    glint::SceneOverrides o;
    o.includePaths.push_back(other);
    EXPECT_NO_THROW(load(scene, o));
}

TEST_F(PovImageMap, ImagesAreDecodedByTheFileAndWorkingGammasAsPovRay37Does) {
    const double v = 96 / 255.0;
    // 3.7, assumed_gamma 1: the file's sRGB to linear.
    expectHalf(redOfTexel("#version 3.7; global_settings { assumed_gamma 1 }", ""), srgbDecode(v));
    // `gamma 2.2` says how the file is encoded.
    expectHalf(redOfTexel("#version 3.7; global_settings { assumed_gamma 1 }", "gamma 2.2"),
               std::pow(v, 2.2));
    // A working gamma of 2.2 encodes the decoded value again.
    expectHalf(redOfTexel("#version 3.7; global_settings { assumed_gamma 2.2 }", ""),
               std::pow(srgbDecode(v), 1 / 2.2));
    // Before 3.7 the file's values are taken as they are.
    EXPECT_NEAR(redOfTexel("#version 3.6; global_settings { assumed_gamma 2.2 }", ""), v, 1e-6);
}

TEST_F(PovImageMap, BadItemsAreErrorsAtTheirPlace) {
    std::string e = errorOf([&] {
        load("sphere { 0, 1\n  pigment { image_map { png \"img.png\" interpolate 1 } } }");
    });
    EXPECT_NE(e.find("scene.pov:2:51: error: invalid interpolate value"), std::string::npos) << e;
    e = errorOf(
        [&] { load("sphere { 0, 1\n  pigment { image_map { png \"img.png\" map_type 3 } } }"); });
    EXPECT_NE(e.find("scene.pov:2:48: error: invalid map_type value"), std::string::npos) << e;
    e = errorOf(
        [&] { load("sphere { 0, 1\n  pigment { image_map { png \"img.png\" twice } } }"); });
    EXPECT_NE(e.find("scene.pov:2:39: error: expected an image_map item"), std::string::npos) << e;
}

TEST_F(PovImageMap, PaletteFilterAndRepeatAreWarnings) {
    glint::SceneDescription s =
        load("sphere { 0, 1 pigment { image_map { png \"img.png\" filter 3, 0.5 } } }\n");
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_NE(s.warnings[0].find("palette index"), std::string::npos) << s.warnings[0];
}

}  // namespace
