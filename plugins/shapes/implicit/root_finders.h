// SPDX-License-Identifier: Apache-2.0
// Root finders for g(t) = f(o + t d) - level along a ray: each finds the first t in (t0, t1)
// where the sign of g changes (g < 0 is inside), brackets it and refines the bracket to the
// float resolution of t by safeguarded Newton iteration. They differ in how they search:
//
// - Bisection: POV-Ray's isosurface method. Segments are bisected down to `accuracy`; one is
//   dropped when the Lipschitz bound `max_gradient` proves g cannot reach 0 in it
//   (|g(a)| + |g(b)| > L |b - a|). Misses roots where the bound is too small (and the monitor
//   sees a larger gradient) and pairs of roots closer than `accuracy`.
// - Sphere tracing (Hart 1996): steps of |g| / L, safe for a correct bound L; the over-relaxed
//   variant (Keinert et al. 2014) steps 1.6 times as far and steps back when the unbounding
//   spheres of two steps do not overlap. Near the surface (a step below `accuracy`) it probes
//   2 accuracy ahead for the sign change.
// - Segment tracing (Galin et al. 2020): like sphere tracing, but L is a local bound over the
//   segment ahead, here the interval enclosure of g' over it (so no declared bound is used,
//   right or wrong), and the segment grows while steps reach its end. Where no finite bound exists
//   (|x|^0.5 at x = 0) it halves the segment, and below `accuracy` steps blindly: it can then step
//   over a crossing.
// - Interval subdivision: a segment is dropped when the enclosure of g over it (intersected
//   with the centred form g(m) + g'([a, b]) ([a, b] - m)) keeps one sign, and resolved when the
//   enclosure of g' proves it monotonic; otherwise it is split, left half first, down to the
//   float resolution of t. With enclosures that hold (interval.h) it finds the first crossing;
//   it misses only touching pairs of roots closer than that resolution. The reference.
// - Newton: g sampled at `step` intervals; the first bracket found is refined. Misses shells
//   thinner than the step.
// - Polynomial (f a polynomial of degree <= 16): the coefficients of g along the ray, about
//   the segment's middle, and the monotonic pieces between the real roots of g' (polynomial.h);
//   the piece ends' signs come from the tape itself, the crossing is refined on the tape. Exact
//   up to the rounding of the coefficients, which can hide a pair of roots closer than it.
#pragma once

#include "polynomial.h"
#include "ray_function.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace glint::implicit {

enum class Method {
    Bisection,
    Sphere,
    SphereRelaxed,
    Segment,
    Interval,
    Newton,
    Polynomial,
    Convex
};

inline const char* methodName(Method m) {
    switch (m) {
        case Method::Bisection:
            return "bisection";
        case Method::Sphere:
            return "sphere";
        case Method::SphereRelaxed:
            return "sphere_relaxed";
        case Method::Segment:
            return "segment";
        case Method::Interval:
            return "interval";
        case Method::Newton:
            return "newton";
        case Method::Polynomial:
            return "polynomial";
        case Method::Convex:
            return "convex";
    }
    return "?";
}

/// The root finder "auto" picks (the implicit plugin's rule, shared with the bench): exact root
/// isolation for a polynomial f (degree >= 1), the convex search for a function known convex,
/// segment tracing where a Lipschitz bound is declared, interval subdivision otherwise.
inline Method autoMethod(int degree, bool boundDeclared, bool convex) {
    if (degree >= 1) return Method::Polynomial;
    if (convex) return Method::Convex;
    return boundDeclared ? Method::Segment : Method::Interval;
}

struct FinderSettings {
    Method method = Method::Interval;
    /// A bound on |grad f| in object units (max_gradient, or the built-in's own), used by
    /// bisection and sphere tracing; infinite when none is known.
    double lipschitz = std::numeric_limits<double>::infinity();
    /// Object-space length at which the searches stop refining (POV-Ray's accuracy).
    double accuracy = 1e-3;
    /// Object-space distance between Newton's samples.
    double step = 1e-2;
    /// f's degree as a polynomial (polynomialDegree), for Method::Polynomial; -1 when f is none,
    /// and the method then falls back to interval subdivision.
    int degree = -1;
    /// f is convex (its restriction to every ray is), for Method::Convex; without it the method
    /// falls back to interval subdivision.
    bool convex = false;
    /// Where bisection and sphere tracing report the gradients they see (may be null).
    GradientMonitor* monitor = nullptr;
};

namespace detail {

// The near-surface probe of the tracers: a crossing within `reach` after t, bracketed.
inline bool probe(const RayFunction& g, double t, double reach, double t1, bool neg0, double tol,
                  Crossing* out, double* tNext, double* gNext) {
    double tp = std::min(t + reach, t1);
    double gp = g.value(tp);
    if ((gp < 0) != neg0) {
        *out = refineCrossing(g, t, tp, neg0, tol);
        return true;
    }
    *tNext = tp;
    *gNext = gp;
    return false;
}

inline constexpr int kMaxSteps = 1 << 16;

// The steepest step bisection and the tracers take on a ray, |g(b) - g(a)| / (b - a) in
// object-space units, for POV-Ray's warning. A quotient of rounded values can exceed the bound
// by their rounding alone (a distance function along its gradient gives 1 plus an ulp against
// its bound 1), and the warning must not fire for an exact bound: so while the monitor has
// seen nothing above the bound, a ray's steps count as above it only if the one that rises
// furthest above the bound, |g(b) - g(a)| - bound (b - a), does so on the enclosures of its
// two values, which hold that rounding. (Ranked by excess rise rather than by quotient, a
// short step lifted by rounding does not hide a long one with a real excess.) One step per
// ray is proved, and none once the bound is known to be exceeded, so a wrong bound costs no
// enclosures.
class SlopeWatch {
  public:
    explicit SlopeWatch(double bound) : bound_(bound) {}

    void see(const RayFunction& g, double ta, double ga, double tb, double gb) {
        double length = (tb - ta) * g.speed();
        steepest_ = std::max(steepest_, std::abs(gb - ga) / length);
        double excess = std::abs(gb - ga) - bound_ * length;
        if (!(excess > excess_)) return;
        excess_ = excess;
        a_ = ta;
        b_ = tb;
    }
    void report(const RayFunction& g, GradientMonitor* monitor) const {
        if (!monitor) return;
        if (!(steepest_ > bound_) || monitor->exceeded()) {
            monitor->observe(steepest_);
            return;
        }
        Interval ea = g.range(a_, a_).v, eb = g.range(b_, b_).v;
        double rise = std::max({0.0, roundDown(eb.lo - ea.hi), roundDown(ea.lo - eb.hi)});
        // |d| bounded above: the speed is rounded to nearest, a few roundings of length(d).
        double speed = roundUp(g.speed() * (1 + gammaD(4)));
        double proven = roundDown(rise / roundUp(roundUp(b_ - a_) * speed));
        // Proved above the bound, the steepest step is reported as seen; else what was proved.
        monitor->observe(proven > bound_ ? std::max(proven, steepest_) : proven);
    }

  private:
    double bound_, steepest_ = 0, excess_ = 0, a_ = 0, b_ = 0;
};

inline bool bisection(const RayFunction& g, double t0, double t1, const FinderSettings& s,
                      Crossing* out) {
    double tol = tResolution(t0, t1), acc = s.accuracy / g.speed(), L = s.lipschitz * g.speed();
    struct Seg {
        double a, b, ga, gb;
    };
    std::vector<Seg> stack;
    stack.push_back({t0, t1, g.value(t0), g.value(t1)});
    SlopeWatch seen(s.lipschitz);
    int work = 0;
    bool found = false;
    while (!stack.empty() && ++work < kMaxSteps) {
        Seg sg = stack.back();
        stack.pop_back();
        seen.see(g, sg.a, sg.ga, sg.b, sg.gb);
        bool na = sg.ga < 0, nb = sg.gb < 0;
        if (na == nb) {
            // With |g'| <= L, g cannot change sign between a and b.
            if (std::abs(sg.ga) + std::abs(sg.gb) > L * (sg.b - sg.a)) continue;
            if (sg.b - sg.a <= acc) continue;
        } else if (sg.b - sg.a <= acc) {
            *out = refineCrossing(g, sg.a, sg.b, na, tol);
            found = true;
            break;
        }
        double m = 0.5 * (sg.a + sg.b), gm = g.value(m);
        stack.push_back({m, sg.b, gm, sg.gb});
        stack.push_back({sg.a, m, sg.ga, gm});
    }
    seen.report(g, s.monitor);
    return found;
}

inline bool sphereTrace(const RayFunction& g, double t0, double t1, const FinderSettings& s,
                        bool relaxed, Crossing* out) {
    double tol = tResolution(t0, t1), acc = s.accuracy / g.speed(), L = s.lipschitz * g.speed();
    double t = t0, gt = g.value(t0);
    SlopeWatch seen(s.lipschitz);
    bool neg0 = gt < 0, found = false;
    double omega = relaxed ? 1.6 : 1.0;
    for (int k = 0; k < kMaxSteps; ++k) {
        double r = std::abs(gt) / L;
        if (r < acc) {
            double tn, gn;
            if (probe(g, t, 2 * acc, t1, neg0, tol, out, &tn, &gn)) {
                found = true;
                break;
            }
            seen.see(g, t, gt, tn, gn);
            if (tn >= t1) break;
            t = tn;
            gt = gn;
            continue;
        }
        double tn = std::min(t + omega * r, t1), gn = g.value(tn);
        if (omega > 1 && (gn < 0) == neg0 && std::abs(gn) / L + r < tn - t) {
            // The spheres of t and tn do not overlap: the relaxed step may have passed a
            // surface. Take the safe step instead, unrelaxed from here on.
            omega = 1;
            tn = std::min(t + r, t1);
            gn = g.value(tn);
        }
        seen.see(g, t, gt, tn, gn);
        if ((gn < 0) != neg0) {
            *out = refineCrossing(g, t, tn, neg0, tol);
            found = true;
            break;
        }
        if (tn >= t1) break;
        t = tn;
        gt = gn;
    }
    seen.report(g, s.monitor);
    return found;
}

inline bool segmentTrace(const RayFunction& g, double t0, double t1, const FinderSettings& s,
                         Crossing* out) {
    double tol = tResolution(t0, t1), acc = s.accuracy / g.speed();
    double t = t0, gt = g.value(t0), len = t1 - t0;
    bool neg0 = gt < 0;
    for (int k = 0; k < kMaxSteps; ++k) {
        double e = std::min(t + len, t1);
        Jet<Interval, 1> j = g.range(t, e);
        double lambda = j.d[0].magnitude();
        bool signKept = j.v.lo >= 0 || j.v.hi < 0;
        if (!signKept && !(lambda < std::numeric_limits<double>::infinity())) {
            // No finite local bound: shrink the segment; below accuracy, step blindly.
            len *= 0.5;
            if (len >= acc) continue;
            double tn, gn;
            if (probe(g, t, acc, t1, neg0, tol, out, &tn, &gn)) return true;
            if (tn >= t1) return false;
            t = tn;
            gt = gn;
            len = 2 * acc;
            continue;
        }
        double r = signKept ? e - t : std::abs(gt) / lambda;
        if (r >= e - t) {
            // No root on the whole segment: move to its end and try a longer one.
            double ge = g.value(e);
            if ((ge < 0) != neg0) {
                *out = refineCrossing(g, t, e, neg0, tol);
                return true;
            }
            if (e >= t1) return false;
            t = e;
            gt = ge;
            len *= 2;
            continue;
        }
        if (r < acc) {
            double tn, gn;
            if (probe(g, t, 2 * acc, t1, neg0, tol, out, &tn, &gn)) return true;
            if (tn >= t1) return false;
            t = tn;
            gt = gn;
            continue;
        }
        double tn = t + r, gn = g.value(tn);
        if ((gn < 0) != neg0) {
            *out = refineCrossing(g, t, tn, neg0, tol);
            return true;
        }
        t = tn;
        gt = gn;
        len = 2 * r;  // Galin et al.'s kappa = 2
    }
    return false;
}

inline bool intervalSubdivision(const RayFunction& g, double t0, double t1, Crossing* out) {
    double tol = tResolution(t0, t1);
    // g at each segment's ends rides along: a split's midpoint value serves both halves.
    struct Seg {
        double a, b, ga, gb;
    };
    std::vector<Seg> stack{{t0, t1, g.value(t0), g.value(t1)}};
    // Each split adds one segment to the stack and at most about 50 splits separate t1 - t0
    // from the resolution, so the cap only stops a function that no enclosure can resolve
    // (f == 0 on a whole stretch).
    for (int work = 0; !stack.empty() && work < 4 * kMaxSteps; ++work) {
        Seg sg = stack.back();
        stack.pop_back();
        Jet<Interval, 1> j = g.range(sg.a, sg.b);
        if (j.v.lo >= 0 || j.v.hi < 0) continue;
        double m = 0.5 * (sg.a + sg.b), gm = g.value(m);
        if (std::isfinite(j.d[0].lo) && std::isfinite(j.d[0].hi)) {
            Interval centred = Interval(gm) + j.d[0] * Interval(sg.a - m, sg.b - m);
            if (centred.lo >= 0 || centred.hi < 0) continue;
        }
        bool monotonic = j.d[0].lo > 0 || j.d[0].hi < 0;
        if (monotonic || sg.b - sg.a <= tol) {
            bool na = sg.ga < 0, nb = sg.gb < 0;
            if (na == nb) continue;
            if (!monotonic) {
                *out = {m, sg.a, sg.b, na};
            } else if ((gm < 0) == na) {
                *out = refineCrossing(g, m, sg.b, na, tol);
            } else {
                *out = refineCrossing(g, sg.a, m, na, tol);
            }
            return true;
        }
        stack.push_back({m, sg.b, gm, sg.gb});
        stack.push_back({sg.a, m, sg.ga, gm});
    }
    return false;
}

inline bool polynomialRoots(const RayFunction& g, double t0, double t1, int degree, Crossing* out) {
    if (degree < 1) return intervalSubdivision(g, t0, t1, out);
    double tol = tResolution(t0, t1), tm = 0.5 * (t0 + t1);
    ++g.counts().f;  // the expansion costs about one evaluation per power of t
    Series p = seriesAlongRay(g.tape(), g.at(tm), g.direction());
    p.c[0] -= g.level();
    double lo = t0 - tm, hi = t1 - tm;
    double dc[kMaxPolynomialDegree];
    for (int i = 0; i < p.degree; ++i) dc[i] = (i + 1) * p.c[size_t(i) + 1];
    double ends[kMaxPolynomialDegree + 1];
    ends[0] = lo;
    int ne = 1 + isolateRoots(dc, p.degree - 1, lo, hi, ends + 1);
    ends[ne++] = hi;
    bool negA = g.value(t0) < 0;
    for (int i = 0; i + 1 < ne; ++i) {
        double b = i + 2 == ne ? t1 : tm + ends[i + 1];
        bool negB = g.value(b) < 0;
        if (negA != negB) {
            *out = refineCrossing(g, i == 0 ? t0 : tm + ends[i], b, negA, tol);
            return true;
        }
        negA = negB;
    }
    return false;
}

// The first crossing of a convex g in (t0, t1): g has at most two roots along the ray and lies
// above its tangents. Inside at t0, the one crossing left is the exit, bracketed by t1 if g is
// not negative there. Outside at both ends, g dips below zero between them only if the lower
// envelope of the two end tangents does: where they meet is the next probe, and the side its slope
// points down to is kept, until a probe is inside (the entry is bracketed) or the envelope stays
// above zero (no crossing). A ray grazing the surface within the rounding of g may be missed; a
// slope that is not finite (a cusp of the function on the ray) hands the segment to interval
// subdivision.
inline bool convexCrossing(const RayFunction& g, double t0, double t1, Crossing* out) {
    double tol = tResolution(t0, t1);
    auto [ga, sa] = g.valueSlope(t0);
    if (!std::isfinite(ga) || !std::isfinite(sa)) return intervalSubdivision(g, t0, t1, out);
    if (ga < 0) {
        if (g.value(t1) < 0) return false;
        *out = refineCrossing(g, t0, t1, true, tol);
        return true;
    }
    auto [gb, sb] = g.valueSlope(t1);
    if (!std::isfinite(gb) || !std::isfinite(sb)) return intervalSubdivision(g, t0, t1, out);
    if (gb < 0) {
        *out = refineCrossing(g, t0, t1, false, tol);
        return true;
    }
    double a = t0, b = t1;
    for (int iter = 0; iter < 200 && b - a > tol; ++iter) {
        // Rising from a, or still falling at b: g is at least min(g(a), g(b)) >= 0 between.
        if (!(sa < 0) || !(sb > 0)) return false;
        double meet = (gb - ga + sa * a - sb * b) / (sa - sb);
        if (!(ga + sa * (meet - a) <= 0)) return false;
        // Tangents that meet at an end make no progress: halve instead.
        double m = meet > a && meet < b ? meet : 0.5 * (a + b);
        if (iter % 8 == 7) m = 0.5 * (a + b);
        auto [gm, sm] = g.valueSlope(m);
        if (!std::isfinite(gm) || !std::isfinite(sm)) return intervalSubdivision(g, a, b, out);
        if (gm < 0) {
            *out = refineCrossing(g, a, m, false, tol);
            return true;
        }
        if (sm < 0) {
            a = m;
            ga = gm;
            sa = sm;
        } else {
            b = m;
            gb = gm;
            sb = sm;
        }
    }
    return false;
}

inline bool sampledNewton(const RayFunction& g, double t0, double t1, const FinderSettings& s,
                          Crossing* out) {
    double tol = tResolution(t0, t1), h = s.step / g.speed();
    double t = t0, gt = g.value(t0);
    while (t < t1) {
        double tn = std::min(t + h, t1), gn = g.value(tn);
        if ((gn < 0) != (gt < 0)) {
            *out = refineCrossing(g, t, tn, gt < 0, tol);
            return true;
        }
        t = tn;
        gt = gn;
    }
    return false;
}

}  // namespace detail

/// The first crossing of g in (t0, t1) by the method of `s`.
inline bool findCrossing(const RayFunction& g, double t0, double t1, const FinderSettings& s,
                         Crossing* out) {
    if (!(t1 > t0) || !(g.speed() > 0)) return false;
    switch (s.method) {
        case Method::Bisection:
            return detail::bisection(g, t0, t1, s, out);
        case Method::Sphere:
            return detail::sphereTrace(g, t0, t1, s, false, out);
        case Method::SphereRelaxed:
            return detail::sphereTrace(g, t0, t1, s, true, out);
        case Method::Segment:
            return detail::segmentTrace(g, t0, t1, s, out);
        case Method::Interval:
            return detail::intervalSubdivision(g, t0, t1, out);
        case Method::Newton:
            return detail::sampledNewton(g, t0, t1, s, out);
        case Method::Polynomial:
            return detail::polynomialRoots(g, t0, t1, s.degree, out);
        case Method::Convex:
            return s.convex ? detail::convexCrossing(g, t0, t1, out)
                            : detail::intervalSubdivision(g, t0, t1, out);
    }
    return false;
}

}  // namespace glint::implicit
