// SPDX-License-Identifier: Apache-2.0
// Grazing rays at the silhouette of every solid. Each ray is built to pass through a point m a
// hair inside the solid (depth 1e-3 to 1e-5 of its size below a surface point, along a tangent
// direction) from an origin outside it; inside() in double confirms both, so the ray must hit
// the surface before reaching m. A miss, or a first hit beyond m, is a failure. Under a shearing
// transform too. The infinite plane is probed at grazing angles down to 1e-7 radians, the disk
// and the polygon down to 1e-6.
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
            World reference = makeWorld(s.json, IntersectMethod::Robust, pl.transform);
            const Shape& shape = *reference.desc.shapes[0].shape;
            Transform objectFromRender = reference.renderFromObject.inverse();
            PerMethod<World> worlds{makeWorld(s.json, IntersectMethod::Naive, pl.transform),
                                    makeWorld(s.json, IntersectMethod::Robust, pl.transform)};
            std::mt19937 rng(31);
            PerMethod<Tally> tally;
            float size = s.size * pl.scale;
            int built = 0;
            for (int attempt = 0; attempt < 200000 && built < 6000; ++attempt) {
                SurfaceHit q;
                if (!randomSurfaceHit(reference, pl.centre, size, rng, &q)) continue;
                Vec3f t1, t2;
                coordinateSystem(q.ng, &t1, &t2);
                float angle = 2 * kPi * std::uniform_real_distribution<float>(0, 1)(rng);
                Vec3f w = normalize(t1 * std::cos(angle) + t2 * std::sin(angle));
                // Depths 1e-3 to 1e-6 of the size below the surface (the origin, 2 sizes away, is
                // itself only known to a float ulp, ~1e-7 of that); on convex solids every other
                // ray passes as far *above* it instead, and must miss.
                double depth = size * std::pow(10.0, -3.0 - double(built % 4));
                bool above = s.convex && built % 2 == 1;
                if (above && built % 4 > 1) depth = size * 1e-3;  // clear of the normal's error
                Vec3d m = Vec3d(q.p) + Vec3d(q.ng) * (above ? depth : -depth);
                double reach = 2 * size;
                Vec3f o(m - Vec3d(w) * reach);
                // Exact from here on, for the ray as the shape sees it: mapped into object space
                // in float as the Embree layer maps it, from its rounded origin it reaches m' at
                // t = reach (t is the same in both spaces).
                Ray objectRay{objectFromRender.point(o), objectFromRender.vector(w)};
                Vec3d mExact = Vec3d(objectRay.o) + Vec3d(objectRay.d) * reach;
                if (shape.inside(mExact) != !above || shape.inside(Vec3d(objectRay.o))) continue;
                ++built;
                for (IntersectMethod meth : kMethods) {
                    const World& world = worlds[meth];
                    SurfaceHit h;
                    bool hit = world.intersect({o, w}, &h);
                    bool failed;
                    if (above) {
                        // The tangent plane separates a convex solid from the ray.
                        failed = hit;
                    } else {
                        // A miss, a first hit at or beyond m (the entry skipped), or a hit that
                        // is not on the surface within its error bound (too early).
                        failed = !hit || double(h.t) >= reach ||
                                 !boxStraddlesBoundary(world, h.p, h.pError);
                    }
                    tally[meth].add(failed);
                }
            }
            EXPECT_GT(built, 1000) << s.name << pl.name;
            report("grazing at silhouette", s.name + pl.name, tally);
            EXPECT_EQ(tally.robust.failures, 0) << s.name << pl.name;
        }
}

// Rays from 1 unit above the plane y = 0 at angles down to 1e-7 radians: they must hit at the
// distance 1 / tan(angle), up to 10^7 away, within the hit's error bound.
TEST(Stability, GrazingRaysOnThePlane) {
    PerMethod<Tally> tally;
    for (IntersectMethod m : kMethods) {
        World w = makeWorld(R"({"type": "plane", "method": "{M}"})", m);
        std::mt19937 rng(37);
        std::uniform_real_distribution<double> u(0, 1);
        for (int i = 0; i < 20000; ++i) {
            double angle = std::pow(10.0, -1 - 6 * u(rng)), phi = 2 * glint::kPiD * u(rng);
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
            tally[m].add(failed);
        }
    }
    report("grazing on the plane", "plane", tally);
    EXPECT_EQ(tally.robust.failures, 0);
}

// Even-odd point-in-polygon in double over (x, z) loops: the test's own reference.
bool insideLoops(const std::vector<std::vector<Vec3d>>& loops, double x, double z, double margin) {
    bool in = false;
    for (const auto& loop : loops)
        for (size_t i = 0; i < loop.size(); ++i) {
            const Vec3d &a = loop[i], &b = loop[(i + 1) % loop.size()];
            // Too close to an edge to call: skip the point.
            Vec3d e = b - a, f = Vec3d{x, 0, z} - a;
            double s = std::clamp(dot(f, e) / dot(e, e), 0.0, 1.0);
            if (length(f - e * s) < margin) return false;
            if ((a.z > z) != (b.z > z) && x < a.x + (z - a.z) / (b.z - a.z) * (b.x - a.x)) in = !in;
        }
    return in;
}

// Rays at 1e-6 to 1e-2 radians to the disk's and the polygon's planes, aimed at points well
// inside them: they must hit, within the error bound of the long-double plane intersection.
TEST(Stability, GrazingRaysOnPlanarShapes) {
    const std::vector<std::vector<Vec3d>> polygon = {
        {{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {0, 0, 0.2}, {-1, 0, 1}},
        {{-0.5, 0, -0.5}, {0.5, 0, -0.5}, {0, 0, -0.1}}};
    for (int shape = 0; shape < 2; ++shape) {
        const Subject& s = planarSurfaces()[shape];
        // Plane dot(n, p) = 0 through the origin: the disk's normal as written, or y for the
        // polygon (all its points have y = 0).
        Vec3d n = shape == 0 ? Vec3d(Vec3f{0.3f, 1, 0.2f}) : Vec3d{0, 1, 0};
        Vec3d nu = normalize(n);
        Vec3f t1f, t2f;
        coordinateSystem(Vec3f(nu), &t1f, &t2f);
        Vec3d t1 = normalize(Vec3d(t1f) - nu * dot(Vec3d(t1f), nu));
        Vec3d t2 = cross(nu, t1);
        PerMethod<Tally> tally;
        for (IntersectMethod m : kMethods) {
            World w = makeWorld(s.json, m);
            std::mt19937 rng(67);
            std::uniform_real_distribution<double> u(0, 1);
            while (tally[m].trials < 20000) {
                // A target point well inside the shape, in the plane.
                Vec3d q;
                if (shape == 0) {
                    double r = 0.32 + 0.66 * u(rng), a = 2 * glint::kPiD * u(rng);
                    q = (t1 * std::cos(a) + t2 * std::sin(a)) * r;
                } else {
                    q = {2 * u(rng) - 1, 0, 2 * u(rng) - 1};
                    if (!insideLoops(polygon, q.x, q.z, 1e-2)) continue;
                }
                double angle = std::pow(10.0, -6 + 4 * u(rng)), phi = 2 * glint::kPiD * u(rng);
                Vec3d along = t1 * std::cos(phi) + t2 * std::sin(phi);
                Vec3f d(along * std::cos(angle) - nu * std::sin(angle));
                Vec3f o(q - Vec3d(d) * 3.0);
                // The rounded ray's own crossing of the plane, in long double.
                long double num = 0, den = 0;
                for (int k = 0; k < 3; ++k) {
                    num -= (long double)n[k] * o[k];
                    den += (long double)n[k] * d[k];
                }
                if (den == 0) continue;
                long double t = num / den;
                long double ref[3];
                for (int k = 0; k < 3; ++k) ref[k] = (long double)o[k] + t * d[k];
                // Still well inside after rounding the ray?
                if (shape == 0) {
                    double r =
                        std::sqrt(double(ref[0] * ref[0] + ref[1] * ref[1] + ref[2] * ref[2]));
                    if (r < 0.31 || r > 0.99) continue;
                } else if (!insideLoops(polygon, double(ref[0]), double(ref[2]), 5e-3)) {
                    continue;
                }
                SurfaceHit h;
                bool failed = !w.intersect({o, d}, &h);
                for (int k = 0; k < 3 && !failed; ++k) {
                    long double slack = 4 * LDBL_EPSILON * (fabsl(o[k]) + fabsl(t * d[k]));
                    if (fabsl(ref[k] - h.p[k]) > h.pError[k] + slack) failed = true;
                }
                tally[m].add(failed);
            }
        }
        report("grazing on planar shapes", s.name, tally);
        EXPECT_EQ(tally.robust.failures, 0) << s.name;
    }
}

}  // namespace
}  // namespace glint::stability
