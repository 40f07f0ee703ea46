// SPDX-License-Identifier: Apache-2.0
// The tape's operations on its three number types: double (the value), Interval (an enclosure
// over a box or a ray segment) and Jet<S, N> (the value and N partial derivatives in S:
// forward-mode automatic differentiation). One set of names (absOf, sqrtOf, ...) overloaded on
// each, so that the tape's evaluator is one template.
//
// The point definitions fix what the function is where POV-Ray's would be undefined, so that f
// is never NaN: sqrt(max(x, 0)), ln(max(x, DBL_MIN)), log10 likewise, asin and acos of x
// clamped to [-1, 1], pow(x, c) for a constant c of x clamped to 0 (c > 0) or DBL_MIN (c < 0),
// mod(a, 0) = 0. Interval enclosures (interval.h) follow the same definitions.
#pragma once

#include "interval.h"
#include "noise/povray_noise.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <type_traits>

namespace glint::implicit {

// ---- double ------------------------------------------------------------------------------------

inline double absOf(double a) {
    return std::abs(a);
}
inline double minOf(double a, double b) {
    return std::min(a, b);
}
inline double maxOf(double a, double b) {
    return std::max(a, b);
}
inline double sqrtOf(double a) {
    return std::sqrt(std::max(a, 0.0));
}
inline double expOf(double a) {
    return std::exp(a);
}
inline double lnOf(double a) {
    return std::log(std::max(a, DBL_MIN));
}
inline double powIntOf(double a, int n) {
    // Small exponents multiply out (the common x^2 costs one product, not a library call).
    if (n >= 0 && n <= 4) {
        double r = 1;
        for (int i = 0; i < n; ++i) r *= a;
        return r;
    }
    return std::pow(a, n);
}
inline double powConstOf(double a, double c) {
    return std::pow(std::max(a, c > 0 ? 0.0 : DBL_MIN), c);
}
inline double sinOf(double a) {
    return std::sin(a);
}
inline double cosOf(double a) {
    return std::cos(a);
}
inline double tanOf(double a) {
    return std::tan(a);
}
inline double asinOf(double a) {
    return std::asin(std::clamp(a, -1.0, 1.0));
}
inline double acosOf(double a) {
    return std::acos(std::clamp(a, -1.0, 1.0));
}
inline double atan2Of(double y, double x) {
    return std::atan2(y, x);
}
inline double floorOf(double a) {
    return std::floor(a);
}
inline double truncQuotient(double a, double b) {
    return b != 0 ? std::trunc(a / b) : 0;
}
inline double modOf(double a, double b) {
    return b != 0 ? std::fmod(a, b) : 0;
}

// ---- f_noise3d ----------------------------------------------------------------------------------

/// POV-Ray's f_noise3d evaluates Noise() with the scene's noise_generator; Glint's is POV-Ray's
/// default, 2.
inline constexpr int kNoiseGenerator = 2;

inline double noise3dOf(double x, double y, double z) {
    return povray::noise({x, y, z}, kNoiseGenerator);
}

/// f_noise3d over a box: its value at the centre c plus or minus the slope bound times the
/// half-widths (|n(p) - n(c)| <= L sum |p_i - c_i|, povray_noise.h), widened by the evaluation
/// error at c and at p, each bound rounded outward, and clipped to the range [0, 1].
inline Interval noise3dOf(const Interval& x, const Interval& y, const Interval& z) {
    const Interval* axes[3] = {&x, &y, &z};
    double c[3], radius = 0, magnitude = 0;
    const double slope = povray::noiseAxisSlopeBound(kNoiseGenerator);
    for (int i = 0; i < 3; ++i) {
        const Interval& a = *axes[i];
        if (!std::isfinite(a.lo) || !std::isfinite(a.hi)) return {0, 1};
        c[i] = 0.5 * a.lo + 0.5 * a.hi;  // halves first: no overflow
        double half = roundUp(std::max(a.hi - c[i], c[i] - a.lo));
        radius = roundUp(radius + roundUp(slope * half));
        magnitude = std::max(magnitude, a.magnitude());
    }
    radius = roundUp(radius + 2 * povray::noiseEvaluationError(magnitude, kNoiseGenerator));
    double v = noise3dOf(c[0], c[1], c[2]);
    return {std::max(0.0, roundDown(v - radius)), std::min(1.0, roundUp(v + radius))};
}

// ---- What differs between the scalar types: decisions and jumps ---------------------------------

/// Three-valued comparison of S values: True / False when it holds or fails for every point,
/// Unknown when the intervals overlap (never Unknown for double).
enum class Truth { False, True, Unknown };
inline Truth lessThan(double a, double b) {
    return a < b ? Truth::True : Truth::False;
}
inline Truth lessThan(const Interval& a, const Interval& b) {
    if (a.hi < b.lo) return Truth::True;
    if (a.lo >= b.hi) return Truth::False;
    return Truth::Unknown;
}
inline Truth equalTo(double a, double b) {
    return a == b ? Truth::True : Truth::False;
}
inline Truth equalTo(const Interval& a, const Interval& b) {
    if (a.lo == a.hi && b.lo == b.hi && a.lo == b.lo) return Truth::True;
    if (a.hi < b.lo || b.hi < a.lo) return Truth::False;
    return Truth::Unknown;
}
inline Truth nonZero(double a) {
    return a != 0 ? Truth::True : Truth::False;
}
inline Truth nonZero(const Interval& a) {
    if (a.lo > 0 || a.hi < 0) return Truth::True;
    if (a.lo == 0 && a.hi == 0) return Truth::False;
    return Truth::Unknown;
}

/// The value of a 0/1-valued operation (comparison, logical): for intervals [0, 1] when undecided.
template <typename S>
S truthValue(Truth t) {
    if (t == Truth::Unknown) {
        if constexpr (std::is_same_v<S, Interval>) return Interval(0.0, 1.0);
    }
    return S(t == Truth::True ? 1.0 : 0.0);
}

/// The derivative of a piecewise-constant operation: 0, except that over an interval that may
/// hold a jump it is unbounded (a Lipschitz bound across a jump does not exist).
template <typename S>
S jumpDerivative(bool mayJump) {
    if constexpr (std::is_same_v<S, Interval>) {
        if (mayJump) return Interval::entire();
    }
    return S(0.0);
}

inline bool hullNeeded(double, double) {
    return false;
}
inline double hull(double a, double) {
    return a;
}
inline double signOf(double a) {
    return a > 0 ? 1.0 : (a < 0 ? -1.0 : 0.0);
}
inline Interval signOf(const Interval& a) {
    if (a.lo > 0) return 1.0;
    if (a.hi < 0) return -1.0;
    return {a.lo < 0 ? -1.0 : 0.0, a.hi > 0 ? 1.0 : 0.0};
}
inline bool isDecided(double) {
    return true;
}
inline bool isDecided(const Interval& q) {
    return q.lo == q.hi && std::isfinite(q.lo);
}
inline bool floorConstant(double) {
    return true;
}
inline bool floorConstant(const Interval& a) {
    return std::floor(a.lo) == std::floor(a.hi);
}

// ---- Jets --------------------------------------------------------------------------------------

/// A value and its derivatives with respect to N seeds (x, y, z for gradients; the ray
/// parameter t for slopes along a ray).
template <typename S, int N>
struct Jet {
    S v;
    S d[N];

    Jet() = default;
    Jet(double c) : v(c) {  // NOLINT(google-explicit-constructor)
        for (S& di : d) di = S(0.0);
    }
    static Jet constant(const S& c) {
        Jet j;
        j.v = c;
        for (S& di : j.d) di = S(0.0);
        return j;
    }
};

/// A jet with value `v` whose derivatives are `scale` times those of `a`.
template <typename S, int N>
Jet<S, N> chain(const S& v, const S& scale, const Jet<S, N>& a) {
    Jet<S, N> r;
    r.v = v;
    for (int i = 0; i < N; ++i) r.d[i] = scale * a.d[i];
    return r;
}
/// A jet with value `v` and derivatives `sa` a' + `sb` b'.
template <typename S, int N>
Jet<S, N> chain2(const S& v, const S& sa, const Jet<S, N>& a, const S& sb, const Jet<S, N>& b) {
    Jet<S, N> r;
    r.v = v;
    for (int i = 0; i < N; ++i) r.d[i] = sa * a.d[i] + sb * b.d[i];
    return r;
}
template <typename S, int N>
Jet<S, N> withDerivative(const S& v, const S& dAll) {
    Jet<S, N> r;
    r.v = v;
    for (S& di : r.d) di = dAll;
    return r;
}

template <typename S, int N>
Jet<S, N> operator-(const Jet<S, N>& a) {
    return chain(S(-a.v), S(-1.0), a);
}
template <typename S, int N>
Jet<S, N> operator+(const Jet<S, N>& a, const Jet<S, N>& b) {
    return chain2(S(a.v + b.v), S(1.0), a, S(1.0), b);
}
template <typename S, int N>
Jet<S, N> operator-(const Jet<S, N>& a, const Jet<S, N>& b) {
    return chain2(S(a.v - b.v), S(1.0), a, S(-1.0), b);
}
template <typename S, int N>
Jet<S, N> operator*(const Jet<S, N>& a, const Jet<S, N>& b) {
    return chain2(S(a.v * b.v), b.v, a, a.v, b);
}
template <typename S, int N>
Jet<S, N> operator/(const Jet<S, N>& a, const Jet<S, N>& b) {
    S q = a.v / b.v;
    S inv = S(1.0) / b.v;
    return chain2(q, inv, a, S(-(q * inv)), b);
}
template <typename S, int N>
Jet<S, N> absOf(const Jet<S, N>& a) {
    return chain(absOf(a.v), signOf(a.v), a);
}
template <typename S, int N>
Jet<S, N> minOf(const Jet<S, N>& a, const Jet<S, N>& b) {
    Truth t = lessThan(a.v, b.v);
    if (t == Truth::True) return a;
    if (t == Truth::False && lessThan(b.v, a.v) != Truth::Unknown) return b;
    if constexpr (std::is_same_v<S, double>) {
        return b;
    } else {
        // Either may be the smaller somewhere: the derivative is one of the two there.
        Jet<S, N> r;
        r.v = minOf(a.v, b.v);
        for (int i = 0; i < N; ++i) r.d[i] = implicit::hull(a.d[i], b.d[i]);
        return r;
    }
}
template <typename S, int N>
Jet<S, N> maxOf(const Jet<S, N>& a, const Jet<S, N>& b) {
    return -minOf(-a, -b);
}
/// a * b, with 0 * inf = 0 (interval.h's endProduct, for the point type).
inline double limitProduct(double a, double b) {
    return endProduct(a, b);
}
inline Interval limitProduct(const Interval& a, const Interval& b) {
    return a * b;
}
template <typename S, int N>
Jet<S, N> sqrtOf(const Jet<S, N>& a) {
    // Where a vanishes with its derivatives -- a squared distance that is 0 over a region, as
    // the box's exterior part is inside the box -- sqrt(a) is 0 there too, with derivative 0,
    // not inf * 0.
    S v = sqrtOf(a.v);
    S scale = S(0.5) / v;
    Jet<S, N> r;
    r.v = v;
    for (int i = 0; i < N; ++i) r.d[i] = limitProduct(scale, a.d[i]);
    return r;
}
template <typename S, int N>
Jet<S, N> expOf(const Jet<S, N>& a) {
    S v = expOf(a.v);
    return chain(v, v, a);
}
template <typename S, int N>
Jet<S, N> lnOf(const Jet<S, N>& a) {
    return chain(lnOf(a.v), S(S(1.0) / a.v), a);
}
template <typename S, int N>
Jet<S, N> powIntOf(const Jet<S, N>& a, int n) {
    if (n == 0) return Jet<S, N>(1.0);
    return chain(powIntOf(a.v, n), S(S(double(n)) * powIntOf(a.v, n - 1)), a);
}
template <typename S, int N>
Jet<S, N> powConstOf(const Jet<S, N>& a, double c) {
    return chain(powConstOf(a.v, c), S(S(c) * powConstOf(a.v, c - 1)), a);
}
template <typename S, int N>
Jet<S, N> sinOf(const Jet<S, N>& a) {
    return chain(sinOf(a.v), cosOf(a.v), a);
}
template <typename S, int N>
Jet<S, N> cosOf(const Jet<S, N>& a) {
    return chain(cosOf(a.v), S(-sinOf(a.v)), a);
}
template <typename S, int N>
Jet<S, N> tanOf(const Jet<S, N>& a) {
    S v = tanOf(a.v);
    return chain(v, S(S(1.0) + v * v), a);
}
template <typename S, int N>
Jet<S, N> asinOf(const Jet<S, N>& a) {
    S c = sqrtOf(S(S(1.0) - a.v * a.v));
    return chain(asinOf(a.v), S(S(1.0) / c), a);
}
template <typename S, int N>
Jet<S, N> acosOf(const Jet<S, N>& a) {
    S c = sqrtOf(S(S(1.0) - a.v * a.v));
    return chain(acosOf(a.v), S(S(-1.0) / c), a);
}
template <typename S, int N>
Jet<S, N> atan2Of(const Jet<S, N>& y, const Jet<S, N>& x) {
    S r2 = x.v * x.v + y.v * y.v;
    return chain2(atan2Of(y.v, x.v), S(-(y.v / r2)), x, S(x.v / r2), y);
}
template <typename S, int N>
Jet<S, N> floorOf(const Jet<S, N>& a) {
    return withDerivative<S, N>(floorOf(a.v), jumpDerivative<S>(!floorConstant(a.v)));
}
template <typename S, int N>
Jet<S, N> modOf(const Jet<S, N>& a, const Jet<S, N>& b) {
    S q = truncQuotient(a.v, b.v);
    if (!isDecided(q)) return withDerivative<S, N>(modOf(a.v, b.v), jumpDerivative<S>(true));
    return chain2(modOf(a.v, b.v), S(1.0), a, S(-q), b);
}

/// f_noise3d of jets: the analytic gradient chained with the arguments' derivatives; over a box
/// (S = Interval) each partial derivative is within the slope bound. That bounds the noise's
/// pieces; the steps between them (noiseEvaluationError's, some 1e-19) are far below the
/// rounding of any f the root finders evaluate, and the value's enclosure covers them.
template <typename S, int N>
Jet<S, N> noise3dOf(const Jet<S, N>& x, const Jet<S, N>& y, const Jet<S, N>& z) {
    Jet<S, N> r;
    if constexpr (std::is_same_v<S, double>) {
        Vec3d g;
        r.v = povray::noiseWithGradient({x.v, y.v, z.v}, kNoiseGenerator, &g);
        for (int i = 0; i < N; ++i) r.d[i] = g.x * x.d[i] + g.y * y.d[i] + g.z * z.d[i];
    } else {
        r.v = noise3dOf(x.v, y.v, z.v);
        double slope = povray::noiseAxisSlopeBound(kNoiseGenerator);
        Interval partial(-slope, slope);
        for (int i = 0; i < N; ++i) r.d[i] = partial * x.d[i] + partial * y.d[i] + partial * z.d[i];
    }
    return r;
}

/// The value of a jet (and of a scalar, itself).
template <typename S, int N>
const S& valueOf(const Jet<S, N>& a) {
    return a.v;
}
inline const double& valueOf(const double& a) {
    return a;
}
inline const Interval& valueOf(const Interval& a) {
    return a;
}

}  // namespace glint::implicit
