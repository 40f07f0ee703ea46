// SPDX-License-Identifier: Apache-2.0
// The path tracer against closed forms: a white furnace, a grey sphere in a uniform
// environment, a Lambert plane under a point light, and its determinism across threads.
#include "irradiance.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace {

using glint::Colour;
using glint::test::loadScene;
using glint::test::pixel;
using glint::test::polygonIrradiance;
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

TEST(PathTracer, ClearcoatedBlackSphereReflectsTheCoatsFresnel) {
    // A black pbr sphere that reflects nothing of its own (specular 0) under a smooth coat, in
    // an environment of radiance 1: a point at angle theta from the view reflects the coat's
    // clearcoat F(cos theta), Schlick's of ior 1.5, 0.04 head-on. Seen through one orthographic
    // pixel kPixel wide, whose normals span kPixel / cos theta radians around the centre's, over
    // which F changes by at most its slope 5 (1 - f0) (1 - cos)^4 sin per radian.
    constexpr double kPixel = 1e-4;
    for (double clearcoat : {1.0, 0.5})
        for (double x : {0.0, 0.866}) {
            char buf[1024];
            std::snprintf(buf, sizeof buf, R"({"render": {"resolution": [1, 1], "spp": 4},
              "camera": {"type": "orthographic", "position": [%.9g, 0, 5],
                         "look_at": [%.9g, 0, 0], "height": %.9g},
              "integrator": {"type": "path"},
              "lights": [{"type": "environment", "colour": 1}],
              "materials": [{"name": "m", "type": "pbr", "base_colour": 0, "specular": 0,
                             "clearcoat": %.9g, "clearcoat_roughness": 0}],
              "shapes": [{"type": "sphere", "radius": 1, "material": "m"}]})",
                          x, x, kPixel, clearcoat);
            double cosTheta = std::sqrt(1 - x * x), m = 1 - cosTheta;
            double expected = clearcoat * (0.04 + 0.96 * std::pow(m, 5));
            double slope = 5 * 0.96 * std::pow(m, 4) * x;
            Colour c = pixel(render(loadScene(buf)).image, 0, 0);
            double tolerance = clearcoat * slope * kPixel / cosTheta + 1e-6;
            EXPECT_NEAR(c.r, expected, tolerance) << "clearcoat " << clearcoat << " at x " << x;
            EXPECT_EQ(c.r, c.g);
            EXPECT_EQ(c.r, c.b);
        }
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
    // strategy that double counted or dropped its share would be off by tens of percent. Light
    // sampling takes 4096 samples (3% is then six of its standard deviations): at 1024 the
    // per-(pixel, sample) random streams gave +3.07% with seed 0, and other seeds +-4%, while
    // 65536 samples agree with the closed form to 0.1%.
    double expected = 0.5 / glint::kPiD * irradianceUnderSquare(1, 10);
    for (auto [strategy, spp, tolerance] :
         {std::tuple{"light", 4096, 0.03}, std::tuple{"mis", 1024, 0.03},
          std::tuple{"bsdf", 16384, 0.03}}) {
        Colour c = pixel(render(loadScene(squareLightOverPlane(1, strategy, spp))).image, 0, 0);
        EXPECT_NEAR(c.r, expected, tolerance * expected) << strategy;
    }
}

TEST(PathTracer, AreaLightSeenNearlyEdgeOnIsNotShadowedByItself) {
    // A wall point 0.05 under the plane of a 2 x 2 emitter facing down, 0.5 to its side: every
    // shadow ray meets the emitter's plane at a grazing angle, just where it ends. Before the
    // shadow ray ignored the triangle it was aimed at, rounding in the triangle test made the
    // emitter hide a third of its own light there.
    glint::Vec3d p{-1.5, 0.95, 0}, n{1, 0, 0};
    double expected = 0.5 / glint::kPiD *
                      polygonIrradiance({{-1, 1, -1}, {1, 1, -1}, {1, 1, 1}, {-1, 1, 1}}, p, n, 10);
    for (const char* strategy : {"light", "mis"}) {
        char buf[2048];
        std::snprintf(buf, sizeof buf, R"({"render": {"resolution": [1, 1], "spp": 65536},
          "camera": {"type": "orthographic", "position": [2, 0.95, 0], "look_at": [-1.5, 0.95, 0],
                     "height": 0.001},
          "integrator": {"type": "path", "max_depth": 1, "strategy": "%s"},
          "materials": [{"name": "lamp", "type": "emissive", "radiance": 10},
                        {"name": "m", "type": "diffuse", "reflectance": 0.5}],
          "shapes": [{"type": "mesh", "material": "lamp",
                      "positions": [[-1, 1, -1], [1, 1, -1], [1, 1, 1], [-1, 1, 1]],
                      "indices": [0, 1, 2, 0, 2, 3]},
                     {"type": "mesh", "material": "m",
                      "positions": [[-1.5, -2, -2], [-1.5, 2, -2], [-1.5, 2, 2], [-1.5, -2, 2]],
                      "indices": [0, 1, 2, 0, 2, 3]}]})",
                      strategy);
        Colour c = pixel(render(loadScene(buf)).image, 0, 0);
        // Seen this obliquely the estimate is noisy: two seeds land 1.5% either side. A third
        // of the light lost is far outside the tolerance.
        EXPECT_NEAR(c.r, expected, 0.05 * expected) << strategy;
    }
}

TEST(PathTracer, StatisticsCountVerticesRouletteAndLightSamples) {
    // A closed white box lit by a point light: every camera ray hits, and every path bounces
    // until roulette or the depth limit ends it.
    auto stats = [](int rrDepth) {
        char buf[2048];
        std::snprintf(buf, sizeof buf, R"({"render": {"resolution": [8, 8], "spp": 4},
          "camera": {"type": "perspective", "position": [0, 0, 0], "look_at": [0, 0, -1]},
          "integrator": {"type": "path", "max_depth": 4, "rr_depth": %d},
          "lights": [{"type": "point", "position": [0, 0.5, 0]}],
          "materials": [{"name": "m", "type": "diffuse", "reflectance": 0.5}],
          "shapes": [{"type": "box", "material": "m", "min": [-1, -1, -1], "max": [1, 1, 1]}]})",
                      rrDepth);
        return render(loadScene(buf)).stats;
    };
    glint::RayStats noRoulette = stats(100);
    // Without roulette every path has max_depth + 1 = 5 vertices (the box is closed), and a
    // light sample at each of the first four.
    EXPECT_EQ(noRoulette.camera, 256u);
    EXPECT_EQ(noRoulette.pathVertices, 256u * 5);
    EXPECT_EQ(noRoulette.lightSamples, 256u * 4);
    EXPECT_EQ(noRoulette.rouletteTerminations, 0u);
    // With roulette from the first bounce on, albedo 0.5 ends about half the paths at each
    // vertex: shorter paths, and every one that is not at the depth limit ended by roulette.
    glint::RayStats roulette = stats(1);
    EXPECT_GT(roulette.rouletteTerminations, 64u);
    EXPECT_LT(roulette.pathVertices, noRoulette.pathVertices);
    EXPECT_GE(roulette.pathVertices, roulette.camera);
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

TEST(PathTracer, AReflectiveLampAddsWhatItReflectsToWhatItEmits) {
    // A dim lamp panel emitting 1e-5 downwards, seen straight on from below, with a point
    // light 1 below its centre (POV-Ray units: a white matte surface facing it shows 1). The
    // lamp is that dim so that next-event estimation all but always picks the point light (in
    // proportion to power: 0.5 / (1 - 3e-6) when it does). Without a reflectance it shows
    // 1e-5; with 0.5, mi.cornell_box()'s kind of lamp, 1e-5 + 0.5; seen from above, with the
    // light above, it emits nothing and reflects 0.5 (Lambert is two-sided).
    struct Case {
        double eye, light;
        const char* reflectance;
        float expected;
    };
    for (const Case& c :
         {Case{-5, -1, "0", 1e-5f}, Case{-5, -1, "0.5", 0.50001f}, Case{5, 1, "0.5", 0.5f}}) {
        char buf[1024];
        std::snprintf(buf, sizeof buf, R"({"render": {"resolution": [1, 1]},
          "camera": {"type": "orthographic", "position": [0, %g, 0], "look_at": [0, 0, 0],
                     "up": [0, 0, -1], "height": 0.001},
          "integrator": {"type": "path", "max_depth": 1},
          "lights": [{"type": "point", "position": [0, %g, 0]}],
          "materials": [{"name": "lamp", "type": "emissive", "radiance": 1e-5,
                         "reflectance": %s}],
          "shapes": [{"type": "mesh", "material": "lamp",
                      "positions": [[-1, 0, -1], [1, 0, -1], [1, 0, 1], [-1, 0, 1]],
                      "indices": [0, 1, 2, 0, 2, 3]}]})",
                      c.eye, c.light, c.reflectance);
        // Within the pixel's half-width of 0.0005 cos theta is 1 to within 1e-6.
        EXPECT_NEAR(pixel(render(loadScene(buf)).image, 0, 0).r, c.expected, 1e-5f)
            << "reflectance " << c.reflectance << " seen from y = " << c.eye;
    }
}

// An emitter of radiance 10 above a plane of albedo 0.5, its centre at height 1 over the
// plane's origin, which one pixel looks at from the side.
std::string analyticLightOverPlane(const std::string& emitter, const char* strategy, int spp) {
    char buf[2048];
    std::snprintf(buf, sizeof buf, R"({"render": {"resolution": [1, 1], "spp": %d},
      "camera": {"type": "orthographic", "position": [4, 0.2, 0], "look_at": [0, 0, 0],
                 "height": 0.001},
      "integrator": {"type": "path", "max_depth": 1, "strategy": "%s"},
      "materials": [{"name": "lamp", "type": "emissive", "radiance": 10},
                    {"name": "m", "type": "diffuse", "reflectance": 0.5}],
      "shapes": [%s,
                 {"type": "mesh", "material": "m",
                  "positions": [[-10, 0, -10], [10, 0, -10], [10, 0, 10], [-10, 0, 10]],
                  "indices": [0, 2, 1, 0, 3, 2]}]})",
                  spp, strategy, emitter.c_str());
    return buf;
}

TEST(PathTracer, EmissiveSpheresAndDisksAreLightsThatMatchTheirClosedForms) {
    // A sphere of radius R seen from a point whose normal points at its centre, h away,
    // delivers E = pi L (R / h)^2; a disk of radius R facing the point on its axis
    // E = pi L R^2 / (h^2 + R^2). The plane then shows 0.5 / pi E. The sphere is scaled
    // uniformly and rotated (a similarity: still sampled by its cone), and once stretched, which
    // leaves it to BSDF sampling alone: every strategy must agree with the closed form either way.
    struct Case {
        const char* what;
        std::string emitter;
        double expected;
        bool light;  // sampled by next-event estimation
    };
    const double R = 0.25;
    const Case cases[] = {
        {"sphere", R"({"type": "sphere", "material": "lamp", "radius": 0.125,
                       "transform": [{"rotate_x": 30}, {"scale": 2}, {"translate": [0, 1, 0]}]})",
         0.5 * 10 * R * R, true},
        {"disk", R"({"type": "disk", "material": "lamp", "radius": 0.25, "normal": [0, -1, 0],
                     "center": [0, 1, 0]})",
         0.5 * 10 * R * R / (1 + R * R), true},
        {"stretched sphere",
         R"({"type": "sphere", "material": "lamp", "radius": 0.25,
             "transform": [{"scale": [1, 1, 1.0000001]}, {"translate": [0, 1, 0]}]})",
         0.5 * 10 * R * R, false},
    };
    for (const Case& c : cases) {
        glint::SceneDescription scene = loadScene(analyticLightOverPlane(c.emitter, "mis", 1));
        EXPECT_EQ(scene.lights.size(), c.light ? 1u : 0u) << c.what;
        for (std::string strategy : {"mis", "light", "bsdf"}) {
            if (!c.light && strategy == "light") continue;  // nothing to sample
            // BSDF sampling alone reaches the emitter with probability (R / h)^2 = 1/16 per
            // sample: 2^18 samples give it a standard deviation of 0.75%, allowed 3.3 of them;
            // light sampling has almost no noise.
            const bool bsdfOnly = strategy == "bsdf" || !c.light;
            Colour v = pixel(render(loadScene(analyticLightOverPlane(c.emitter, strategy.c_str(),
                                                                     bsdfOnly ? 1 << 18 : 4096)))
                                 .image,
                             0, 0);
            EXPECT_NEAR(v.r, c.expected, (bsdfOnly ? 0.025 : 0.005) * c.expected)
                << c.what << ", " << strategy;
        }
    }
}

// Polygon "points" as JSON.
std::string pointsJson(const std::vector<glint::Vec3d>& points) {
    std::string s = "[";
    for (size_t i = 0; i < points.size(); ++i) {
        char buf[128];
        std::snprintf(buf, sizeof buf, "%s[%.9g, %.9g, %.9g]", i ? ", " : "", points[i].x,
                      points[i].y, points[i].z);
        s += buf;
    }
    return s + "]";
}

TEST(PathTracer, EmissiveRectanglesAndParallelogramsAreLightsThatMatchTheirClosedForms) {
    // Polygons of four points over the plane of analyticLightOverPlane, against Lambert's
    // contour formula (polygonIrradiance): a tilted rectangle off to the side (sampled by its
    // spherical rectangle), a square so small and far that it subtends 1.1e-7 sr (below the
    // 1.9e-7 where the spherical rectangle hands over to area sampling), a parallelogram that
    // is not a rectangle (by area), and a trapezoid, which is no light (BSDF sampling alone);
    // and a rectangle in the plane of its object space's origin, placed by a translation.
    // The points are decimals, which float rounds: the shapes are recognised within that.
    struct Case {
        const char* what;
        glint::Vec3d corner, ex, ey;
        bool light;
        bool tiny;        // too small for BSDF sampling to find
        double lift = 0;  // placed this far up by a translation
    };
    const Case cases[] = {
        {"rectangle", {-0.2, 0.6, -0.5}, {0.8, 0, 0}, {0, 0.3, 0.6}, true, false},
        {"far square", {-0.0005, 3, -0.0005}, {0.001, 0, 0}, {0, 0, 0.001}, true, true},
        {"parallelogram", {-0.5, 0.8, -0.4}, {0.8, 0, 0}, {0.3, 0, 0.7}, true, false},
        {"trapezoid", {-0.5, 0.8, -0.4}, {0.8, 0, 0}, {0.3, 0, 0.7}, false, false},
        {"placed rectangle", {-0.4, 0, -0.3}, {0.8, 0, 0}, {0, 0, 0.6}, true, false, 0.9},
    };
    for (const Case& c : cases) {
        // Counter-clockwise seen from below: the emitting side faces the plane's origin.
        std::vector<glint::Vec3d> v = {c.corner, c.corner + c.ex, c.corner + c.ex + c.ey,
                                       c.corner + c.ey};
        if (!c.light) v[2] = v[2] + c.ex * 0.5;  // one side longer than its opposite
        char placement[96];
        std::snprintf(placement, sizeof placement, R"(, "transform": [{"translate": [0, %g, 0]}])",
                      c.lift);
        std::string emitter = R"({"type": "polygon", "material": "lamp", "points": )" +
                              pointsJson(v) + (c.lift != 0 ? placement : "") + "}";
        for (glint::Vec3d& p : v) p.y += c.lift;
        double expected = 0.5 / glint::kPiD * polygonIrradiance(v, {0, 0, 0}, {0, 1, 0}, 10);
        glint::SceneDescription scene = loadScene(analyticLightOverPlane(emitter, "mis", 1));
        ASSERT_EQ(scene.lights.size(), c.light ? 1u : 0u) << c.what;
        if (c.light) {
            // Light selection by power: pi L per unit area (one-sided); the placed rectangle's
            // power is found from a point off its plane, where its object space's origin sees
            // nothing of it. Within a few float roundings of the area and the product.
            double area = glint::length(glint::cross(c.ex, c.ey));
            EXPECT_NEAR(scene.lights[0]->power(glint::Bounds3f{}), glint::kPiD * 10 * area,
                        1e-6 * glint::kPiD * 10 * area)
                << c.what;
            // Uniform in solid angle, the rectangle's density is the same for every sample (1 /
            // its solid angle); by area it follows d^2 / cos from point to point.
            float lo = INFINITY, hi = 0;
            for (float ux : {0.125f, 0.375f, 0.625f, 0.875f})
                for (float uy : {0.125f, 0.375f, 0.625f, 0.875f}) {
                    glint::LightSample ls;
                    ASSERT_TRUE(scene.lights[0]->sample({0, 0, 0}, {ux, uy}, &ls));
                    lo = std::min(lo, ls.pdf);
                    hi = std::max(hi, ls.pdf);
                }
            const bool bySolidAngle = std::string(c.what).ends_with("rectangle");
            EXPECT_EQ(lo == hi, bySolidAngle) << c.what << ": densities " << lo << " to " << hi;
        }
        for (std::string strategy : {"mis", "light", "bsdf"}) {
            if (!c.light && strategy == "light") continue;  // nothing to sample
            if (c.tiny && strategy == "bsdf") continue;     // nothing found
            // BSDF sampling alone hits these with probability 0.19 to 0.24: at 2^18 samples
            // the rectangle's estimate spreads by 0.6% over seeds (theory, independent samples:
            // 0.4%), allowed four times that. Light sampling at 4096 samples is within 0.1%.
            const bool bsdfOnly = strategy == "bsdf" || !c.light;
            Colour px = pixel(render(loadScene(analyticLightOverPlane(emitter, strategy.c_str(),
                                                                      bsdfOnly ? 1 << 18 : 4096)))
                                  .image,
                              0, 0);
            EXPECT_NEAR(px.r, expected, (bsdfOnly ? 0.025 : 0.005) * expected)
                << c.what << ", " << strategy;
        }
    }
}

// A water ball (index 1.33) in front of emissive stripes, with a marble of index `marbleIor`
// in its middle (none at 0), seen by an orthographic camera through the path tracer.
glint::Image marbleInWater(double marbleIor) {
    std::string marble =
        marbleIor > 0 ? R"(, {"type": "sphere", "material": "marble", "radius": 0.5})" : "";
    char buf[4096];
    std::snprintf(buf, sizeof buf, R"({"render": {"resolution": [32, 32], "spp": 256},
      "camera": {"type": "orthographic", "position": [0, 0, 5], "look_at": [0, 0, 0],
                 "height": 2.2},
      "integrator": {"type": "path", "max_depth": 32},
      "materials": [{"name": "lamp", "type": "emissive", "radiance": 1},
                    {"name": "water", "type": "dielectric", "ior": 1.33},
                    {"name": "marble", "type": "dielectric", "ior": %.9g}],
      "shapes": [{"type": "sphere", "material": "water", "radius": 1}%s,
                 {"type": "mesh", "material": "lamp", "positions":
                   [[-1.2, -2, -3], [-0.8, -2, -3], [-0.8, 2, -3], [-1.2, 2, -3],
                    [-0.4, -2, -3], [0, -2, -3], [0, 2, -3], [-0.4, 2, -3],
                    [0.4, -2, -3], [0.8, -2, -3], [0.8, 2, -3], [0.4, 2, -3]],
                  "indices": [0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7, 8, 9, 10, 8, 10, 11]}]})",
                  marbleIor > 0 ? marbleIor : 1.0, marble.c_str());
    return render(loadScene(buf)).image;
}

double meanAbsoluteDifference(const glint::Image& a, const glint::Image& b) {
    double sum = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4) sum += std::abs(a.rgba[i] - b.rgba[i]);
    return sum / (double(a.rgba.size()) / 4);
}

TEST(PathTracer, NestedDielectricsRefractByTheRatioOfTheirIndices) {
    // A marble of water's own index inside the water is no boundary at all (1.33 / 1.33 = 1):
    // the image is the water ball's alone, but for the noise of the Fresnel reflections
    // (measured: a mean absolute difference of 0.002 at 256 spp). Were every boundary taken
    // against air, it would bend light as a 1.33 lens inside the ball (0.12); a glass marble
    // (1.5 / 1.33) does visibly (0.10).
    const glint::Image water = marbleInWater(0);
    const double matched = meanAbsoluteDifference(water, marbleInWater(1.33));
    const double glass = meanAbsoluteDifference(water, marbleInWater(1.5));
    EXPECT_LT(matched, 0.01);
    EXPECT_GT(glass, 0.05);
}

// Its determinism across threads is checked in determinism_test.cpp.

}  // namespace
