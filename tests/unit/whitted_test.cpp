// SPDX-License-Identifier: Apache-2.0
// The Whitted integrator against closed forms: Lambert + ambient radiance, mirror reflection,
// refraction through a slab, total internal reflection in a prism, recursion limits, shadows
// through transmissive surfaces, and determinism across thread counts.
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace {

using glint::Colour;
using glint::Vec3f;
using glint::test::loadScene;
using glint::test::pixel;
using glint::test::render;

// A quad with corners a, b, c, d (counter-clockwise seen from the side it faces).
std::string quad(Vec3f a, Vec3f b, Vec3f c, Vec3f d, const std::string& material) {
    char buf[512];
    std::snprintf(
        buf, sizeof buf,
        R"({"type": "mesh", "material": "%s", "positions": [[%.9g,%.9g,%.9g],[%.9g,%.9g,%.9g],[%.9g,%.9g,%.9g],[%.9g,%.9g,%.9g]], "indices": [0, 1, 2, 0, 2, 3]})",
        material.c_str(), a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z);
    return buf;
}

TEST(Whitted, DiffuseSphereMatchesClosedForm) {
    // Orthographic view down -z onto a unit sphere lit by a point light on +z; pixel centres
    // map to known (x, y) so each hit point and its Lambert term are known exactly.
    const int n = 9;
    const float height = 2.5f;
    auto scene = loadScene(R"({
      "render": {"resolution": [9, 9]},
      "camera": {"type": "orthographic", "position": [0, 0, 5], "look_at": [0, 0, 0], "height": 2.5},
      "background": [0.25, 0.5, 0.75],
      "ambient_light": [1, 1, 1],
      "materials": [{"name": "m", "type": "classic", "pigment": [0.5, 0.25, 1.0], "ambient": 0.1, "diffuse": 0.6}],
      "lights": [{"type": "point", "position": [1, 2, 10], "colour": [1, 0.5, 2]}],
      "shapes": [{"type": "sphere", "material": "m"}]
    })");
    glint::RenderResult r = render(scene);
    const Colour pigment{0.5f, 0.25f, 1.0f}, light{1, 0.5f, 2};
    const Vec3f lightPos{1, 2, 10};
    int checked = 0;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            double x = (2 * (i + 0.5) / n - 1) * height / 2;
            double y = (1 - 2 * (j + 0.5) / n) * height / 2;
            double z2 = 1 - x * x - y * y;
            Colour got = pixel(r.image, i, j);
            if (z2 <= 0.01) {
                if (z2 < -0.01) {
                    EXPECT_EQ(got, Colour(0.25f, 0.5f, 0.75f));
                }
                continue;
            }
            double z = std::sqrt(z2);
            double lx = lightPos.x - x, ly = lightPos.y - y, lz = lightPos.z - z;
            double ll = std::sqrt(lx * lx + ly * ly + lz * lz);
            double cosL = std::max(0.0, (x * lx + y * ly + z * lz) / ll);
            for (int c = 0; c < 3; ++c) {
                double p = c == 0 ? pigment.r : c == 1 ? pigment.g : pigment.b;
                double li = c == 0 ? light.r : c == 1 ? light.g : light.b;
                double expected = p * 0.1 + p * 0.6 * cosL * li;
                double value = c == 0 ? got.r : c == 1 ? got.g : got.b;
                EXPECT_NEAR(value, expected, 1e-3) << "pixel " << i << "," << j << " channel " << c;
            }
            ++checked;
        }
    EXPECT_GE(checked, 30);
}

TEST(Whitted, MirrorReflectsAKnownColour) {
    // The camera looks down -z at a mirror tilted 45 degrees about x, which sends the rays to -y
    // (down) onto a floor whose colour is pure ambient: the pixel is reflection x that colour.
    auto scene = loadScene(R"({
      "render": {"resolution": [3, 3]},
      "camera": {"type": "orthographic", "position": [0, 0, 5], "look_at": [0, 0, 0], "height": 0.5},
      "materials": [
        {"name": "mirror", "type": "classic", "pigment": [0, 0, 0], "ambient": 0, "diffuse": 0, "reflection": [0.8, 0.6, 0.4]},
        {"name": "red", "type": "classic", "pigment": [1, 0.2, 0.1], "ambient": 1, "diffuse": 0}],
      "shapes": [)" + quad({-1, -1, -1}, {1, -1, -1}, {1, 1, 1}, {-1, 1, 1}, "mirror") +
                           "," + quad({-5, -3, 5}, {5, -3, 5}, {5, -3, -5}, {-5, -3, -5}, "red") +
                           "]}");
    glint::RenderResult r = render(scene);
    Colour c = pixel(r.image, 1, 1);
    EXPECT_NEAR(c.r, 0.8f * 1.0f, 1e-6);
    EXPECT_NEAR(c.g, 0.6f * 0.2f, 1e-6);
    EXPECT_NEAR(c.b, 0.4f * 0.1f, 1e-6);
    EXPECT_EQ(r.stats.reflection, 9u);
}

TEST(Whitted, GlassSlabShiftsTheRayByTheAnalyticOffset) {
    // Ray-level: through the Embree scene, spawning with the SDK's refract() as the integrator
    // does. A slab of thickness h between y = 0 and y = -h; a ray at incidence theta exits
    // parallel to itself, shifted sideways by h sin(theta - theta_t) / cos(theta_t).
    const float h = 0.5f, ior = 1.5f, theta = glint::radians(50);
    auto scene = loadScene(
        R"({"camera": {"type": "perspective"},
      "materials": [{"name": "glass", "type": "classic", "transmission": 1, "ior": 1.5}],
      "shapes": [)" +
        quad({-50, 0, 50}, {50, 0, 50}, {50, 0, -50}, {-50, 0, -50}, "glass") + "," +
        quad({-50, -0.5f, -50}, {50, -0.5f, -50}, {50, -0.5f, 50}, {-50, -0.5f, 50}, "glass") +
        "]}");
    glint::EmbreeScene accel(scene);
    Vec3f d{std::sin(theta), -std::cos(theta), 0};
    glint::Ray ray{Vec3f{0, 1, 0} - d * 0.f, d};
    glint::SurfaceHit top, bottom;
    ASSERT_TRUE(accel.intersect(ray, 1e30f, &top));
    EXPECT_GT(glint::dot(-d, top.ng), 0.f);  // entering through the outward normal
    Vec3f inside;
    ASSERT_TRUE(glint::refract(-d, top.ng, ior, &inside));
    ASSERT_TRUE(accel.intersect(top.spawnRay(inside), 1e30f, &bottom));
    EXPECT_LT(glint::dot(-inside, bottom.ng), 0.f);  // leaving
    Vec3f out;
    ASSERT_TRUE(glint::refract(-inside, -bottom.ng, 1 / ior, &out));
    // Exits parallel to the incoming ray...
    EXPECT_NEAR(out.x, d.x, 1e-6);
    EXPECT_NEAR(out.y, d.y, 1e-6);
    // ... displaced perpendicular to it by the analytic offset.
    double thetaT = std::asin(std::sin(double(theta)) / ior);
    double expected = h * std::sin(double(theta) - thetaT) / std::cos(thetaT);
    Vec3f toExit = bottom.p - top.p;  // the unrefracted line through top.p runs along d
    Vec3f perp = toExit - d * glint::dot(toExit, d);
    EXPECT_NEAR(glint::length(perp), expected, 1e-5);
}

class RefractionThroughSlab : public ::testing::TestWithParam<const char*> {};

TEST_P(RefractionThroughSlab, ShiftsAnEdgeByTheSlabOffset) {
    // Image-level: a red|blue edge at x = 0 on a wall seen through a slab rotated about y. The
    // edge appears shifted by the slab's lateral offset; the integrator does all the tracing.
    // The slab is symmetric in z, so a mirroring transform must leave the image unchanged,
    // whether the mesh is baked into render space or instanced.
    const int width = 400;
    const float viewWidth = 2.0f, h = 0.5f, ior = 1.5f, theta = glint::radians(45);
    std::string slab =
        R"({"type": "mesh", "material": "glass", "positions": [[-5,-5,0.25],[5,-5,0.25],[5,5,0.25],[-5,5,0.25],[-5,-5,-0.25],[-5,5,-0.25],[5,5,-0.25],[5,-5,-0.25]], "indices": [0,1,2, 0,2,3, 4,5,6, 4,6,7], )" +
        std::string(GetParam()) + "}";
    auto scene =
        loadScene(R"({
      "render": {"resolution": [400, 4]},
      "camera": {"type": "orthographic", "position": [0, 0, 5], "look_at": [0, 0, 0], "height": 0.02},
      "materials": [
        {"name": "glass", "type": "classic", "pigment": [0, 0, 0], "ambient": 0, "diffuse": 0, "transmission": 1, "ior": 1.5},
        {"name": "red", "type": "classic", "pigment": [1, 0, 0], "ambient": 1, "diffuse": 0},
        {"name": "blue", "type": "classic", "pigment": [0, 0, 1], "ambient": 1, "diffuse": 0}],
      "shapes": [)" +
                  slab + "," + quad({-10, -1, -3}, {0, -1, -3}, {0, 1, -3}, {-10, 1, -3}, "red") +
                  "," + quad({0, -1, -3}, {10, -1, -3}, {10, 1, -3}, {0, 1, -3}, "blue") + "]}");
    glint::RenderResult r = render(scene);
    // Find the first blue column.
    int edge = -1;
    for (int i = 0; i < width; ++i)
        if (pixel(r.image, i, 1).b > 0.5f) {
            edge = i;
            break;
        }
    ASSERT_GE(edge, 0);
    double pixelSize = viewWidth * 1.0 / width * (400.0 / 4.0) * 0.02 / viewWidth;  // = 0.005
    double xEdge = -1.0 + (edge)*pixelSize;  // left side of that pixel
    double thetaT = std::asin(std::sin(double(theta)) / ior);
    double shift = h * std::sin(double(theta) - thetaT) / std::cos(thetaT);
    // A slab rotated +45 degrees about y shifts rays travelling along -z towards -x, so the
    // edge at x = 0 is seen at x = +shift.
    EXPECT_NEAR(xEdge, shift, pixelSize) << "edge column " << edge;
    EXPECT_EQ(r.stats.refraction, 2u * 400 * 4);
}

INSTANTIATE_TEST_SUITE_P(
    Placements, RefractionThroughSlab,
    ::testing::Values(
        R"("transform": {"rotate_y": 45})",
        R"("transform": [{"scale": [1, 1, -1]}, {"rotate_y": 45}])",
        R"("instances": [[{"scale": [1, 1, -1]}, {"rotate_y": 45}], [{"translate": [0, 0, 100]}]])"));

std::string prismScene(float ior) {
    // A right-angle prism: front face z = 1, side face x = -1, hypotenuse x = z. Rays along -z
    // meet the hypotenuse at 45 degrees, beyond the critical angle for ior 1.5 (41.8 degrees),
    // reflect totally towards -x, leave through the side face and see a green wall. For ior 1.3
    // (critical 50.3 degrees) they refract out of the hypotenuse and see the background.
    char ior_[32];
    std::snprintf(ior_, sizeof ior_, "%.6g", ior);
    return std::string(R"({
      "render": {"resolution": [1, 1]},
      "camera": {"type": "orthographic", "position": [-0.2, 0, 5], "look_at": [-0.2, 0, 0], "height": 0.01},
      "background": [0, 0, 1],
      "integrator": {"type": "whitted", "max_depth": 6},
      "materials": [
        {"name": "glass", "type": "classic", "pigment": [0, 0, 0], "ambient": 0, "diffuse": 0, "transmission": 1, "ior": )") +
           ior_ + R"(},
        {"name": "green", "type": "classic", "pigment": [0, 1, 0], "ambient": 1, "diffuse": 0}],
      "shapes": [)" +
           quad({-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}, "glass") + "," +
           quad({-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}, "glass") + "," +
           quad({1, -1, 1}, {-1, -1, -1}, {-1, 1, -1}, {1, 1, 1}, "glass") + "," +
           quad({-3, -5, 5}, {-3, -5, -5}, {-3, 5, -5}, {-3, 5, 5}, "green") + "]}";
}

TEST(Whitted, TotalInternalReflectionInAPrism) {
    glint::RenderResult tir = render(loadScene(prismScene(1.5f)));
    EXPECT_EQ(pixel(tir.image, 0, 0), Colour(0, 1, 0));
    // camera -> front face (refract) -> hypotenuse (TIR, reflect) -> side face (refract) -> wall
    EXPECT_EQ(tir.stats.refraction, 2u);
    EXPECT_EQ(tir.stats.reflection, 1u);
    EXPECT_EQ(tir.stats.maxDepth, 4u);

    glint::RenderResult through = render(loadScene(prismScene(1.3f)));
    EXPECT_EQ(pixel(through.image, 0, 0), Colour(0, 0, 1));
    EXPECT_EQ(through.stats.reflection, 0u);
}

TEST(Whitted, FresnelAndTirHelpers) {
    Vec3f n{0, 0, 1}, wt;
    // Beyond the critical angle from the dense side: refraction fails, Fresnel is 1.
    float eta = 1 / 1.5f;
    float sinCrit = eta;
    float s = sinCrit * 1.01f;
    Vec3f wo{s, 0, std::sqrt(1 - s * s)};
    EXPECT_FALSE(glint::refract(wo, n, eta, &wt));
    EXPECT_EQ(glint::fresnelDielectric(wo.z, eta), 1.f);
    s = sinCrit * 0.99f;
    wo = {s, 0, std::sqrt(1 - s * s)};
    EXPECT_TRUE(glint::refract(wo, n, eta, &wt));
    EXPECT_LT(glint::fresnelDielectric(wo.z, eta), 1.f);
    // Normal incidence on glass: ((n - 1) / (n + 1))^2 = 0.04.
    EXPECT_NEAR(glint::fresnelDielectric(1, 1.5f), 0.04f, 1e-6);
}

// Two parallel mirrors of reflection 0.5 facing each other, the camera between them. The
// integrator's parameters are given only when asked for, so the defaults can be tested too.
std::string twoMirrors(int maxDepth = -1, float minWeight = -1) {
    std::string params;
    if (maxDepth > 0) params += ", \"max_depth\": " + std::to_string(maxDepth);
    if (minWeight >= 0) {
        char buf[64];
        std::snprintf(buf, sizeof buf, ", \"min_weight\": %.9g", minWeight);
        params += buf;
    }
    return std::string(R"({"render": {"resolution": [1, 1]},
      "camera": {"type": "orthographic", "position": [0, 0, 0], "look_at": [0, 0, -1], "height": 0.01},
      "integrator": {"type": "whitted")") +
           params + R"(},
      "materials": [{"name": "m", "type": "classic", "reflection": 0.5}],
      "shapes": [)" +
           quad({-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, "m") + "," +
           quad({-1, -1, 1}, {-1, 1, 1}, {1, 1, 1}, {1, -1, 1}, "m") + "]}";
}

TEST(Whitted, RecursionStopsAtTheWeightThresholdOrTheDepthLimit) {
    // Between two mirrors of reflection 0.5 a ray at level d carries weight 0.5^(d-1). With the
    // default threshold 1/255 the last level traced is d = 8 (0.5^7 = 1/128 >= 1/255 > 1/256).
    EXPECT_EQ(render(loadScene(twoMirrors(64))).stats.maxDepth, 8u);
    EXPECT_EQ(render(loadScene(twoMirrors(64, 1.f / 255))).stats.maxDepth, 8u);
    // A threshold of 0.1: 0.5^3 = 0.125 >= 0.1 > 0.0625, so level 4.
    EXPECT_EQ(render(loadScene(twoMirrors(64, 0.1f))).stats.maxDepth, 4u);
    // The depth limit wins when it is lower.
    glint::RenderResult r = render(loadScene(twoMirrors(3)));
    EXPECT_EQ(r.stats.maxDepth, 3u);
    EXPECT_EQ(r.stats.reflection, 2u);
    // With neither given, the default limit of 5 (POV-Ray's max_trace_level) comes first.
    r = render(loadScene(twoMirrors()));
    EXPECT_EQ(r.stats.maxDepth, 5u);
    EXPECT_EQ(r.stats.reflection, 4u);
}

TEST(Whitted, FresnelSplitsLightBetweenReflectionAndRefraction) {
    // Normal incidence on a glass slab (ior 1.5, F = 0.04 at each face) in front of a blue
    // ambient wall, with a red background behind the camera. Paths, with their weights:
    //   front reflection -> red                   0.04
    //   front, back (transmit 0.96 each) -> blue   0.96 * 0.96 = 0.9216
    //   front, back reflection, front -> red      0.96 * 0.04 * 0.96 = 0.036864
    // The next path back to the wall weighs 0.96 * 0.04 * 0.04 = 0.0015 < 1/255: not traced.
    auto scene =
        loadScene(R"({"render": {"resolution": [1, 1]},
      "camera": {"type": "orthographic", "position": [0, 0, 5], "look_at": [0, 0, 0], "height": 0.01},
      "background": [1, 0, 0],
      "materials": [
        {"name": "glass", "type": "classic", "pigment": [0, 0, 0], "ambient": 0, "diffuse": 0,
         "transmission": 1, "ior": 1.5, "fresnel": true},
        {"name": "blue", "type": "classic", "pigment": [0, 0, 1], "ambient": 1, "diffuse": 0}],
      "shapes": [)" +
                  quad({-1, -1, 0.5f}, {1, -1, 0.5f}, {1, 1, 0.5f}, {-1, 1, 0.5f}, "glass") + "," +
                  quad({-1, -1, -0.5f}, {-1, 1, -0.5f}, {1, 1, -0.5f}, {1, -1, -0.5f}, "glass") +
                  "," + quad({-3, -3, -2}, {3, -3, -2}, {3, 3, -2}, {-3, 3, -2}, "blue") + "]}");
    glint::RenderResult r = render(scene);
    Colour c = pixel(r.image, 0, 0);
    EXPECT_NEAR(c.r, 0.04f + 0.036864f, 1e-5);
    EXPECT_EQ(c.g, 0.f);
    EXPECT_NEAR(c.b, 0.9216f, 1e-5);
}

TEST(Whitted, ShadowsThroughTransmissiveSurfacesAreAttenuated) {
    auto scene = loadScene(R"({"camera": {"type": "perspective"},
      "materials": [{"name": "glass", "type": "classic", "transmission": [0.9, 0.8, 0.5]},
                    {"name": "opaque", "type": "classic"}],
      "shapes": [{"type": "sphere", "material": "glass", "center": [0, 0, 0]},
                 {"type": "sphere", "material": "opaque", "center": [10, 0, 0]},
                 )" + quad({-1, 5, -1}, {1, 5, -1}, {1, 5, 1}, {-1, 5, 1}, "glass") +
                           "]}");
    glint::EmbreeScene accel(scene);
    // Through the sphere: both of its surfaces filter.
    Colour t = accel.transmittance({{0.3f, -3, -0.1f}, {0, 1, 0}}, 6);
    EXPECT_NEAR(t.r, 0.81f, 1e-6);
    EXPECT_NEAR(t.g, 0.64f, 1e-6);
    EXPECT_NEAR(t.b, 0.25f, 1e-6);
    // Sphere and quad: three surfaces.
    t = accel.transmittance({{0.3f, -3, -0.1f}, {0, 1, 0}}, 10);
    EXPECT_NEAR(t.r, 0.729f, 1e-6);
    // Through the quad's diagonal, an edge both of its triangles report: still one surface.
    t = accel.transmittance({{0.25f, 3, 0.25f}, {0, 1, 0}}, 10);
    EXPECT_NEAR(t.r, 0.9f, 1e-6);
    t = accel.transmittance({{0.f, 3, 0.f}, {0, 1, 0}}, 10);
    EXPECT_NEAR(t.r, 0.9f, 1e-6);
    // One mesh holding a pane twice, front and back faces on separate vertices: two surfaces,
    // each counted, though they coincide.
    auto panes = loadScene(R"({"camera": {"type": "perspective"},
      "materials": [{"name": "glass", "type": "classic", "transmission": 0.5}],
      "shapes": [{"type": "mesh", "material": "glass",
        "positions": [[-1,0,-1],[1,0,-1],[1,0,1],[-1,0,1], [-1,0,-1],[1,0,-1],[1,0,1],[-1,0,1]],
        "indices": [0,1,2, 0,2,3, 4,6,5, 4,7,6]}]})");
    glint::EmbreeScene paneAccel(panes);
    EXPECT_EQ(paneAccel.transmittance({{0.3f, -1, 0.1f}, {0, 1, 0}}, 2), Colour(0.25f));
    // An opaque sphere blocks; a segment ending before the glass is clear.
    EXPECT_EQ(accel.transmittance({{10, -3, 0}, {0, 1, 0}}, 6), Colour(0.f));
    EXPECT_EQ(accel.transmittance({{0, -3, 0}, {0, 1, 0}}, 1.5f), Colour(1.f));
}

TEST(Whitted, OneAndTwoThreadRendersAreBitIdentical) {
    std::string text = R"({
      "render": {"resolution": [96, 72], "spp": 5, "filter": "gaussian", "tile_size": 8, "seed": 42},
      "background": [0.2, 0.3, 0.5],
      "camera": {"type": "perspective", "position": [0, 1, 5], "look_at": [0, 0.5, 0]},
      "materials": [{"name": "g", "type": "classic", "transmission": 0.9, "ior": 1.5, "fresnel": true},
                    {"name": "m", "type": "classic", "reflection": 0.7, "phong": 0.5}],
      "lights": [{"type": "point", "position": [3, 5, 4]}],
      "shapes": [{"type": "sphere", "material": "g", "center": [-0.6, 0.5, 0], "radius": 0.5},
                 {"type": "sphere", "material": "m", "center": [0.6, 0.5, 0], "radius": 0.5},
                 )" + quad({-5, 0, 5}, {5, 0, 5}, {5, 0, -5}, {-5, 0, -5}, "m") +
                       "]}";
    auto scene = loadScene(text);
    glint::RenderResult one = render(scene, 1);
    glint::RenderResult two = render(scene, 2);
    ASSERT_EQ(one.image.rgba.size(), two.image.rgba.size());
    EXPECT_EQ(0, std::memcmp(one.image.rgba.data(), two.image.rgba.data(),
                             one.image.rgba.size() * sizeof(float)));
    EXPECT_EQ(0, std::memcmp(one.image.depth.data(), two.image.depth.data(),
                             one.image.depth.size() * sizeof(float)));
    EXPECT_EQ(one.stats.total(), two.stats.total());
    // A different seed changes the jittered image: the seed is really used.
    auto reseeded = loadScene(text);
    reseeded.render.seed = 43;
    glint::RenderResult other = render(reseeded, 2);
    EXPECT_NE(0, std::memcmp(one.image.rgba.data(), other.image.rgba.data(),
                             one.image.rgba.size() * sizeof(float)));
}

}  // namespace
