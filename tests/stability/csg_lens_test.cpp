// SPDX-License-Identifier: Apache-2.0
// Refraction through a convex-concave CSG lens (a sphere minus a larger one, a meniscus) of
// index 1.5, following Snell's law and total internal reflection for up to 12 bounces. A path
// fails when a segment runs through the wrong medium (the exact inside() at its midpoint
// disagrees with where the path should be) or when a ray inside the glass escapes without
// reaching the surface. Paths with total internal reflection are counted, to show they occur.
#include "stability.h"

#include <glint/shading.h>

#include <gtest/gtest.h>

namespace glint::stability {
namespace {

TEST(Stability, CsgLensWithTotalInternalReflection) {
    const std::string lens = solids()[9].json;  // csg-lens
    ASSERT_EQ(solids()[9].name, "csg-lens");
    PerMethod<Tally> tally;
    PerMethod<long long> tirPaths{};
    const float eta = 1.5f;
    for (IntersectMethod m : kMethods) {
        World w = makeWorld(lens, m);
        std::mt19937 rng(59);
        for (int path = 0; path < 20000; ++path) {
            Vec3f o = test::randomUnit(rng) * 8.f;
            Vec3f target = test::randomUnit(rng) * 1.5f + Vec3f{0, 0, 0.2f};
            Ray ray{o, normalize(target - o)};
            bool inGlass = false, failed = false, tir = false;
            SurfaceHit h;
            if (!w.intersect(ray, &h)) continue;
            for (int bounce = 0; bounce < 12; ++bounce) {
                // The segment just traced must lie in the medium the path is in.
                Vec3d mid = Vec3d(ray.o) + Vec3d(ray.d) * (0.5 * double(h.t));
                if (w.inside(mid) != inGlass) {
                    failed = true;
                    break;
                }
                Vec3f wo = -normalize(ray.d);
                bool entering = dot(wo, h.ng) > 0;
                Vec3f n = entering ? h.ng : -h.ng;
                Vec3f wt;
                if (refract(wo, n, entering ? eta : 1 / eta, &wt)) {
                    inGlass = entering;
                } else {
                    wt = reflect(wo, n);
                    tir = true;
                }
                ray = h.spawnRay(wt);
                if (!w.intersect(ray, &h)) {
                    failed = inGlass;  // leaving the glass without crossing its surface
                    break;
                }
            }
            tally[m].add(failed);
            tirPaths[m] += tir;
        }
    }
    report("CSG lens, refraction + TIR", "csg-lens", tally);
    std::printf("[stability] lens paths with total internal reflection: naive %lld, robust %lld\n",
                tirPaths.naive, tirPaths.robust);
    EXPECT_EQ(tally.robust.failures, 0);
    EXPECT_GT(tirPaths.robust, 500);
}

}  // namespace
}  // namespace glint::stability
