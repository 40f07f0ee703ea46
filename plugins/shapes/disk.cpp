// SPDX-License-Identifier: Apache-2.0
/**
 * disk — flat disk or annulus: the points of a plane between two radii of a centre.
 *
 * | parameter    | type   | default   | meaning                                            |
 * |--------------|--------|-----------|----------------------------------------------------|
 * | center       | point  | [0, 0, 0] | centre in object space                             |
 * | normal       | vec3   | [0, 1, 0] | normal of the disk's plane (non-zero; normalised)  |
 * | radius       | float  | 1         | outer radius (> 0)                                 |
 * | inner_radius | float  | 0         | radius of the hole (0 <= inner_radius < radius)    |
 * | method       | string | "robust"  | "robust" or "naive" (textbook float intersection)  |
 *
 * With an emissive material it is an area light, sampled uniformly by area (one-sided emission
 * leaves along +normal).
 *
 * A surface, not a solid (it encloses nothing, so it cannot be a CSG operand). The geometric
 * normal is +normal whichever side a ray comes from. A hit is a point of the plane whose distance
 * r from the centre satisfies inner_radius <= r <= radius.
 *
 * uv: u = the angle about the normal / 2pi, measured in the frame coordinateSystem builds around
 * the normal; v = (r - inner_radius) / (radius - inner_radius), 0 on the inner rim and 1 on the
 * outer one.
 *
 * "robust": the plane is crossed at t = dot(n, c - o) / dot(n, d) in double, the hit point is
 * projected back onto the plane (so its distance from the plane does not grow with t's error for
 * grazing or distant rays), and the radial test is made in double on the projected point.
 * "naive": the same in float with p = o + t d and a bound that ignores the error of t. Rays in
 * the plane of the disk miss.
 */
#include <glint/glint.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace {

using glint::Vec3d;
using glint::Vec3f;

class Disk final : public glint::Shape {
  public:
    Disk(Vec3f center, const Vec3d& n, float radius, float inner, glint::IntersectMethod method)
        : c_(center), cf_(center), n_(n), nf_(n), radius_(radius), inner_(inner), method_(method) {
        glint::coordinateSystem(nf_, &s_, &t_);
    }

    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        Vec3f center = params.getVec3("center");
        Vec3f normal = params.getVec3("normal");
        float radius = params.getFloat("radius");
        float inner = params.getFloat("inner_radius");
        glint::IntersectMethod method = params.getMethod();
        Vec3d n(normal);
        double len = glint::length(n);
        // Finite float components: in double their squares neither overflow nor vanish.
        if (!(len > 0)) params.error("normal", "must be non-zero");
        if (!(radius > 0)) params.error("radius", "must be positive");
        if (!(inner >= 0)) params.error("inner_radius", "must not be negative");
        if (!(inner < radius)) params.error("inner_radius", "must be less than radius");
        return new Disk(center, n / len, radius, inner, method);
    }

    glint::Bounds3f bounds(uint32_t) const override {
        // The disk spans radius sqrt(1 - n_i^2) about the centre along axis i (the length of
        // the projection of the axis onto the plane). Padding: a hit point's error bound is
        // gamma(1) of its magnitude (<= |c_i| + extent) plus the double residual of the
        // projection. gamma(4) of the magnitude covers the former twice over (the point may lie
        // on the box's face and its error box reach beyond), the double rounding of the extent
        // and rounding the box itself. The residual is gamma(13) of about
        // sum |c_i| + 2 radius + |s| (see intersect), with |s| (the distance the projection
        // moved the point) itself double rounding noise of the ray: gamma(2) of
        // radius + max |c_i| holds it for any ray within 2^50 times that of the disk, and keeps
        // the box of an axis-aligned disk from being flat.
        glint::Bounds3f b;
        double scale = double(radius_) + glint::maxComponent(glint::abs(c_));
        for (int i = 0; i < 3; ++i) {
            double extent = double(radius_) * std::sqrt(std::max(0.0, 1 - n_[i] * n_[i]));
            double pad = double(glint::gamma(4)) * (std::abs(c_[i]) + extent) +
                         double(glint::gamma(2)) * scale;
            b.lower[i] = glint::nextFloatDown(float(c_[i] - extent - pad));
            b.upper[i] = glint::nextFloatUp(float(c_[i] + extent + pad));
        }
        return b;
    }

    bool intersect(uint32_t, const glint::Ray& ray, float tMin, float tMax,
                   glint::ShapeHit* hit) const override {
        if (method_ == glint::IntersectMethod::Naive) return intersectNaive(ray, tMin, tMax, hit);
        double t;
        Vec3d local;
        double s;
        if (!solve(ray, tMin, tMax, &t, &local, &s)) return false;
        Vec3d p = local + c_;
        // Relative to the centre (f = o - c, local = q - n s): the projection's bound as for any
        // planar hit, plus the rounding of f and of adding c back (gamma(1) of |f_i| and of
        // |n . p| across the plane).
        Vec3d q = local + n_ * s;
        Vec3d f = Vec3d(ray.o) - c_;
        Vec3d extra = glint::abs(f) * glint::gammaD(1);
        double added = glint::gammaD(1) * glint::dot(glint::abs(n_), glint::abs(p));
        extra = extra + Vec3d{added, added, added};
        hit->t = float(t);
        hit->p = Vec3f(p);
        hit->pError = glint::planarHitError(n_, 0, f, Vec3d(ray.d), t, q, s, hit->p, extra);
        hit->ng = hit->ns = nf_;
        hit->uv = uv(glint::dot(Vec3d(s_), local), glint::dot(Vec3d(t_), local));
        return true;
    }

    // Area-light sampling: a point uniform on the disk (or annulus) by area, its density
    // converted to solid angle at ref.
    bool sampleFrom(const Vec3f& ref, glint::Vec2f u, glint::ShapeSample* s) const override {
        double r2 = double(inner_) * inner_ +
                    double(u.x) * (double(radius_) * radius_ - double(inner_) * inner_);
        double r = std::sqrt(r2), phi = 2 * glint::kPiD * double(u.y);
        Vec3d local = Vec3d(s_) * (r * std::cos(phi)) + Vec3d(t_) * (r * std::sin(phi));
        Vec3d p = local + c_;
        s->p = Vec3f(p);
        // A few double roundings of |local| + |c|, then one float rounding.
        Vec3f e = glint::abs(s->p) * glint::gamma(1) +
                  Vec3f((glint::abs(local) + glint::abs(c_)) * glint::gammaD(8));
        s->pError = {glint::nextFloatUp(e.x), glint::nextFloatUp(e.y), glint::nextFloatUp(e.z)};
        s->n = nf_;
        s->pdf = pdfFrom(ref, s->p, nf_);
        return s->pdf > 0;
    }
    float pdfFrom(const Vec3f& ref, const Vec3f& onSurface, const Vec3f&) const override {
        Vec3d wi = Vec3d(onSurface) - Vec3d(ref);
        double dist2 = glint::dot(wi, wi);
        double cos = std::abs(glint::dot(n_, wi)) / std::sqrt(dist2);
        if (!(dist2 > 0) || !(cos > 0)) return 0;
        float pdf = float(dist2 / (cos * double(area())));
        return std::isfinite(pdf) ? pdf : 0;
    }
    float area() const override {
        return float(glint::kPiD * (double(radius_) * radius_ - double(inner_) * inner_));
    }

    bool occluded(uint32_t, const glint::Ray& ray, float tMin, float tMax) const override {
        if (method_ == glint::IntersectMethod::Naive) {
            glint::ShapeHit hit;
            return intersectNaive(ray, tMin, tMax, &hit);
        }
        double t, s;
        Vec3d local;
        return solve(ray, tMin, tMax, &t, &local, &s);
    }

  private:
    // The plane crossing in double, then the point projected onto the plane (relative to the
    // centre, so that a disk far from the origin keeps the precision of its own size) and the
    // radial test on it. Returns the projected point relative to the centre and the distance s
    // removed by the projection.
    bool solve(const glint::Ray& ray, float tMin, float tMax, double* t, Vec3d* local,
               double* s) const {
        Vec3d d(ray.d);
        double denom = glint::dot(n_, d);
        // Exact zero only for a direction truly in the plane: rays in the plane miss.
        if (denom == 0) return false;
        Vec3d f = Vec3d(ray.o) - c_;
        *t = -glint::dot(n_, f) / denom;
        if (!(std::abs(*t) < std::numeric_limits<double>::infinity()) ||
            !glint::inOpenRange(*t, tMin, tMax))
            return false;
        Vec3d q = f + d * *t;
        *s = glint::dot(n_, q);
        *local = q - n_ * *s;
        double r2 = glint::dot(*local, *local);
        double ro = radius_, ri = inner_;
        return r2 <= ro * ro && r2 >= ri * ri;
    }

    glint::Vec2f uv(double x, double y) const {
        double phi = std::atan2(y, x);
        if (phi < 0) phi += 2 * glint::kPiD;
        double r = std::sqrt(x * x + y * y);
        double v = (r - double(inner_)) / (double(radius_) - double(inner_));
        return {std::min(float(phi / (2 * glint::kPiD)), 1.f), float(std::clamp(v, 0.0, 1.0))};
    }

    // The textbook version in float: t, p = o + t d and the radial test all in single precision,
    // and an error bound that ignores the error of t.
    bool intersectNaive(const glint::Ray& ray, float tMin, float tMax, glint::ShapeHit* hit) const {
        float denom = glint::dot(nf_, ray.d);
        if (denom == 0) return false;
        float t = glint::dot(nf_, cf_ - ray.o) / denom;
        if (!(t > tMin && t < tMax)) return false;
        Vec3f p = ray.o + ray.d * t;
        Vec3f local = p - cf_;
        float r2 = glint::dot(local, local);
        if (!(r2 <= radius_ * radius_ && r2 >= inner_ * inner_)) return false;
        hit->t = t;
        hit->p = p;
        hit->pError = glint::abs(p) * glint::gamma(1);
        hit->ng = hit->ns = nf_;
        hit->uv = uv(glint::dot(s_, local), glint::dot(t_, local));
        return true;
    }

    Vec3d c_;
    Vec3f cf_;
    Vec3d n_;
    Vec3f nf_, s_, t_;
    float radius_, inner_;
    glint::IntersectMethod method_;
};

constexpr glint::ParamSpec kParams[] = {
    {"center", glint::ParamType::Point, "[0, 0, 0]", "centre in object space"},
    {"normal", glint::ParamType::Vec3, "[0, 1, 0]",
     "normal of the disk's plane (non-zero; normalised)"},
    {"radius", glint::ParamType::Float, "1", "outer radius (> 0)"},
    {"inner_radius", glint::ParamType::Float, "0",
     "radius of the hole (0 <= inner_radius < radius)"},
    {"method", glint::ParamType::String, "\"robust\"",
     "\"robust\" or \"naive\" (textbook float intersection)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Shape, "disk", "flat disk or annulus (analytic)", kParams, Disk::create)
