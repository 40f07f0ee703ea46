// SPDX-License-Identifier: Apache-2.0
// Shapes of size 1e-4 placed 1e4 from the origin, where a float ulp is ten times the shape: every
// hit must stand for a surface point inside its stated error box, i.e. the box must reach both
// sides of the boundary (checked with the exact inside() test), and the box must be tight
// (within 64 ulps of the coordinates). Placed by a transform (scale
// 5e-5 of shapes about 2 across, translate to |p| ~ 1e4), so every solid takes part; and, where
// the shape takes a position, placed by its own parameters (the sphere's centre).
#include "stability.h"

#include <gtest/gtest.h>

namespace glint::stability {
namespace {

// Hits of `json` placed by `transform`, shot from rays chosen on the robust world: the error
// box of each must straddle the boundary.
void tinyCase(const std::string& name, const std::string& json, const std::string& transform,
              float size) {
    const Vec3f centre{6000, 5000, -6000};
    PerMethod<Tally> tally;
    for (IntersectMethod m : kMethods) {
        World w = makeWorld(json, m, transform);
        World reference = makeWorld(json, IntersectMethod::Robust, transform);
        std::mt19937 rng(29);
        Tally& t = tally[m];
        long long attempts = 0;
        while (t.trials < 1000 && ++attempts < 100000) {
            SurfaceHit hit;
            Ray primary;
            // The error box here is larger than the shape, so there are no smooth patches to
            // choose and no spawned ray can start on a defined side: only the bound is tested.
            if (!randomSurfaceHit(reference, centre, size, rng, &hit, &primary, false)) continue;
            // A miss where the robust method hits is a failure too.
            // A bound is only worth stating if it is tight: within 64 ulps of the coordinates
            // (a box of any size would contain the surface).
            bool got = w.intersect(primary, &hit);
            float scale = maxComponent(abs(hit.p));
            bool tight = maxComponent(hit.pError) <= 64 * (nextFloatUp(scale) - scale);
            t.add(!got || !tight || !boxStraddlesBoundary(w, hit.p, hit.pError));
        }
        EXPECT_GT(t.trials, 100) << name << " " << methodName(m) << ": too few hits";
    }
    report("tiny (1e-4) at 1e4", name, tally);
    EXPECT_EQ(tally.robust.failures, 0) << name;
}

TEST(Stability, TinyShapesFarFromTheOrigin) {
    for (const Subject& s : solids())
        tinyCase(s.name, s.json, R"([{"scale": 0.00005}, {"translate": [6000, 5000, -6000]}])",
                 s.size * 5e-5f);
    // Placed by their own parameters, where a centre and radii can say where at 1e4 (corners
    // 1e-4 apart cannot: they round to the same float there).
    tinyCase(
        "sphere by centre",
        R"({"type": "sphere", "center": [6000, 5000, -6000], "radius": 0.00005, "method": "{M}"})",
        "", 1e-4f);
    tinyCase(
        "ellipsoid by centre",
        R"({"type": "ellipsoid", "center": [6000, 5000, -6000], "radii": [0.00005, 0.00003, 0.00004], "method": "{M}"})",
        "", 1e-4f);
}

}  // namespace
}  // namespace glint::stability
