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
    PerMethod<Tally> notch, merged;
    for (const char* transform : {"", R"([{"rotate": [25, 1, 2, 3]}, {"translate": [7, -3, 2]}])"})
        for (IntersectMethod m : kMethods) {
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
                notch[m].add(!ok);
                // Merged boxes: from inside the left box along +x the first hit is the far face.
                Vec3f o2{-0.5f, u(rng), u(rng)};
                Ray ray2{wm.renderFromObject.point(o2), wm.renderFromObject.vector(dObj * -1.f)};
                ok = wm.intersect(ray2, &h);
                if (ok) ok = std::abs(wm.renderFromObject.inverse().point(h.p).x - 1) < 1e-4f;
                merged[m].add(!ok);
            }
        }
    report("CSG coincident faces", "box minus box", notch);
    report("CSG coincident faces", "merge of boxes", merged);
    EXPECT_EQ(notch.robust.failures, 0);
    EXPECT_EQ(merged.robust.failures, 0);
}

TEST(Stability, CsgRaysFromSubtractedSurfaces) {
    PerMethod<Tally> floor, cavity;
    for (IntersectMethod m : kMethods) {
        World w = makeWorld(kNotch, m);
        World wc = makeWorld(kCavity, m);
        std::mt19937 rng(53);
        std::uniform_real_distribution<float> u(-0.45f, 0.45f);
        while (floor[m].trials < 50000) {
            SurfaceHit h;
            if (!w.intersect({{5, u(rng), u(rng)}, {-1, 0, 0}}, &h)) continue;
            for (int k = 0; k < 10; ++k) floor[m].add(spawnFails(w, h, test::randomUnit(rng)));
        }
        // Into the cavity through the cylindrical shaft: hits on the sphere's inner surface.
        while (cavity[m].trials < 50000) {
            Vec3f o{u(rng) * 0.6f, 5, u(rng) * 0.6f};
            Vec3f target = test::randomUnit(rng) * 0.9f;
            SurfaceHit h;
            if (!wc.intersect({o, normalize(target - o)}, &h)) continue;
            for (int k = 0; k < 10; ++k) cavity[m].add(spawnFails(wc, h, test::randomUnit(rng)));
        }
    }
    report("CSG rays from subtracted surface", "notch floor", floor);
    report("CSG rays from subtracted surface", "spherical cavity", cavity);
    EXPECT_EQ(floor.robust.failures, 0);
    EXPECT_EQ(cavity.robust.failures, 0);
}

}  // namespace
}  // namespace glint::stability

namespace glint::stability {
namespace {

// Curved surfaces that coincide: a solid minus itself turned about its axis of symmetry is empty
// (any hit is a speckle), and merged with itself so turned it is itself (its crossings along any
// ray must alternate entering and leaving). Grazing crossings are where their t are least
// certain.
TEST(Stability, CsgCoincidentCurvedSurfaces) {
    struct Solid {
        const char* name;
        const char* json;
        const char* turn;  // a rotation about the shape's own symmetry axis
        float size;
    } solidsToTurn[] = {
        {"sphere", R"({"type": "sphere", "radius": 1, "method": "{M}"})",
         R"({"rotate": [37, 1, 2, 3]})", 1},
        {"cylinder",
         R"({"type": "cylinder", "base": [0, -1, 0], "cap": [0, 1, 0], "radius": 0.7, "method": "{M}"})",
         R"({"rotate_y": 37})", 1},
        {"torus", R"({"type": "torus", "major_radius": 1, "minor_radius": 0.3, "method": "{M}"})",
         R"({"rotate_y": 37})", 1.3f},
    };
    for (const Solid& sv : solidsToTurn) {
        std::string turned = std::string(sv.json);
        turned = turned.substr(0, turned.rfind('}')) + R"(, "transform": )" + sv.turn + "}";
        std::string empty =
            std::string(R"({"type": "difference", "method": "{M}", "children": [)") + sv.json +
            ", " + turned + "]}";
        std::string same = std::string(R"({"type": "merge", "method": "{M}", "children": [)") +
                           sv.json + ", " + turned + "]}";
        PerMethod<Tally> speckles, crossings;
        for (IntersectMethod m : kMethods) {
            World we = makeWorld(empty, m), ws = makeWorld(same, m);
            const Shape& merged = *ws.desc.shapes[0].shape;
            std::mt19937 rng(71);
            std::uniform_real_distribution<float> u(-1, 1);
            for (int i = 0; i < 40000; ++i) {
                Vec3f o = test::randomUnit(rng) * (4 * sv.size);
                // Aimed anywhere in the bounding box: many graze the surfaces.
                Vec3f target = Vec3f{u(rng), u(rng), u(rng)} * sv.size;
                Ray ray{o, normalize(target - o)};
                SurfaceHit h;
                speckles[m].add(we.intersect(ray, &h));
                // Every crossing of the merge, in order: entering and leaving must alternate.
                float tMin = 0;
                bool inside = false, broken = false;
                int count = 0;
                ShapeHit sh;
                while (count < 16 && merged.intersect(0, ray, tMin, 1e30f, &sh)) {
                    bool leaving = dot(ray.d, sh.ng) > 0;
                    if (leaving != inside) broken = true;
                    inside = !leaving;
                    tMin = sh.t;
                    ++count;
                }
                crossings[m].add(broken || inside);
            }
        }
        report("CSG coincident curved faces", std::string(sv.name) + " minus itself turned",
               speckles);
        report("CSG coincident curved faces", std::string(sv.name) + " merged with itself turned",
               crossings);
        EXPECT_EQ(speckles.robust.failures, 0) << sv.name;
        EXPECT_EQ(crossings.robust.failures, 0) << sv.name;
    }
}

}  // namespace
}  // namespace glint::stability
