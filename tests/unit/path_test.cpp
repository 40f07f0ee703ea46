// SPDX-License-Identifier: Apache-2.0
// The path tracer against closed forms: a white furnace, a grey sphere in a uniform
// environment, a Lambert plane under a point light, and its determinism across threads.
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <utility>

namespace {

using glint::Colour;
using glint::test::loadScene;
using glint::test::pixel;
using glint::test::render;

// A unit sphere filling most of a 16x16 orthographic view, inside an environment of radiance
// `env`, its material classic with pigment `albedo` and nothing but the Lambert term.
std::string sphereInEnvironment(float albedo, float env, int spp, int maxDepth = 16,
                                int rrDepth = 3) {
    char buf[1024];
    std::snprintf(buf, sizeof buf, R"({"render": {"resolution": [16, 16], "spp": %d},
      "camera": {"type": "orthographic", "position": [0, 0, 5], "look_at": [0, 0, 0], "height": 1.2},
      "integrator": {"type": "path", "max_depth": %d, "rr_depth": %d},
      "lights": [{"type": "environment", "colour": %.9g}],
      "materials": [{"name": "m", "type": "classic", "pigment": %.9g, "ambient": 0, "diffuse": 1}],
      "shapes": [{"type": "sphere", "radius": 1, "material": "m"}]})",
                  spp, maxDepth, rrDepth, env, albedo);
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

// A unit sphere of `material` (a JSON object) in a uniform environment of radiance 0.5.
std::string materialSphereInEnvironment(const std::string& material, int spp) {
    return std::string(R"({"render": {"resolution": [16, 16], "spp": )") + std::to_string(spp) +
           R"(},
      "camera": {"type": "orthographic", "position": [0, 0, 5], "look_at": [0, 0, 0], "height": 1.2},
      "integrator": {"type": "path", "max_depth": 64},
      "lights": [{"type": "environment", "colour": 0.5}],
      "materials": [{"name": "m", )" +
           material + R"(}],
      "shapes": [{"type": "sphere", "radius": 1, "material": "m"}]})";
}

TEST(PathTracer, FurnaceHoldsForTheDiffuseAndIndexMatchedMaterials) {
    // Energy-conserving materials without loss return the environment exactly: a white Lambert
    // surface, and glass of the surrounding index (smooth or rough), which lets everything through
    // undeviated and reflects nothing.
    for (const char* material :
         {R"("type": "diffuse", "reflectance": 1)", R"("type": "dielectric", "ior": 1)",
          R"("type": "dielectric", "ior": 1, "thin": true)"}) {
        Colour m = meanOf(render(loadScene(materialSphereInEnvironment(material, 64))).image);
        EXPECT_NEAR(m.r, 0.5f, 0.0025f) << material;
        EXPECT_NEAR(m.b, 0.5f, 0.0025f) << material;
    }
}

TEST(PathTracer, GlassSphereInAFurnaceLosesNothing) {
    // A smooth glass ball of index 1.5 reflects and refracts, with total internal reflection
    // inside, but absorbs nothing: with paths long enough, the furnace still returns 0.5.
    Colour m = meanOf(
        render(loadScene(materialSphereInEnvironment(R"("type": "dielectric", "ior": 1.5)", 64)))
            .image);
    EXPECT_NEAR(m.r, 0.5f, 0.0025f);
}

TEST(PathTracer, RussianRouletteKeepsTheEstimateUnbiased) {
    // Roulette from the first bounce on: a path leaving the grey sphere survives with
    // probability 0.5 and must then count twice, or the sphere comes out darker than 0.5 * 1.
    glint::RenderResult r = render(loadScene(sphereInEnvironment(0.5f, 1, 256, 16, 1)));
    Colour m = meanOf(r.image);
    EXPECT_NEAR(m.r, 0.5f, 0.005f);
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

// A square emitter of radiance 10 and half-side a at height 1 above a plane of albedo 0.5,
// facing down; one pixel looks at the plane's origin from the side, past the emitter.
std::string squareLightOverPlane(double a, const char* strategy, int spp) {
    char buf[2048];
    std::snprintf(buf, sizeof buf, R"({"render": {"resolution": [1, 1], "spp": %d},
      "camera": {"type": "orthographic", "position": [4, 2, 0], "look_at": [0, 0, 0],
                 "height": 0.001},
      "integrator": {"type": "path", "max_depth": 1, "strategy": "%s"},
      "materials": [{"name": "lamp", "type": "emissive", "radiance": 10},
                    {"name": "m", "type": "classic", "pigment": 0.5, "ambient": 0, "diffuse": 1}],
      "shapes": [{"type": "mesh", "material": "lamp",
                  "positions": [[-%g, 1, -%g], [%g, 1, -%g], [%g, 1, %g], [-%g, 1, %g]],
                  "indices": [0, 1, 2, 0, 2, 3]},
                 {"type": "mesh", "material": "m",
                  "positions": [[-10, 0, -10], [10, 0, -10], [10, 0, 10], [-10, 0, 10]],
                  "indices": [0, 2, 1, 0, 3, 2]}]})",
                  spp, strategy, a, a, a, a, a, a, a, a);
    return buf;
}

// Irradiance under the centre of a square of half-side a at height 1 that emits radiance L:
// four corner rectangles, each 2 pi F L with the differential-element-to-parallel-rectangle
// form factor F = X / sqrt(1 + X^2) atan(X / sqrt(1 + X^2)) / pi, X = a (Howell's C-11).
double irradianceUnderSquare(double a, double L) {
    double s = std::sqrt(1 + a * a);
    return 4 * L * (a / s) * std::atan(a / s);
}

TEST(PathTracer, AreaLightOverAPlaneMatchesTheFormFactor) {
    // a = 0.25: E = 2.30846; the plane shows 0.5 / pi * E = 0.36740.
    double expected = 0.5 / glint::kPiD * irradianceUnderSquare(0.25, 10);
    Colour c = pixel(render(loadScene(squareLightOverPlane(0.25, "mis", 1024))).image, 0, 0);
    EXPECT_NEAR(c.r, expected, 0.005 * expected);
}

TEST(PathTracer, LightBsdfAndMisEstimatesConvergeToTheSameValue) {
    // A light big enough for BSDF sampling alone to find it often (it covers 55% of the
    // cosine-weighted hemisphere): each strategy alone is unbiased, and so is their mix.
    // Tolerances are about three standard deviations of each estimate at its sample count; a
    // strategy that double counted or dropped its share would be off by tens of percent.
    double expected = 0.5 / glint::kPiD * irradianceUnderSquare(1, 10);
    for (auto [strategy, spp, tolerance] :
         {std::tuple{"light", 1024, 0.03}, std::tuple{"mis", 1024, 0.03},
          std::tuple{"bsdf", 16384, 0.03}}) {
        Colour c = pixel(render(loadScene(squareLightOverPlane(1, strategy, spp))).image, 0, 0);
        EXPECT_NEAR(c.r, expected, tolerance * expected) << strategy;
    }
}

TEST(PathTracer, EmittersShowTheirRadianceOnTheEmittingSideOnly) {
    for (auto [y, expected] : {std::pair{-5.0, 10.f}, std::pair{5.0, 0.f}}) {
        char buf[1024];
        std::snprintf(buf, sizeof buf, R"({"render": {"resolution": [1, 1]},
          "camera": {"type": "orthographic", "position": [0, %g, 0], "look_at": [0, 0, 0],
                     "up": [0, 0, -1], "height": 0.01},
          "integrator": {"type": "path"},
          "materials": [{"name": "lamp", "type": "emissive", "radiance": 10}],
          "shapes": [{"type": "mesh", "material": "lamp",
                      "positions": [[-1, 0, -1], [1, 0, -1], [1, 0, 1], [-1, 0, 1]],
                      "indices": [0, 1, 2, 0, 2, 3]}]})",
                      y);
        EXPECT_EQ(pixel(render(loadScene(buf)).image, 0, 0).r, expected) << "seen from y = " << y;
    }
}

// Its determinism across threads is checked in determinism_test.cpp.

}  // namespace
