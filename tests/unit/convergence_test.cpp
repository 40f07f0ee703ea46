// SPDX-License-Identifier: Apache-2.0
// The path tracer's error on the Cornell box falls as 1/spp: no bias that would make it level
// off, no correlation between samples that would make it fall slower.
#include "test_support.h"

#include <gtest/gtest.h>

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
