// SPDX-License-Identifier: Apache-2.0
// POV-Ray's blob field and its crossings along a ray, found exactly. Each component (a sphere, or
// a cylinder with hemispherical ends) adds strength (1 - r^2 / R^2)^2 within its radius R of its
// centre or axis segment, in its own coordinates. Along a ray r^2 is a quadratic in t on each
// piece of a component (a sphere; a cylinder's body, where the nearest axis point lies between
// its ends, and its two end caps), so between consecutive piece ends the field is one quartic.
// POV-Ray solves those quartics; so does this, about each segment's middle (the coefficients are
// formed there, not at the ray's origin, so far-away rays do not cancel). The quartic's
// monotonic pieces (between the real roots of its derivative) bracket the crossings, whose ends'
// signs come from the field itself, evaluated directly, and the crossing is refined on that
// field, not on the quartic. The field is C1 (each term and its slope vanish at R), so the
// pieces join without jumps.
#pragma once

#include "../implicit/bracketing.h"

#include <glint/math.h>
#include <glint/roots.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace glint::blob {

/// An affine map x -> L x + t (rows of L, then t).
struct Affine {
    double m[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};

    Vec3d point(const Vec3d& p) const {
        return {m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3],
                m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3],
                m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3]};
    }
    Vec3d vector(const Vec3d& v) const {
        return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
                m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
                m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
    }
    /// L^T v: carries a gradient in the image's coordinates back to the source's.
    Vec3d transposed(const Vec3d& v) const {
        return {m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z,
                m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z,
                m[0][2] * v.x + m[1][2] * v.y + m[2][2] * v.z};
    }
    /// Sum over rows of |L| |p| + |t|: the size of the numbers the image of p is formed from.
    Vec3d magnitude(const Vec3d& p) const {
        Vec3d r;
        for (int i = 0; i < 3; ++i)
            r[i] = std::abs(m[i][0] * p.x) + std::abs(m[i][1] * p.y) + std::abs(m[i][2] * p.z) +
                   std::abs(m[i][3]);
        return r;
    }
    /// The inverse, or false when L is singular (or not finite).
    bool inverse(Affine* out) const {
        const double(&a)[3][4] = m;
        double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
        double c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
        double c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
        double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
        if (!(std::abs(det) > 0) || !std::isfinite(det)) return false;
        double inv[3][3] = {
            {c00, a[0][2] * a[2][1] - a[0][1] * a[2][2], a[0][1] * a[1][2] - a[0][2] * a[1][1]},
            {c01, a[0][0] * a[2][2] - a[0][2] * a[2][0], a[0][2] * a[1][0] - a[0][0] * a[1][2]},
            {c02, a[0][1] * a[2][0] - a[0][0] * a[2][1], a[0][0] * a[1][1] - a[0][1] * a[1][0]}};
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) out->m[i][j] = inv[i][j] / det;
            out->m[i][3] =
                -(out->m[i][0] * a[0][3] + out->m[i][1] * a[1][3] + out->m[i][2] * a[2][3]);
        }
        return true;
    }
};

/// One component, in its own coordinates: a sphere about `a`, or a cylinder from `a` to `b`.
struct Component {
    bool cylinder = false;
    Vec3d a, b;
    double radius = 1, strength = 1;
    Affine blobFromComponent;

    // Derived by Field's constructor.
    Affine componentFromBlob;
    Vec3d axis;  // unit, a to b
    double length = 0, invR2 = 1;
};

/// A piece of a component along one ray, where r^2 is one quadratic in t: the whole sphere, or a
/// cylinder's body or one of its caps.
enum class Part : unsigned char { Sphere, Body, CapA, CapB };

class Field {
  public:
    /// Components with positive finite radii, cylinders with distinct ends, invertible
    /// transforms (Blob::create checks them); `threshold` > 0.
    Field(std::vector<Component> components, double threshold)
        : components_(std::move(components)), threshold_(threshold) {
        for (Component& c : components_) {
            c.blobFromComponent.inverse(&c.componentFromBlob);
            c.invR2 = 1 / (c.radius * c.radius);
            if (c.cylinder) {
                Vec3d d = c.b - c.a;
                c.length = length(d);
                c.axis = d / c.length;
            }
        }
    }

    double threshold() const { return threshold_; }
    const std::vector<Component>& components() const { return components_; }

    /// The field at p, in the blob's coordinates.
    double value(const Vec3d& p) const { return valueOf(p, nullptr, components_.size()); }

    /// g = threshold - field (negative inside) and its gradient, at p.
    double gradient(const Vec3d& p, Vec3d* grad) const {
        return gradientOf(p, grad, nullptr, components_.size());
    }

    /// A bound on the rounding error of g computed at p (by value or gradient).
    double evaluationError(const Vec3d& p) const {
        double e = 0, terms = 0;
        for (const Component& c : components_) {
            Vec3d q = c.componentFromBlob.point(p);
            double r2 = norm2(q - nearest(c, q));
            if (!(r2 < c.radius * c.radius)) continue;
            // Each coordinate of q - nearest is formed from numbers of the size of
            // |L||p| + |t| + |a| (+ the cylinder's projection, as large again): a few
            // roundings of those; r^2 sums three squares of them.
            Vec3d mag = c.componentFromBlob.magnitude(p) + glint::abs(c.a) * 2.0 + glint::abs(c.b);
            double size2 = norm2(mag);
            double r2Error = gammaD(12) * size2;
            double k = 1 - r2 * c.invR2;
            double term = std::abs(c.strength) * k * k;
            terms += term;
            e += std::abs(c.strength) * (2 * std::abs(k) + r2Error * c.invR2) * r2Error * c.invR2 +
                 gammaD(4) * term;
        }
        return e + gammaD(int(components_.size()) + 2) * (terms + threshold_);
    }

    /// Calls visit(crossing) for each crossing of g along o + t d in (t0, t1), in order, until
    /// it returns false. Counts the quartic segments solved in *segments.
    template <class Visit>
    void crossings(const Vec3d& o, const Vec3d& d, double t0, double t1, Visit visit,
                   long* segments) const {
        thread_local std::vector<Piece> pieces;
        thread_local std::vector<Event> events;
        thread_local std::vector<int> active, activeComponents;
        pieces.clear();
        events.clear();
        for (size_t i = 0; i < components_.size(); ++i) addPieces(int(i), o, d, t0, t1, &pieces);
        if (pieces.empty()) return;
        for (size_t i = 0; i < pieces.size(); ++i) {
            events.push_back({pieces[i].t0, int(i), true});
            events.push_back({pieces[i].t1, int(i), false});
        }
        std::sort(events.begin(), events.end(), [](const Event& x, const Event& y) {
            return x.t < y.t || (x.t == y.t && !x.enter && y.enter);
        });
        active.clear();
        RayField g{*this, o, d, nullptr, 0};
        double a = events.front().t;
        bool negA = false;
        for (size_t e = 0; e < events.size();) {
            double t = events[e].t;
            // Apply every event at t, then solve the segment to the next one.
            for (; e < events.size() && events[e].t == t; ++e) {
                if (events[e].enter) {
                    active.push_back(events[e].piece);
                } else {
                    active.erase(std::find(active.begin(), active.end(), events[e].piece));
                }
            }
            if (e == events.size()) break;
            double b = events[e].t;
            // Where no piece is active the field is 0 and g = threshold > 0.
            bool wasEmpty = g.count == 0;
            activeComponents.clear();
            for (int index : active) activeComponents.push_back(pieces[size_t(index)].component);
            g.only = activeComponents.data();
            g.count = activeComponents.size();
            if (active.empty()) {
                negA = false;
                a = b;
                continue;
            }
            // The sign carries over from segment to segment, so crossings alternate; it is
            // evaluated afresh only where pieces begin after a gap (at 0, unless the ray
            // starts inside a component, clipped at t0).
            if (wasEmpty) negA = g.value(a) < 0;
            ++*segments;
            if (!solveSegment(g, o, d, a, b, pieces, active, &negA, visit)) return;
            a = b;
        }
    }

    /// g along one ray, over the components of one stretch (the others add 0 there): what
    /// refineCrossing needs.
    struct RayField {
        const Field& field;
        Vec3d o, d;
        const int* only;
        size_t count;
        double value(double t) const {
            return field.threshold_ - field.valueOf(o + d * t, only, count);
        }
        std::pair<double, double> valueSlope(double t) const {
            Vec3d grad;
            double v = field.gradientOf(o + d * t, &grad, only, count);
            return {v, dot(grad, d)};
        }
    };

  private:
    // Component i of the list `only` (of n), or of all when it is null.
    const Component& at(const int* only, size_t i) const {
        return components_[only ? size_t(only[i]) : i];
    }

    double valueOf(const Vec3d& p, const int* only, size_t n) const {
        double f = 0;
        for (size_t i = 0; i < n; ++i) {
            const Component& c = at(only, i);
            Vec3d q = c.componentFromBlob.point(p);
            double r2 = norm2(q - nearest(c, q));
            if (r2 < c.radius * c.radius) f += c.strength * square(1 - r2 * c.invR2);
        }
        return f;
    }

    double gradientOf(const Vec3d& p, Vec3d* grad, const int* only, size_t n) const {
        double f = 0;
        Vec3d gsum{0, 0, 0};
        for (size_t i = 0; i < n; ++i) {
            const Component& c = at(only, i);
            Vec3d q = c.componentFromBlob.point(p);
            Vec3d w = q - nearest(c, q);
            double r2 = norm2(w), k = 1 - r2 * c.invR2;
            if (!(r2 < c.radius * c.radius)) continue;
            f += c.strength * k * k;
            // d/dp of s (1 - r^2/R^2)^2 = -4 s (1 - r^2/R^2) / R^2 L^T w (the nearest point
            // moves along the axis only, perpendicular to w: it drops out).
            gsum -= c.componentFromBlob.transposed(w) * (4 * c.strength * k * c.invR2);
        }
        *grad = -gsum;
        return threshold_ - f;
    }

    struct Piece {
        int component;
        Part part;
        double t0, t1;
    };
    struct Event {
        double t;
        int piece;
        bool enter;
    };

    static double square(double x) { return x * x; }
    static double norm2(const Vec3d& v) { return dot(v, v); }

    // The component's point nearest q (its centre, or the nearest point of its axis segment).
    static Vec3d nearest(const Component& c, const Vec3d& q) {
        if (!c.cylinder) return c.a;
        double s = std::clamp(dot(q - c.a, c.axis), 0.0, c.length);
        return c.a + c.axis * s;
    }

    // r^2 along the ray as A s^2 + B s + C in s = t - m, for one piece.
    static void quadraticAt(const Component& c, Part part, const Vec3d& o, const Vec3d& d, double m,
                            double q[3]) {
        Vec3d dl = c.componentFromBlob.vector(d);
        Vec3d w = c.componentFromBlob.point(o + d * m) - (part == Part::CapB ? c.b : c.a);
        if (part == Part::Body) {
            w -= c.axis * dot(w, c.axis);
            dl -= c.axis * dot(dl, c.axis);
        }
        q[0] = dot(w, w);
        q[1] = 2 * dot(w, dl);
        q[2] = dot(dl, dl);
    }

    // Where r^2 < R^2 for the piece along the ray, within (t0, t1) and within the piece's own
    // range of t (a cylinder's body between its ends' planes, a cap beyond its end's plane).
    void addPieces(int index, const Vec3d& o, const Vec3d& d, double t0, double t1,
                   std::vector<Piece>* out) const {
        const Component& c = components_[size_t(index)];
        Vec3d ol = c.componentFromBlob.point(o), dl = c.componentFromBlob.vector(d);
        auto add = [&](Part part, double lo, double hi) {
            lo = std::max(lo, t0);
            hi = std::min(hi, t1);
            if (!(lo < hi)) return;
            // Where r^2 < R^2, about the ray's point nearest the piece's centre or axis (so a
            // far origin does not cancel the constant term against R^2).
            double q[3];
            quadraticAt(c, part, o, d, 0, q);
            double m = q[2] > 0 ? -q[1] / (2 * q[2]) : 0;
            if (!std::isfinite(m)) m = 0;
            if (m != 0) quadraticAt(c, part, o, d, m, q);
            double r0 = 0, r1 = 0, c0 = q[0] - c.radius * c.radius;
            int n = solveQuadratic(q[2], q[1], c0, &r0, &r1);
            double iv[2][2];
            int k = quadraticNegativeIntervals(n, q[2], q[1], c0, r0, r1, iv);
            for (int i = 0; i < k; ++i) {
                double a = std::max(lo, m + iv[i][0]), b = std::min(hi, m + iv[i][1]);
                if (a < b) out->push_back({index, part, a, b});
            }
        };
        constexpr double inf = std::numeric_limits<double>::infinity();
        if (!c.cylinder) {
            add(Part::Sphere, -inf, inf);
            return;
        }
        // s(t) = (ol + t dl - a) . axis: the body where 0 <= s <= length.
        double s0 = dot(ol - c.a, c.axis), ds = dot(dl, c.axis);
        double tA, tB;  // where s = 0 and s = length
        if (ds != 0) {
            tA = -s0 / ds;
            tB = (c.length - s0) / ds;
        } else {
            tA = tB = s0 < 0 ? inf : s0 > c.length ? -inf : 0;
        }
        if (ds > 0) {
            add(Part::CapA, -inf, tA);
            add(Part::Body, tA, tB);
            add(Part::CapB, tB, inf);
        } else if (ds < 0) {
            add(Part::CapB, -inf, tB);
            add(Part::Body, tB, tA);
            add(Part::CapA, tA, inf);
        } else if (s0 < 0) {
            add(Part::CapA, -inf, inf);
        } else if (s0 > c.length) {
            add(Part::CapB, -inf, inf);
        } else {
            add(Part::Body, -inf, inf);
        }
    }

    // The crossings of g in (a, b), where the active pieces make g one quartic. negA: g < 0 at
    // a (updated to b's). Returns false when visit asked to stop.
    template <class Visit>
    bool solveSegment(const RayField& g, const Vec3d& o, const Vec3d& d, double a, double b,
                      const std::vector<Piece>& pieces, const std::vector<int>& active, bool* negA,
                      Visit& visit) const {
        double m = 0.5 * (a + b);
        // g(s) = threshold - sum strength (1 - q(s)/R^2)^2, q = r^2 of the piece.
        double c[5] = {threshold_, 0, 0, 0, 0};
        for (int index : active) {
            const Piece& p = pieces[size_t(index)];
            const Component& comp = components_[size_t(p.component)];
            double q[3];
            quadraticAt(comp, p.part, o, d, m, q);
            double p0 = 1 - q[0] * comp.invR2, p1 = -q[1] * comp.invR2, p2 = -q[2] * comp.invR2;
            double s = comp.strength;
            c[0] -= s * p0 * p0;
            c[1] -= s * 2 * p0 * p1;
            c[2] -= s * (p1 * p1 + 2 * p0 * p2);
            c[3] -= s * 2 * p1 * p2;
            c[4] -= s * p2 * p2;
        }
        int degree = 4;
        while (degree > 0 && c[degree] == 0) --degree;
        double lo = a - m, hi = b - m;
        double ends[6];
        ends[0] = lo;
        int ne = 1;
        if (degree >= 2) {
            double dc[4];
            for (int i = 0; i < degree; ++i) dc[i] = (i + 1) * c[i + 1];
            ne += implicit::isolateRoots(dc, degree - 1, lo, hi, ends + 1);
        }
        ends[ne++] = hi;
        double tol = implicit::tResolution(a, b);
        for (int i = 0; i + 1 < ne; ++i) {
            double x0 = i == 0 ? a : m + ends[i], x1 = i + 2 == ne ? b : m + ends[i + 1];
            bool negB = g.value(x1) < 0;
            if (negB != *negA) {
                implicit::Crossing cr = implicit::refineCrossing(g, x0, x1, *negA, tol);
                *negA = negB;
                if (!visit(cr)) return false;
            }
            *negA = negB;
        }
        return true;
    }

    std::vector<Component> components_;
    double threshold_;
};

}  // namespace glint::blob
