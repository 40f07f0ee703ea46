// SPDX-License-Identifier: Apache-2.0
// Shadow acne on subdivision surfaces (issue 11, requirement 5): a cube with every edge
// infinitely sharp, lit by a point light, rendered by Whitted with shadows and without. Where
// the light is above the facet a camera ray hit, the convex surface cannot hide it, so the
// shadow ray from that point must reach the light and the pixel must be exactly the
// shadowless one; a spawned ray that re-hit its own surface (acne) would darken it.
#include "test_support.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace {

using glint::Colour;
using glint::Vec3f;

constexpr int kWidth = 80, kHeight = 60;

std::string creasedCubeScene(const std::string& method, const Vec3f& light, bool shadowless) {
    char lightJson[256];
    std::snprintf(lightJson, sizeof lightJson,
                  R"({"type": "point", "position": [%.9g, %.9g, %.9g], "colour": [40, 40, 40],
                      "inverse_square": true, "shadowless": %s})",
                  double(light.x), double(light.y), double(light.z), shadowless ? "true" : "false");
    return R"({"render": {"resolution": [)" + std::to_string(kWidth) + ", " +
           std::to_string(kHeight) + R"(], "spp": 1, "threads": 1},
      "camera": {"type": "perspective", "position": [3.2, 2.6, 4.1], "look_at": [0, 0, 0],
                 "fov": 40},
      "integrator": {"type": "whitted"},
      "materials": [{"name": "m", "type": "classic", "pigment": [0.8, 0.8, 0.8],
                     "ambient": 0, "diffuse": 1}],
      "lights": [)" +
           std::string(lightJson) + R"(],
      "shapes": [{"type": "subdiv", "material": "m",
        "positions": [[-1,-1,-1],[1,-1,-1],[1,1,-1],[-1,1,-1],[-1,-1,1],[1,-1,1],[1,1,1],[-1,1,1]],
        "indices": [0,3,2,1, 4,5,6,7, 0,1,5,4, 3,7,6,2, 0,4,7,3, 1,2,6,5],
        "creases": [0,1, 1,2, 2,3, 3,0, 4,5, 5,6, 6,7, 7,4, 0,4, 1,5, 2,6, 3,7],
        "crease_sharpness": [10], )" +
           method + "}]}";
}

TEST(SubdivShadow, CreasedCubeHasNoShadowAcne) {
    // A light well above the three faces in view, and grazing ones: some 2 degrees above the
    // top face (y = 1) and 3 above the +z face, then 10 above the +x face, where a spawned
    // origin left on or under its facet is most easily caught by it.
    const Vec3f lights[] = {{5, 7, 6}, {9, 1.35f, 1.5f}, {1.2f, 0.5f, 1.65f}};
    const char* methods[] = {R"("method": "embree", "rate": 4)",
                             R"("method": "embree", "rate": 16)", R"("method": "osd", "level": 2)",
                             R"("method": "osd", "level": 5)"};
    for (const char* method : methods)
        for (const Vec3f& light : lights) {
            SCOPED_TRACE(std::string(method) + " light at " + std::to_string(light.x) + ", " +
                         std::to_string(light.y) + ", " + std::to_string(light.z));
            glint::SceneDescription shadowed =
                glint::test::loadScene(creasedCubeScene(method, light, false));
            glint::SceneDescription unshadowed =
                glint::test::loadScene(creasedCubeScene(method, light, true));
            glint::RenderResult with = glint::test::render(shadowed);
            glint::RenderResult without = glint::test::render(unshadowed);
            // The facet each pixel's camera ray hit (the renderer's one sample per pixel is at
            // its centre), to tell which points the light sees.
            glint::EmbreeScene accel(shadowed);
            const glint::Camera& camera = *shadowed.camera;
            int lit = 0, unlit = 0, acne = 0;
            for (int y = 0; y < kHeight; ++y)
                for (int x = 0; x < kWidth; ++x) {
                    glint::Ray ray =
                        camera.generateRay({float(x) + 0.5f, float(y) + 0.5f}, kWidth, kHeight);
                    glint::SurfaceHit hit;
                    if (!accel.intersect(ray, 1e30f, &hit)) continue;
                    Colour w = glint::test::pixel(with.image, x, y);
                    Colour wo = glint::test::pixel(without.image, x, y);
                    // Lit where Whitted's normal (ns turned to the viewer) faces the light,
                    // and seen by the light where it is above the plane of the facet hit: on
                    // a convex surface nothing else can block it. (OpenSubdiv's triangles
                    // next to a sharp crease blend its normals, so ns alone is not enough.)
                    Vec3f n = glint::faceForward(hit.ns, -ray.d);
                    if (dot(hit.ng, light - hit.p) <= 0 || dot(n, light - hit.p) <= 0) {
                        ++unlit;
                        continue;
                    }
                    ++lit;
                    // Shadowless lighting is the same product with a transmittance of exactly
                    // 1 left out: any difference is the shadow ray stopped on the way.
                    EXPECT_GT(wo.r, 0) << "pixel " << x << "," << y;
                    if (!(w == wo)) {
                        ++acne;
                        ADD_FAILURE() << "pixel " << x << "," << y << ": " << w.r
                                      << " with shadows, " << wo.r << " without";
                        if (acne > 5) return;
                    }
                }
            std::printf("[subdiv shadow] %s, light (%g, %g, %g): %d lit pixels, %d unlit\n", method,
                        double(light.x), double(light.y), double(light.z), lit, unlit);
            // Each light lights at least two of the three faces in view.
            EXPECT_GT(lit, kWidth * kHeight / 8);
            EXPECT_EQ(acne, 0);
        }
}

}  // namespace
