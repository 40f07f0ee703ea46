// SPDX-License-Identifier: Apache-2.0
// CSG where surfaces coincide and where rays start on a subtracted surface:
// - a box minus a box that shares the face x = 1: rays into the notch must reach its floor at
//   x = 0 (a hit on the coincident face is a speckle);
// - a merge of two boxes sharing the face x = 0: no interior surface there;
// - rays spawned from the notch floor and from a spherical cavity (surfaces of subtracted
//   operands) must leave cleanly (the spawn check of the reintersection case).
#include "stability.h"

#include <gtest/gtest.h>

namespace glint::stability {
namespace {

const char* kNotch =
    R"({"type": "difference", "method": "{M}", "children": [{"type": "box", "method": "{M}"}, {"type": "box", "min": [0, -0.5, -0.5], "max": [1, 0.5, 0.5], "method": "{M}"}]})";
const char* kMergedBoxes =
    R"({"type": "merge", "method": "{M}", "children": [{"type": "box", "min": [-1, -1, -1], "max": [0, 1, 1], "method": "{M}"}, {"type": "box", "min": [0, -1, -1], "max": [1, 1, 1], "method": "{M}"}]})";
const char* kCavity =
    R"({"type": "difference", "method": "{M}", "children": [{"type": "box", "min": [-2, -2, -2], "max": [2, 2, 2], "method": "{M}"}, {"type": "sphere", "radius": 1, "method": "{M}"}, {"type": "cylinder", "base": [0, 0, 0], "cap": [0, 3, 0], "radius": 0.4, "method": "{M}"}]})";

TEST(Stability, CsgCoincidentFaces) {
    Tally notch[2], merged[2];
    for (const char* transform : {"", R"([{"rotate": [25, 1, 2, 3]}, {"translate": [7, -3, 2]}])"})
        for (Method m : kMethods) {
            World w = makeWorld(kNotch, m, transform);
            World wm = makeWorld(kMergedBoxes, m, transform);
            std::mt19937 rng(47);
            // Aimed so that every ray stays inside the notch's mouth (|y|, |z| < 0.5) down to x =
            // 0.
            std::uniform_real_distribution<float> u(-0.3f, 0.3f), jitter(-0.03f, 0.03f);
            for (int i = 0; i < 20000; ++i) {
                Vec3f oObj{5, u(rng), u(rng)},
                    dObj = normalize(Vec3f{-1, jitter(rng), jitter(rng)});
                // The notch floor is x = 0 with normal +x (out of the result, into the notch).
                Ray ray{w.renderFromObject.point(oObj), w.renderFromObject.vector(dObj)};
                SurfaceHit h;
                bool ok = w.intersect(ray, &h);
                if (ok) {
                    Vec3f pObj = w.renderFromObject.inverse().point(h.p);
                    Vec3f nObj = normalize(w.renderFromObject.inverse().vector(h.ng));
                    ok = std::abs(pObj.x) < 1e-4f && nObj.x > 0.999f;
                }
                notch[int(m)].add(!ok);
                // Merged boxes: from inside the left box along +x the first hit is the far face.
                Vec3f o2{-0.5f, u(rng), u(rng)};
                Ray ray2{wm.renderFromObject.point(o2), wm.renderFromObject.vector(dObj * -1.f)};
                ok = wm.intersect(ray2, &h);
                if (ok) ok = std::abs(wm.renderFromObject.inverse().point(h.p).x - 1) < 1e-4f;
                merged[int(m)].add(!ok);
            }
        }
    report("CSG coincident faces", "box minus box", notch[0], notch[1]);
    report("CSG coincident faces", "merge of boxes", merged[0], merged[1]);
    EXPECT_EQ(notch[1].failures, 0);
    EXPECT_EQ(merged[1].failures, 0);
}

TEST(Stability, CsgRaysFromSubtractedSurfaces) {
    Tally floor[2], cavity[2];
    for (Method m : kMethods) {
        World w = makeWorld(kNotch, m);
        World wc = makeWorld(kCavity, m);
        std::mt19937 rng(53);
        std::uniform_real_distribution<float> u(-0.45f, 0.45f);
        while (floor[int(m)].trials < 50000) {
            SurfaceHit h;
            if (!w.intersect({{5, u(rng), u(rng)}, {-1, 0, 0}}, &h)) continue;
            for (int k = 0; k < 10; ++k) floor[int(m)].add(spawnFails(w, h, test::randomUnit(rng)));
        }
        // Into the cavity through the cylindrical shaft: hits on the sphere's inner surface.
        while (cavity[int(m)].trials < 50000) {
            Vec3f o{u(rng) * 0.6f, 5, u(rng) * 0.6f};
            Vec3f target = test::randomUnit(rng) * 0.9f;
            SurfaceHit h;
            if (!wc.intersect({o, normalize(target - o)}, &h)) continue;
            for (int k = 0; k < 10; ++k)
                cavity[int(m)].add(spawnFails(wc, h, test::randomUnit(rng)));
        }
    }
    report("CSG rays from subtracted surface", "notch floor", floor[0], floor[1]);
    report("CSG rays from subtracted surface", "spherical cavity", cavity[0], cavity[1]);
    EXPECT_EQ(floor[1].failures, 0);
    EXPECT_EQ(cavity[1].failures, 0);
}

}  // namespace
}  // namespace glint::stability
