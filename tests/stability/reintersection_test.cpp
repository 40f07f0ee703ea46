// SPDX-License-Identifier: Apache-2.0
// Rays spawned from surface points of every shape in random directions, 10^6 in all for each
// method: the robust method must never re-hit the surface it leaves (nor start on the wrong
// side of it), at three placements: as written, under a shearing non-uniform transform, and far
// from the origin.
#include "stability.h"

#include <gtest/gtest.h>

#include <cstdio>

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

namespace glint::stability {
namespace {

// A smooth cube cage (every vertex extraordinary), by both of the subdiv shape's methods:
// Embree's own tessellation, and OpenSubdiv's limit points as triangles.
const char* kCubeCage =
    R"("positions": [[-1,-1,-1],[1,-1,-1],[1,1,-1],[-1,1,-1],[-1,-1,1],[1,-1,1],[1,1,1],[-1,1,1]], "indices": [0,3,2,1, 4,5,6,7, 0,1,5,4, 3,7,6,2, 0,4,7,3, 1,2,6,5])";

struct SubdivSubject {
    const char* name;
    const char* method;
};
constexpr SubdivSubject kSubdivSubjects[] = {
    {"subdiv-embree", R"("method": "embree", "rate": 8)"},
    {"subdiv-osd", R"("method": "osd", "level": 3)"},
};

// Subdivision surfaces have no exact inside(): a spawned ray fails when its next hit is the
// point it left (the two hits' error boxes overlap, so they cannot be told apart). The naive
// column spawns the same rays without any offset (a zero error box); the robust one uses the
// hit's bound. Rays that go in and find no way out are counted apart, as they are no re-hit:
// 1 in 26000 on Embree's surface at 1000 from the origin, a false miss of its traversal that
// RTC_SCENE_FLAG_ROBUST leaves too (its origin is inside: the reverse ray finds the surface).
TEST(Stability, ReintersectionFromSubdivisionSurfaces) {
    for (const SubdivSubject& s : kSubdivSubjects) {
        std::string json =
            std::string(R"({"type": "subdiv", )") + kCubeCage + ", " + s.method + "}";
        for (const Placement& pl : kPlacements) {
            World w = makeWorld(json, IntersectMethod::Robust, pl.transform);
            PerMethod<Tally> tally;
            long long escapes = 0;
            std::mt19937 rng(17);
            float size = 2 * pl.scale;
            while (tally.robust.trials < kSpawnsPerSubjectPlacement) {
                SurfaceHit hit;
                if (!randomSurfaceHit(w, pl.offset, size, rng, &hit)) continue;
                for (int k = 0; k < 10; ++k) {
                    Vec3f dir = test::randomUnit(rng);
                    for (IntersectMethod m : kMethods) {
                        SurfaceHit from = hit;
                        if (m == IntersectMethod::Naive) from.pError = {0, 0, 0};
                        SurfaceHit again;
                        bool found = w.intersect(from.spawnRay(dir), &again);
                        bool same = found;
                        for (int i = 0; i < 3; ++i)
                            same = same && std::abs(again.p[i] - from.p[i]) <=
                                               from.pError[i] + again.pError[i];
                        tally[m].add(same);
                        if (m == IntersectMethod::Robust && !found && dot(dir, from.ng) < 0)
                            ++escapes;
                    }
                }
            }
            report("reintersection (subdivision)", std::string(s.name) + pl.name, tally);
            std::printf("[stability] %s%s: %lld inward rays escaped\n", s.name, pl.name, escapes);
            EXPECT_EQ(tally.robust.failures, 0) << s.name << pl.name;
        }
    }
}

}  // namespace
}  // namespace glint::stability
