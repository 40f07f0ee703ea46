// SPDX-License-Identifier: Apache-2.0
// The implicit surface's failure-map cases and bench surfaces, shared by the failure map
// (implicit_failure_map_test.cpp, which asserts on their failure rates) and the bench of speed
// against accuracy (tests/bench/implicit_bench.cpp, the data of tools/chart-implicit), so that
// both measure the same functions, containers, settings and rays, judged the same way. A case is
// f in a cube with the root finders' settings, random rays for the failure rates, a camera for
// camera-like rays, and rays on a pixel grid for the failure-map images. A ray is judged
// against the exact first root where one is known, else against interval subdivision (the
// reference), which finds the first crossing down to the float resolution of t.
#pragma once

#include "implicit/builtins.h"
#include "implicit/parser.h"
#include "implicit/root_finders.h"

#include <glint/math.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace glint::implicit_cases {

namespace im = glint::implicit;
using Real = long double;

/// The thread's CPU time in seconds: unlike the wall clock, it leaves out the time other
/// processes on a shared machine take the core away, so that times per ray compare.
inline double threadSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

/// The tape of `expr`, calling the user functions `functions` ("name(a, b) = body").
inline im::Tape compile(const std::string& expr, const std::vector<std::string>& functions = {}) {
    im::TapeBuilder b;
    im::ExpressionParser p(b);
    for (const std::string& fn : functions) p.declare(fn);
    return b.finish(p.parse(expr));
}

/// A uniformly distributed unit vector, drawn exactly as test::randomUnit draws it (the failure
/// map's rays predate this header and keep their values).
inline Vec3d randomUnit(std::mt19937& rng) {
    std::normal_distribution<float> n;
    for (;;) {
        Vec3f v{n(rng), n(rng), n(rng)};
        float l = length(v);
        if (l > 1e-3f) return Vec3d(v / l);
    }
}

struct RayCase {
    Vec3d o, d;
    std::optional<Real> exact;  // the first root, when known in closed form
};

/// How a failure-map image lays its rays on the pixel grid: a pinhole camera's view of the
/// cube, or (for grazing failures, which a camera's view shows on no pixel) one surface point
/// and tangent per row with the ray's tilt into the solid growing along the row.
enum class Grid { View, Grazing };

struct MapCase {
    std::string mode;
    im::Tape tape;
    double lo = -1, hi = 1;  // the container box, [lo, hi]^3
    im::FinderSettings base;
    /// Whether the plugin's "auto" would see a bound (a built-in's own, or max_gradient given).
    bool boundDeclared = true;
    std::vector<RayCase> rays;
    Vec3d eye{2.2, 1.5, 2.9};  // the camera of viewRays, looking at the origin
    Grid grid = Grid::View;
    unsigned gridSeed = 0;
};

inline MapCase makeCase(std::string mode, im::Tape tape, double lo = -1, double hi = 1) {
    MapCase c;
    c.mode = std::move(mode);
    c.tape = std::move(tape);
    c.lo = lo;
    c.hi = hi;
    return c;
}

/// The ray's stretch inside the cube [lo, hi]^3.
inline bool clip(const Vec3d& o, const Vec3d& d, double lo, double hi, double* t0, double* t1) {
    double a = 0, b = 1e30;
    for (int i = 0; i < 3; ++i) {
        double u = (lo - o[i]) / d[i], v = (hi - o[i]) / d[i];
        if (u > v) std::swap(u, v);
        a = std::max(a, u);
        b = std::min(b, v);
    }
    *t0 = a;
    *t1 = b;
    return a < b;
}

/// One method on one ray: its first crossing in the cube, if the ray enters the cube.
struct Traced {
    bool inBox = false, hit = false;
    double t0 = 0, t1 = 0;
    im::Crossing x;
};
inline Traced trace(const MapCase& c, const RayCase& r, im::Method method, im::EvalCounts* counts) {
    Traced res;
    res.inBox = clip(r.o, r.d, c.lo, c.hi, &res.t0, &res.t1);
    if (!res.inBox) return res;
    im::RayFunction g(c.tape, 0, r.o, r.d, counts);
    im::FinderSettings s = c.base;
    s.method = method;
    res.hit = im::findCrossing(g, res.t0, res.t1, s, &res.x);
    return res;
}

/// The interval reference of every ray (none where it finds no crossing or the ray misses the
/// cube).
inline std::vector<std::optional<im::Crossing>> references(const MapCase& c,
                                                           const std::vector<RayCase>& rays) {
    std::vector<std::optional<im::Crossing>> out(rays.size());
    im::EvalCounts scratch;
    for (size_t i = 0; i < rays.size(); ++i) {
        Traced r = trace(c, rays[i], im::Method::Interval, &scratch);
        if (r.hit) out[i] = r.x;
    }
    return out;
}

/// A ray's outcome: right (a hit at the reference's crossing, or no crossing where the
/// reference has none), missed, a wrong root (a crossing other than the first), a false hit (a
/// crossing where the reference has none). The letters are the bench's map encoding.
enum class Outcome : char { Hit = 'h', Empty = 'e', Missed = 'm', Wrong = 'w', FalseHit = 'f' };
inline bool failed(Outcome o) {
    return o != Outcome::Hit && o != Outcome::Empty;
}

/// Judges `r` (traced by a method) against the exact root when the ray has one, else against
/// the reference `ref`. A crossing is right when it lies within both brackets' widths of the
/// root, plus a few float resolutions of t for the rounding of the comparison.
inline Outcome judge(const RayCase& ray, const Traced& r, const std::optional<im::Crossing>& ref) {
    if (!r.inBox) return Outcome::Empty;
    double slack = 4 * im::tResolution(r.t0, r.t1);
    if (ray.exact) {
        if (!r.hit) return Outcome::Missed;
        return std::abs(Real(r.x.t) - *ray.exact) > Real(r.x.hi - r.x.lo + slack) ? Outcome::Wrong
                                                                                  : Outcome::Hit;
    }
    if (!ref) return r.hit ? Outcome::FalseHit : Outcome::Empty;
    if (!r.hit) return Outcome::Missed;
    return std::abs(r.x.t - ref->t) > (r.x.hi - r.x.lo) + (ref->hi - ref->lo) + slack
               ? Outcome::Wrong
               : Outcome::Hit;
}

/// A bound on |grad f| over the cube from one interval evaluation of the gradient: valid, and
/// loose by as much as interval arithmetic overestimates; infinite where f has no bound there.
inline double enclosedLipschitz(const im::Tape& tape, double lo, double hi) {
    using J = im::Jet<im::Interval, 3>;
    J x = J::constant(im::Interval(lo, hi)), y = x, z = x;
    x.d[0] = y.d[1] = z.d[2] = im::Interval(1.0);
    J v = im::evaluateTape<J>(tape, x, y, z);
    double s = 0;
    for (const im::Interval& di : v.d) s += di.magnitude() * di.magnitude();
    // Three products, two sums and the root each round once: gammaD(6) covers them.
    return std::sqrt(s) * (1 + gammaD(6));
}

/// Rays from a sphere of radius 3 about the origin towards random targets.
template <typename Target>
std::vector<RayCase> shootAt(int n, std::mt19937& rng, Target target) {
    std::vector<RayCase> rays;
    for (int i = 0; i < n; ++i) {
        Vec3d o = randomUnit(rng) * 3.0;
        auto [p, exact] = target(o);
        rays.push_back({o, p - o, exact});
    }
    return rays;
}

/// The first root of a ray with the sphere |p| = radius about the origin, in long double.
inline std::optional<Real> sphereRoot(const Vec3d& o, const Vec3d& d, Real radius) {
    Real a = 0, b = 0, cc = -radius * radius;
    for (int i = 0; i < 3; ++i) {
        a += Real(d[i]) * d[i];
        b += Real(o[i]) * d[i];
        cc += Real(o[i]) * o[i];
    }
    return (-b - std::sqrt(b * b - a * cc)) / a;
}

/// The w x h rays of a pinhole camera at c.eye looking at the origin, row-major from the top
/// left, with the cube's bounding sphere filling the frame's height.
inline std::vector<RayCase> viewRays(const MapCase& c, int w, int h) {
    Vec3d f = normalize(-c.eye);
    Vec3d right = normalize(cross(f, Vec3d{0, 1, 0})), up = cross(right, f);
    double reach = std::sqrt(3.0) * std::max(std::abs(c.lo), std::abs(c.hi));
    double half = std::tan(std::asin(std::min(1.0, reach / length(c.eye))));
    std::vector<RayCase> rays;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double sx = (2 * (x + 0.5) / w - 1) * half * w / h;
            double sy = (1 - 2 * (y + 0.5) / h) * half;
            rays.push_back({c.eye, f + right * sx + up * sy, std::nullopt});
        }
    return rays;
}

/// A grazing ray through the surface point p (normal nrm) along the tangent, tilted into the
/// solid by `tilt` radians, starting well before p.
inline RayCase grazingRay(const Vec3d& p, const Vec3d& nrm, const Vec3d& tangent, double tilt) {
    Vec3d d = normalize(tangent - nrm * tilt);
    return {p - d * 1.5, d, std::nullopt};
}

/// A point on the surface (found by intervals along a random ray at the inner 0.3 of the cube),
/// its unit normal and a random unit tangent.
inline void surfacePoint(const im::Tape& tape, std::mt19937& rng, Vec3d* p, Vec3d* nrm,
                         Vec3d* tangent) {
    im::EvalCounts counts;
    for (;;) {
        Vec3d o = randomUnit(rng) * 3.0;
        Vec3d target = randomUnit(rng) * 0.3;
        im::RayFunction g(tape, 0, o, target - o, &counts);
        im::FinderSettings s;
        s.method = im::Method::Interval;
        double t0, t1;
        im::Crossing x;
        if (!clip(o, target - o, -1, 1, &t0, &t1) || !im::findCrossing(g, t0, t1, s, &x)) continue;
        *p = o + (target - o) * x.t;
        using J = im::Jet<double, 3>;
        J jx = J::constant(p->x), jy = J::constant(p->y), jz = J::constant(p->z);
        jx.d[0] = jy.d[1] = jz.d[2] = 1;
        J v = im::evaluateTape<J>(tape, jx, jy, jz);
        *nrm = normalize(Vec3d{v.d[0], v.d[1], v.d[2]});
        *tangent = normalize(cross(*nrm, randomUnit(rng)));
        return;
    }
}

// Rays grazing the surface, tilted into the solid by 10^-4 to 10^-1 of a radian (log-uniform):
// the first crossing is near the surface point, the chord through the solid short.
inline std::vector<RayCase> grazingRays(const im::Tape& tape, int n, std::mt19937& rng) {
    std::vector<RayCase> rays;
    std::uniform_real_distribution<double> u(0, 1);
    while (int(rays.size()) < n) {
        Vec3d p, nrm, tangent;
        surfacePoint(tape, rng, &p, &nrm, &tangent);
        rays.push_back(grazingRay(p, nrm, tangent, std::pow(10.0, -4 + 3 * u(rng))));
    }
    return rays;
}

/// The failure map's w x h rays of the case (see Grid), row-major from the top left.
inline std::vector<RayCase> gridRays(const MapCase& c, int w, int h) {
    if (c.grid == Grid::View) return viewRays(c, w, h);
    std::mt19937 rng(c.gridSeed);
    std::vector<RayCase> rays;
    for (int y = 0; y < h; ++y) {
        Vec3d p, nrm, tangent;
        surfacePoint(c.tape, rng, &p, &nrm, &tangent);
        for (int x = 0; x < w; ++x)
            rays.push_back(grazingRay(p, nrm, tangent, std::pow(10.0, -4 + 3 * (x + 0.5) / w)));
    }
    return rays;
}

/// The pixel grid's axes, for the images' captions.
inline std::string gridAxes(const MapCase& c) {
    return c.grid == Grid::View ? "camera view"
                                : "rows: surface points; columns: tilt 1e-4 to 1e-1 rad";
}

// The cases. `n` is the number of random rays (the bench, which needs only the grids and the
// views, asks for none).

inline MapCase sqrtSlab(int n) {
    // sqrt|x| - 0.05 < 0 is the slab |x| < 0.0025, where |grad f| = 1 / (2 sqrt|x|) is 10 and
    // grows without bound towards x = 0: POV-Ray's max_gradient 1.1 is far too small.
    MapCase c = makeCase("non-Lipschitz sqrt(abs(x)) slab", compile("sqrt(abs(x)) - 0.05"));
    c.base.lipschitz = 1.1;
    c.eye = {2.6, 1.2, 2.2};
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    c.rays = shootAt(n, rng, [&](const Vec3d& o) {
        Vec3d p{0.002 * u(rng), 0.8 * u(rng), 0.8 * u(rng)};
        Vec3d d = p - o;
        // The tape's slab face is at x = 0.05^2 with 0.05 rounded to double. A ray from
        // (nearly) within the slab's plane runs inside it: no closed form, the reference.
        Real w = Real(0.05) * Real(0.05);
        Real face = o.x < 0 ? -w : w;
        if (std::abs(o.x) < 0.01) return std::pair{p, std::optional<Real>()};
        return std::pair{p, std::optional<Real>((face - Real(o.x)) / Real(d.x))};
    });
    return c;
}

inline MapCase thinShell(int n) {
    // | |p| - 0.6 | < 0.002: a spherical shell 0.004 thick, under Newton's sampling step 0.01.
    MapCase c =
        makeCase("shell 0.004 thick, step 0.01", compile("abs(sqrt(x^2+y^2+z^2) - 0.6) - 0.002"));
    c.base.lipschitz = 1.1;
    c.base.step = 0.01;
    std::mt19937 rng(12);
    c.rays = shootAt(n, rng, [&](const Vec3d& o) {
        Vec3d p = randomUnit(rng) * 0.5;
        return std::pair{p, sphereRoot(o, p - o, Real(0.602))};
    });
    return c;
}

/// A gyroid of period 0.15 (|grad f| up to sqrt(3) 2 pi / 0.15 = 72.6) in the unit cube, with
/// POV-Ray's default max_gradient 1.1 (`ownBound` false) or with the built-in's own bound.
inline MapCase gyroid(int n, bool ownBound) {
    im::BuiltinParams bp;
    bp.period = 0.15;
    im::BuiltinFunction fn = im::builtinFunction("gyroid", bp);
    MapCase c = makeCase(
        ownBound ? "gyroid period 0.15, its own bound" : "gyroid period 0.15, max_gradient 1.1",
        compile(fn.expression));
    c.base.lipschitz = ownBound ? fn.lipschitz : 1.1;
    c.base.step = 0.01;
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> u(-0.9, 0.9);
    c.rays = shootAt(n, rng, [&](const Vec3d&) {
        return std::pair{Vec3d{u(rng), u(rng), u(rng)}, std::optional<Real>()};
    });
    return c;
}

inline MapCase grazingBlob(int n) {
    // A two-component blob, whose gradient is at most 8 / (3 sqrt 3 radius) per unit strength,
    // given its true bound.
    im::BuiltinParams bp;
    bp.centers = {{-0.3, 0, 0}, {0.35, 0.1, 0}};
    bp.radii = {0.7, 0.6};
    bp.strengths = {1, 1};
    im::BuiltinFunction blob = im::builtinFunction("blob", bp);
    // The blob's level is -threshold on the negated field: fold it into the expression.
    MapCase c = makeCase("grazing a blob", compile(blob.expression + "+0.3"));
    c.base.lipschitz = 8 / (3 * std::sqrt(3.0)) * (1 / 0.7 + 1 / 0.6);
    c.base.step = 0.01;
    c.eye = {0.4, 1.2, 3.4};
    c.grid = Grid::Grazing;
    c.gridSeed = 25;
    std::mt19937 rng(15);
    c.rays = grazingRays(c.tape, n, rng);
    return c;
}

inline MapCase grazingSuperellipsoid(int n) {
    // A boxy superellipsoid (e = n = 0.3: flat faces, rounded edges), given its true bound.
    im::BuiltinParams bp;
    bp.exponentE = bp.exponentN = 0.3;
    im::BuiltinFunction fn = im::builtinFunction("superellipsoid", bp);
    MapCase c = makeCase("grazing a superellipsoid", compile(fn.expression), -1.05, 1.05);
    c.base.convex = fn.convex;
    // |grad| of (|x|^a + |y|^a)^(1) + |z|^a - 1 with a = 2 / 0.3: a |x|^(a-1) <= a in the cube.
    c.base.lipschitz = std::sqrt(3.0) * (2 / 0.3) * std::pow(1.05, 2 / 0.3 - 1);
    c.base.step = 0.01;
    c.grid = Grid::Grazing;
    c.gridSeed = 27;
    std::mt19937 rng(17);
    c.rays = grazingRays(c.tape, n, rng);
    return c;
}

inline MapCase closeRoots(int n) {
    // (x - c)(x - c - 0.0015)(x + 0.5) with c = 0.1 + 0.2 (y^2 + z^2): a curved layer 0.0015
    // thick along x in front of the half-space x < -0.5. A ray from the +x side meets two roots
    // closer together than Newton's step (0.01) and than the tracers' probe (2 accuracy), and a
    // method that steps over them reports the plane behind them: a wrong root. A polynomial of
    // degree 5, given its true bound over the cube.
    MapCase c =
        makeCase("root pair 0.0015 apart before a plane",
                 compile("(x - 0.1 - 0.2*(y^2+z^2)) * (x - 0.1015 - 0.2*(y^2+z^2)) * (x + 0.5)"));
    c.base.lipschitz = enclosedLipschitz(c.tape, c.lo, c.hi);
    c.base.step = 0.01;
    c.base.degree = im::polynomialDegree(c.tape);
    c.eye = {3.1, 1.3, 1.6};
    std::mt19937 rng(18);
    std::uniform_real_distribution<double> u(-0.8, 0.8);
    c.rays = shootAt(n, rng, [&](const Vec3d&) {
        return std::pair{Vec3d{u(rng), u(rng), u(rng)}, std::optional<Real>()};
    });
    return c;
}

inline MapCase barth(int n) {
    // Barth's sextic: 65 nodes where sheets meet, roots pairing up along many rays. Its gradient
    // grows as |p|^5: the bound is the enclosure's over the cube, valid and loose.
    im::BuiltinParams bp;
    MapCase c = makeCase("Barth sextic (degree 6)",
                         compile(im::builtinFunction("barth", bp).expression), -1.2, 1.2);
    c.base.step = 0.01;
    c.base.degree = im::polynomialDegree(c.tape);
    c.base.lipschitz = enclosedLipschitz(c.tape, c.lo, c.hi);
    c.boundDeclared = false;
    c.eye = {2.9, 2.2, 3.6};
    std::mt19937 rng(16);
    std::uniform_real_distribution<double> u(-1, 1);
    c.rays = shootAt(n, rng, [&](const Vec3d&) {
        return std::pair{Vec3d{u(rng), u(rng), u(rng)}, std::optional<Real>()};
    });
    return c;
}

inline MapCase noiseSphere(int n) {
    // The built-in "noise": a sphere of radius 0.6 displaced outward by 0.3 f_noise3d(5 p), with
    // its declared bound 1 + sqrt 3 0.3 5 3.43 = 9.9 (the noise's own slope bound, never
    // reached: the surface's steepest slopes are about a third of it, so the tracers step
    // short). Rays towards random points of the ball of radius 0.9 cross the bumps at every
    // angle, grazing them along the silhouettes; the reference is interval subdivision.
    im::BuiltinParams bp;
    bp.radius = 0.6;
    bp.amplitude = 0.3;
    bp.frequency = 5;
    im::BuiltinFunction noise = im::builtinFunction("noise", bp);
    MapCase c = makeCase("noise-displaced sphere", compile(noise.expression));
    c.base.lipschitz = noise.lipschitz;
    c.base.step = 0.01;
    std::mt19937 rng(17);
    c.rays = shootAt(n, rng, [&](const Vec3d&) {
        return std::pair{Vec3d(randomUnit(rng)) * 0.9, std::optional<Real>()};
    });
    return c;
}

inline MapCase easySphere(int n) {
    // A distance function with its exact bound: every method must find every root.
    MapCase c = makeCase("sphere distance (easy)", compile("sqrt(x^2+y^2+z^2) - 0.7"));
    c.base.lipschitz = 1;
    c.base.accuracy = 1e-3;
    std::mt19937 rng(14);
    c.rays = shootAt(n, rng, [&](const Vec3d& o) {
        Vec3d p = randomUnit(rng) * 0.6;
        return std::pair{p, sphereRoot(o, p - o, Real(0.7))};
    });
    return c;
}

/// The failure-map cases, in the images' order.
inline std::vector<MapCase> failureCases(int n) {
    return {sqrtSlab(n),     thinShell(n),   gyroid(n, false),
            gyroid(n, true), grazingBlob(n), grazingSuperellipsoid(n),
            closeRoots(n),   barth(n),       easySphere(n)};
}

/// A built-in as the bench's surface, in its own cube, with its own bound where it has one and
/// the enclosure's otherwise.
inline MapCase builtinSurface(const std::string& label, const std::string& name,
                              const im::BuiltinParams& bp, double lo, double hi) {
    im::BuiltinFunction fn = im::builtinFunction(name, bp);
    MapCase c = makeCase(label, compile(fn.expression, fn.functions), lo, hi);
    c.boundDeclared = std::isfinite(fn.lipschitz);
    c.base.lipschitz = c.boundDeclared ? fn.lipschitz : enclosedLipschitz(c.tape, lo, hi);
    c.base.degree = im::polynomialDegree(c.tape);
    return c;
}

/// The bench's surfaces: the failure map's functions where it has them (the easy sphere, the
/// gyroid with its bound, the blob, the superellipsoid, Barth's sextic), and the torus, the
/// heart and the smooth union of distance functions. Their rays are the views (viewRays).
inline std::vector<MapCase> benchSurfaces() {
    std::vector<MapCase> s;
    s.push_back(easySphere(0));
    s.back().mode = "sphere distance";
    im::BuiltinParams torus;
    torus.majorRadius = 0.65;
    torus.minorRadius = 0.25;
    s.push_back(builtinSurface("torus (distance)", "torus", torus, -1, 1));
    s.back().eye = {1.2, 2.4, 2.6};
    s.push_back(gyroid(0, true));
    s.back().mode = "gyroid period 0.15";
    s.push_back(grazingBlob(0));
    s.back().mode = "blob (2 components)";
    s.push_back(grazingSuperellipsoid(0));
    s.back().mode = "superellipsoid e = n = 0.3";
    s.push_back(builtinSurface("heart (degree 6)", "heart", {}, -1.5, 1.5));
    s.back().eye = {1.5, 4.0, 2.8};
    s.push_back(barth(0));
    s.back().mode = "Barth sextic (degree 6)";
    im::BuiltinParams sdf;
    sdf.centers = {{0, 0.1, 0}};
    sdf.radii = {0.4};
    sdf.boxCenters = {{0.45, -0.45, 0.1}};
    sdf.boxHalfSizes = {{0.35, 0.2, 0.3}};
    sdf.boxRounding = 0.05;
    sdf.capsuleStarts = {{-0.7, -0.5, 0}};
    sdf.capsuleEnds = {{-0.2, 0.6, 0.2}};
    sdf.capsuleRadii = {0.15};
    sdf.torusCenters = {{0.3, 0.55, -0.1}};
    sdf.torusMajorRadii = {0.3};
    sdf.torusMinorRadii = {0.1};
    sdf.smoothness = 0.2;
    s.push_back(builtinSurface("sdf union of sphere + box + capsule + torus", "sdf", sdf, -1, 1));
    for (MapCase& c : s) {
        c.base.step = 0.01;
        c.grid = Grid::View;
    }
    return s;
}

}  // namespace glint::implicit_cases
