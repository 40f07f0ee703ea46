// SPDX-License-Identifier: Apache-2.0
// The path tracer's error on the Cornell box falls as 1/spp: no bias that would make it level
// off, no correlation between samples that would make it fall slower.
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

// scenes/cornell.json at 32x32 (Mitsuba's Gaussian splat filter), at `spp` with `seed`.
glint::Image cornell(int spp, uint64_t seed) {
    glint::SceneDescription scene = glint::test::loadScene(
        glint::test::readFile(std::string(GLINT_SOURCE_DIR) + "/scenes/cornell.json"));
    scene.render.width = scene.render.height = 32;
    scene.render.spp = spp;
    scene.render.seed = seed;
    scene.render.sampler = glint::SamplerType::Independent;
    scene.render.filter = glint::PixelFilter::Gaussian;
    return glint::test::render(scene).image;
}

// relMSE as tools/compare-peers measures it: the mean over pixels and channels of
// (x - r)^2 / (r^2 + 0.01).
double relMse(const glint::Image& x, const glint::Image& r) {
    double sum = 0;
    int n = 0;
    for (size_t i = 0; i < x.rgba.size(); ++i) {
        if (i % 4 == 3) continue;
        double d = double(x.rgba[i]) - double(r.rgba[i]);
        sum += d * d / (double(r.rgba[i]) * double(r.rgba[i]) + 0.01);
        ++n;
    }
    return sum / n;
}

TEST(Convergence, CornellBoxRelMseFallsAsOneOverSpp) {
    // Against a 4096-spp reference of another seed, each fourfold increase in spp must divide
    // relMSE by 4 within 20%. Each estimate averages 3072 pixel channels over five seeds. The
    // reference's own noise (c / 4096 against c / n) lowers the 64 -> 256 ratio by 6%, and the
    // stratified pixel positions raise both a little (edges converge faster than 1/spp). A bias
    // of 2% in the image would bring the second ratio to 2.7, and samples correlated within a
    // pixel would flatten both.
    const glint::Image reference = cornell(4096, 1000);
    auto error = [&](int spp) {
        double sum = 0;
        for (uint64_t seed = 0; seed < 5; ++seed) sum += relMse(cornell(spp, seed), reference);
        return sum / 5;
    };
    const double e16 = error(16), e64 = error(64), e256 = error(256);
    EXPECT_NEAR(e16 / e64, 4, 0.8) << "relMSE " << e16 << " at 16 spp, " << e64 << " at 64";
    EXPECT_NEAR(e64 / e256, 4, 0.8) << "relMSE " << e64 << " at 64 spp, " << e256 << " at 256";
}

}  // namespace

namespace {

TEST(Convergence, AdaptiveSamplingStopsEachPixelAtTheNoiseTarget) {
    // Box filter: a pixel's value is the mean of its own samples, the quantity whose relative
    // standard error the stopping rule estimates. At noise_target 0.1 every pixel should end
    // with relMSE (against a 1024-spp reference, whose own noise is 0.0004) near 0.01.
    glint::SceneDescription scene = glint::test::loadScene(
        glint::test::readFile(std::string(GLINT_SOURCE_DIR) + "/scenes/cornell.json"));
    scene.render.width = scene.render.height = 32;
    scene.render.sampler = glint::SamplerType::Independent;
    scene.render.filter = glint::PixelFilter::Box;
    scene.render.spp = 1024;
    scene.render.seed = 1000;
    const glint::Image reference = glint::test::render(scene).image;
    for (float spp : reference.spp) ASSERT_EQ(spp, 1024.f);  // no noise_target: all of them

    scene.render.spp = 4096;
    scene.render.minSpp = 8;
    scene.render.noiseTarget = 0.1f;
    scene.render.seed = 1;
    const glint::Image adaptive = glint::test::render(scene).image;
    float fewest = 1e9f, most = 0;
    for (float spp : adaptive.spp) {
        ASSERT_EQ(std::fmod(spp, 8.f), 0.f) << "a pixel stopped inside a batch";
        fewest = std::min(fewest, spp);
        most = std::max(most, spp);
    }
    EXPECT_GE(fewest, 8.f);
    EXPECT_LT(most, 4096.f) << "no pixel should need every sample at this target";
    EXPECT_GT(most, 4 * fewest) << "noisy pixels take more samples than quiet ones";
    // Near the target, not far below it: the rule stops pixels as soon as they get there. (It
    // stops a little late on average, one batch past the crossing, and a little early where
    // the first batches happened to miss the rare bright paths.)
    const double error = relMse(adaptive, reference);
    EXPECT_LT(error, 1.3 * 0.01);
    EXPECT_GT(error, 0.5 * 0.01);
}

TEST(Convergence, AdaptiveSamplingStopsANoiselessPixelAtMinSpp) {
    // An emissive plane seen by every pixel: each sample is the same, the variance zero.
    glint::SceneDescription scene = glint::test::loadScene(R"({
      "render": {"resolution": [4, 4], "spp": 256, "min_spp": 12, "noise_target": 0.001},
      "camera": {"type": "orthographic", "position": [0, 0, 5], "look_at": [0, 0, 0], "height": 1},
      "integrator": {"type": "path"},
      "materials": [{"name": "lamp", "type": "emissive", "radiance": 3}],
      "shapes": [{"type": "mesh", "material": "lamp",
                  "positions": [[-9, -9, 0], [9, -9, 0], [9, 9, 0], [-9, 9, 0]],
                  "indices": [0, 1, 2, 0, 2, 3]}]})");
    const glint::Image image = glint::test::render(scene).image;
    for (size_t p = 0; p < image.spp.size(); ++p) {
        EXPECT_EQ(image.spp[p], 12.f) << "pixel " << p;
        EXPECT_EQ(image.rgba[4 * p], 3.f);
    }
}

}  // namespace
