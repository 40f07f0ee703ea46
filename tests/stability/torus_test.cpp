// SPDX-License-Identifier: Apache-2.0
// Rays where quartic solvers fail on a torus, at major radius 1e-3, 1 and 1e4: rays in the
// equatorial plane just inside the hole, tangent to the inner equator (four crossings, the inner
// two nearly a double root); rays parallel to the symmetry axis through the tube (two
// crossings) and along the axis itself (none). Every crossing must be found, each reference
// point must lie in its hit's error box, and no crossing may be invented.
#include "stability.h"

#include <gtest/gtest.h>

namespace glint::stability {
namespace {

struct Expected {
    Ray ray;
    std::vector<Vec3d> points;  // reference crossings in order, in long-double-exact form
};

// All crossings of the ray with the torus, by stepping tMin from hit to hit.
std::vector<SurfaceHit> allHits(const World& w, Ray ray) {
    std::vector<SurfaceHit> hits;
    // Step through the scene in object space: the shape is the only one, so its crossings are
    // the scene's. Stepping uses the shape directly, as CSG and transmissive shadows do.
    const Shape& shape = *w.desc.shapes[0].shape;
    float tMin = 0;
    ShapeHit h;
    while (hits.size() < 8 && shape.intersect(0, ray, tMin, 1e30f, &h)) {
        SurfaceHit s;
        s.t = h.t;
        s.p = h.p;
        s.pError = h.pError;
        s.ng = h.ng;
        hits.push_back(s);
        if (!(h.t > tMin)) break;
        tMin = h.t;
    }
    return hits;
}

bool matches(const std::vector<SurfaceHit>& hits, const std::vector<Vec3d>& expected) {
    if (hits.size() != expected.size()) return false;
    for (size_t i = 0; i < hits.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            // The reference rounded to float is a representable surface point; allow that rounding.
            double slack = std::abs(double(float(expected[i][k])) - expected[i][k]);
            if (std::abs(double(hits[i].p[k]) - expected[i][k]) > double(hits[i].pError[k]) + slack)
                return false;
        }
        if (!std::isfinite(hits[i].ng.x) || !std::isfinite(hits[i].ng.y) ||
            !std::isfinite(hits[i].ng.z))
            return false;
    }
    return true;
}

TEST(Stability, TorusTangentAndAxisRays) {
    PerMethod<Tally> tangent, parallel, axis;
    for (double major : {1e-3, 1.0, 1e4}) {
        // The torus holds its radii as floats: the reference must use exactly those.
        double R = double(float(major)), r = double(float(0.3 * major));
        char json[200];
        std::snprintf(
            json, sizeof json,
            R"({"type": "torus", "major_radius": %.17g, "minor_radius": %.17g, "method": "{M}"})",
            R, r);
        for (IntersectMethod m : kMethods) {
            World w = makeWorld(json, m);
            std::mt19937 rng(41);
            std::uniform_real_distribution<double> u(0, 1);
            for (int i = 0; i < 3000; ++i) {
                // In the plane y = 0, rotated by phi about the axis: the line at distance x0
                // from the axis, x0 = (R - r)(1 - delta), crosses the circles rho = R +- r at
                // s = +-sqrt((R +- r)^2 - x0^2) along the line.
                double phi = 2 * glint::kPiD * u(rng), delta = std::pow(10.0, -2 - 4 * u(rng));
                Vec3d across{std::cos(phi), 0, std::sin(phi)},
                    along{-std::sin(phi), 0, std::cos(phi)};
                float x0f = float((R - r) * (1 - delta));
                Vec3f o(across * double(x0f) - along * (3 * R));
                Vec3f d(along);
                // The rounded ray is what is traced: recompute the reference for it exactly.
                Vec3d od(o), dd(d);
                double dn = length(dd);
                Vec3d du = dd / dn;
                // Closest approach of the traced line to the axis, and distances along it.
                Vec3d oxz{od.x, 0, od.z}, dxz{du.x, 0, du.z};
                double sClosest = -dot(oxz, dxz) / dot(dxz, dxz);
                Vec3d c = od + du * sClosest;
                double rho2 = c.x * c.x + c.z * c.z;
                std::vector<Vec3d> pts;
                double inner = (R - r) * (R - r) - rho2, outer = (R + r) * (R + r) - rho2;
                double sDir = std::sqrt(dot(dxz, dxz));
                if (std::abs(c.y) < 1e-30 && inner > 0) {
                    double a = std::sqrt(outer) / sDir, b = std::sqrt(inner) / sDir;
                    for (double s : {-a, -b, b, a}) pts.push_back(c + du * s);
                }
                if (pts.size() != 4) continue;
                tangent[m].add(!matches(allHits(w, {o, d}), pts));
            }
            for (int i = 0; i < 2000; ++i) {
                // Parallel to the axis at distance rho0 in (R - r, R + r): y = +-sqrt(r^2 - (rho0 -
                // R)^2).
                double phi = 2 * glint::kPiD * u(rng);
                float rho0 = float(R - r + 2 * r * (0.001 + 0.998 * u(rng)));
                Vec3f o(Vec3d{rho0 * std::cos(phi), -3 * R, rho0 * std::sin(phi)});
                double rho = std::sqrt(double(o.x) * o.x + double(o.z) * o.z);
                double h = std::sqrt(r * r - (rho - R) * (rho - R));
                std::vector<Vec3d> pts = {{o.x, -h, o.z}, {o.x, h, o.z}};
                parallel[m].add(!matches(allHits(w, {o, {0, 1, 0}}), pts));
                // Along the axis itself, and a hair off it: no crossing at all.
                float off = float((R - r) * std::pow(10.0, -1 - 6 * u(rng)));
                Vec3f oa{off * float(std::cos(phi)), float(-3 * R), off * float(std::sin(phi))};
                axis[m].add(!allHits(w, {oa, {0, 1, 0}}).empty());
            }
        }
    }
    report("torus tangent to inner equator", "torus", tangent);
    report("torus parallel to axis", "torus", parallel);
    report("torus along the axis", "torus", axis);
    EXPECT_EQ(tangent.robust.failures, 0);
    EXPECT_EQ(parallel.robust.failures, 0);
    EXPECT_EQ(axis.robust.failures, 0);
    EXPECT_GT(tangent.robust.trials, 3000);
}

}  // namespace
}  // namespace glint::stability
