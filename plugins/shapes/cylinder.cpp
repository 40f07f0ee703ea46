// SPDX-License-Identifier: Apache-2.0
/**
 * cylinder — finite circular cylinder between two points (POV-Ray's cylinder).
 *
 * | parameter | type   | default   | meaning                                                |
 * |-----------|--------|-----------|--------------------------------------------------------|
 * | base      | point  | [0, 0, 0] | centre of the base disc                                |
 * | cap       | point  | [0, 1, 0] | centre of the cap disc (!= base)                       |
 * | radius    | float  | 1         | radius (> 0)                                           |
 * | open      | bool   | false     | true: no end caps (a tube, not a solid)                |
 * | method    | string | "robust"  | "robust" or "naive" (textbook float quadratic)         |
 *
 * Closed (the default), the flat end caps make it a solid, so it can be a CSG operand; open, it
 * is a tube whose normal points radially outward on both sides.
 *
 * The ray is taken into an orthonormal frame in double precision, where the axis is +y from 0
 * to |cap - base|. The side is solved there from the ray's perpendicular offset to the axis
 * (the 2-D form of Ray Tracing Gems ch. 7): with o' the point of the ray's projection closest
 * to the axis, the roots are t' +- sqrt((r^2 - |o'|^2) / |d_xz|^2), which neither cancels for
 * distant origins nor loses grazing rays. Hits are reprojected radially onto the side (or onto
 * the cap's plane), so the reported point is exact to double precision and only its rounding to
 * float remains in its error bound. uv: side: u = azimuth about the axis / 2pi, v = height
 * fraction from base to cap; caps: u = azimuth / 2pi, v = distance from the axis / radius.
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
using glint::shapes::kInf;
using glint::shapes::kSide;
using glint::shapes::kTop;

class Cylinder final : public glint::Shape {
  public:
    Cylinder(Vec3f base, Vec3f cap, float radius, bool open, glint::IntersectMethod method)
        : base_(base),
          cap_(cap),
          radius_(radius),
          open_(open),
          method_(method),
          height_(glint::length(Vec3d(cap) - Vec3d(base))),
          frame_((Vec3d(cap) - Vec3d(base)) / height_) {
        // The double-precision work (frame, projection, reprojection, base + frame * local) rounds
        // a few times at 2^-53 of the magnitudes involved; gammaD(32) of them bounds it with room
        // to spare and is still 2^-24 of float resolution.
        double magnitude = std::max(glint::maxComponent(glint::abs(Vec3d(base))),
                                    glint::maxComponent(glint::abs(Vec3d(cap)))) +
                           double(radius) + height_;
        doubleError_ = glint::nextFloatUp(float(glint::gammaD(32) * magnitude));
    }

    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        Vec3f base = finiteVec3(params, "base");
        Vec3f cap = finiteVec3(params, "cap");
        float radius = params.getFloat("radius");
        bool open = params.getBool("open");
        glint::IntersectMethod method = params.getMethod();
        if (!(radius > 0) || !std::isfinite(radius))
            params.error("radius", "must be positive and finite");
        if (base == cap) params.error("cap", "must differ from base (the axis has no length)");
        if (!std::isfinite(glint::length(Vec3d(cap) - Vec3d(base))))
            params.error("cap", "is too far from base");
        return new Cylinder(base, cap, radius, open, method);
    }

    bool isSolid() const override { return !open_; }
    bool inside(const glint::Vec3d& p) const override {
        Vec3d l = frame_.toLocal(Vec3d(p) - Vec3d(base_));
        double r = radius_;
        return l.y > 0 && l.y < height_ && l.x * l.x + l.z * l.z < r * r;
    }

    glint::Bounds3f bounds(uint32_t) const override {
        // The two end discs: along axis i a disc of radius r normal to w reaches
        // r sqrt(1 - w_i^2). Padded by the largest error bound of a hit.
        glint::Bounds3f b;
        double m = 0;
        Vec3d lo, hi;
        for (int i = 0; i < 3; ++i) {
            double wi = frame_.w[i];
            double e = double(radius_) * std::sqrt(std::max(0.0, (1 - wi) * (1 + wi)));
            lo[i] = double(std::min(base_[i], cap_[i])) - e;
            hi[i] = double(std::max(base_[i], cap_[i])) + e;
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
        Vec3d o = frame_.toLocal(Vec3d(ray.o) - Vec3d(base_)), d = frame_.toLocal(Vec3d(ray.d));
        Crossing cs[2];
        int n = crossings(o, d, cs);
        for (int k = 0; k < n; ++k) {
            if (!glint::inOpenRange(cs[k].t, tMin, tMax)) continue;
            resolve(o, d, cs[k], hit);
            return true;
        }
        return false;
    }

    bool occluded(uint32_t, const glint::Ray& ray, float tMin, float tMax) const override {
        if (method_ == glint::IntersectMethod::Naive) {
            glint::ShapeHit hit;
            return intersectNaive(ray, tMin, tMax, &hit);
        }
        Vec3d o = frame_.toLocal(Vec3d(ray.o) - Vec3d(base_)), d = frame_.toLocal(Vec3d(ray.d));
        Crossing cs[2];
        int n = crossings(o, d, cs);
        for (int k = 0; k < n; ++k)
            if (glint::inOpenRange(cs[k].t, tMin, tMax)) return true;
        return false;
    }

  private:
    // Crossings of the local ray o + t d in increasing t; returns how many (at most 2).
    int crossings(const Vec3d& o, const Vec3d& d, Crossing out[2]) const {
        // The side: the open interval (l0, l1) where the ray is within the radius.
        double r = radius_;
        double a = d.x * d.x + d.z * d.z;
        double l0 = kInf, l1 = -kInf;
        if (a == 0) {
            // Parallel to the axis: inside the radius everywhere or nowhere, no side crossing.
            if (o.x * o.x + o.z * o.z < r * r) l0 = -kInf, l1 = kInf;
        } else {
            // The perpendicular offset: the projected ray's closest point to the axis.
            double tc = -(o.x * d.x + o.z * d.z) / a;
            double px = o.x + tc * d.x, pz = o.z + tc * d.z;
            double rho = std::sqrt(px * px + pz * pz);
            double disc = (r - rho) * (r + rho);
            if (disc > 0) {
                double half = std::sqrt(disc / a);
                l0 = tc - half;
                l1 = tc + half;
            }
        }
        if (!(l0 < l1)) return 0;
        // The slab 0 <= y <= h, [s0, s1], and the caps it enters and leaves by.
        double s0, s1;
        int f0, f1;
        if (!glint::shapes::slabInterval(o, d, height_, &s0, &s1, &f0, &f1)) return 0;
        int n = 0;
        if (open_) {
            for (double t : {l0, l1})
                if (t >= s0 && t <= s1) out[n++] = {t, kSide, t == l0};
            return n;
        }
        // The solid is convex: one interval, the side's and the slab's intersection.
        double start = l0, end = l1;
        int ps = kSide, pe = kSide;
        if (s0 >= start) start = s0, ps = f0;
        if (s1 <= end) end = s1, pe = f1;
        // An interval whose ends round to the same float t would show a caller stepping tMin
        // from hit to hit the entry and never the exit.
        if (!(start < end) || float(start) == float(end)) return 0;
        out[n++] = {start, ps, true};
        out[n++] = {end, pe, false};
        return n;
    }

    void resolve(const Vec3d& o, const Vec3d& d, const Crossing& c, glint::ShapeHit* hit) const {
        double r = radius_;
        Vec3d l = o + d * c.t;
        Vec3d n;
        double rho = std::sqrt(l.x * l.x + l.z * l.z);
        if (c.part == kSide) {
            // Radially onto the side, and within the slab it was clipped to.
            l.y = std::clamp(l.y, 0.0, height_);
            if (rho > 0) {
                l.x *= r / rho;
                l.z *= r / rho;
                n = {l.x / r, 0, l.z / r};
            } else {
                n = {1, 0, 0};  // unreachable for r > 0; keeps the normal finite regardless
            }
        } else {
            l.y = c.part == kTop ? height_ : 0;
            if (rho > r) {  // rounding at the rim
                l.x *= r / rho;
                l.z *= r / rho;
            }
            n = {0, c.part == kTop ? 1.0 : -1.0, 0};
        }
        if (!open_) {
            // CSG reads entering / leaving from the sign of d . ng; for a grazing ray the rounded
            // normal may disagree with the exact interval classification. Mirroring its
            // component along the ray fixes the sign and changes it only by that tiny component.
            double dn = glint::dot(d, n);
            if ((c.entering && dn > 0) || (!c.entering && dn < 0)) {
                Vec3d dh = glint::normalize(d);
                n = n - dh * (2 * glint::dot(dh, n));
            }
        }
        Vec3f p(Vec3d(base_) + frame_.toWorld(l));
        hit->t = float(c.t);
        hit->p = p;
        // Reprojected in double: the point is on the cylinder to within doubleError_, and its
        // rounding to float adds half an ulp per axis (gamma(1)); gamma(4) leaves room for the
        // sum base + frame * local.
        float add = doubleError_;
        Vec3f e = glint::abs(p) * glint::gamma(4);
        hit->pError = {glint::nextFloatUp(e.x + add), glint::nextFloatUp(e.y + add),
                       glint::nextFloatUp(e.z + add)};
        Vec3f nw = glint::normalize(Vec3f(frame_.toWorld(n)));
        hit->ng = hit->ns = nw;
        hit->uv = uv(l, c.part);
        if (c.part == kSide) hit->curvatureRadius = radius_;
    }

    glint::Vec2f uv(const Vec3d& l, int part) const {
        double phi = std::atan2(l.z, l.x);
        if (phi < 0) phi += 2 * glint::kPiD;
        float u = float(std::min(phi / (2 * glint::kPiD), double(glint::nextFloatDown(1.f))));
        if (part == kSide) return {u, float(l.y / height_)};
        return {u, float(std::min(std::sqrt(l.x * l.x + l.z * l.z) / double(radius_), 1.0))};
    }

    // The textbook version: the frame in float, b^2 - 4ac in float, candidate hits tested one
    // by one, p = o + t d, and an error bound ignoring the error of t.
    bool intersectNaive(const glint::Ray& ray, float tMin, float tMax, glint::ShapeHit* hit) const {
        Vec3f u(frame_.u), v(frame_.v), w(frame_.w);
        Vec3f ob = ray.o - base_;
        Vec3f o{glint::dot(ob, u), glint::dot(ob, w), glint::dot(ob, v)};
        Vec3f d{glint::dot(ray.d, u), glint::dot(ray.d, w), glint::dot(ray.d, v)};
        float r = radius_, h = float(height_);
        float best = tMax;
        int part = kSide - 1;
        float t0, t1;
        if (glint::solveQuadraticNaive(d.x * d.x + d.z * d.z, 2 * (o.x * d.x + o.z * d.z),
                                       o.x * o.x + o.z * o.z - r * r, &t0, &t1))
            for (float t : {t0, t1}) {
                float y = o.y + t * d.y;
                if (t > tMin && t < best && y >= 0 && y <= h) best = t, part = kSide;
            }
        if (!open_ && d.y != 0)
            for (int f : {kBottom, kTop}) {
                float t = ((f == kTop ? h : 0.f) - o.y) / d.y;
                float x = o.x + t * d.x, z = o.z + t * d.z;
                if (t > tMin && t < best && x * x + z * z <= r * r) best = t, part = f;
            }
        if (part < kSide) return false;
        Vec3f l = o + d * best;
        Vec3f n = part == kSide ? glint::normalize(u * l.x + v * l.z) : (part == kTop ? w : -w);
        hit->t = best;
        hit->p = ray.o + ray.d * best;
        hit->pError = glint::abs(hit->p) * glint::gamma(1);
        hit->ng = hit->ns = n;
        hit->uv = uv(Vec3d(l), part);
        return true;
    }

    Vec3f base_, cap_;
    float radius_;
    bool open_;
    glint::IntersectMethod method_;
    double height_;
    AxialFrame frame_;
    float doubleError_ = 0;
};

constexpr glint::ParamSpec kParams[] = {
    {"base", glint::ParamType::Point, "[0, 0, 0]", "centre of the base disc"},
    {"cap", glint::ParamType::Point, "[0, 1, 0]", "centre of the cap disc (!= base)"},
    {"radius", glint::ParamType::Float, "1", "radius (> 0)"},
    {"open", glint::ParamType::Bool, "false", "true: no end caps (a tube, not a solid)"},
    {"method", glint::ParamType::String, "\"robust\"",
     "\"robust\" or \"naive\" (textbook float quadratic)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Shape, "cylinder", "finite circular cylinder (POV-Ray's cylinder)",
             kParams, Cylinder::create)
