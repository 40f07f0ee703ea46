// SPDX-License-Identifier: Apache-2.0
/**
 * sphere — analytic sphere, intersected exactly as Embree user geometry.
 *
 * | parameter | type  | default   | meaning                   |
 * |-----------|-------|-----------|---------------------------|
 * | center    | vec3  | [0, 0, 0] | centre in object space    |
 * | radius    | float | 1         | radius (> 0)              |
 *
 * Both roots are returned, so rays starting inside (refraction, rays from inside glass) hit the
 * far side. uv: u = azimuth about +y / 2pi, v = polar angle from +y / pi.
 */
#include <glint/glint.h>

#include <cmath>

namespace {

using glint::Vec3d;
using glint::Vec3f;

class Sphere final : public glint::Shape {
  public:
    Sphere(Vec3f center, float radius) : center_(center), radius_(radius) {}

    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        Vec3f center = params.getVec3("center");
        float radius = params.getFloat("radius");
        if (!(radius > 0)) params.error("radius", "must be positive");
        return new Sphere(center, radius);
    }

    glint::Bounds3f bounds(uint32_t) const override {
        // Pad by the hit points' error bound so that the box contains every hit's error box.
        float pad = glint::gamma(5) * (glint::maxComponent(glint::abs(center_)) + radius_);
        Vec3f r{radius_ + pad, radius_ + pad, radius_ + pad};
        glint::Bounds3f b;
        b.extend(center_ - r);
        b.extend(center_ + r);
        return b;
    }

    bool intersect(uint32_t, const glint::Ray& ray, float tMin, float tMax,
                   glint::ShapeHit* hit) const override {
        double t;
        if (!solve(ray, tMin, tMax, &t)) return false;
        Vec3d o = Vec3d(ray.o) - Vec3d(center_), d(ray.d);
        // Reproject onto the surface: the point is then exact to double precision whatever the
        // error in t, and only its rounding to float remains (pbrt-v4's sphere, section 6.8.5).
        Vec3d local = o + d * t;
        local = local * (double(radius_) / glint::length(local));
        Vec3d world = local + Vec3d(center_);
        hit->t = float(t);
        hit->p = Vec3f(world);
        hit->pError = glint::abs(hit->p) * glint::gamma(5);
        Vec3f n(local / double(radius_));
        hit->ng = n;
        hit->ns = n;
        double phi = std::atan2(local.z, local.x);
        if (phi < 0) phi += 2 * 3.14159265358979323846;
        double cosTheta = std::clamp(local.y / double(radius_), -1.0, 1.0);
        hit->uv = {float(phi / (2 * 3.14159265358979323846)),
                   float(std::acos(cosTheta) / 3.14159265358979323846)};
        return true;
    }

    bool occluded(uint32_t, const glint::Ray& ray, float tMin, float tMax) const override {
        double t;
        return solve(ray, tMin, tMax, &t);
    }

  private:
    // Ray Tracing Gems ch. 7 (Haines et al.): the discriminant is formed from the ray's
    // perpendicular offset to the centre, which does not cancel catastrophically for distant or
    // grazing rays, and the second root comes from c/q rather than the subtractive formula.
    bool solve(const glint::Ray& ray, float tMin, float tMax, double* tOut) const {
        Vec3d f = Vec3d(ray.o) - Vec3d(center_);
        Vec3d d(ray.d);
        double a = glint::dot(d, d);
        double b = glint::dot(f, d);  // half of the textbook b
        double r = radius_;
        Vec3d perp = f - d * (b / a);
        double disc = a * (r * r - glint::dot(perp, perp));  // = b^2 - a c
        if (disc < 0) return false;
        double c = glint::dot(f, f) - r * r;
        double q = -(b + std::copysign(std::sqrt(disc), b));
        double t0 = q != 0 ? c / q : 0, t1 = q / a;
        if (t0 > t1) std::swap(t0, t1);
        // Compare the t that will be reported, rounded to float, so that (tMin, tMax) holds for
        // the caller exactly (a caller stepping tMin from hit to hit must see progress).
        for (double t : {t0, t1}) {
            float tf = float(t);
            if (tf > tMin && tf < tMax) {
                *tOut = t;
                return true;
            }
        }
        return false;
    }

    Vec3f center_;
    float radius_;
};

constexpr glint::ParamSpec kParams[] = {
    {"center", glint::ParamType::Vec3, "[0, 0, 0]", "centre in object space"},
    {"radius", glint::ParamType::Float, "1", "radius (> 0)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Shape, "sphere", "analytic sphere (exact user geometry)", kParams,
             Sphere::create)
