// SPDX-License-Identifier: Apache-2.0
// Radiance of the point and spot lights at known distances and angles: POV-Ray's distance fade
// 2 / (1 + (d / fade_distance)^fade_power), sampled from the plugin and seen in a render, and the
// spot cone's smooth step and tightness.
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using glint::Colour;
using glint::Vec3f;

glint::LightSample sampleLight(const std::string& type, const std::string& params, Vec3f p) {
    auto object = glint::test::createObject(glint::Kind::Light, type, params);
    auto* light = dynamic_cast<const glint::Light*>(object.get());
    EXPECT_NE(light, nullptr) << type;
    glint::LightSample s;
    if (light) {
        EXPECT_TRUE(light->sample(p, {0.5f, 0.5f}, &s)) << type << " does not reach " << p.x;
    }
    return s;
}

void expectColour(const Colour& got, const Colour& expected, const std::string& what) {
    EXPECT_FLOAT_EQ(got.r, expected.r) << what;
    EXPECT_FLOAT_EQ(got.g, expected.g) << what;
    EXPECT_FLOAT_EQ(got.b, expected.b) << what;
}

TEST(LightFade, PointLightFadesAsPovRay) {
    // A light of colour (1, 0.5, 0.25) x intensity 2 at the origin, sampled along +x. Each case:
    // fade_distance d0, fade_power p, distance d, and 2 / (1 + (d / d0)^p) worked out by hand.
    struct Case {
        float d0, power, d, attenuation;
    };
    const Case cases[] = {
        {2, 2, 2, 1.f},         // at the fade distance: exactly the unfaded colour
        {2, 2, 4, 0.4f},        // 2 / (1 + 4)
        {2, 2, 1, 1.6f},        // closer than d0 is brighter: 2 / (1 + 1/4)
        {2, 1, 6, 0.5f},        // linear fade: 2 / (1 + 3)
        {2, 3, 4, 2.f / 9},     // cubic: 2 / (1 + 8)
        {0.5f, 2, 1.5f, 0.2f},  // 2 / (1 + 9)
    };
    const Colour unfaded{2, 1, 0.5f};
    for (const Case& c : cases) {
        char params[256];
        std::snprintf(params, sizeof params,
                      R"({"colour": [1, 0.5, 0.25], "intensity": 2, "fade_distance": %.9g,
                          "fade_power": %.9g})",
                      c.d0, c.power);
        glint::LightSample s = sampleLight("point", params, {c.d, 0, 0});
        std::string what = "d0 " + std::to_string(c.d0) + ", power " + std::to_string(c.power) +
                           ", distance " + std::to_string(c.d);
        expectColour(s.radiance, unfaded * c.attenuation, what);
        EXPECT_FLOAT_EQ(s.distance, c.d) << what;
        EXPECT_EQ(s.wi, Vec3f(-1, 0, 0)) << what;
    }
}

TEST(LightFade, FadePowerDefaultsToTwoAndNoFadeDistanceMeansNoFade) {
    // fade_power defaults to 2 (POV-Ray's default is 2 too): 2 / (1 + (3 / 1)^2) = 0.2.
    expectColour(sampleLight("point", R"({"fade_distance": 1})", {0, 3, 0}).radiance, Colour(0.2f),
                 "default fade_power");
    // Without fade_distance POV-Ray lights do not fall off at all, however far.
    for (float d : {0.5f, 1.f, 1000.f})
        expectColour(
            sampleLight("point", R"({"intensity": 3, "fade_power": 1})", {0, 0, d}).radiance,
            Colour(3), "no fade at " + std::to_string(d));
}

TEST(LightFade, RenderedDiffusePlaneUnderAFadingLight) {
    // A diffuse white floor (no ambient) seen straight down through one orthographic pixel; the
    // light 4 above the centre, fade_distance 2, fade_power 2: attenuation 2 / (1 + 4) = 0.4, so
    // the pixel is diffuse 0.6 x cos 1 x 0.4 = 0.24 per unit of light colour.
    auto scene = glint::test::loadScene(R"({
      "render": {"resolution": [1, 1]},
      "camera": {"type": "orthographic", "position": [0, 1, 0], "look_at": [0, 0, 0],
                 "up": [0, 0, -1], "height": 0.001},
      "materials": [{"name": "floor", "type": "classic", "pigment": [1, 1, 1], "ambient": 0,
                     "diffuse": 0.6}],
      "lights": [{"type": "point", "position": [0, 4, 0], "colour": [1, 0.5, 0.25],
                  "fade_distance": 2, "fade_power": 2}],
      "shapes": [{"type": "mesh", "material": "floor",
                  "positions": [[-1, 0, -1], [1, 0, -1], [1, 0, 1], [-1, 0, 1]],
                  "indices": [0, 2, 1, 0, 3, 2]}]
    })");
    Colour c = glint::test::pixel(glint::test::render(scene).image, 0, 0);
    expectColour(c, Colour(1, 0.5f, 0.25f) * 0.24f, "rendered floor");
}

TEST(LightFade, SpotLightConeIsASmoothStepInTheCosine) {
    // A spot at the origin pointing down -y; a point at (x, -1, 0) is atan(x) off the axis.
    // radius 30, falloff 60: inside 30 degrees full, beyond 60 nothing, between them POV-Ray's
    // cubic t^2 (3 - 2 t) in t = (cos a - cos 60) / (cos 30 - cos 60).
    const std::string spot = R"({"point_at": [0, -1, 0], "colour": [1, 0.5, 0.25],
                                 "intensity": 2, "radius": 30, "falloff": 60)";
    const Colour full{2, 1, 0.5f};
    // On the axis and at 20 degrees: fully lit, the light does not fall off with distance.
    expectColour(sampleLight("spot", spot + "}", {0, -7, 0}).radiance, full, "on the axis");
    expectColour(sampleLight("spot", spot + "}", {std::tan(glint::radians(20.f)), -1, 0}).radiance,
                 full, "20 degrees");
    // At 45 degrees: t = (0.70711 - 0.5) / (0.86603 - 0.5) = 0.565826, k = 0.598169 (by hand).
    glint::LightSample s = sampleLight("spot", spot + "}", {1, -1, 0});
    EXPECT_NEAR(s.radiance.r, 2 * 0.598169f, 2e-6f);  // k is given to 6 digits
    EXPECT_NEAR(s.radiance.g, 0.598169f, 1e-6f);
    EXPECT_FLOAT_EQ(s.distance, std::sqrt(2.f));
    // Beyond the falloff the spot does not reach the point at all.
    auto object = glint::test::createObject(glint::Kind::Light, "spot", spot + "}");
    glint::LightSample outside;
    EXPECT_FALSE(
        dynamic_cast<const glint::Light&>(*object).sample({2, -1, 0}, {0.5f, 0.5f}, &outside));
    // tightness 2 inside the fully lit cone: k = cos^2 45 = 1/2.
    const std::string tight = R"({"point_at": [0, -1, 0], "radius": 50, "falloff": 60,
                                  "tightness": 2})";
    EXPECT_FLOAT_EQ(sampleLight("spot", tight, {1, -1, 0}).radiance.r, 0.5f);
}

// POV-Ray's cones past 90 degrees: radius 50, falloff 100 steps in the cosine between
// cos 100 = -0.173648 and cos 50 = 0.642788, and nothing lights behind the spot.
TEST(LightFade, ASpotWiderThanAHemisphereStepsInTheCosineAndLightsNothingBehind) {
    const std::string spot = R"({"point_at": [0, -1, 0], "radius": 50, "falloff": 100})";
    // At 70 degrees: t = (0.342020 + 0.173648) / (0.642788 + 0.173648) = 0.631609,
    // k = t^2 (3 - 2 t) = 0.692855 (by hand).
    float x = std::tan(glint::radians(70.f));
    EXPECT_NEAR(sampleLight("spot", spot, {x, -1, 0}).radiance.r, 0.692855f, 2e-6f);
    // 95 degrees off the axis, inside the falloff but behind the light: not reached.
    auto object = glint::test::createObject(glint::Kind::Light, "spot", spot);
    glint::LightSample behind;
    EXPECT_FALSE(dynamic_cast<const glint::Light&>(*object).sample(
        {std::sin(glint::radians(95.f)), -std::cos(glint::radians(95.f)), 0}, {0.5f, 0.5f},
        &behind));
}

// inverse_square makes a spot physical, as it does a point light: radiant intensity in W/sr,
// irradiance intensity / d^2 (a delta light's sample radiance is that over pi), the cone's
// smooth step still applied.
TEST(LightFade, InverseSquareSpotFallsOffWithDistance) {
    const std::string spot = R"({"point_at": [0, -1, 0], "colour": [1, 0.5, 0.25],
                                 "intensity": 8, "radius": 30, "falloff": 60,
                                 "inverse_square": true})";
    float pi = glint::kPi;
    for (float d : {1.f, 2.f, 7.f})
        expectColour(sampleLight("spot", spot, {0, -d, 0}).radiance,
                     Colour{8, 4, 2} * (1 / (pi * d * d)), "on the axis at " + std::to_string(d));
    // At 45 degrees, distance sqrt 2: the same smooth-step factor as without inverse_square.
    glint::LightSample s = sampleLight("spot", spot, {1, -1, 0});
    EXPECT_NEAR(s.radiance.r * pi * 2, 8 * 0.598169f, 2e-5f);
}

}  // namespace
