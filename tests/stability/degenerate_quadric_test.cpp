// SPDX-License-Identifier: Apache-2.0
// Quadrics whose ray polynomial is close to degenerate: a cylinder written as a general quadric
// hit by rays nearly along its axis (the t^2 coefficient tends to 0), a nearly-cylindrical
// ellipsoid with A = 1e-8, and rays through and around a cone's apex, where the gradient
// vanishes. Each hit is checked against a long-double reference: the reference point must lie in
// the hit's error box, and the normal must be finite; a miss where the reference hits inside the
// clip box, or a hit where it misses, is a failure.
#include "stability.h"

#include <gtest/gtest.h>

#include <array>

namespace glint::stability {
namespace {

using Coeffs = std::array<long double, 10>;

long double evaluate(const Coeffs& q, long double x, long double y, long double z) {
    return q[0] * x * x + q[1] * y * y + q[2] * z * z + q[3] * x * y + q[4] * x * z + q[5] * y * z +
           q[6] * x + q[7] * y + q[8] * z + q[9];
}

// The nearest crossing of the open quadric surface inside the clip box (lo, hi), in long double;
// returns false when there is none. `margin` reports how close it is to the box boundary.
bool reference(const Coeffs& q, Vec3d lo, Vec3d hi, Vec3f of, Vec3f df, Vec3d* p, double* margin) {
    long double o[3] = {of.x, of.y, of.z}, d[3] = {df.x, df.y, df.z};
    // Q(o + t d) = a t^2 + b t + c, expanded exactly in long double.
    auto at = [&](long double t) {
        return evaluate(q, o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]);
    };
    long double c = at(0), s1 = at(1), sm = at(-1);
    long double a = (s1 + sm) / 2 - c, b = (s1 - sm) / 2;
    long double roots[2];
    int n = 0;
    if (fabsl(a) == 0) {
        if (b != 0) roots[n++] = -c / b;
    } else {
        long double disc = b * b - 4 * a * c;
        if (disc >= 0) {
            long double qq = -0.5L * (b + (b < 0 ? -1 : 1) * sqrtl(disc));
            roots[n++] = qq / a;
            if (qq != 0) roots[n++] = c / qq;
        }
    }
    if (n == 2 && roots[0] > roots[1]) std::swap(roots[0], roots[1]);
    for (int i = 0; i < n; ++i) {
        if (roots[i] <= 0) continue;
        Vec3d pt{double(o[0] + roots[i] * d[0]), double(o[1] + roots[i] * d[1]),
                 double(o[2] + roots[i] * d[2])};
        double m = 1e300;
        for (int k = 0; k < 3; ++k) m = std::min({m, pt[k] - lo[k], hi[k] - pt[k]});
        if (m < 0) continue;
        *p = pt;
        *margin = m;
        return true;
    }
    return false;
}

struct Case {
    const char* name;
    Coeffs q;
    Vec3d lo, hi;
};

bool pointInBox(const SurfaceHit& h, const Vec3d& p) {
    for (int k = 0; k < 3; ++k) {
        double slack = std::abs(double(float(p[k])) - p[k]);
        if (std::abs(double(h.p[k]) - p[k]) > double(h.pError[k]) + slack) return false;
    }
    return std::isfinite(h.ng.x) && std::isfinite(h.ng.y) && std::isfinite(h.ng.z);
}

TEST(Stability, NearlyDegenerateQuadrics) {
    const Case cases[] = {
        {"cylinder as quadric, rays near its axis",
         {1, 0, 1, 0, 0, 0, 0, 0, 0, -1},
         {-2, -1000, -2},
         {2, 1000, 2}},
        {"ellipsoid with A = 1e-8",
         {1e-8L, 1, 1, 0, 0, 0, 0, 0, 0, -1},
         {-900, -2, -2},
         {900, 2, 2}},
        {"double cone at its apex", {1, -1, 1, 0, 0, 0, 0, 0, 0, 0}, {-1, -1, -1}, {1, 1, 1}},
    };
    for (int ci = 0; ci < 3; ++ci) {
        const Case& cs = cases[ci];
        char json[512];
        std::snprintf(
            json, sizeof json,
            R"({"type": "quadric", "coefficients": [%.17Lg, %.17Lg, %.17Lg, %.17Lg, %.17Lg, %.17Lg, %.17Lg, %.17Lg, %.17Lg, %.17Lg], "bounds_min": [%g, %g, %g], "bounds_max": [%g, %g, %g], "method": "{M}"})",
            cs.q[0], cs.q[1], cs.q[2], cs.q[3], cs.q[4], cs.q[5], cs.q[6], cs.q[7], cs.q[8],
            cs.q[9], cs.lo.x, cs.lo.y, cs.lo.z, cs.hi.x, cs.hi.y, cs.hi.z);
        PerMethod<Tally> tally;
        for (IntersectMethod m : kMethods) {
            World w = makeWorld(json, m);
            std::mt19937 rng(43);
            std::uniform_real_distribution<double> u(0, 1);
            for (int i = 0; i < 20000; ++i) {
                Vec3f o, d;
                double phi = 2 * glint::kPiD * u(rng);
                if (ci == 0) {
                    // From inside the cylinder near the bottom of the box, 1e-3 to 0.3 rad off
                    // the axis: the t^2 coefficient is sin^2 of that.
                    double th = std::pow(10.0, -3 + 2.5 * u(rng));
                    o = Vec3f(Vec3d{0.5 * u(rng), -990, 0.5 * u(rng)});
                    d = Vec3f(Vec3d{std::sin(th) * std::cos(phi), std::cos(th),
                                    std::sin(th) * std::sin(phi)});
                } else if (ci == 1) {
                    // Along the long axis from inside, slowly drifting to the wall.
                    double th = std::pow(10.0, -3 + 2 * u(rng));
                    o = Vec3f(Vec3d{-850, 0.3 * u(rng), 0.3 * u(rng)});
                    d = Vec3f(Vec3d{std::cos(th), std::sin(th) * std::cos(phi),
                                    std::sin(th) * std::sin(phi)});
                } else {
                    // Through points within 1e-7..1e-1 of the apex, from outside the box.
                    double e = std::pow(10.0, -7 + 6 * u(rng));
                    Vec3d target{e * (u(rng) - 0.5), e * (u(rng) - 0.5), e * (u(rng) - 0.5)};
                    Vec3d from = Vec3d(test::randomUnit(rng)) * 3.0;
                    o = Vec3f(from);
                    d = Vec3f(normalize(target - Vec3d(o)));
                }
                Vec3d pRef;
                double margin;
                bool refHit = reference(cs.q, cs.lo, cs.hi, o, d, &pRef, &margin);
                // Crossings within float rounding of the clip box's faces are ambiguous.
                if (refHit && margin < 1e-5 * (1 + length(pRef))) continue;
                SurfaceHit h;
                bool got = w.intersect({o, d}, &h);
                tally[m].add(got != refHit || (got && !pointInBox(h, pRef)));
            }
        }
        report("near-degenerate quadric", cs.name, tally);
        EXPECT_EQ(tally.robust.failures, 0) << cs.name;
    }
}

}  // namespace
}  // namespace glint::stability
