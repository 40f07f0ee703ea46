// SPDX-License-Identifier: Apache-2.0
// The bicubic patch's single-patch failure-map cases, shared by the failure map
// (bezier_failure_map_test.cpp, which asserts on their failure rates over random rays) and the
// bench's --maps mode (tests/bench/bezier_bench.cpp, the failure-map images of
// tools/chart-bezier), so that both measure the same patches against the same closed forms,
// judged the same way. The saddle z = 4 (x - 1/2)(y - 1/2) and the patch folded over itself
// are bicubics whose crossings with a ray are the roots of a quadratic and of a cubic in t.
#pragma once

#include "bezier/clipping.h"
#include "bezier/newton.h"
#include "bezier/tessellate.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace glint::bezier_cases {

namespace bz = glint::bezier;
using Real = long double;

struct Exact {
    Real t, u, v;
};
struct PatchRay {
    bz::RayD ray;
    std::vector<Exact> exact;  // every crossing with t > 0, in order
};

/// A ray's outcome against the exact crossings: right (every crossing found, or none where there
/// is none), missed (fewer crossings than the exact ones), wrong (as many, one of them off by
/// more than its bound), a false hit (more crossings than the exact ones). The letters are the
/// bench's map encoding, the implicit surface's (tests/stability/implicit_cases.h).
enum class Outcome : char { Hit = 'h', Empty = 'e', Missed = 'm', Wrong = 'w', FalseHit = 'f' };
inline bool failed(Outcome o) {
    return o != Outcome::Hit && o != Outcome::Empty;
}

/// Judges a crossing count and, where it is right, whether crossing k is within its bound.
template <class WithinBound>
Outcome judge(size_t found, const PatchRay& r, WithinBound within) {
    if (found < r.exact.size()) return Outcome::Missed;
    if (found > r.exact.size()) return Outcome::FalseHit;
    for (size_t k = 0; k < found; ++k)
        if (!within(k)) return Outcome::Wrong;
    return r.exact.empty() ? Outcome::Empty : Outcome::Hit;
}

/// Newton's or clipping's crossings: each point within its own error box of the exact point.
inline Outcome judgeCrossings(const std::vector<bz::Crossing>& got, const PatchRay& r) {
    return judge(got.size(), r, [&](size_t k) {
        for (int i = 0; i < 3; ++i) {
            Real q = Real(r.ray.o[i]) + r.exact[k].t * Real(r.ray.d[i]);
            if (std::abs(Real(got[k].sp.p[i]) - q) > Real(got[k].pError[i])) return false;
        }
        return true;
    });
}

/// Crossings of a ray with triangles (Moller-Trumbore in double, both sides), sorted by t.
inline std::vector<double> triangleCrossings(const bz::Tessellation& tess, const bz::RayD& r) {
    std::vector<double> ts;
    for (size_t k = 0; k + 2 < tess.indices.size(); k += 3) {
        const Vec3d& a = tess.positions[tess.indices[k]];
        const Vec3d& b = tess.positions[tess.indices[k + 1]];
        const Vec3d& c = tess.positions[tess.indices[k + 2]];
        Vec3d e1 = b - a, e2 = c - a, pv = cross(r.d, e2);
        double det = dot(e1, pv);
        if (det == 0) continue;
        Vec3d tv = r.o - a;
        double u = dot(tv, pv) / det;
        if (u < 0 || u > 1) continue;
        Vec3d qv = cross(tv, e1);
        double v = dot(r.d, qv) / det;
        if (v < 0 || u + v > 1) continue;
        double t = dot(e2, qv) / det;
        if (t > 0) ts.push_back(t);
    }
    std::sort(ts.begin(), ts.end());
    // A ray through a shared edge or vertex crosses each triangle there: one crossing.
    ts.erase(std::unique(ts.begin(), ts.end(),
                         [](double x, double y) {
                             return std::abs(x - y) <= 1e-12 * std::max(1.0, std::abs(x));
                         }),
             ts.end());
    return ts;
}

/// A tessellation's crossings, judged by its own bound: the triangles are within the sag of the
/// patch (at the same parameters); along the ray that is the sag over the cosine of incidence,
/// to first order.
inline Outcome judgeTriangles(const bz::Tessellation& tess, const bz::Patch& patch,
                              const PatchRay& r) {
    std::vector<double> ts = triangleCrossings(tess, r.ray);
    double dl = length(r.ray.d);
    return judge(ts.size(), r, [&](size_t k) {
        const Exact& e = r.exact[k];
        bz::SurfacePoint sp = bz::evaluate(patch, double(e.u), double(e.v));
        Vec3d n = normalize(cross(sp.dpdu, sp.dpdv));
        double cosine = std::abs(dot(n, r.ray.d)) / dl;
        return double(std::abs(Real(ts[k]) - e.t)) * dl <= tess.sag / cosine;
    });
}

// ---- The saddle ----------------------------------------------------------------------------

/// The saddle z = 4 (x - 1/2)(y - 1/2), x = u, y = v.
inline Vec3d saddlePoint(double u, double v) {
    return {u, v, 4 * (u - 0.5) * (v - 0.5)};
}
/// The saddle as a bicubic: a bilinear map's Bernstein coefficients are its values at (j / 3,
/// i / 3) (degree elevation), so the bicubic is exactly the saddle.
inline bz::Patch saddlePatch() {
    bz::Patch p;
    for (size_t i = 0; i < 4; ++i)
        for (size_t j = 0; j < 4; ++j) p.P[i][j] = saddlePoint(double(j) / 3, double(i) / 3);
    return p;
}
inline std::vector<Exact> saddleCrossings(const bz::RayD& r) {
    Real ox = r.o.x - 0.5L, oy = r.o.y - 0.5L, oz = r.o.z, dx = r.d.x, dy = r.d.y, dz = r.d.z;
    Real a = 4 * dx * dy, b = 4 * (ox * dy + oy * dx) - dz, c = 4 * ox * oy - oz;
    std::vector<Real> ts;
    if (a == 0) {
        if (b != 0) ts.push_back(-c / b);
    } else {
        Real disc = b * b - 4 * a * c;
        if (disc < 0) return {};
        Real q = -0.5L * (b + std::copysign(std::sqrt(disc), b));
        ts = {q / a, c / q};
    }
    std::vector<Exact> out;
    for (Real t : ts) {
        Real u = r.o.x + t * dx, v = r.o.y + t * dy;
        if (t > 0 && u >= 0 && u <= 1 && v >= 0 && v <= 1) out.push_back({t, u, v});
    }
    std::sort(out.begin(), out.end(), [](const Exact& x, const Exact& y) { return x.t < y.t; });
    return out;
}
/// Whether a crossing lies within a rounding of the patch's edge, where whether it is one is
/// the rounding's choice: such rays are left out.
inline bool nearEdge(const bz::RayD& r, const std::vector<Exact>& xs) {
    for (const Exact& e : xs) {
        Real u = r.o.x + e.t * r.d.x, v = r.o.y + e.t * r.d.y;
        if (std::min({u, 1 - u, v, 1 - v}) < 1e-9L) return true;
    }
    return false;
}

/// A nearly horizontal ray at azimuth `a` and `tilt` through `through`, near the saddle point,
/// where the tangent plane is horizontal and Newton's Jacobian [Su Sv -d] is singular.
inline PatchRay saddleStartRay(double a, double tilt, const Vec3d& through) {
    Vec3d dir = normalize(Vec3d{std::cos(a), std::sin(a), tilt});
    bz::RayD r{through - dir * 2.0, dir};
    return {r, saddleCrossings(r)};
}

/// The ray from the saddle's point p along `tangent`, tilted into the surface by `tilt` rad
/// (negative: outward, a near miss), starting 1.5 before p.
inline PatchRay grazingRay(const bz::SurfacePoint& sp, const Vec3d& tangent, double tilt) {
    Vec3d n = normalize(cross(sp.dpdu, sp.dpdv));
    Vec3d d = normalize(tangent - n * tilt);
    bz::RayD r{sp.p - d * 1.5, d};
    return {r, saddleCrossings(r)};
}

/// Rays from a point of the saddle along a random tangent, tilted into the surface by 10^lo to
/// 10^hi of a radian (either way: outward, a near miss): two crossings close together, or none.
inline std::vector<PatchRay> grazingRays(const bz::Patch& p, double lo, double hi,
                                         std::mt19937& rng) {
    std::uniform_real_distribution<double> U(0.1, 0.9), S(-1, 1), E(0, 1);
    std::vector<PatchRay> rays;
    while (rays.size() < 2000) {
        bz::SurfacePoint sp = bz::evaluate(p, U(rng), U(rng));
        Vec3d n = normalize(cross(sp.dpdu, sp.dpdv));
        Vec3d tangent = normalize(cross(n, normalize(Vec3d{S(rng), S(rng), S(rng)})));
        double tilt = std::pow(10.0, lo + (hi - lo) * E(rng)) * (S(rng) < 0 ? -1 : 1);
        PatchRay r = grazingRay(sp, tangent, tilt);
        if (nearEdge(r.ray, r.exact)) continue;
        rays.push_back(r);
    }
    return rays;
}

/// The failure map's grid of grazing rays: each row one point of the saddle and one tangent,
/// the tilt growing from 10^lo to 10^hi rad along the row, into the surface on the even rows
/// and outward (near misses) on the odd ones. A row with a crossing at the edge is drawn again.
inline std::vector<PatchRay> grazingGrid(const bz::Patch& p, double lo, double hi, int w, int h,
                                         unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(0.1, 0.9), S(-1, 1);
    std::vector<PatchRay> rays;
    for (int y = 0; y < h;) {
        bz::SurfacePoint sp = bz::evaluate(p, U(rng), U(rng));
        Vec3d n = normalize(cross(sp.dpdu, sp.dpdv));
        Vec3d tangent = normalize(cross(n, normalize(Vec3d{S(rng), S(rng), S(rng)})));
        std::vector<PatchRay> row;
        bool edge = false;
        for (int x = 0; x < w && !edge; ++x) {
            double tilt = std::pow(10.0, lo + (hi - lo) * (x + 0.5) / w) * (y % 2 ? -1 : 1);
            row.push_back(grazingRay(sp, tangent, tilt));
            edge = nearEdge(row.back().ray, row.back().exact);
        }
        if (edge) continue;
        rays.insert(rays.end(), row.begin(), row.end());
        ++y;
    }
    return rays;
}

// ---- The fold ------------------------------------------------------------------------------

// x(u) runs forward, back and forward again (control x 0, 2.2, -1.2, 1), z(u) rises, y = v:
// rays along z meet it up to three times, where x(u) = x0 (a cubic, bisected in long double).
constexpr double kFoldX[4] = {0, 2.2, -1.2, 1}, kFoldZ[4] = {0, 0.4, 0.8, 1.2};

inline bz::Patch foldedPatch() {
    bz::Patch p;
    for (size_t i = 0; i < 4; ++i)
        for (size_t j = 0; j < 4; ++j) p.P[i][j] = {kFoldX[j], double(i) / 3, kFoldZ[j]};
    return p;
}

/// The ray up z from (x0, y0, -1) and its crossings with the fold.
inline PatchRay foldRay(double x0, double y0) {
    auto bez = [](const double c[4], Real u) {
        Real s = 1 - u;
        return c[0] * s * s * s + 3 * c[1] * u * s * s + 3 * c[2] * u * u * s + c[3] * u * u * u;
    };
    bz::RayD r{{x0, y0, -1}, {0, 0, 1}};
    std::vector<Exact> ex;
    const int kGrid = 2048;
    for (int k = 0; k < kGrid; ++k) {
        Real a = Real(k) / kGrid, b = Real(k + 1) / kGrid;
        Real fa = bez(kFoldX, a) - x0, fb = bez(kFoldX, b) - x0;
        if ((fa < 0) == (fb < 0)) continue;
        for (int it = 0; it < 80; ++it) {
            Real m = (a + b) / 2, fm = bez(kFoldX, m) - x0;
            if ((fm < 0) == (fa < 0)) {
                a = m;
                fa = fm;
            } else {
                b = m;
            }
        }
        ex.push_back({bez(kFoldZ, (a + b) / 2) + 1, (a + b) / 2, Real(y0)});
    }
    return {r, ex};
}

// ---- The cases as the maps lay them out ------------------------------------------------------

/// A case of the map: its patch, its rays on a w x h pixel grid (row-major from the top left)
/// and a caption of the grid's axes.
struct MapCase {
    const char* mode;
    const char* axes;
    bz::Patch patch;
    std::vector<PatchRay> rays;
};

inline std::vector<MapCase> mapCases(int w, int h) {
    std::vector<MapCase> out;
    bz::Patch saddle = saddlePatch();
    {
        // Through a point a third of a 64 x 64 cell from the saddle point (off the
        // tessellation's vertex there, which its triangles' edge tests would decide), at every
        // azimuth and tilt.
        MapCase c{
            "Newton start in a saddle", "rows: azimuth; columns: tilt -0.02 to 0.02", saddle, {}};
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                c.rays.push_back(saddleStartRay(kPiD * (2.0 * (y + 0.5) / h - 1),
                                                0.02 * (2.0 * (x + 0.5) / w - 1),
                                                {0.5 + 1.0 / 192, 0.5 + 0.5 / 192, 0}));
        out.push_back(c);
    }
    out.push_back({"grazing a saddle, tilt 1e-3 to 1e-1",
                   "rows: surface points, even in, odd out; columns: tilt 1e-3 to 1e-1 rad", saddle,
                   grazingGrid(saddle, -3, -1, w, h, 31)});
    out.push_back({"grazing a saddle, tilt 1e-6 to 1e-3",
                   "rows: surface points, even in, odd out; columns: tilt 1e-6 to 1e-3 rad", saddle,
                   grazingGrid(saddle, -6, -3, w, h, 32)});
    {
        MapCase c{"patch folded over itself",
                  "view along z: x -0.1 to 1.1, y 0.02 to 0.98",
                  foldedPatch(),
                  {}};
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                c.rays.push_back(foldRay(-0.1 + 1.2 * (x + 0.5) / w, 0.98 - 0.96 * (y + 0.5) / h));
        out.push_back(c);
    }
    return out;
}

}  // namespace glint::bezier_cases
