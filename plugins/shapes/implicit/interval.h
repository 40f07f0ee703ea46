// SPDX-License-Identifier: Apache-2.0
// Interval arithmetic in double, rounded outward, for the implicit surface's tape.
//
// Every operation computes its bounds in round-to-nearest and then moves each bound one ulp
// outward (to the next double, as std::nextafter). That covers the half-ulp rounding of + - * / and
// sqrt and the sub-ulp error of glibc's exp, log, sin, cos, tan, asin, acos, atan2 and pow, so the
// result encloses the exact value of the operation on every point of its arguments. Bounds may be
// infinite (log near 0, division by an interval holding 0); they are never NaN: an operation
// that would produce one (inf - inf, 0 * inf) yields the whole line instead.
//
// Outside its domain each function takes the value the point evaluation gives it (see
// ops.h): sqrt(x) = sqrt(max(x, 0)), ln(x) = ln(max(x, DBL_MIN)), asin/acos clamp to [-1, 1];
// the enclosures here follow the same definitions, so they enclose the function the tape
// actually evaluates.
#pragma once

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>

namespace glint::implicit {

struct Interval {
    double lo, hi;

    Interval() = default;  // trivial: the tape's register file is not initialised per call
    constexpr Interval(double v) : lo(v), hi(v) {}  // NOLINT(google-explicit-constructor)
    constexpr Interval(double l, double h) : lo(l), hi(h) {}

    static constexpr Interval entire() {
        return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    }
    bool contains(double v) const { return lo <= v && v <= hi; }
    double width() const { return hi - lo; }
    double magnitude() const { return std::max(std::abs(lo), std::abs(hi)); }
};

// The next double towards -inf / +inf: std::nextafter's result, by stepping the bit pattern
// inline instead of a library call on every bound (pbrt-v4's NextFloatUp, in double).
inline double roundUp(double v) {
    if (std::isinf(v) && v > 0) return v;
    if (std::isnan(v)) return v;
    if (v == 0) v = 0.0;  // -0 steps up like +0
    uint64_t bits = std::bit_cast<uint64_t>(v);
    bits = v >= 0 ? bits + 1 : bits - 1;
    return std::bit_cast<double>(bits);
}
inline double roundDown(double v) {
    return -roundUp(-v);
}

/// [lo, hi] widened by one ulp each way; NaN bounds (an undefined combination) become infinite.
inline Interval outward(double lo, double hi) {
    if (std::isnan(lo) || std::isnan(hi)) return Interval::entire();
    return {roundDown(lo), roundUp(hi)};
}

inline Interval hull(const Interval& a, const Interval& b) {
    return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}

inline Interval operator-(const Interval& a) {
    return {-a.hi, -a.lo};  // exact
}
inline Interval operator+(const Interval& a, const Interval& b) {
    return outward(a.lo + b.lo, a.hi + b.hi);
}
inline Interval operator-(const Interval& a, const Interval& b) {
    return outward(a.lo - b.hi, a.hi - b.lo);
}

// An end-point product with 0 * inf = 0: the bounds stand for limits of finite values, and a
// factor that is exactly 0 makes the product 0 however large the other.
inline double endProduct(double a, double b) {
    return (a == 0 || b == 0) ? 0 : a * b;
}
inline Interval operator*(const Interval& a, const Interval& b) {
    double p0 = endProduct(a.lo, b.lo), p1 = endProduct(a.lo, b.hi);
    double p2 = endProduct(a.hi, b.lo), p3 = endProduct(a.hi, b.hi);
    return outward(std::min({p0, p1, p2, p3}), std::max({p0, p1, p2, p3}));
}
inline Interval operator/(const Interval& a, const Interval& b) {
    if (b.lo <= 0 && b.hi >= 0) return Interval::entire();
    double q0 = a.lo / b.lo, q1 = a.lo / b.hi, q2 = a.hi / b.lo, q3 = a.hi / b.hi;
    return outward(std::min({q0, q1, q2, q3}), std::max({q0, q1, q2, q3}));
}

inline Interval absOf(const Interval& a) {
    if (a.lo >= 0) return a;
    if (a.hi <= 0) return -a;
    return {0, std::max(-a.lo, a.hi)};
}
inline Interval minOf(const Interval& a, const Interval& b) {
    return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)};
}
inline Interval maxOf(const Interval& a, const Interval& b) {
    return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)};
}

inline Interval sqrtOf(const Interval& a) {
    double lo = std::max(a.lo, 0.0), hi = std::max(a.hi, 0.0);
    return {std::max(0.0, roundDown(std::sqrt(lo))), roundUp(std::sqrt(hi))};
}
inline Interval expOf(const Interval& a) {
    return {std::max(0.0, roundDown(std::exp(a.lo))), roundUp(std::exp(a.hi))};
}
inline Interval lnOf(const Interval& a) {
    return outward(std::log(std::max(a.lo, DBL_MIN)), std::log(std::max(a.hi, DBL_MIN)));
}

// a^n for a >= 0 by repeated multiplication, each product stepped down (up): one ulp per step
// covers its half-ulp rounding. std::pow would be a library call per bound.
inline double powDown(double a, int n) {
    double r = 1;
    for (int i = 0; i < n; ++i) r = std::max(0.0, roundDown(r * a));
    return r;
}
inline double powUp(double a, int n) {
    double r = 1;
    for (int i = 0; i < n; ++i) r = roundUp(r * a);
    return r;
}
/// x^n for an integer n (the tape's power with a constant integer exponent).
inline Interval powIntOf(const Interval& a, int n) {
    if (n == 0) return 1.0;
    if (n < 0) return Interval(1.0) / powIntOf(a, -n);
    if (n % 2 == 1)
        return {a.lo < 0 ? -powUp(-a.lo, n) : powDown(a.lo, n),
                a.hi < 0 ? -powDown(-a.hi, n) : powUp(a.hi, n)};
    Interval m = absOf(a);
    return {powDown(m.lo, n), powUp(m.hi, n)};
}
/// x^c for a constant real c, with x clamped into its domain as the point evaluation does
/// (x >= 0 for c > 0, x >= DBL_MIN for c < 0): monotonic in x there.
inline Interval powConstOf(const Interval& a, double c) {
    double floorX = c > 0 ? 0.0 : DBL_MIN;
    double l = std::pow(std::max(a.lo, floorX), c), h = std::pow(std::max(a.hi, floorX), c);
    Interval r = c > 0 ? outward(l, h) : outward(h, l);
    r.lo = std::max(r.lo, 0.0);
    return r;
}

// sin over [lo, hi]: the end values, widened to +-1 where a crest (pi/2 + 2k pi) or trough lies
// inside. The crest test runs on k from the rounded quotient, taking either neighbour of a
// near-tie: a wrongly included extremum only widens the result.
inline Interval sinOf(const Interval& a) {
    constexpr double kTwoPi = 2 * 3.14159265358979323846;
    constexpr double kHalfPi = 0.5 * 3.14159265358979323846;
    if (!(a.hi - a.lo < kTwoPi) || !std::isfinite(a.lo) || !std::isfinite(a.hi)) return {-1, 1};
    double sl = std::sin(a.lo), sh = std::sin(a.hi);
    double lo = std::min(sl, sh), hi = std::max(sl, sh);
    auto holds = [&](double phase) {
        // Is some phase + 2k pi within [a.lo, a.hi] (or within a rounding of it)?
        double k = std::ceil((a.lo - phase) / kTwoPi) - 1;
        for (int i = 0; i < 3; ++i) {
            double v = phase + (k + i) * kTwoPi;
            double slack = 4 * DBL_EPSILON * (std::abs(v) + 1);
            if (v >= a.lo - slack && v <= a.hi + slack) return true;
        }
        return false;
    };
    if (holds(kHalfPi)) hi = 1;
    if (holds(-kHalfPi)) lo = -1;
    Interval r = outward(lo, hi);
    return {std::max(r.lo, -1.0), std::min(r.hi, 1.0)};
}
inline Interval cosOf(const Interval& a) {
    constexpr double kHalfPi = 0.5 * 3.14159265358979323846;
    // cos x = sin(x + pi/2); the shift's rounding is covered by widening the argument.
    Interval shifted = a + Interval(kHalfPi);
    return sinOf(outward(shifted.lo, shifted.hi));
}
inline Interval tanOf(const Interval& a) {
    constexpr double kPi = 3.14159265358979323846;
    if (!(a.hi - a.lo < kPi) || !std::isfinite(a.lo) || !std::isfinite(a.hi))
        return Interval::entire();
    // A pole pi/2 + k pi inside (or within rounding of) [lo, hi] makes it unbounded.
    double k = std::floor((a.lo - 0.5 * kPi) / kPi);
    for (int i = 0; i < 3; ++i) {
        double v = 0.5 * kPi + (k + i) * kPi;
        double slack = 4 * DBL_EPSILON * (std::abs(v) + 1);
        if (v >= a.lo - slack && v <= a.hi + slack) return Interval::entire();
    }
    return outward(std::tan(a.lo), std::tan(a.hi));
}
inline Interval asinOf(const Interval& a) {
    double l = std::clamp(a.lo, -1.0, 1.0), h = std::clamp(a.hi, -1.0, 1.0);
    return outward(std::asin(l), std::asin(h));
}
inline Interval acosOf(const Interval& a) {
    double l = std::clamp(a.lo, -1.0, 1.0), h = std::clamp(a.hi, -1.0, 1.0);
    return outward(std::acos(h), std::acos(l));
}
// atan2 over a box: the angle of a convex box that holds neither the origin nor a point of the
// branch cut (the negative x axis) is attained at its corners; otherwise [-pi, pi].
inline Interval atan2Of(const Interval& y, const Interval& x) {
    constexpr double kPi = 3.14159265358979323846;
    bool cut = x.lo <= 0 && y.lo <= 0 && y.hi >= 0;
    if (cut || !std::isfinite(x.lo + x.hi + y.lo + y.hi)) return outward(-kPi, kPi);
    double c[4] = {std::atan2(y.lo, x.lo), std::atan2(y.lo, x.hi), std::atan2(y.hi, x.lo),
                   std::atan2(y.hi, x.hi)};
    return outward(std::min({c[0], c[1], c[2], c[3]}), std::max({c[0], c[1], c[2], c[3]}));
}
inline Interval floorOf(const Interval& a) {
    return {std::floor(a.lo), std::floor(a.hi)};  // exact
}
/// trunc(a / b): POV-Ray's mod is C's fmod, a - trunc(a / b) b.
inline Interval truncQuotient(const Interval& a, const Interval& b) {
    Interval q = a / b;
    return {std::trunc(q.lo), std::trunc(q.hi)};
}
inline Interval modOf(const Interval& a, const Interval& b) {
    Interval q = truncQuotient(a, b);
    if (q.lo == q.hi && std::isfinite(q.lo)) return a - q * b;
    // |fmod(a, b)| < |b|, with the sign of a.
    double m = absOf(b).hi;
    return {a.lo >= 0 ? 0.0 : -m, a.hi <= 0 ? 0.0 : m};
}

}  // namespace glint::implicit
