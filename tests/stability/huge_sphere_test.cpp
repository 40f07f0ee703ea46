// SPDX-License-Identifier: Apache-2.0
// The classic huge ground sphere: radius 1e6, the eye 1 unit above its surface. Every ray the
// double-precision reference says hits must hit (no holes), the hit must lie within its error
// bound, and a shadow ray from it to a light overhead must not be blocked by the sphere itself
// (no acne).
#include "stability.h"

#include <gtest/gtest.h>

namespace glint::stability {
namespace {

// Nearest root of |o + t d - c|^2 = r^2 in long double, or -1.
long double referenceT(Vec3f o, Vec3f d, Vec3d c, double r) {
    long double f[3] = {(long double)o.x - c.x, (long double)o.y - c.y, (long double)o.z - c.z};
    long double dd[3] = {d.x, d.y, d.z};
    long double a = 0, b = 0, cc = -(long double)r * r;
    for (int i = 0; i < 3; ++i) {
        a += dd[i] * dd[i];
        b += f[i] * dd[i];
        cc += f[i] * f[i];
    }
    long double disc = b * b - a * cc;
    if (disc < 0) return -1;
    long double q = -(b + (b < 0 ? -1 : 1) * sqrtl(disc));
    long double t0 = cc / q, t1 = q / a;
    if (t0 > t1) std::swap(t0, t1);
    return t0 > 0 ? t0 : (t1 > 0 ? t1 : -1);
}

TEST(Stability, HugeGroundSphere) {
    const double radius = 1e6;
    const Vec3d centre{0, -1e6, 0};
    const Vec3f eye{0, 1, 0}, light{0, 100, 0};
    std::string json =
        R"({"type": "sphere", "center": [0, -1e6, 0], "radius": 1e6, "method": "{M}"})";
    PerMethod<Tally> tally;
    for (IntersectMethod m : kMethods) {
        World w = makeWorld(json, m);
        std::mt19937 rng(23);
        std::uniform_real_distribution<float> u(0, 1);
        Tally& t = tally[m];
        for (int i = 0; i < 100000; ++i) {
            // Ground points from 1 to 1000 units away (log-uniform), up to the horizon's third.
            float dist = std::pow(10.f, 3 * u(rng)), phi = 2 * kPi * u(rng);
            Vec3f target{dist * std::cos(phi), 0, dist * std::sin(phi)};
            Vec3f d = normalize(target - eye);
            long double tRef = referenceT(eye, d, centre, radius);
            if (tRef <= 0) continue;
            SurfaceHit hit;
            bool failed = !w.intersect({eye, d}, &hit);  // a hole
            if (!failed) {
                // The reference point must lie in the hit's error box.
                for (int k = 0; k < 3; ++k) {
                    long double pRef = (long double)eye[k] + tRef * d[k];
                    if (fabsl(pRef - hit.p[k]) > hit.pError[k]) failed = true;
                }
                // Acne: the light is above every tangent plane here, so nothing may block it.
                if (w.accel->transmittance(hit.spawnRayTo(light), 1.f).isBlack()) failed = true;
            }
            t.add(failed);
        }
    }
    report("huge sphere (r=1e6, eye 1 up)", "sphere", tally);
    EXPECT_EQ(tally.robust.failures, 0);
}

}  // namespace
}  // namespace glint::stability
