// SPDX-License-Identifier: Apache-2.0
// Rays spawned from implicit surfaces (each of its root finders' defaults and the container's
// caps) and from a blob in random directions, as written, sheared and far from the origin: none may
// re-hit the surface it leaves or start on the wrong side of it. The implicit shape has no naive
// method; its rows fill the table's robust column.
#include "stability.h"

#include <gtest/gtest.h>

namespace glint::stability {
namespace {

struct ImplicitSubject {
    const char* name;
    const char* json;
    float size;
};
const ImplicitSubject kSubjects[] = {
    {"implicit sphere (segment)", R"({"type": "implicit", "builtin": "sphere", "radius": 0.8})", 2},
    {"implicit quadratic (polynomial)",
     R"({"type": "implicit", "expression": "x^2 + 2*y^2 + z^2 - 0.6"})", 2},
    {"implicit torus (bisection)",
     R"({"type": "implicit", "builtin": "torus", "major_radius": 0.6, "minor_radius": 0.25,
         "method": "bisection", "accuracy": 1e-4})",
     2},
    {"implicit blob, capped (interval)",
     R"({"type": "implicit", "builtin": "blob", "threshold": 0.2, "centers": [[-0.4, 0, 0],
         [0.5, 0.2, 0]], "radii": [1, 0.9], "strengths": [1, 1]})",
     2},
    {"blob: spheres, a negative one and a stretched cylinder",
     R"({"type": "blob", "threshold": 0.3, "centers": [[-0.4, 0, 0], [0.5, 0.2, 0], [0, 0, 0.3]],
         "radii": [1, 0.9, 0.4], "strengths": [1, 1, -0.5], "cylinder_starts": [[-0.5, -0.3, 0]],
         "cylinder_ends": [[0.5, -0.3, 0]], "cylinder_radii": [0.5], "cylinder_strengths": [1],
         "cylinder_transforms": [[1, 0, 0], [0, 1, 0.5], [0, 0, 0.6], [0, 0, 0]]})",
     2},
    {"implicit gyroid in a sphere (segment)",
     R"({"type": "implicit", "builtin": "gyroid", "period": 0.8, "threshold": 0.2,
         "contained_by": "sphere"})",
     2},
};

struct Placement {
    const char* name;
    const char* transform;
    Vec3f offset;
    float scale;
};
constexpr Placement kPlacements[] = {
    {"", "", {0, 0, 0}, 1},
    {" sheared",
     R"([{"scale": [2, 0.5, 1]}, {"matrix": [1, 0.4, 0, 0, 0, 1, 0.3, 0, 0, 0, 1, 0, 0, 0, 0, 1]}, {"rotate": [30, 1, 1, 0]}, {"translate": [3, 4, 5]}])",
     {3, 4, 5},
     2.5f},
    {" far", R"([{"scale": 0.05}, {"translate": [1000, -300, 20]}])", {1000, -300, 20}, 0.05f},
};

TEST(Stability, ImplicitReintersection) {
    for (const ImplicitSubject& s : kSubjects) {
        for (const Placement& pl : kPlacements) {
            PerMethod<Tally> tally;
            World w = makeWorld(s.json, IntersectMethod::Robust, pl.transform);
            std::mt19937 rng(23);
            Tally& t = tally.robust;
            long long attempts = 0;
            while (t.trials < 4000) {
                ASSERT_LT(++attempts, 100000) << s.name << pl.name;
                SurfaceHit hit;
                if (!randomSurfaceHit(w, pl.offset, s.size * pl.scale, rng, &hit)) continue;
                for (int k = 0; k < 10; ++k) t.add(spawnFails(w, hit, test::randomUnit(rng)));
            }
            report("reintersection", std::string(s.name) + pl.name, tally);
            EXPECT_EQ(t.failures, 0) << s.name << pl.name;
        }
    }
}

}  // namespace
}  // namespace glint::stability
