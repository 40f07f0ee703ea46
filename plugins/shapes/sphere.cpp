// SPDX-License-Identifier: Apache-2.0
/**
 * sphere — analytic sphere, intersected exactly as Embree user geometry.
 *
 * | parameter | type  | default   | meaning                   |
 * |-----------|-------|-----------|---------------------------|
 * | center    | point | [0, 0, 0] | centre in object space    |
 * | radius    | float | 1         | radius (> 0)              |
 * | method    | string | "robust" | "robust", "naive" (textbook float quadratic) or "embree"
 * (Embree's native sphere points) |
 *
 * With an emissive material it is an area light sampled exactly, by the cone of directions it
 * subtends (uniformly over its surface from inside).
 *
 * A closed solid, so it can be a CSG operand. With "embree" Embree intersects the sphere itself
 * (RTC_GEOMETRY_TYPE_SPHERE_POINT) and Glint only resolves the hit; it is there to be measured
 * against. Both roots are returned, so rays starting inside (refraction, rays from inside glass)
 * hit the far side. uv: u = azimuth about +y / 2pi, v = 1 - polar angle from +y / pi (v = 1 at
 * the top: Glint's texture coordinates grow upwards, as OBJ's).
 */
#include <glint/glint.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace {

using glint::Vec3d;
using glint::Vec3f;

class Sphere final : public glint::Shape {
  public:
    /// `embreeNative`: Embree intersects the sphere itself (nativeGeometry()), and the analytic
    /// intersector below is never called.
    Sphere(Vec3f center, float radius, glint::IntersectMethod method, bool embreeNative)
        : center_(center), radius_(radius), method_(method), embreeNative_(embreeNative) {}

    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        Vec3f center = params.getVec3("center");
        float radius = params.getFloat("radius");
        if (!(radius > 0)) params.error("radius", "must be positive");
        // Besides the two intersectors every analytic shape has, "embree" hands the sphere to
        // Embree's native sphere points.
        std::string m = params.getString("method");
        bool embreeNative = m == "embree";
        if (m != "robust" && m != "naive" && !embreeNative)
            params.error("method",
                         "must be \"robust\", \"naive\" or \"embree\", not \"" + m + "\"");
        glint::IntersectMethod method =
            m == "naive" ? glint::IntersectMethod::Naive : glint::IntersectMethod::Robust;
        return new Sphere(center, radius, method, embreeNative);
    }

    bool isSolid() const override { return true; }
    bool inside(const glint::Vec3d& p) const override {
        Vec3d f = Vec3d(p) - Vec3d(center_);
        return glint::dot(f, f) < double(radius_) * double(radius_);
    }
    glint::NativeGeometry nativeGeometry() const override {
        if (!embreeNative_) return {};
        return glint::NativeGeometry::spherePoint(center_, radius_);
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
        if (method_ == glint::IntersectMethod::Naive) return intersectNaive(ray, tMin, tMax, hit);
        if (!solve(ray, tMin, tMax, &t)) return false;
        Vec3d o = Vec3d(ray.o) - Vec3d(center_), d(ray.d);
        // Reproject onto the surface: the point is then exact to double precision whatever the
        // error in t, and only its rounding to float remains (pbrt-v4's sphere, section 6.8.5).
        Vec3d local = o + d * t;
        local = local * (double(radius_) / glint::length(local));
        Vec3d world = local + Vec3d(center_);
        hit->t = float(t);
        hit->p = Vec3f(world);
        hit->pError = errorBound(local, hit->p);
        hit->curvatureRadius = radius_;
        Vec3f n(local / double(radius_));
        hit->ng = n;
        hit->ns = n;
        setUv(local, double(radius_), hit);
        return true;
    }

    // Area-light sampling (pbrt-v4's Sphere::Sample, in double): from outside, a direction
    // uniform in the cone the sphere subtends, whose density 1 / (2 pi (1 - cos theta_max)) is
    // exact; from inside, a point uniform on the whole surface.
    bool sampleFrom(const Vec3f& ref, glint::Vec2f u, glint::ShapeSample* s) const override {
        const Vec3d c(center_), toCentre = c - Vec3d(ref);
        const double r = radius_, d2 = glint::dot(toCentre, toCentre);
        Vec3d n;
        double pdf;
        if (d2 <= r * r) {
            double z = 1 - 2 * double(u.x), sinTheta = std::sqrt(std::max(0.0, 1 - z * z));
            double phi = 2 * glint::kPiD * double(u.y);
            n = {sinTheta * std::cos(phi), sinTheta * std::sin(phi), z};
            pdf = areaPdf(Vec3d(ref), c + n * r, n);
            if (!(pdf > 0)) return false;
        } else {
            double sin2Max = r * r / d2, sinMax = std::sqrt(sin2Max);
            double oneMinusCosMax = oneMinusCosThetaMax(sin2Max);
            double oneMinusCos = double(u.x) * oneMinusCosMax, cosTheta = 1 - oneMinusCos;
            double sin2Theta = oneMinusCos * (2 - oneMinusCos);
            // The angle at the centre between the point and the direction back to ref.
            double cosAlpha =
                sin2Theta / sinMax + cosTheta * std::sqrt(std::max(0.0, 1 - sin2Theta / sin2Max));
            double sinAlpha = std::sqrt(std::max(0.0, 1 - cosAlpha * cosAlpha));
            double phi = 2 * glint::kPiD * double(u.y);
            Vec3d z = toCentre / std::sqrt(d2), x, y;
            basis(z, &x, &y);
            n = -(x * (sinAlpha * std::cos(phi)) + y * (sinAlpha * std::sin(phi)) + z * cosAlpha);
            pdf = 1 / (2 * glint::kPiD * oneMinusCosMax);
        }
        Vec3d local = n * r;
        s->p = Vec3f(local + c);
        s->pError = errorBound(local, s->p);
        s->n = Vec3f(n);
        s->pdf = float(pdf);
        return std::isfinite(s->pdf) && s->pdf > 0;
    }
    float pdfFrom(const Vec3f& ref, const Vec3f& onSurface, const Vec3f& n) const override {
        const Vec3d toCentre = Vec3d(center_) - Vec3d(ref);
        const double r = radius_, d2 = glint::dot(toCentre, toCentre);
        if (d2 <= r * r) return float(areaPdf(Vec3d(ref), Vec3d(onSurface), Vec3d(n)));
        return float(1 / (2 * glint::kPiD * oneMinusCosThetaMax(r * r / d2)));
    }
    float area() const override { return float(4 * glint::kPiD) * radius_ * radius_; }

    bool occluded(uint32_t, const glint::Ray& ray, float tMin, float tMax) const override {
        if (method_ == glint::IntersectMethod::Naive) {
            glint::ShapeHit hit;
            return intersectNaive(ray, tMin, tMax, &hit);
        }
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

    // The reprojected point is exact to a few double roundings of the magnitudes that formed
    // it, |local| + |centre| (which is far more than |p| where a huge sphere's surface passes the
    // origin: p = local + centre cancels); then it is rounded once to float.
    Vec3f errorBound(const Vec3d& local, const Vec3f& p) const {
        Vec3d doubleError = (glint::abs(local) + glint::abs(Vec3d(center_))) * glint::gammaD(8);
        Vec3f e = glint::abs(p) * glint::gamma(1) + Vec3f(doubleError);
        return {glint::nextFloatUp(e.x), glint::nextFloatUp(e.y), glint::nextFloatUp(e.z)};
    }

    // 1 - cos theta_max of the cone the sphere subtends, from sin^2 / (1 + cos), which does not
    // cancel for a distant sphere.
    static double oneMinusCosThetaMax(double sin2Max) {
        return sin2Max / (1 + std::sqrt(std::max(0.0, 1 - sin2Max)));
    }
    // From inside: the density per solid angle at ref of a point p (normal n) uniform on the
    // surface by area; 0 where the direction is degenerate.
    double areaPdf(const Vec3d& ref, const Vec3d& p, const Vec3d& n) const {
        Vec3d wi = p - ref;
        double dist2 = glint::dot(wi, wi), cos = std::abs(glint::dot(n, wi)) / std::sqrt(dist2);
        if (!(dist2 > 0) || !(cos > 0)) return 0;
        double r = radius_;
        return dist2 / (cos * 4 * glint::kPiD * r * r);
    }

    // An orthonormal basis with z (Duff et al. 2017), in double.
    static void basis(const Vec3d& z, Vec3d* x, Vec3d* y) {
        double sign = std::copysign(1.0, z.z), a = -1 / (sign + z.z), b = z.x * z.y * a;
        *x = {1 + sign * z.x * z.x * a, sign * b, -sign * z.x};
        *y = {b, sign + z.y * z.y * a, -z.y};
    }

    // The textbook version: b^2 - 4ac in float, the subtractive root, p = o + t d, and an
    // error bound that ignores the error of t.
    bool intersectNaive(const glint::Ray& ray, float tMin, float tMax, glint::ShapeHit* hit) const {
        Vec3f f = ray.o - center_;
        float t0, t1;
        if (!glint::solveQuadraticNaive(glint::dot(ray.d, ray.d), 2 * glint::dot(f, ray.d),
                                        glint::dot(f, f) - radius_ * radius_, &t0, &t1))
            return false;
        float t = t0 > tMin && t0 < tMax ? t0 : t1;
        if (!(t > tMin && t < tMax)) return false;
        hit->t = t;
        hit->p = ray.o + ray.d * t;
        hit->pError = glint::abs(hit->p) * glint::gamma(1);
        Vec3f n = glint::normalize(hit->p - center_);
        hit->ng = hit->ns = n;
        setUv(Vec3d(hit->p - center_), double(radius_), hit);
        return true;
    }

    // uv and its derivatives at `local`, the hit's offset from the centre: u = phi / 2pi,
    // v = 1 - theta / pi, so dp/du = 2 pi (-z, 0, x) and dp/dv = -pi r (cos phi cos theta,
    // -sin theta, sin phi cos theta).
    static void setUv(const Vec3d& local, double radius, glint::ShapeHit* hit) {
        double phi = std::atan2(local.z, local.x);
        if (phi < 0) phi += 2 * glint::kPiD;
        double theta = std::acos(std::clamp(local.y / radius, -1.0, 1.0));
        hit->uv = {float(phi / (2 * glint::kPiD)), float(1 - theta / glint::kPiD)};
        double cosTheta = std::cos(theta), sinTheta = std::sin(theta);
        hit->dpdu = Vec3f(Vec3d{-local.z, 0, local.x} * (2 * glint::kPiD));
        hit->dpdv = Vec3f(Vec3d{std::cos(phi) * cosTheta, -sinTheta, std::sin(phi) * cosTheta} *
                          (-glint::kPiD * radius));
    }

    Vec3f center_;
    float radius_;
    glint::IntersectMethod method_;
    bool embreeNative_;
};

constexpr glint::ParamSpec kParams[] = {
    {"center", glint::ParamType::Point, "[0, 0, 0]", "centre in object space"},
    {"radius", glint::ParamType::Float, "1", "radius (> 0)"},
    {"method", glint::ParamType::String, "\"robust\"",
     "\"robust\", \"naive\" (textbook float quadratic) or \"embree\" (native sphere points)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Shape, "sphere", "analytic sphere (exact user geometry)", kParams,
             Sphere::create)
