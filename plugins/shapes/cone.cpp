// SPDX-License-Identifier: Apache-2.0
/**
 * cone — finite cone or frustum between two points (POV-Ray's cone).
 *
 * | parameter   | type   | default   | meaning                                            |
 * |-------------|--------|-----------|----------------------------------------------------|
 * | base        | point  | [0, 0, 0] | centre of the base disc                            |
 * | base_radius | float  | 1         | radius at the base (>= 0)                          |
 * | cap         | point  | [0, 1, 0] | centre of the cap disc (!= base)                   |
 * | cap_radius  | float  | 0         | radius at the cap (>= 0; not both radii zero)      |
 * | open        | bool   | false     | true: no end caps (not a solid)                    |
 * | method      | string | "robust"  | "robust" or "naive" (textbook float quadratic)     |
 *
 * The radius varies linearly from base_radius to cap_radius; a radius of 0 is an apex. Closed
 * (the default), flat caps close the ends whose radius is positive and it is a solid, a CSG
 * operand; open, it is a surface whose normal points away from the axis on both sides.
 *
 * The ray is taken into an orthonormal frame in double precision (axis +y, from 0 to
 * |cap - base|), its origin moved along it to the point closest to the frustum's centre so that
 * the ray's quadratic is formed from terms of the cone's size, and the stable quadratic of
 * roots.h solves it (a ray parallel to a generator line makes it linear; the solver's linear
 * branch takes it). The hit is projected orthogonally onto the cone's generator line in its
 * half-plane through the axis, so it is exact to double precision. At the apex the cone is
 * singular -- the gradient of x^2 + z^2 - r(y)^2 vanishes and there is no tangent plane -- so
 * the normal there is the axis direction pointing out through the apex: the mean of the side's
 * normals around it, and a direction that is never NaN. uv: side: u = azimuth about the axis /
 * 2pi, v = height fraction from base to cap; caps: u = azimuth / 2pi, v = distance from the axis
 * / that cap's radius.
 */
#include <glint/glint.h>

#include "common/axial_frame.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace {

using glint::Vec3d;
using glint::Vec3f;

using glint::shapes::AxialFrame;
using glint::shapes::Crossing;
using glint::shapes::finiteVec3;
using glint::shapes::kBottom;
using glint::shapes::kSide;
using glint::shapes::kTop;

class Cone final : public glint::Shape {
  public:
    Cone(Vec3f base, float baseRadius, Vec3f cap, float capRadius, bool open,
         glint::IntersectMethod method)
        : base_(base),
          cap_(cap),
          r0_(baseRadius),
          r1_(capRadius),
          open_(open),
          method_(method),
          height_(glint::length(Vec3d(cap) - Vec3d(base))),
          frame_((Vec3d(cap) - Vec3d(base)) / height_),
          slope_((double(capRadius) - double(baseRadius)) / height_) {
        // As for the cylinder: the double-precision work rounds at 2^-53 of these magnitudes a
        // few times; gammaD(32) of them bounds it and is still 2^-24 of float resolution.
        double magnitude = std::max(glint::maxComponent(glint::abs(Vec3d(base))),
                                    glint::maxComponent(glint::abs(Vec3d(cap)))) +
                           std::max(r0_, r1_) + height_;
        doubleError_ = glint::nextFloatUp(float(glint::gammaD(32) * magnitude));
        normalScale_ = 1 / std::sqrt(1 + slope_ * slope_);
    }

    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        Vec3f base = finiteVec3(params, "base");
        float baseRadius = params.getFloat("base_radius");
        Vec3f cap = finiteVec3(params, "cap");
        float capRadius = params.getFloat("cap_radius");
        bool open = params.getBool("open");
        glint::IntersectMethod method = params.getMethod();
        if (!(baseRadius >= 0) || !std::isfinite(baseRadius))
            params.error("base_radius", "must be finite and >= 0");
        if (!(capRadius >= 0) || !std::isfinite(capRadius))
            params.error("cap_radius", "must be finite and >= 0");
        if (baseRadius == 0 && capRadius == 0)
            params.error("cap_radius", "and base_radius are both zero: the cone is a line");
        if (base == cap) params.error("cap", "must differ from base (the axis has no length)");
        if (!std::isfinite(glint::length(Vec3d(cap) - Vec3d(base))))
            params.error("cap", "is too far from base");
        return new Cone(base, baseRadius, cap, capRadius, open, method);
    }

    bool isSolid() const override { return !open_; }
    bool inside(const glint::Vec3d& p) const override {
        Vec3d l = frame_.toLocal(Vec3d(p) - Vec3d(base_));
        double s = radiusAt(l.y);
        return l.y > 0 && l.y < height_ && l.x * l.x + l.z * l.z < s * s;
    }

    glint::Bounds3f bounds(uint32_t) const override {
        // The two end discs (one may be a point): a disc of radius r normal to w reaches
        // r sqrt(1 - w_i^2) along axis i. Padded by the largest error bound of a hit.
        glint::Bounds3f b;
        double m = 0;
        Vec3d lo, hi;
        for (int i = 0; i < 3; ++i) {
            double wi = frame_.w[i];
            double s = std::sqrt(std::max(0.0, (1 - wi) * (1 + wi)));
            double e0 = r0_ * s, e1 = r1_ * s;
            lo[i] = std::min(double(base_[i]) - e0, double(cap_[i]) - e1);
            hi[i] = std::max(double(base_[i]) + e0, double(cap_[i]) + e1);
            m = std::max({m, std::abs(lo[i]), std::abs(hi[i])});
        }
        float pad = glint::nextFloatUp(glint::gamma(5) * float(m) + doubleError_);
        for (int i = 0; i < 3; ++i) {
            b.lower[i] = glint::nextFloatDown(float(lo[i]) - pad);
            b.upper[i] = glint::nextFloatUp(float(hi[i]) + pad);
        }
        return b;
    }

    bool intersect(uint32_t, const glint::Ray& ray, float tMin, float tMax,
                   glint::ShapeHit* hit) const override {
        if (method_ == glint::IntersectMethod::Naive) return intersectNaive(ray, tMin, tMax, hit);
        return find(ray, tMin, tMax, hit);
    }

    bool occluded(uint32_t, const glint::Ray& ray, float tMin, float tMax) const override {
        if (method_ == glint::IntersectMethod::Naive) {
            glint::ShapeHit hit;
            return intersectNaive(ray, tMin, tMax, &hit);
        }
        return find(ray, tMin, tMax, nullptr);
    }

  private:
    double radiusAt(double y) const { return r0_ + slope_ * y; }

    bool find(const glint::Ray& ray, float tMin, float tMax, glint::ShapeHit* hit) const {
        Vec3d o0 = frame_.toLocal(Vec3d(ray.o) - Vec3d(base_)), d = frame_.toLocal(Vec3d(ray.d));
        double dd = glint::dot(d, d);
        if (!(dd > 0)) return false;
        // Move the origin to the ray's point closest to the frustum's centre: the quadratic's
        // coefficients are then of the cone's size, whatever the ray's distance.
        Vec3d centre{0, height_ / 2, 0};
        double tc = -glint::dot(o0 - centre, d) / dd;
        Vec3d o = o0 + d * tc;
        Crossing cs[4];
        int n = crossings(o, d, tc, cs);
        for (int k = 0; k < n; ++k) {
            double t = tc + cs[k].t;
            if (!glint::inOpenRange(t, tMin, tMax)) continue;
            if (hit) resolve(o, d, t, cs[k], hit);
            return true;
        }
        return false;
    }

    // Crossings of the local ray o + t d in increasing t; returns how many.
    int crossings(const Vec3d& o, const Vec3d& d, double tc, Crossing out[4]) const {
        // x^2 + z^2 - s(y)^2 along the ray, s(y) = r0 + k y, with o near the cone (above).
        double k = slope_;
        double s0 = radiusAt(o.y), sd = k * d.y;
        double a = d.x * d.x + d.z * d.z - sd * sd;
        double b = 2 * (o.x * d.x + o.z * d.z - s0 * sd);
        double c = o.x * o.x + o.z * o.z - s0 * s0;
        // Read only for the roots solveQuadratic reports (zeroed for the compiler, which cannot
        // tell).
        double q0 = 0, q1 = 0;
        int roots = glint::solveQuadratic(a, b, c, &q0, &q1);

        // The slab 0 <= y <= h, [sl0, sl1], and the caps it enters and leaves by.
        double sl0, sl1;
        int f0, f1;
        if (!glint::shapes::slabInterval(o, d, height_, &sl0, &sl1, &f0, &f1)) return 0;
        if (open_) return glint::shapes::patchCrossings(roots, a, b, q0, q1, sl0, sl1, kSide, out);
        // The double cone's inside {q < 0}, clipped by the slab. Within the slab s(y) >= 0, so
        // only this frustum's nappe is there; the other nappe's interval clips away.
        return glint::shapes::solidCrossings(roots, a, b, c, q0, q1, sl0, sl1, f0, f1, kSide, tc,
                                             out);
    }

    void resolve(const Vec3d& o, const Vec3d& d, double t, const Crossing& c,
                 glint::ShapeHit* hit) const {
        Vec3d l = o + d * c.t;
        double k = slope_;
        double rho = std::sqrt(l.x * l.x + l.z * l.z);
        Vec3d n;
        // The apex: where the radius reaches 0 (at the base or the cap; none for a frustum).
        double apexY = r1_ == 0 ? height_ : 0;
        bool hasApex = r0_ == 0 || r1_ == 0;
        Vec3d apexNormal{0, r1_ == 0 ? 1.0 : -1.0, 0};
        if (c.part == kSide) {
            // Orthogonal projection onto the generator line rho = r0 + k y in the half-plane of
            // the point: the closest point of the cone, along its normal.
            double lambda = ((rho - r0_) * k + l.y) / (1 + k * k);
            double y = std::clamp(lambda, 0.0, height_);
            double s = radiusAt(y);
            if (rho > 0 && s > 0) {
                double cx = l.x / rho, cz = l.z / rho;
                l = {cx * s, y, cz * s};
                // grad (x^2 + z^2 - s(y)^2) = 2 s (cos phi, -k, sin phi): normalised, exactly.
                n = Vec3d{cx, -k, cz} * normalScale_;
            } else {
                // At the apex (s = 0) or on the axis, which the side meets only at the apex:
                // no azimuth, no gradient; the axis direction out through the apex instead.
                l = {0, hasApex ? apexY : y, 0};
                n = apexNormal;
            }
        } else {
            double r = c.part == kTop ? r1_ : r0_;
            l.y = c.part == kTop ? height_ : 0;
            if (rho > r) {  // rounding at the rim, or a radius-0 "cap" at an apex
                double f = rho > 0 ? r / rho : 0;
                l.x *= f;
                l.z *= f;
            }
            n = {0, c.part == kTop ? 1.0 : -1.0, 0};
        }
        if (!open_) {
            // CSG reads entering / leaving from the sign of d . ng; a grazing ray's normal, or the
            // apex's, may disagree with the exact interval classification. Mirroring its
            // component along the ray fixes the sign and keeps it a unit vector.
            double dn = glint::dot(d, n);
            if ((c.entering && dn > 0) || (!c.entering && dn < 0)) {
                Vec3d dh = glint::normalize(d);
                n = n - dh * (2 * glint::dot(dh, n));
            }
        }
        Vec3f p(Vec3d(base_) + frame_.toWorld(l));
        hit->t = float(t);
        hit->p = p;
        // The point is on the cone to within doubleError_ in double; rounding it to float adds
        // half an ulp per axis (gamma(1)), and gamma(4) leaves room for base + frame * local.
        Vec3f e = glint::abs(p) * glint::gamma(4);
        hit->pError = {glint::nextFloatUp(e.x + doubleError_),
                       glint::nextFloatUp(e.y + doubleError_),
                       glint::nextFloatUp(e.z + doubleError_)};
        Vec3f nw = glint::normalize(Vec3f(frame_.toWorld(n)));
        hit->ng = hit->ns = nw;
        hit->uv = uv(l, c.part);
        // The side's one curved direction has radius rho / cos(half-angle) >= rho, which
        // vanishes towards the apex (the host then caps the sag by the error box).
        if (c.part == kSide)
            hit->curvatureRadius = glint::nextFloatDown(float(std::sqrt(l.x * l.x + l.z * l.z)));
    }

    glint::Vec2f uv(const Vec3d& l, int part) const {
        double phi = std::atan2(l.z, l.x);
        if (phi < 0) phi += 2 * glint::kPiD;
        float u = float(std::min(phi / (2 * glint::kPiD), double(glint::nextFloatDown(1.f))));
        if (part == kSide) return {u, float(std::clamp(l.y / height_, 0.0, 1.0))};
        double r = part == kTop ? r1_ : r0_;
        double rho = std::sqrt(l.x * l.x + l.z * l.z);
        return {u, float(r > 0 ? std::min(rho / r, 1.0) : 0.0)};
    }

    // The textbook version: the frame in float, the quadratic about the float local origin with
    // b^2 - 4ac in float, candidate hits tested one by one, p = o + t d, the normal from the float
    // gradient (NaN at the apex), and an error bound ignoring the error of t.
    bool intersectNaive(const glint::Ray& ray, float tMin, float tMax, glint::ShapeHit* hit) const {
        Vec3f u(frame_.u), v(frame_.v), w(frame_.w);
        Vec3f ob = ray.o - base_;
        Vec3f o{glint::dot(ob, u), glint::dot(ob, w), glint::dot(ob, v)};
        Vec3f d{glint::dot(ray.d, u), glint::dot(ray.d, w), glint::dot(ray.d, v)};
        float r0 = float(r0_), k = float(slope_), h = float(height_);
        float s0 = r0 + k * o.y, sd = k * d.y;
        float best = tMax;
        int part = kSide - 1;
        float t0, t1;
        if (glint::solveQuadraticNaive(d.x * d.x + d.z * d.z - sd * sd,
                                       2 * (o.x * d.x + o.z * d.z - s0 * sd),
                                       o.x * o.x + o.z * o.z - s0 * s0, &t0, &t1))
            for (float t : {t0, t1}) {
                float y = o.y + t * d.y;
                if (t > tMin && t < best && y >= 0 && y <= h) best = t, part = kSide;
            }
        if (!open_ && d.y != 0)
            for (int f : {kBottom, kTop}) {
                float r = float(f == kTop ? r1_ : r0_);
                if (r == 0) continue;
                float t = ((f == kTop ? h : 0.f) - o.y) / d.y;
                float x = o.x + t * d.x, z = o.z + t * d.z;
                if (t > tMin && t < best && x * x + z * z <= r * r) best = t, part = f;
            }
        if (part < kSide) return false;
        Vec3f l = o + d * best;
        Vec3f n = part == kSide ? glint::normalize(u * l.x + w * (-(r0 + k * l.y) * k) + v * l.z)
                                : (part == kTop ? w : -w);
        hit->t = best;
        hit->p = ray.o + ray.d * best;
        hit->pError = glint::abs(hit->p) * glint::gamma(1);
        hit->ng = hit->ns = n;
        hit->uv = uv(Vec3d(l), part);
        return true;
    }

    Vec3f base_, cap_;
    double r0_, r1_;
    bool open_;
    glint::IntersectMethod method_;
    double height_;
    AxialFrame frame_;
    double slope_;
    double normalScale_ = 1;
    float doubleError_ = 0;
};

constexpr glint::ParamSpec kParams[] = {
    {"base", glint::ParamType::Point, "[0, 0, 0]", "centre of the base disc"},
    {"base_radius", glint::ParamType::Float, "1", "radius at the base (>= 0)"},
    {"cap", glint::ParamType::Point, "[0, 1, 0]", "centre of the cap disc (!= base)"},
    {"cap_radius", glint::ParamType::Float, "0", "radius at the cap (>= 0; not both radii zero)"},
    {"open", glint::ParamType::Bool, "false", "true: no end caps (not a solid)"},
    {"method", glint::ParamType::String, "\"robust\"",
     "\"robust\" or \"naive\" (textbook float quadratic)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Shape, "cone", "finite cone or frustum (POV-Ray's cone)", kParams,
             Cone::create)
