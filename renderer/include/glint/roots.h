// SPDX-License-Identifier: Apache-2.0
// Polynomial root helpers shared by the analytic intersectors: the stable quadratic every
// quadric uses, its textbook counterpart (for "method": "naive"), Horner evaluation and a
// safeguarded bracketed root search for higher degrees (the torus' quartic, implicit surfaces),
// and the test that decides whether a root lies in a ray's (tMin, tMax) exactly as the caller
// will see it.
#pragma once

#include <glint/math.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint {

/// Real roots of a t^2 + b t + c = 0 in double precision, t0 <= t1. The root of larger magnitude
/// comes from q = -(b + sign(b) sqrt(b^2 - 4ac)) / 2 and the other from c / q, so neither is
/// formed by subtracting nearly equal numbers (Numerical Recipes 5.6; pbrt-v4 Quadratic). A
/// vanishing `a` (a quadric that degenerates to a plane along this ray) gives the one linear
/// root. Returns the number of roots (0, 1 or 2; a double root is returned twice).
inline int solveQuadratic(double a, double b, double c, double* t0, double* t1) {
    if (a == 0) {
        if (b == 0) return 0;
        *t0 = *t1 = -c / b;
        return 1;
    }
    double disc = b * b - 4 * a * c;
    if (disc < 0) return 0;
    double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    double r0 = q / a, r1 = q != 0 ? c / q : r0;
    *t0 = std::min(r0, r1);
    *t1 = std::max(r0, r1);
    return 2;
}

/// Where a t^2 + b t + c < 0, from the `roots` solveQuadratic found (r0 <= r1): up to two open
/// intervals (ends may be infinite), written to iv; returns how many. Without roots the sign is
/// constant: that of a, or of c when the quadratic is constant; with one (linear) root it is
/// negative on the side b points away from.
inline int quadraticNegativeIntervals(int roots, double a, double b, double c, double r0, double r1,
                                      double iv[2][2]) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    int n = 0;
    if (roots == 0) {
        if (a == 0 ? c < 0 : a < 0) iv[n][0] = -inf, iv[n++][1] = inf;
    } else if (roots == 1) {
        if (b > 0)
            iv[n][0] = -inf, iv[n++][1] = r0;
        else
            iv[n][0] = r0, iv[n++][1] = inf;
    } else if (a > 0) {
        iv[n][0] = r0, iv[n++][1] = r1;
    } else {
        iv[n][0] = -inf, iv[n++][1] = r0;
        iv[n][0] = r1, iv[n++][1] = inf;
    }
    return n;
}

/// The textbook formula (-b +- sqrt(b^2 - 4ac)) / 2a in single precision: it cancels
/// catastrophically when b^2 >> 4ac and is what the stability suite compares against.
inline int solveQuadraticNaive(float a, float b, float c, float* t0, float* t1) {
    if (a == 0) return 0;
    float disc = b * b - 4 * a * c;
    if (disc < 0) return 0;
    float s = std::sqrt(disc);
    *t0 = (-b - s) / (2 * a);
    *t1 = (-b + s) / (2 * a);
    if (*t0 > *t1) std::swap(*t0, *t1);
    return 2;
}

/// Horner evaluation of c[0] + c[1] x + ... + c[N-1] x^(N-1): N - 1 multiply-adds, each rounded
/// once, and no powers of x formed on their own.
template <size_t N>
double horner(const double (&c)[N], double x) {
    double v = c[N - 1];
    for (size_t i = N - 1; i-- > 0;) v = v * x + c[i];
    return v;
}

/// The one root of f in [a, b], where the sign predicate f < 0 differs at a and b (`negA` is
/// whether f(a) < 0), with df its derivative: safeguarded Newton iteration (Numerical Recipes'
/// rtsafe). Newton from the middle converges quadratically at simple roots; a step that leaves
/// the bracket or does not halve the step before it is replaced by bisection, so near-double
/// roots (a ray tangent to a surface), where Newton crawls or jumps, still converge linearly.
/// Only the sign of f is trusted to shrink the bracket, so f may be evaluated in any form that
/// gets its sign right (on factors rather than from expanded coefficients, say), while df only
/// steers. It stops when the bracket or the Newton step is no wider than `tol`, which the caller
/// sets at the double resolution of its problem (a few ulps of a unit-sized interval), not at a
/// tuned tolerance; the iteration cap only guards against a `tol` below that resolution, where
/// the bracket could stop shrinking. The result is then within `tol` of a simple root (the last
/// Newton step bounds the error that quadratic convergence leaves) and within (m - 1) tol of a
/// root of multiplicity m, where each Newton step removes only 1/m of the error.
template <typename F, typename DF>
double bracketedRoot(F f, DF df, double a, double b, bool negA, double tol) {
    double x = 0.5 * (a + b), dxOld = b - a, dx = dxOld;
    for (int iter = 0; iter < 200; ++iter) {
        double fx = f(x);
        if ((fx < 0) == negA)
            a = x;
        else
            b = x;
        if (!(b - a > tol)) return 0.5 * (a + b);
        double d = df(x);
        double xn = d != 0 ? x - fx / d : a;
        if (!(xn > a && xn < b) || std::abs(2 * fx) > std::abs(dxOld * d)) {
            dxOld = dx;
            dx = 0.5 * (b - a);
            x = a + dx;
        } else {
            dxOld = dx;
            dx = xn - x;
            x = xn;
            if (std::abs(dx) <= tol) return x;
        }
    }
    return x;
}

/// Whether root `t` lies in (tMin, tMax) once rounded to the float the hit will report. Testing
/// the rounded value keeps the contract exact for a caller that steps tMin from hit to hit
/// (transmissive shadows, CSG): it always sees progress and never the same hit twice.
inline bool inOpenRange(double t, float tMin, float tMax) {
    float tf = float(t);
    return tf > tMin && tf < tMax;
}

/// Bound on the absolute error of t = (offset - dot(n, o)) / dot(n, d) evaluated in double: the
/// numerator carries gammaD(4) of sum |n_i o_i| + |offset|, the denominator gammaD(3) of
/// sum |n_i d_i| (relative, so |t| times that), the division one more rounding. At grazing
/// incidence the 1 / |dot(n, d)| makes it large: a planar shape that projects its hit onto the
/// plane removes the error across the plane but not the one along it: the in-plane part of d
/// times this.
inline double planeCrossingTError(const Vec3d& n, const Vec3d& o, double offset, const Vec3d& d,
                                  double t) {
    double num = dot(abs(n), abs(o)) + std::abs(offset), den = dot(abs(n), abs(d));
    return gammaD(5) * (num + std::abs(t) * den) / std::abs(dot(n, d));
}

/// Error bound of a planar shape's hit: q = o + t d projected onto the plane dot(n, x) = offset
/// (s = dot(n, q) - offset removed along the unit n), then rounded to float as `p`. Across the
/// plane (pbrt-v4 6.8 style): forming s costs gamma(4) of sum |n_i q_i| + |offset|, q - n s two
/// roundings per component, gamma(2) (sum |n_i q_i| + |s|) through dot(n, .), and n being unit
/// only to within gamma(6) leaves s (1 - |n|^2): gamma(12) of the sum covers the three. Along the
/// plane: the in-plane part of d times planeCrossingTError. Then rounding to float, half an ulp
/// per axis, at most gamma(1) |p| (|x - fl(x)| <= u |x| <= gamma(1) |fl(x)|). `extra` is added
/// per axis (a shape working relative to a centre adds that subtraction's rounding).
inline Vec3f planarHitError(const Vec3d& n, double offset, const Vec3d& o, const Vec3d& d, double t,
                            const Vec3d& q, double s, const Vec3f& p, const Vec3d& extra = {}) {
    double across = gammaD(12) * (dot(abs(n), abs(q)) + std::abs(offset) + std::abs(s));
    double tError = planeCrossingTError(n, o, offset, d, t);
    Vec3d along = abs(d - n * dot(n, d));
    Vec3f e;
    for (int i = 0; i < 3; ++i)
        e[i] = nextFloatUp(
            float(double(gamma(1) * std::abs(p[i])) + across + along[i] * tError + extra[i]));
    return e;
}

}  // namespace glint
