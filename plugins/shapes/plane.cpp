// SPDX-License-Identifier: Apache-2.0
/**
 * plane — infinite plane dot(normal, p) = offset, a solid half-space (POV-Ray's plane).
 *
 * | parameter | type   | default   | meaning                                                |
 * |-----------|--------|-----------|--------------------------------------------------------|
 * | normal    | vec3   | [0, 1, 0] | normal (non-zero; normalised), out of the solid        |
 * | offset    | float  | 0         | signed distance from the origin along the unit normal  |
 * | method    | string | "robust"  | "robust" or "naive" (textbook float intersection)      |
 *
 * The solid is the half-space dot(n, p) < offset below the plane (n the unit normal), as in
 * POV-Ray, so a plane is a CSG operand: inside() decides the side in double precision and the
 * geometric normal is always +n, out of the half-space. A ray crosses the boundary at most once;
 * rays parallel to the plane miss (they are either wholly inside or wholly outside).
 *
 * The plane is unbounded: bounded() is false. A box reaching to infinity would be the root of
 * every BVH subtree it shared and would wreck the surface-area heuristic (its area is infinite,
 * so every split looks equally bad) and make every ray traverse it anyway; the Embree layer
 * therefore keeps unbounded shapes out of the BVH and tests them on every ray, as POV-Ray keeps
 * its infinite objects out of its bounding hierarchy.
 *
 * uv: the hit point's coordinates along an orthonormal frame (s, t) of the plane
 * (coordinateSystem around n), reduced to their fractional parts, so that a texture tiles every
 * unit of object space.
 *
 * "robust": t = (offset - dot(n, o)) / dot(n, d) in double, then the hit point is projected back
 * onto the plane in double, so that whatever the error in t (grazing rays far away) the point
 * reported lies on the plane to within its float rounding. "naive": the same formula in float and
 * p = o + t d, whose error grows with |t d| and is not in the bound it reports.
 */
#include <glint/glint.h>

#include <cmath>
#include <limits>

namespace {

using glint::Vec3d;
using glint::Vec3f;

constexpr double kInf = std::numeric_limits<double>::infinity();

// The fractional part in [0, 1): rounding x - floor(x) to float can give 1 for x just below an
// integer, which is the same texture point as 0.
float fraction(double x) {
    float f = float(x - std::floor(x));
    return f < 1.f ? f : 0.f;
}

class Plane final : public glint::Shape {
  public:
    Plane(const Vec3d& n, double offset, glint::IntersectMethod method)
        : n_(n), nf_(n), offset_(offset), method_(method) {
        glint::coordinateSystem(nf_, &s_, &t_);
    }

    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        Vec3f normal = params.getVec3("normal");
        float offset = params.getFloat("offset");
        glint::IntersectMethod method = params.getMethod();
        Vec3d n(normal);
        double len = glint::length(n);
        // The components are finite floats, so in double their squares neither overflow nor
        // underflow to zero: len is zero only for the zero vector.
        if (!(len > 0)) params.error("normal", "must be non-zero");
        return new Plane(n / len, offset, method);
    }

    bool bounded() const override { return false; }
    glint::Bounds3f bounds(uint32_t) const override {
        // Never called for an unbounded shape; the honest answer all the same.
        constexpr float inf = std::numeric_limits<float>::infinity();
        glint::Bounds3f b;
        b.lower = {-inf, -inf, -inf};
        b.upper = {inf, inf, inf};
        return b;
    }

    bool isSolid() const override { return true; }
    bool inside(const glint::Vec3d& p) const override { return glint::dot(n_, Vec3d(p)) < offset_; }
    bool halfSpace(Vec3d* normal, double* offset) const override {
        *normal = n_;
        *offset = offset_;
        return true;
    }

    bool intersect(uint32_t, const glint::Ray& ray, float tMin, float tMax,
                   glint::ShapeHit* hit) const override {
        if (method_ == glint::IntersectMethod::Naive) return intersectNaive(ray, tMin, tMax, hit);
        double t;
        if (!solve(ray, tMin, tMax, &t)) return false;
        Vec3d q = Vec3d(ray.o) + Vec3d(ray.d) * t;
        // Project onto the plane: t carries the error of the division (and, for rays at grazing
        // incidence, a large factor 1 / dot(n, d) on it), the projected point does not.
        double s = glint::dot(n_, q) - offset_;
        Vec3d p = q - n_ * s;
        hit->t = float(t);
        hit->p = Vec3f(p);
        hit->pError =
            glint::planarHitError(n_, offset_, Vec3d(ray.o), Vec3d(ray.d), t, q, s, hit->p);
        hit->ng = hit->ns = nf_;
        hit->uv = {fraction(glint::dot(Vec3d(s_), p)), fraction(glint::dot(Vec3d(t_), p))};
        return true;
    }

    bool occluded(uint32_t, const glint::Ray& ray, float tMin, float tMax) const override {
        if (method_ == glint::IntersectMethod::Naive) {
            glint::ShapeHit hit;
            return intersectNaive(ray, tMin, tMax, &hit);
        }
        double t;
        return solve(ray, tMin, tMax, &t);
    }

  private:
    bool solve(const glint::Ray& ray, float tMin, float tMax, double* t) const {
        double denom = glint::dot(n_, Vec3d(ray.d));
        // Parallel rays (an exact zero in double: the products of floats are exact there, so
        // only a direction truly in the plane gives it) never cross the boundary.
        if (denom == 0) return false;
        *t = (offset_ - glint::dot(n_, Vec3d(ray.o))) / denom;
        return std::abs(*t) < kInf && glint::inOpenRange(*t, tMin, tMax);
    }

    // The textbook version in float: t from the same formula, p = o + t d, and an error bound
    // that ignores the error of t.
    bool intersectNaive(const glint::Ray& ray, float tMin, float tMax, glint::ShapeHit* hit) const {
        float denom = glint::dot(nf_, ray.d);
        if (denom == 0) return false;
        float t = (float(offset_) - glint::dot(nf_, ray.o)) / denom;
        if (!(t > tMin && t < tMax)) return false;
        hit->t = t;
        hit->p = ray.o + ray.d * t;
        hit->pError = glint::abs(hit->p) * glint::gamma(1);
        hit->ng = hit->ns = nf_;
        hit->uv = {fraction(glint::dot(s_, hit->p)), fraction(glint::dot(t_, hit->p))};
        return true;
    }

    Vec3d n_;
    Vec3f nf_, s_, t_;
    double offset_;
    glint::IntersectMethod method_;
};

constexpr glint::ParamSpec kParams[] = {
    {"normal", glint::ParamType::Vec3, "[0, 1, 0]",
     "normal (non-zero; normalised), out of the solid"},
    {"offset", glint::ParamType::Float, "0",
     "signed distance from the origin along the unit normal"},
    {"method", glint::ParamType::String, "\"robust\"",
     "\"robust\" or \"naive\" (textbook float intersection)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Shape, "plane", "infinite plane, a solid half-space (unbounded)", kParams,
             Plane::create)
