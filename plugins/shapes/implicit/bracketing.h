// SPDX-License-Identifier: Apache-2.0
// What every root finder along a ray shares, apart from how f is evaluated: a crossing and its
// bracket, the float resolution of t, the safeguarded refinement of a bracket on any function of
// t (the implicit shape's tape, the blob's field), and the real-root isolation of a polynomial in
// t by monotonic pieces (Yuksel, HPG 2022), which the polynomial method and the blob's quartics
// use.
#pragma once

#include <glint/math.h>
#include <glint/roots.h>
#include <glint/shape.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace glint::implicit {

/// The highest degree the polynomial method takes (POV-Ray's poly stops at 35; beyond ~16 the
/// double coefficients of a ray's restriction lose their roots to cancellation).
inline constexpr int kMaxPolynomialDegree = 16;

/// A crossing: the root estimate t within its bracket [lo, hi], and whether g < 0 before it.
struct Crossing {
    double t = 0, lo = 0, hi = 0;
    bool negativeBefore = false;
};

/// The float resolution of t on [t0, t1]: below it the t a hit reports cannot change.
inline double tResolution(double t0, double t1) {
    return double(kMachineEpsilon) * std::max({std::abs(t0), std::abs(t1), DBL_MIN});
}

/// Shrinks the bracket [a, b] (sign predicate g < 0 is `negA` at a and differs at b) to `tol`:
/// Newton steps from the middle while they stay inside and halve the step, bisection otherwise
/// (Numerical Recipes' rtsafe). When a Newton step is below `tol` the bracket is closed around
/// it by two probes, so the result is always a bracket. G has value(t) and valueSlope(t) (a
/// RayFunction, or the blob's field along a ray).
template <class G>
Crossing refineCrossing(const G& g, double a, double b, bool negA, double tol) {
    double x = 0.5 * (a + b), dxOld = b - a, dx = dxOld;
    for (int iter = 0; iter < 200 && b - a > tol; ++iter) {
        auto [fx, dfx] = g.valueSlope(x);
        if ((fx < 0) == negA)
            a = x;
        else
            b = x;
        if (!(b - a > tol)) break;
        double xn = (dfx != 0 && std::isfinite(dfx)) ? x - fx / dfx : a;
        if (!(xn > a && xn < b) || std::abs(2 * fx) > std::abs(dxOld * dfx)) {
            dxOld = dx;
            dx = 0.5 * (b - a);
            x = a + dx;
            continue;
        }
        dxOld = dx;
        dx = xn - x;
        x = xn;
        if (std::abs(dx) <= tol) {
            double lo = std::max(a, x - tol), hi = std::min(b, x + tol);
            if (lo > a && (g.value(lo) < 0) == negA) a = lo;
            if (hi < b && (g.value(hi) < 0) != negA) b = hi;
            x = 0.5 * (a + b);
        }
    }
    return {0.5 * (a + b), a, b, negA};
}

inline double hornerSeries(const double* c, int n, double s) {
    double v = c[n];
    for (int i = n - 1; i >= 0; --i) v = v * s + c[i];
    return v;
}

/// The real roots of c[0] + ... + c[n] s^n in (lo, hi), ascending: the roots of the
/// derivative split the range into monotonic pieces, each searched by safeguarded Newton where
/// its ends differ in sign. Returns their number.
inline int isolateRoots(const double* c, int n, double lo, double hi, double* roots) {
    if (n <= 0) return 0;
    if (n == 1) {
        if (c[1] == 0) return 0;
        double r = -c[0] / c[1];
        if (!(r > lo && r < hi)) return 0;
        roots[0] = r;
        return 1;
    }
    double dc[kMaxPolynomialDegree];
    for (int i = 0; i < n; ++i) dc[i] = (i + 1) * c[i + 1];
    double ends[kMaxPolynomialDegree + 1];
    ends[0] = lo;
    int ne = 1 + isolateRoots(dc, n - 1, lo, hi, ends + 1);
    ends[ne++] = hi;
    // The double resolution of the range: roots are not resolved below it.
    double tol = 4 * DBL_EPSILON * std::max({std::abs(lo), std::abs(hi), DBL_MIN});
    auto f = [&](double s) { return hornerSeries(c, n, s); };
    auto df = [&](double s) { return hornerSeries(dc, n - 1, s); };
    int count = 0;
    double va = f(ends[0]);
    for (int i = 0; i + 1 < ne; ++i) {
        double vb = f(ends[i + 1]);
        if ((va < 0) != (vb < 0))
            roots[count++] = bracketedRoot(f, df, ends[i], ends[i + 1], va < 0, tol);
        va = vb;
    }
    return count;
}

/// The error box of the point p of a refined crossing `c` along direction d: the bracket's width
/// along the ray plus `across`, p's distance to the surface to first order (abs(g) with its
/// rounding, over abs(grad g)), each axis at most `extent` (the shape's size), and p's rounding.
inline Vec3d crossingError(const Crossing& c, const Vec3d& d, const Vec3d& p, double across,
                           double extent) {
    double along = c.hi - c.lo;
    Vec3d err;
    for (int i = 0; i < 3; ++i)
        err[i] = std::min(along * std::abs(d[i]) + across, extent) + gammaD(4) * std::abs(p[i]);
    return err;
}

/// The unit normal of a crossing, grad g / abs(grad g) with g < 0 inside. It must say which way
/// the ray crosses (CSG reads entering from it): a gradient that vanishes, is not finite or
/// disagrees with the sign change (a crease of min or max) gives way to the ray's own direction.
inline Vec3d crossingNormal(const Vec3d& grad, const Vec3d& d, bool entering) {
    double gl = length(grad);
    bool usable = gl > 0 && std::isfinite(gl);
    Vec3d n = usable ? grad / gl : Vec3d{};
    double nd = dot(n, d);
    if (!usable || (entering ? nd >= 0 : nd <= 0)) n = d * ((entering ? -1 : 1) / length(d));
    return n;
}

/// Writes the hit of a crossing at t, point p, error box err (rounded up with p's float
/// rounding) and normal n; no uv.
inline void writeCrossingHit(double t, const Vec3d& p, const Vec3d& err, const Vec3d& n,
                             ShapeHit* hit) {
    hit->t = float(t);
    hit->p = Vec3f(p);
    for (int i = 0; i < 3; ++i)
        hit->pError[i] =
            nextFloatUp(float(err[i] + double(gamma(1)) * std::abs(double(hit->p[i]))));
    hit->ng = hit->ns = normalize(Vec3f(n));
    hit->uv = {0, 0};
}

}  // namespace glint::implicit
