// SPDX-License-Identifier: Apache-2.0
// The general quadric intersector shared by the quadric, ellipsoid, paraboloid and hyperboloid
// plugins: those three are named parameterisations of one representation (coefficients about a
// reference point, clipped by an axis-aligned box whose sides may be unbounded), so they share
// one solver, one hit-point refinement and one error bound.
//
// Robust method, per ray:
//  1. The origin is moved along the ray to the point closest to the reference point (the centre
//     of the shape or of its box). The ray polynomial q(t) = a t^2 + b t + c is then formed from
//     terms of the size of the shape, not of the ray's distance, so c = Q(o) does not cancel for
//     far origins. For a sphere this is exactly the perpendicular-offset discriminant of Ray
//     Tracing Gems ch. 7 (b = 0 there); here it is its generalisation to any quadric.
//  2. q is solved in double with the stable quadratic of roots.h. A vanishing `a` (a cylinder
//     written as a quadric and a ray along its axis; a paraboloid along its axis) takes the
//     solver's linear branch, and a tiny `a` simply gives a huge second root: no epsilon decides
//     when a quadratic "is" linear.
//  3. The crossings are the end points of {t : q(t) < 0} (up to two open intervals, from the
//     sign of `a` and the roots) intersected with the ray's chord through the clip box. For an
//     open patch only the roots inside the chord count. Classifying whole intervals, instead of
//     testing candidate hits one by one, keeps a closed solid's crossings alternating entering /
//     leaving even at the box's edges, which CSG depends on.
//  4. The hit point o + t d is evaluated in double, then moved by (at most two) Newton steps
//     along the gradient onto Q = 0, each step kept only when it reduces |Q| (so the steps cannot
//     run away near a point where the gradient vanishes, without a threshold on the gradient).
//     Its error bound is the distance to the surface that the double residual allows plus the
//     rounding to float; see QuadricSurface::errorBound.
#pragma once

#include <glint/glint.h>

#include "checked_params.h"
#include "quadratic_crossings.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace glint::shapes {

/// A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J, coefficients in POV-Ray's
/// order A..J.
struct Coefficients {
    double k[10] = {};

    double eval(const Vec3d& p) const {
        return p.x * (k[0] * p.x + k[3] * p.y + k[4] * p.z + k[6]) +
               p.y * (k[1] * p.y + k[5] * p.z + k[7]) + p.z * (k[2] * p.z + k[8]) + k[9];
    }
    Vec3d gradient(const Vec3d& p) const {
        return {2 * k[0] * p.x + k[3] * p.y + k[4] * p.z + k[6],
                2 * k[1] * p.y + k[3] * p.x + k[5] * p.z + k[7],
                2 * k[2] * p.z + k[4] * p.x + k[5] * p.y + k[8]};
    }
    /// The quadratic part alone, Q2(d): the t^2 coefficient of Q(o + t d).
    double quadratic(const Vec3d& d) const {
        return d.x * (k[0] * d.x + k[3] * d.y + k[4] * d.z) + d.y * (k[1] * d.y + k[5] * d.z) +
               k[2] * d.z * d.z;
    }
    /// Sum of the magnitudes of Q's terms at a point with coordinates of magnitude |p|: the scale
    /// against which the rounding error of eval() is measured.
    double magnitude(const Vec3d& a) const {
        return a.x * (std::abs(k[0]) * a.x + std::abs(k[3]) * a.y + std::abs(k[4]) * a.z +
                      std::abs(k[6])) +
               a.y * (std::abs(k[1]) * a.y + std::abs(k[5]) * a.z + std::abs(k[7])) +
               a.z * (std::abs(k[2]) * a.z + std::abs(k[8])) + std::abs(k[9]);
    }
    /// A bound on |Q2(e)| / |e|^2: the Frobenius norm of the symmetric matrix of the quadratic
    /// part, which is at least its spectral norm.
    double curvatureBound() const {
        return std::sqrt(k[0] * k[0] + k[1] * k[1] + k[2] * k[2] +
                         (k[3] * k[3] + k[4] * k[4] + k[5] * k[5]) / 2);
    }
    /// The same quadric written about `p0`: Q'(u) = Q(p0 + u). The quadratic part is unchanged;
    /// the linear part becomes the gradient at p0 and the constant Q(p0).
    Coefficients recentred(const Vec3d& p0) const {
        Coefficients r = *this;
        Vec3d g = gradient(p0);
        r.k[6] = g.x;
        r.k[7] = g.y;
        r.k[8] = g.z;
        r.k[9] = eval(p0);
        return r;
    }
    bool finite() const {
        for (double c : k)
            if (!std::isfinite(c)) return false;
        return true;
    }
};

/// Which part of the boundary a crossing lies on: the quadric, or a face of the clip box
/// (2 * axis for the lower face, 2 * axis + 1 for the upper).
inline constexpr int kSurface = -1;

/// Everything a named parameterisation decides; the intersector does the rest.
struct QuadricSpec {
    /// The quadric about `origin`: Q(p) = coefficients.eval(p - origin). The solid is Q < 0, and
    /// +grad Q (towards Q > 0) is the outward normal, of open patches too.
    Coefficients coefficients;
    Vec3d origin;
    /// The clip box in object space; +-infinity on a side leaves that side unclipped.
    Vec3f clipLo{-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                 -std::numeric_limits<float>::infinity()};
    Vec3f clipHi{std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
                 std::numeric_limits<float>::infinity()};
    /// True: the solid {Q < 0} within the box, closed by the box faces where they are inside
    /// Q < 0. False: the open patch of Q = 0 within the box.
    bool solid = false;
    /// Finite object-space bounds of the shape (before padding by the error bound).
    glint::Bounds3f bounds;
    /// A bound on |Q_exact - Q| over the bounds from computing the coefficients (e.g. recentring
    /// a user's quadric); the rounding of coefficients like 1/r^2 is added by QuadricShape.
    double coefficientError = 0;
};

/// A hit in double precision, before rounding, relative to the spec's origin.
struct LocalHit {
    double t;  // the ray parameter of the caller's ray
    Vec3d u;   // point relative to origin
    Vec3d n;   // unit outward normal
    int part;
};

class QuadricShape : public glint::Shape {
  public:
    QuadricShape(const QuadricSpec& spec, glint::IntersectMethod method)
        : spec_(spec), method_(method) {
        for (int i = 0; i < 3; ++i) {
            lo_[i] = double(spec.clipLo[i]) - spec.origin[i];
            hi_[i] = double(spec.clipHi[i]) - spec.origin[i];
        }
        const glint::Bounds3f& b = spec.bounds;
        Vec3d extent = glint::max(glint::abs(Vec3d(b.lower) - spec.origin),
                                  glint::abs(Vec3d(b.upper) - spec.origin));
        // The size of the shape about its origin, and that of its coordinates in object space.
        scale_ = glint::maxComponent(extent);
        double objectScale = std::max(glint::maxComponent(glint::abs(Vec3d(b.lower))),
                                      glint::maxComponent(glint::abs(Vec3d(b.upper))));
        // Rounding of everything done in double (the shifted origin, the root, the Newton steps,
        // origin + u) is a few units of 2^-53 of these scales; gammaD(32) bounds it with room to
        // spare, and is still 2^-24 of float resolution.
        doubleError_ = glint::nextFloatUp(float(glint::gammaD(32) * (scale_ + objectScale)));
        // Where the gradient cannot bound the distance to the surface (next to a point where it
        // vanishes, a cone's apex), the position along the ray is all there is: the double root
        // of a (near-)double root is accurate to sqrt(2^-53) ~ 2^-26.5 of the shape's size, below
        // gamma(2) of it. It also caps the gradient bound, so bounds() can pad by it.
        singularError_ = glint::nextFloatUp(glint::gamma(2) * float(scale_));
        // The error of the coefficients themselves: what the creator reports, plus a few
        // roundings of each (1/r^2 and the like), over every point of the bounds.
        coefficientError_ =
            spec.coefficientError + glint::gammaD(8) * spec.coefficients.magnitude(extent);
        curvature_ = spec.coefficients.curvatureBound();
    }

    bool isSolid() const override { return spec_.solid; }
    bool inside(const glint::Vec3d& p) const override {
        Vec3d u = Vec3d(p) - spec_.origin;
        for (int i = 0; i < 3; ++i)
            if (!(u[i] > lo_[i] && u[i] < hi_[i])) return false;
        return spec_.coefficients.eval(u) < 0;
    }

    glint::Bounds3f bounds(uint32_t) const override {
        // Every hit lies in spec.bounds within its error bound: gamma(4)|p| + the double terms +
        // at most singularError_ (errorBound caps the distance term there).
        const glint::Bounds3f& b = spec_.bounds;
        float m = std::max(glint::maxComponent(glint::abs(b.lower)),
                           glint::maxComponent(glint::abs(b.upper)));
        float pad = glint::nextFloatUp(glint::gamma(5) * m + doubleError_ + singularError_);
        glint::Bounds3f r;
        for (int i = 0; i < 3; ++i) {
            r.lower[i] = glint::nextFloatDown(b.lower[i] - pad);
            r.upper[i] = glint::nextFloatUp(b.upper[i] + pad);
        }
        return r;
    }

    bool intersect(uint32_t, const glint::Ray& ray, float tMin, float tMax,
                   glint::ShapeHit* hit) const override {
        if (method_ == glint::IntersectMethod::Naive) return intersectNaive(ray, tMin, tMax, hit);
        LocalHit h;
        if (!findRobust(ray, tMin, tMax, true, &h)) return false;
        fill(h, hit);
        return true;
    }

    bool occluded(uint32_t, const glint::Ray& ray, float tMin, float tMax) const override {
        glint::ShapeHit hit;
        if (method_ == glint::IntersectMethod::Naive) return intersectNaive(ray, tMin, tMax, &hit);
        LocalHit h;
        return findRobust(ray, tMin, tMax, false, &h);
    }

  protected:
    /// uv of a hit at `u` (relative to the origin) on `part`, in [0, 1]^2.
    virtual glint::Vec2f uvAt(const Vec3d& u, int part) const = 0;

    /// Azimuth about +y in [0, 1) and polar angle from +y in [0, 1], of `u` as seen from the
    /// origin: a parameterisation that covers any closed quadric.
    static glint::Vec2f sphericalUv(const Vec3d& u) {
        double phi = std::atan2(u.z, u.x);
        if (phi < 0) phi += 2 * glint::kPiD;
        double r = glint::length(u);
        double cosTheta = r > 0 ? std::clamp(u.y / r, -1.0, 1.0) : 1.0;
        return {float(std::min(phi / (2 * glint::kPiD), double(glint::nextFloatDown(1.f)))),
                float(std::acos(cosTheta) / glint::kPiD)};
    }
    /// Azimuth about +y in [0, 1).
    static float azimuth(const Vec3d& u) {
        double phi = std::atan2(u.z, u.x);
        if (phi < 0) phi += 2 * glint::kPiD;
        return float(std::min(phi / (2 * glint::kPiD), double(glint::nextFloatDown(1.f))));
    }

  private:
    // The robust crossings of the ray o + t d (o already shifted by tc along the caller's ray, so
    // the caller's t is tc + t), in increasing t; returns how many.
    int crossings(const Vec3d& o, const Vec3d& d, double tc, Crossing out[4]) const {
        // The chord through the clip box, [tb0, tb1], and the faces it enters and leaves by.
        double tb0 = -kInf, tb1 = kInf;
        int face0 = kSurface, face1 = kSurface;
        for (int i = 0; i < 3; ++i) {
            if (lo_[i] == -kInf && hi_[i] == kInf) continue;
            if (d[i] == 0) {
                if (o[i] < lo_[i] || o[i] > hi_[i]) return 0;
                continue;
            }
            double ta = (lo_[i] - o[i]) / d[i], tb = (hi_[i] - o[i]) / d[i];
            int fa = 2 * i, fb = 2 * i + 1;
            if (ta > tb) {
                std::swap(ta, tb);
                std::swap(fa, fb);
            }
            if (ta > tb0) tb0 = ta, face0 = fa;
            if (tb < tb1) tb1 = tb, face1 = fb;
        }
        if (!(tb0 <= tb1)) return 0;

        const Coefficients& q = spec_.coefficients;
        double a = q.quadratic(d), b = glint::dot(q.gradient(o), d), c = q.eval(o);
        double r0, r1;
        int roots = glint::solveQuadratic(a, b, c, &r0, &r1);
        // The open patch: its roots within the chord; the solid: {q < 0} clipped by it.
        if (!spec_.solid) return patchCrossings(roots, a, b, r0, r1, tb0, tb1, kSurface, out);
        return solidCrossings(roots, a, b, c, r0, r1, tb0, tb1, face0, face1, kSurface, tc, out);
    }

    bool findRobust(const glint::Ray& ray, float tMin, float tMax, bool resolve,
                    LocalHit* hit) const {
        Vec3d d(ray.d);
        double dd = glint::dot(d, d);
        if (!(dd > 0)) return false;
        Vec3d o0 = Vec3d(ray.o) - spec_.origin;
        double tc = -glint::dot(o0, d) / dd;
        Vec3d o = o0 + d * tc;
        Crossing cs[4];
        int n = crossings(o, d, tc, cs);
        for (int k = 0; k < n; ++k) {
            double t = tc + cs[k].t;
            if (!glint::inOpenRange(t, tMin, tMax)) continue;
            if (!resolve) return true;
            resolveHit(o, d, cs[k], hit);
            hit->t = t;
            return true;
        }
        return false;
    }

    void resolveHit(const Vec3d& o, const Vec3d& d, const Crossing& c, LocalHit* hit) const {
        const Coefficients& q = spec_.coefficients;
        Vec3d u = o + d * c.t;
        hit->part = c.part;
        // Rounding may leave the point a hair outside the box it was clipped to (and Newton steps
        // below move it along the normal): keep it on the patch.
        auto clampToBox = [&](Vec3d* v) {
            for (int i = 0; i < 3; ++i) (*v)[i] = std::clamp((*v)[i], lo_[i], hi_[i]);
        };
        clampToBox(&u);
        if (c.part != kSurface) {
            // On a face of the box: the plane coordinate is exact, the face normal is the axis.
            int axis = c.part / 2;
            bool upper = c.part % 2 == 1;
            u[axis] = upper ? hi_[axis] : lo_[axis];
            Vec3d n;
            n[axis] = upper ? 1 : -1;
            hit->u = u;
            hit->n = n;
            return;
        }
        for (int step = 0; step < 2; ++step) {
            double r = q.eval(u);
            if (r == 0) break;
            Vec3d g = q.gradient(u);
            double g2 = glint::dot(g, g);
            if (!(g2 > 0)) break;
            Vec3d next = u - g * (r / g2);
            // Keep a step only when it improves the residual: near a vanishing gradient a step
            // could be long and wrong, and the improvement test needs no threshold.
            if (!(std::abs(q.eval(next)) < std::abs(r))) break;
            u = next;
        }
        clampToBox(&u);
        hit->u = u;
        Vec3d g = q.gradient(u);
        double len = glint::length(g);
        Vec3d n;
        if (len > 0 && std::isfinite(len)) {
            n = g / len;
        } else {
            // The gradient vanishes (a cone's apex): every direction of the normal cone there is
            // as good, and the one that tells CSG the truth is along the ray: against it where the
            // ray enters the solid, with it where it leaves (open patches: facing the ray).
            n = d / glint::length(d);
            if (c.entering || !spec_.solid) n = -n;
        }
        if (spec_.solid) n = agreeWithCrossing(n, d, c.entering);
        hit->n = n;
    }

    // CSG reads entering / leaving from the sign of d . ng. The classification above is exact for
    // the intervals; a grazing ray's normal, rounded, may disagree in sign. Mirroring the normal's
    // component along the ray fixes the sign while keeping it a unit vector that differs from
    // the true normal only by that (tiny, grazing) component.
    static Vec3d agreeWithCrossing(const Vec3d& n, const Vec3d& d, bool entering) {
        double dn = glint::dot(d, n);
        if ((entering && dn > 0) || (!entering && dn < 0)) {
            Vec3d dh = d / glint::length(d);
            return n - dh * (2 * glint::dot(dh, n));
        }
        return n;
    }

  protected:
    /// The per-axis error bound of a hit at `u` (double, relative to origin) rounded to float.
    ///
    /// The double point is within `dist` of the exact surface: with residual R = |Q(u)| plus the
    /// rounding of evaluating Q (gammaD(14) of its term magnitudes: ten products of at most three
    /// factors summed) plus the coefficients' own error, gradient length g and curvature bound m
    /// (|Q2(e)| <= m |e|^2), Q changes sign along the normal line within
    /// s = 2R / (g + sqrt(g^2 - 4 m R)) (the smaller root of R - g s + m s^2 = 0), provided
    /// g^2 >= 4 m R. Otherwise (next to a vanishing gradient) the point's position along the ray
    /// bounds it: singularError_. Rounding the point to float adds half an ulp per axis,
    /// gamma(1) |p|; gamma(4) leaves room for the double-precision sum origin + u.
    Vec3f errorBound(const Vec3d& u, const Vec3f& p, int part) const {
        Vec3f e = glint::abs(p) * glint::gamma(4);
        float dist = 0;
        if (part == kSurface) {
            const Coefficients& q = spec_.coefficients;
            double r = std::abs(q.eval(u)) + glint::gammaD(14) * q.magnitude(glint::abs(u)) +
                       coefficientError_;
            double g = glint::length(q.gradient(u));
            double disc = g * g - 4 * curvature_ * r;
            double s = disc >= 0 && g > 0 ? 2 * r / (g + std::sqrt(disc)) : kInf;
            dist = float(std::min(s, double(singularError_)));
            dist = glint::nextFloatUp(dist);
        }
        float add = glint::nextFloatUp(dist + doubleError_);
        return {glint::nextFloatUp(e.x + add), glint::nextFloatUp(e.y + add),
                glint::nextFloatUp(e.z + add)};
    }

  private:
    void fill(const LocalHit& h, glint::ShapeHit* hit) const {
        Vec3d world = h.u + spec_.origin;
        Vec3f p(world);
        if (h.part != kSurface) {
            // The face's own coordinate, exactly as the scene gave it.
            int axis = h.part / 2;
            p[axis] = h.part % 2 == 1 ? spec_.clipHi[axis] : spec_.clipLo[axis];
        }
        hit->t = float(h.t);
        hit->p = p;
        hit->pError = errorBound(h.u, p, h.part);
        // Principal curvatures are at most |H| / |grad Q| (H the Hessian, |H|_F = 2 curvature_):
        // the radius the host needs for the surface's sag across the error box.
        if (h.part == kSurface && curvature_ > 0)
            hit->curvatureRadius = glint::nextFloatDown(
                float(glint::length(spec_.coefficients.gradient(h.u)) / (2 * curvature_)));
        Vec3f n(h.n);
        n = glint::normalize(n);
        hit->ng = hit->ns = n;
        hit->uv = uvAt(h.u, h.part);
    }

    // The textbook version: coefficients about the origin in float, b^2 - 4ac in float (no linear
    // branch: a ray along a cylinder's axis misses), candidate hits tested one by one (a root
    // inside the box; for solids a box face where Q < 0), p = o + t d, the normal from the float
    // gradient (NaN at a cone's apex), and an error bound ignoring the error of t.
    bool intersectNaive(const glint::Ray& ray, float tMin, float tMax, glint::ShapeHit* hit) const {
        const Coefficients& qd = spec_.coefficients;
        float k[10];
        for (int i = 0; i < 10; ++i) k[i] = float(qd.k[i]);
        auto eval = [&](const Vec3f& p) {
            return k[0] * p.x * p.x + k[1] * p.y * p.y + k[2] * p.z * p.z + k[3] * p.x * p.y +
                   k[4] * p.x * p.z + k[5] * p.y * p.z + k[6] * p.x + k[7] * p.y + k[8] * p.z +
                   k[9];
        };
        auto grad = [&](const Vec3f& p) {
            return Vec3f{2 * k[0] * p.x + k[3] * p.y + k[4] * p.z + k[6],
                         2 * k[1] * p.y + k[3] * p.x + k[5] * p.z + k[7],
                         2 * k[2] * p.z + k[4] * p.x + k[5] * p.y + k[8]};
        };
        Vec3f origin(spec_.origin);
        Vec3f o = ray.o - origin, d = ray.d;
        Vec3f lo(lo_), hi(hi_);
        auto inBox = [&](const Vec3f& p, int skip) {
            for (int i = 0; i < 3; ++i)
                if (i != skip && !(p[i] >= lo[i] && p[i] <= hi[i])) return false;
            return true;
        };
        float a = d.x * d.x * k[0] + d.y * d.y * k[1] + d.z * d.z * k[2] + d.x * d.y * k[3] +
                  d.x * d.z * k[4] + d.y * d.z * k[5];
        float b = glint::dot(grad(o), d), c = eval(o);
        float best = tMax;
        int bestPart = kSurface - 1;
        float t0, t1;
        if (glint::solveQuadraticNaive(a, b, c, &t0, &t1))
            for (float t : {t0, t1})
                if (t > tMin && t < best && inBox(o + d * t, -1)) best = t, bestPart = kSurface;
        if (spec_.solid)
            for (int i = 0; i < 3; ++i)
                for (int side = 0; side < 2; ++side) {
                    float plane = side ? hi[i] : lo[i];
                    if (!std::isfinite(plane) || d[i] == 0) continue;
                    float t = (plane - o[i]) / d[i];
                    Vec3f p = o + d * t;
                    if (t > tMin && t < best && inBox(p, i) && eval(p) < 0)
                        best = t, bestPart = 2 * i + side;
                }
        if (bestPart < kSurface) return false;
        Vec3f p = ray.o + ray.d * best;
        Vec3f n;
        if (bestPart == kSurface)
            n = glint::normalize(grad(p - origin));
        else
            n[bestPart / 2] = bestPart % 2 ? 1.f : -1.f;
        hit->t = best;
        hit->p = p;
        hit->pError = glint::abs(p) * glint::gamma(1);
        hit->ng = hit->ns = n;
        hit->uv = uvAt(Vec3d(p) - spec_.origin, bestPart);
        return true;
    }

    QuadricSpec spec_;
    glint::IntersectMethod method_;
    Vec3d lo_, hi_;  // the clip box relative to origin
    double scale_ = 0, coefficientError_ = 0, curvature_ = 0;
    float doubleError_ = 0, singularError_ = 0;
};

}  // namespace glint::shapes
