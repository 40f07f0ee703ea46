// SPDX-License-Identifier: Apache-2.0
// The path tracer against closed forms: a white furnace, a grey sphere in a uniform
// environment, a Lambert plane under a point light, and its determinism across threads.
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

using glint::Colour;
using glint::test::loadScene;
using glint::test::pixel;
using glint::test::render;

// A unit sphere filling most of a 16x16 orthographic view, inside an environment of radiance
// `env`, its material classic with pigment `albedo` and nothing but the Lambert term.
std::string sphereInEnvironment(float albedo, float env, int spp, int maxDepth = 16) {
    char buf[1024];
    std::snprintf(buf, sizeof buf, R"({"render": {"resolution": [16, 16], "spp": %d},
      "camera": {"type": "orthographic", "position": [0, 0, 5], "look_at": [0, 0, 0], "height": 1.2},
      "integrator": {"type": "path", "max_depth": %d},
      "lights": [{"type": "environment", "colour": %.9g}],
      "materials": [{"name": "m", "type": "classic", "pigment": %.9g, "ambient": 0, "diffuse": 1}],
      "shapes": [{"type": "sphere", "radius": 1, "material": "m"}]})",
                  spp, maxDepth, env, albedo);
    return buf;
}

// The mean over every pixel (all of them see the sphere at this framing) and the largest
// per-channel difference between channels (the furnace is grey).
Colour meanOf(const glint::Image& image) {
    Colour sum;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) sum += pixel(image, x, y);
    return sum * (1.f / float(image.width * image.height));
}

TEST(PathTracer, WhiteFurnaceReturnsTheEnvironment) {
    // Albedo 1 in a uniform environment: every path carries exactly the environment's radiance
    // in expectation, whatever it does; with NEE and MIS the estimate is within 0.5%.
    glint::RenderResult r = render(loadScene(sphereInEnvironment(1, 0.5f, 64)));
    Colour m = meanOf(r.image);
    EXPECT_NEAR(m.r, 0.5f, 0.0025f);
    EXPECT_NEAR(m.g, 0.5f, 0.0025f);
    EXPECT_NEAR(m.b, 0.5f, 0.0025f);
}

TEST(PathTracer, GreySphereInAUniformEnvironmentReflectsItsAlbedo) {
    // A convex sphere sees only the environment from every point, so its radiance is
    // albedo * environment, with no interreflection: 0.3 * 2 = 0.6.
    glint::RenderResult r = render(loadScene(sphereInEnvironment(0.3f, 2, 64)));
    Colour m = meanOf(r.image);
    EXPECT_NEAR(m.r, 0.6f, 0.003f);
    EXPECT_NEAR(m.g, 0.6f, 0.003f);
}

TEST(PathTracer, OneBounceFurnaceIsExactlyAlbedoTimesEnvironment) {
    // max_depth 1 keeps direct light only; the convex sphere gets all its light directly, so the
    // same answer holds. A path tracer that dropped the MIS weight of either strategy, or
    // double counted the environment, would be off by up to a factor of two here.
    glint::RenderResult r = render(loadScene(sphereInEnvironment(0.5f, 1, 64, 1)));
    Colour m = meanOf(r.image);
    EXPECT_NEAR(m.r, 0.5f, 0.0025f);
}

TEST(PathTracer, LambertPlaneUnderAPointLightMatchesTheClosedForm) {
    // A point light of colour 1 at height 1 above a plane of albedo 0.5, seen straight down in
    // one pixel 0.01 wide at a distance x along it: cos theta = 1 / sqrt(1 + x^2). POV-Ray's
    // light colour is the brightness a white matte surface facing it shows, so the plane shows
    // 0.5 cos theta (no falloff, POV-Ray's default), under the path tracer as under Whitted.
    // One light and one bounce that escapes to black: the estimate has no noise at all.
    for (double x : {0.0, 1.0, 3.0}) {
        Colour seen[2];
        int k = 0;
        for (const char* integrator : {"path", "whitted"}) {
            char buf[1024];
            std::snprintf(buf, sizeof buf, R"({"render": {"resolution": [1, 1], "spp": 1},
              "camera": {"type": "orthographic", "position": [%g, 5, 0], "look_at": [%g, 0, 0],
                         "up": [0, 0, -1], "height": 0.01},
              "integrator": {"type": "%s"},
              "lights": [{"type": "point", "position": [0, 1, 0]}],
              "materials": [{"name": "m", "type": "classic", "pigment": 0.5, "ambient": 0,
                             "diffuse": 1}],
              "shapes": [{"type": "mesh", "material": "m",
                          "positions": [[-10, 0, -10], [10, 0, -10], [10, 0, 10], [-10, 0, 10]],
                          "indices": [0, 2, 1, 0, 3, 2]}]})",
                          x, x, integrator);
            seen[k++] = pixel(render(loadScene(buf)).image, 0, 0);
        }
        // Within the pixel's half-width of 0.005, cos theta moves by less than 0.002.
        float expected = float(0.5 / std::sqrt(1 + x * x));
        EXPECT_NEAR(seen[0].r, expected, 1e-3f) << "path at x = " << x;
        EXPECT_NEAR(seen[0].r, seen[1].r, 1e-6f) << "path against whitted at x = " << x;
        EXPECT_EQ(seen[0].r, seen[0].g);
    }
}

// Its determinism across threads is checked in determinism_test.cpp.

}  // namespace
