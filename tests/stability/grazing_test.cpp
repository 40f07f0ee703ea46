// SPDX-License-Identifier: Apache-2.0
// Grazing rays at the silhouette of every solid. Each ray is built to pass through a point m a
// hair inside the solid (depth 1e-3 to 1e-5 of its size below a surface point, along a tangent
// direction) from an origin outside it; inside() in double confirms both, so the ray must hit
// the surface before reaching m. A miss, or a first hit beyond m, is a failure. Under a shearing
// transform too. The infinite plane is probed at grazing angles down to 1e-7 radians.
#include "stability.h"

#include <gtest/gtest.h>

#include <cfloat>

namespace glint::stability {
namespace {

TEST(Stability, GrazingRaysAtSilhouettes) {
    struct Placement {
        const char* name;
        const char* transform;
        Vec3f centre;
        float scale;
    } placements[] = {
        {"", "", {0, 0, 0}, 1},
        {" sheared",
         R"([{"scale": [1, 3, 0.5]}, {"matrix": [1, 0.5, 0, 0, 0, 1, 0, 0, 0.2, 0, 1, 0, 0, 0, 0, 1]}, {"translate": [-2, 1, 4]}])",
         {-2, 1, 4},
         3},
    };
    for (const Subject& s : solids())
        for (const Placement& pl : placements) {
            // Rays are built from the robust method's surface points and then shot with both
            // methods; their validity rests only on inside().
            World reference = makeWorld(s.json, Method::Robust, pl.transform);
            World worlds[2] = {makeWorld(s.json, Method::Naive, pl.transform),
                               makeWorld(s.json, Method::Robust, pl.transform)};
            std::mt19937 rng(31);
            Tally tally[2];
            float size = s.size * pl.scale;
            int built = 0;
            for (int attempt = 0; attempt < 200000 && built < 6000; ++attempt) {
                SurfaceHit q;
                if (!randomSurfaceHit(reference, pl.centre, size, rng, &q)) continue;
                Vec3f t1, t2;
                coordinateSystem(q.ng, &t1, &t2);
                float angle = 2 * kPi * std::uniform_real_distribution<float>(0, 1)(rng);
                Vec3f w = normalize(t1 * std::cos(angle) + t2 * std::sin(angle));
                double depth = size * std::pow(10.0, -3.0 - double(built % 3));
                Vec3d m = Vec3d(q.p) - Vec3d(q.ng) * depth;
                double reach = 2 * size;
                Vec3f o(m - Vec3d(w) * reach);
                // Exact from here on: the ray from the rounded origin reaches m' at t = reach.
                Vec3d mExact = Vec3d(o) + Vec3d(w) * reach;
                if (!reference.inside(mExact) || reference.inside(Vec3d(o))) continue;
                ++built;
                for (Method meth : kMethods) {
                    SurfaceHit h;
                    bool hit = worlds[int(meth)].intersect({o, w}, &h);
                    // A first hit at or beyond m skipped the entry.
                    tally[int(meth)].add(!hit || double(h.t) >= reach);
                }
            }
            EXPECT_GT(built, 1000) << s.name << pl.name;
            report("grazing at silhouette", s.name + pl.name, tally[0], tally[1]);
            EXPECT_EQ(tally[1].failures, 0) << s.name << pl.name;
        }
}

// Rays from 1 unit above the plane y = 0 at angles down to 1e-7 radians: they must hit at the
// distance 1 / tan(angle), up to 10^7 away, within the hit's error bound.
TEST(Stability, GrazingRaysOnThePlane) {
    Tally tally[2];
    for (Method m : kMethods) {
        World w = makeWorld(R"({"type": "plane", "method": "{M}"})", m);
        std::mt19937 rng(37);
        std::uniform_real_distribution<double> u(0, 1);
        for (int i = 0; i < 20000; ++i) {
            double angle = std::pow(10.0, -1 - 6 * u(rng)), phi = 2 * 3.141592653589793 * u(rng);
            Vec3f d(Vec3d{std::cos(angle) * std::cos(phi), -std::sin(angle),
                          std::cos(angle) * std::sin(phi)});
            Vec3f o{0.3f, 1, -0.2f};
            SurfaceHit h;
            bool failed = !w.intersect({o, d}, &h);
            if (!failed) {
                // The reference point, in long double, must be in the hit's error box.
                long double t = (long double)o.y / -(long double)d.y;
                // (its own rounding is a few long-double ulps of |o| + |t d|).
                for (int k = 0; k < 3; ++k) {
                    long double ref = (long double)o[k] + t * d[k];
                    long double slack = 4 * LDBL_EPSILON * (fabsl(o[k]) + fabsl(t * d[k]));
                    if (fabsl(ref - h.p[k]) > h.pError[k] + slack) failed = true;
                }
            }
            tally[int(m)].add(failed);
        }
    }
    report("grazing on the plane", "plane", tally[0], tally[1]);
    EXPECT_EQ(tally[1].failures, 0);
}

}  // namespace
}  // namespace glint::stability
