// SPDX-License-Identifier: Apache-2.0
// Rays spawned from surface points of every shape in random directions, 10^6 in all for each
// method: the robust method must never re-hit the surface it leaves (nor start on the wrong
// side of it), at three placements: as written, under a shearing non-uniform transform, and far
// from the origin.
#include "stability.h"

#include <gtest/gtest.h>

namespace glint::stability {
namespace {

struct Placement {
    const char* name;
    const char* transform;
    Vec3f offset;
    float scale;  // of the object's size
};
constexpr Placement kPlacements[] = {
    {"", "", {0, 0, 0}, 1},
    {" sheared",
     R"([{"scale": [2, 0.5, 1]}, {"matrix": [1, 0.4, 0, 0, 0, 1, 0.3, 0, 0, 0, 1, 0, 0, 0, 0, 1]}, {"rotate": [30, 1, 1, 0]}, {"translate": [3, 4, 5]}])",
     {3, 4, 5},
     2.5f},
    {" far", R"([{"scale": 0.05}, {"translate": [1000, -300, 20]}])", {1000, -300, 20}, 0.05f},
};

constexpr int kSpawnsPerSubjectPlacement = 26000;  // 13 subjects x 3 placements: > 10^6

TEST(Stability, ReintersectionFromSurfacePoints) {
    long long robustTotal = 0;
    auto run = [&](const Subject& s, bool planar) {
        for (const Placement& pl : kPlacements) {
            PerMethod<Tally> tally;
            for (IntersectMethod m : kMethods) {
                World w = makeWorld(s.json, m, pl.transform);
                World reference = makeWorld(s.json, IntersectMethod::Robust, pl.transform);
                std::mt19937 rng(17);
                Tally& t = tally[m];
                float size = s.size * pl.scale;
                long long attempts = 0;
                while (t.trials < kSpawnsPerSubjectPlacement) {
                    // A shape that is never hit would otherwise spin here forever.
                    ASSERT_LT(++attempts, 100 * kSpawnsPerSubjectPlacement) << s.name << pl.name;
                    SurfaceHit hit;
                    Ray primary;
                    if (!randomSurfaceHit(reference, pl.offset, size, rng, &hit, &primary) ||
                        !w.intersect(primary, &hit))
                        continue;
                    for (int k = 0; k < 10; ++k) {
                        Vec3f dir = test::randomUnit(rng);
                        if (planar) {
                            SurfaceHit again;
                            t.add(w.intersect(hit.spawnRay(dir), &again));
                        } else {
                            t.add(spawnFails(w, hit, dir));
                        }
                    }
                }
            }
            report("reintersection", s.name + pl.name, tally);
            EXPECT_EQ(tally.robust.failures, 0) << s.name << pl.name;
            robustTotal += tally.robust.trials;
        }
    };
    for (const Subject& s : solids()) run(s, false);
    for (const Subject& s : planarSurfaces()) run(s, true);
    EXPECT_GE(robustTotal, 1000000);
}

}  // namespace
}  // namespace glint::stability
