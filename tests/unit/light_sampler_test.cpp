// SPDX-License-Identifier: Apache-2.0
// The path tracer's light samplers ("light_sampler": "power", "bvh" or "auto") on a ceiling of many
// small emissive squares: both converge to Lambert's closed form, the BVH with less error at
// equal samples, and the BVH's images are the same on any number of threads.
#include "irradiance.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

using glint::Vec3d;
using glint::test::loadScene;
using glint::test::pixel;
using glint::test::polygonIrradiance;
using glint::test::render;

constexpr int kGrid = 16;         // squares along each side of the ceiling
constexpr double kSide = 0.1;     // of each square
constexpr double kHeight = 1;     // of the ceiling over the floor
constexpr double kRadiance = 10;  // of each square
constexpr double kReflectance = 0.5;

// The squares, one unit apart, centred on the origin, counter-clockwise seen from below.
std::vector<std::vector<Vec3d>> squares() {
    std::vector<std::vector<Vec3d>> out;
    for (int j = 0; j < kGrid; ++j)
        for (int i = 0; i < kGrid; ++i) {
            double x = i - (kGrid - 1) / 2.0, z = j - (kGrid - 1) / 2.0, h = kSide / 2;
            out.push_back({{x - h, kHeight, z - h},
                           {x + h, kHeight, z - h},
                           {x + h, kHeight, z + h},
                           {x - h, kHeight, z + h}});
        }
    return out;
}

// The ceiling as one mesh of 2 * 16^2 = 512 emissive triangles over a diffuse floor, seen by
// `camera`, with max_depth 1 (direct light only: the closed form's).
std::string ceilingScene(const std::string& camera, const char* sampler, const char* strategy,
                         int spp, int threads = 0) {
    const bool onePixel = camera.find("orthographic") != std::string::npos;
    std::string positions, indices;
    int v = 0;
    for (const auto& sq : squares()) {
        for (const Vec3d& p : sq) {
            char buf[96];
            std::snprintf(buf, sizeof buf, "%s[%.9g, %.9g, %.9g]", v ? ", " : "", p.x, p.y, p.z);
            positions += buf;
            ++v;
        }
        int b = v - 4;
        char buf[96];
        std::snprintf(buf, sizeof buf, "%s%d, %d, %d, %d, %d, %d", b ? ", " : "", b, b + 1, b + 2,
                      b, b + 2, b + 3);
        indices += buf;
    }
    char head[1024];
    std::snprintf(head, sizeof head,
                  R"({"render": {"resolution": [%d, %d], "spp": %d, "threads": %d},
      "camera": %s,
      "integrator": {"type": "path", "max_depth": 1, "light_sampler": "%s", "strategy": "%s"},
      "materials": [{"name": "lamp", "type": "emissive", "radiance": %g},
                    {"name": "m", "type": "diffuse", "reflectance": %g}],)",
                  onePixel ? 1 : 16, onePixel ? 1 : 16, spp, threads, camera.c_str(), sampler,
                  strategy, kRadiance, kReflectance);
    return std::string(head) + R"("shapes": [{"type": "mesh", "material": "lamp", "positions": [)" +
           positions + R"(], "indices": [)" + indices + R"(]},
        {"type": "mesh", "material": "m",
         "positions": [[-20, 0, -20], [20, 0, -20], [20, 0, 20], [-20, 0, 20]],
         "indices": [0, 2, 1, 0, 3, 2]}]})";
}

// One pixel looking at the floor point (x, 0, z) from the side, under the ceiling.
std::string pointCamera(double x, double z) {
    char buf[256];
    std::snprintf(buf, sizeof buf, R"({"type": "orthographic", "position": [%g, 0.2, %g],
                 "look_at": [%g, 0, %g], "height": 0.001})",
                  x + 4, z, x, z);
    return buf;
}

// A 16 x 16 view straight down from just under the ceiling, 2.7 units of floor across.
const char* kViewCamera = R"({"type": "perspective", "position": [0.3, 0.5, 0.2],
                 "look_at": [0.3, 0, 0.2], "up": [0, 0, -1], "fov": 140})";

TEST(LightSampler, BothSamplersConvergeToTheClosedFormUnderManyLights) {
    // The floor shows reflectance / pi times the sum of the squares' irradiances (Lambert's
    // formula for each) at two points: under a square and between four. Light sampling alone
    // and MIS, with either sampler: the power sampler spreads its samples over all 512
    // triangles, most of them far off, and is off by 12% at 4096 samples; at 65536 it is within
    // 1.2% (measured), the BVH at 4096 within 1.1%, allowed 4%. A pmf that did not match the
    // choices, or a triangle sampled with the whole mesh's density, is off by far more.
    for (auto [x, z] : {std::pair{0.5, 0.5}, std::pair{0.0, 0.0}}) {
        double E = 0;
        for (const auto& sq : squares())
            E += polygonIrradiance(sq, {x, 0, z}, {0, 1, 0}, kRadiance);
        double expected = kReflectance / glint::kPiD * E;
        for (const char* sampler : {"power", "bvh"})
            for (const char* strategy : {"light", "mis"}) {
                const bool power = std::string(sampler) == "power";
                double got = pixel(render(loadScene(ceilingScene(pointCamera(x, z), sampler,
                                                                 strategy, power ? 65536 : 4096)))
                                       .image,
                                   0, 0)
                                 .r;
                EXPECT_NEAR(got, expected, 0.04 * expected)
                    << sampler << ", " << strategy << " at " << x << ", " << z;
            }
    }
}

// The relative mean squared error of `image` against `reference`, whose every pixel is lit.
double relMse(const glint::Image& image, const glint::Image& reference) {
    double sum = 0;
    for (size_t i = 0; i < image.rgba.size(); i += 4) {
        double d = image.rgba[i] - reference.rgba[i];
        sum += d * d / (double(reference.rgba[i]) * reference.rgba[i]);
    }
    return sum / (double(image.rgba.size()) / 4);
}

TEST(LightSampler, TheBvhHasTheLowerErrorAtEqualSamplesWhereLightsAreSpreadOut) {
    // Each floor point is lit mostly by the few squares nearest it; choosing by power spends
    // almost every sample on the other 500 triangles. At 16 samples per pixel against a 1024
    // sample BVH reference the BVH's relative MSE is 0.056 of power's (measured; README). The
    // reference's own error (1/64 of the BVH's at 16) raises both alike, and the estimate of
    // each relMSE from 256 pixels varies by about 10%: a bound of 1/4 holds far from noise and
    // fails for any BVH that does not at least quarter the error.
    glint::Image reference = render(loadScene(ceilingScene(kViewCamera, "bvh", "mis", 1024))).image;
    for (size_t i = 0; i < reference.rgba.size(); i += 4) ASSERT_GT(reference.rgba[i], 0.f);
    double power =
        relMse(render(loadScene(ceilingScene(kViewCamera, "power", "mis", 16))).image, reference);
    double bvh =
        relMse(render(loadScene(ceilingScene(kViewCamera, "bvh", "mis", 16))).image, reference);
    std::printf("relMSE at 16 spp: power %.4g, bvh %.4g, ratio %.4g\n", power, bvh, bvh / power);
    EXPECT_LT(bvh / power, 0.25);
}

TEST(LightSampler, TheBvhGivesTheSameImageOnAnyNumberOfThreads) {
    // The BVH is built once, in the order of the lights, and the choice at a vertex depends on
    // the vertex alone: one and two threads give the same bits.
    glint::Image one = render(loadScene(ceilingScene(kViewCamera, "bvh", "mis", 4, 1))).image;
    glint::Image two = render(loadScene(ceilingScene(kViewCamera, "bvh", "mis", 4, 2))).image;
    ASSERT_EQ(one.rgba.size(), two.rgba.size());
    EXPECT_EQ(std::memcmp(one.rgba.data(), two.rgba.data(), one.rgba.size() * sizeof(float)), 0);
}

// "auto" is the BVH from 256 bounded light parts on: the ceiling's 512 triangles render as with
// "bvh", bit for bit, and one emissive square (2 triangles) as with "power".
TEST(LightSampler, AutoTakesTheBvhForManyEmittersAndPowerForFew) {
    auto image = [](const std::string& scene) { return render(loadScene(scene), 1).image; };
    auto same = [](const glint::Image& a, const glint::Image& b) {
        return a.rgba.size() == b.rgba.size() &&
               std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(float)) == 0;
    };
    glint::Image autoMany = image(ceilingScene(kViewCamera, "auto", "mis", 2, 1));
    EXPECT_TRUE(same(autoMany, image(ceilingScene(kViewCamera, "bvh", "mis", 2, 1))));
    EXPECT_FALSE(same(autoMany, image(ceilingScene(kViewCamera, "power", "mis", 2, 1))));
    // The same ceiling with one square left: under the threshold.
    std::string one = ceilingScene(kViewCamera, "auto", "mis", 2, 1);
    std::string onePower = ceilingScene(kViewCamera, "power", "mis", 2, 1);
    std::string oneBvh = ceilingScene(kViewCamera, "bvh", "mis", 2, 1);
    auto keepFirstSquare = [](std::string scene) {
        // The lamp's indices: keep the first square's two triangles.
        size_t at = scene.find(R"("indices": [)") + std::strlen(R"("indices": [)");
        size_t end = scene.find(']', at);
        return scene.replace(at, end - at, "0, 1, 2, 0, 2, 3");
    };
    glint::Image autoOne = image(keepFirstSquare(one));
    EXPECT_TRUE(same(autoOne, image(keepFirstSquare(onePower))));
    EXPECT_FALSE(same(autoOne, image(keepFirstSquare(oneBvh))));
}

TEST(LightSampler, AnUnknownSamplerIsAnErrorNamingTheKey) {
    std::string message =
        glint::test::errorOf([] { loadScene(ceilingScene(pointCamera(0, 0), "tree", "mis", 1)); });
    EXPECT_NE(message.find("light_sampler"), std::string::npos) << message;
    EXPECT_NE(message.find("\"auto\", \"power\" or \"bvh\""), std::string::npos) << message;
}

}  // namespace
