// SPDX-License-Identifier: Apache-2.0
// Rays spawned at edges of solids: hits within their error box of a cylinder's rim or a box's
// edge, where the offset along the face's normal can land the origin outside the other face.
// Directions strictly inside the wedge of the two faces must run through the solid (the point
// halfway to the next hit is inside) and those strictly outside must run outside.
#include "stability.h"

#include <gtest/gtest.h>

namespace glint::stability {
namespace {

struct Edge {
    const char* name;
    const char* json;
    // A point of the edge in object space for parameter s in [0, 1), and its two face normals.
    void (*at)(float s, Vec3f* p, Vec3f* n1, Vec3f* n2);
};

const Edge kEdges[] = {
    {"cylinder rim",
     R"({"type": "cylinder", "base": [0, -1, 0], "cap": [0, 1, 0], "radius": 0.6, "method": "{M}"})",
     [](float s, Vec3f* p, Vec3f* n1, Vec3f* n2) {
         float a = 2 * kPi * s;
         *n1 = {std::cos(a), 0, std::sin(a)};
         *p = *n1 * 0.6f + Vec3f{0, 1, 0};
         *n2 = {0, 1, 0};
     }},
    {"box edge", R"({"type": "box", "method": "{M}"})",
     [](float s, Vec3f* p, Vec3f* n1, Vec3f* n2) {
         *p = {1, 2 * s - 1, 1};
         *n1 = {1, 0, 0};
         *n2 = {0, 0, 1};
     }},
    {"cone base rim",
     R"({"type": "cone", "base": [0, -1, 0], "base_radius": 1, "cap": [0, 1, 0], "cap_radius": 0.3, "method": "{M}"})",
     [](float s, Vec3f* p, Vec3f* n1, Vec3f* n2) {
         float a = 2 * kPi * s;
         Vec3f radial{std::cos(a), 0, std::sin(a)};
         *p = radial + Vec3f{0, -1, 0};
         *n1 = normalize(radial * 2.f + Vec3f{0, 0.7f, 0});
         *n2 = {0, -1, 0};
     }},
};

TEST(Stability, SpawnedRaysAtEdges) {
    const char* transforms[] = {
        R"([{"scale": 0.05}, {"translate": [1000, -300, 20]}])",
        R"([{"scale": [2, 0.5, 1]}, {"matrix": [1, 0.4, 0, 0, 0, 1, 0.3, 0, 0, 0, 1, 0, 0, 0, 0, 1]}, {"translate": [3, 4, 5]}])",
    };
    for (const Edge& e : kEdges) {
        PerMethod<Tally> tally;
        for (const char* transform : transforms)
            for (IntersectMethod m : kMethods) {
                World w = makeWorld(e.json, m, transform);
                const Transform& xf = w.renderFromObject;
                std::mt19937 rng(61);
                std::uniform_real_distribution<float> u(0, 1);
                for (int i = 0; i < 4000; ++i) {
                    Vec3f pe, n1, n2;
                    e.at(u(rng), &pe, &n1, &n2);
                    // Aim from outside the wedge at the edge itself.
                    Vec3f out = normalize(n1 * u(rng) + n2 * u(rng) + Vec3f{1e-3f, 1e-3f, 1e-3f});
                    Vec3f target = xf.point(pe);
                    Vec3f o = xf.point(pe + out * 3.f);
                    SurfaceHit hit;
                    if (!w.intersect({o, normalize(target - o)}, &hit)) continue;
                    // Only hits whose error box reaches the edge: the hard case.
                    Vec3f q = xf.inverse().point(hit.p);
                    if (length(xf.vector(q - pe)) > 2 * length(hit.pError)) continue;
                    // Render-space normals of the two faces; a direction inside both or outside
                    // both, well away from either face.
                    Vec3f m1 = normalize(xf.normal(n1)), m2 = normalize(xf.normal(n2));
                    float a = 0.2f + u(rng), b = 0.2f + u(rng);
                    bool in = u(rng) < 0.5f;
                    Vec3f dir = normalize((m1 * a + m2 * b) * (in ? -1.f : 1.f) +
                                          test::randomUnit(rng) * 0.1f);
                    if ((dot(dir, m1) < 0.05f || dot(dir, m2) < 0.05f) && !in) continue;
                    if ((dot(dir, m1) > -0.05f || dot(dir, m2) > -0.05f) && in) continue;
                    Ray ray = hit.spawnRay(dir);
                    SurfaceHit next;
                    bool got = w.intersect(ray, &next);
                    bool failed;
                    if (!got) {
                        failed = in;
                    } else {
                        Vec3d half = Vec3d(ray.o) + Vec3d(ray.d) * (0.5 * double(next.t));
                        failed = w.inside(half) != in;
                    }
                    tally[m].add(failed);
                }
            }
        report("spawned at edges", e.name, tally);
        EXPECT_GT(tally.robust.trials, 500) << e.name;
        EXPECT_EQ(tally.robust.failures, 0) << e.name;
    }
}

}  // namespace
}  // namespace glint::stability
