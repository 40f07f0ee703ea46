// SPDX-License-Identifier: Apache-2.0
/**
 * box — axis-aligned box (POV-Ray's box), a closed solid intersected by the slab test.
 *
 * | parameter | type   | default      | meaning                                              |
 * |-----------|--------|--------------|------------------------------------------------------|
 * | min       | point  | [-1, -1, -1] | lower corner in object space                         |
 * | max       | point  | [1, 1, 1]    | upper corner (each component greater than min's)     |
 * | method    | string | "robust"     | "robust" or "naive" (textbook float slab test)       |
 *
 * A closed solid, so it can be a CSG operand: both the entering and the leaving crossing are
 * reported, the normal is the face's outward axis and inside() is strict (faces are outside).
 * Rotate or shear it with a transform. The robust slab test runs in double precision and treats
 * a direction component of 0 (or -0) as "parallel to that slab" instead of dividing by it, so a
 * ray lying in a face plane neither produces NaN nor enters the box (it only touches the
 * boundary). The hit point takes the face's coordinate exactly, so its error is in the other two
 * coordinates only. uv: the face's two other axes in cyclic order (x face: (y, z), y face:
 * (z, x), z face: (x, y)), each scaled from [min, max] to [0, 1].
 */
#include <glint/glint.h>

#include <cmath>
#include <limits>

namespace {

using glint::Vec3d;
using glint::Vec3f;

class Box final : public glint::Shape {
  public:
    Box(Vec3f lo, Vec3f hi, glint::IntersectMethod method) : lo_(lo), hi_(hi), method_(method) {}

    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        Vec3f lo = params.getVec3("min"), hi = params.getVec3("max");
        glint::IntersectMethod method = params.getMethod();
        for (int i = 0; i < 3; ++i) {
            if (!std::isfinite(lo[i])) params.error("min", "must be finite");
            if (!std::isfinite(hi[i])) params.error("max", "must be finite");
        }
        for (int i = 0; i < 3; ++i)
            if (!(hi[i] > lo[i]))
                params.error("max", std::string("must exceed min in every component (") + "xyz"[i] +
                                        ": " + std::to_string(lo[i]) +
                                        " >= " + std::to_string(hi[i]) + ")");
        return new Box(lo, hi, method);
    }

    bool isSolid() const override { return true; }
    bool inside(const glint::Vec3d& p) const override {
        // Comparisons with the float corners are exact in double.
        Vec3d lo(lo_), hi(hi_);
        return p.x > lo.x && p.x < hi.x && p.y > lo.y && p.y < hi.y && p.z > lo.z && p.z < hi.z;
    }

    glint::Bounds3f bounds(uint32_t) const override {
        // Hit points are clamped into [min, max]; their error boxes reach beyond by the bound
        // robustHit() states: half an ulp of the coordinate plus the double-precision term,
        // which stays below another ulp unless the ray starts ~2^28 box sizes away. Two
        // roundings of the largest coordinate cover both.
        glint::Bounds3f b;
        Vec3f pad;
        for (int i = 0; i < 3; ++i)
            pad[i] = glint::gamma(2) * std::max(std::abs(lo_[i]), std::abs(hi_[i]));
        b.extend(lo_ - pad);
        b.extend(hi_ + pad);
        return b;
    }

    bool intersect(uint32_t, const glint::Ray& ray, float tMin, float tMax,
                   glint::ShapeHit* hit) const override {
        if (method_ == glint::IntersectMethod::Naive) return intersectNaive(ray, tMin, tMax, hit);
        Slabs s;
        if (!slabs(ray, &s)) return false;
        if (glint::inOpenRange(s.tNear, tMin, tMax)) {
            robustHit(ray, s.tNear, s.axisNear, ray.d[s.axisNear] < 0, hit);
            return true;
        }
        if (glint::inOpenRange(s.tFar, tMin, tMax)) {
            robustHit(ray, s.tFar, s.axisFar, ray.d[s.axisFar] > 0, hit);
            return true;
        }
        return false;
    }

  private:
    struct Slabs {
        double tNear, tFar;
        int axisNear, axisFar;
    };

    // Kay-Kajiya slabs in double. min - o of two floats is exact or within one double rounding,
    // and the quotient adds one more, so each t is within gammaD(2) |t|: far below float
    // resolution, which is what the caller sees.
    bool slabs(const glint::Ray& ray, Slabs* s) const {
        double tNear = -std::numeric_limits<double>::infinity();
        double tFar = std::numeric_limits<double>::infinity();
        int axisNear = -1, axisFar = -1;
        for (int i = 0; i < 3; ++i) {
            double o = ray.o[i], d = ray.d[i];
            if (d == 0) {  // true for -0 too: parallel to this slab, no division
                // On a face plane (or outside the slab) the ray never enters the open interior:
                // it only touches the boundary, which belongs to the outside.
                if (!(o > double(lo_[i]) && o < double(hi_[i]))) return false;
                continue;
            }
            double t0 = (double(lo_[i]) - o) / d, t1 = (double(hi_[i]) - o) / d;
            if (d < 0) std::swap(t0, t1);
            if (t0 > tNear) tNear = t0, axisNear = i;
            if (t1 < tFar) tFar = t1, axisFar = i;
        }
        // A zero direction, or NaN in the ray, leaves an axis unset. tNear == tFar touches an
        // edge or corner without entering.
        if (axisNear < 0 || axisFar < 0 || !(tNear < tFar)) return false;
        // A box thinner along the ray than float t's resolution: both crossings would report the
        // same t and a caller stepping tMin from hit to hit would see only the entering one, so
        // it would think it stays inside. Report neither.
        if (float(tNear) == float(tFar)) return false;
        *s = {tNear, tFar, axisNear, axisFar};
        return true;
    }

    void robustHit(const glint::Ray& ray, double t, int axis, bool maxFace,
                   glint::ShapeHit* hit) const {
        Vec3d p;
        Vec3f err;
        for (int j = 0; j < 3; ++j) {
            if (j == axis) {
                // The face's coordinate exactly: the crossing lies on that plane by definition.
                p[j] = maxFace ? hi_[j] : lo_[j];
                err[j] = 0;
                continue;
            }
            double oj = ray.o[j], tdj = t * double(ray.d[j]);
            // The exact crossing lies within the face (t is inside the other slabs), so clamping
            // only moves the computed point towards it.
            p[j] = std::clamp(oj + tdj, double(lo_[j]), double(hi_[j]));
            // t carries gammaD(2) relative error, the product and the sum one rounding each:
            // gammaD(4)(|o| + |t d|) with one to spare; then the rounding to float, half an ulp.
            double e = glint::gammaD(5) * (std::abs(oj) + std::abs(tdj)) +
                       double(glint::kMachineEpsilon * std::abs(float(p[j])));
            err[j] = glint::nextFloatUp(float(e));
        }
        hit->t = float(t);
        hit->p = Vec3f(p);
        hit->pError = err;
        Vec3f n{0, 0, 0};
        n[axis] = maxFace ? 1.f : -1.f;
        hit->ng = hit->ns = n;
        hit->uv = faceUv(hit->p, axis);
    }

    glint::Vec2f faceUv(const Vec3f& p, int axis) const {
        int j = (axis + 1) % 3, k = (axis + 2) % 3;
        auto unit = [&](int i) {
            return std::clamp((p[i] - lo_[i]) / (hi_[i] - lo_[i]), 0.f, 1.f);
        };
        return {unit(j), unit(k)};
    }

    // The textbook version: reciprocal direction in float (a zero component gives 0 * inf = NaN
    // for a ray in a face plane, which the comparisons then silently ignore), p = o + t d, the
    // face found from the point, and an error bound that ignores t's error.
    bool intersectNaive(const glint::Ray& ray, float tMin, float tMax, glint::ShapeHit* hit) const {
        float tNear = -std::numeric_limits<float>::infinity();
        float tFar = std::numeric_limits<float>::infinity();
        for (int i = 0; i < 3; ++i) {
            float inv = 1.f / ray.d[i];
            float t0 = (lo_[i] - ray.o[i]) * inv, t1 = (hi_[i] - ray.o[i]) * inv;
            if (t0 > t1) std::swap(t0, t1);
            if (t0 > tNear) tNear = t0;
            if (t1 < tFar) tFar = t1;
        }
        if (tNear > tFar) return false;
        float t = tNear > tMin && tNear < tMax ? tNear : tFar;
        if (!(t > tMin && t < tMax)) return false;
        Vec3f p = ray.o + ray.d * t;
        int axis = 0;
        float best = -1;
        bool maxFace = false;
        for (int i = 0; i < 3; ++i) {
            float c = 0.5f * (lo_[i] + hi_[i]), h = 0.5f * (hi_[i] - lo_[i]);
            float f = std::abs(p[i] - c) / h;
            if (f > best) best = f, axis = i, maxFace = p[i] > c;
        }
        hit->t = t;
        hit->p = p;
        hit->pError = glint::abs(p) * glint::gamma(1);
        Vec3f n{0, 0, 0};
        n[axis] = maxFace ? 1.f : -1.f;
        hit->ng = hit->ns = n;
        hit->uv = faceUv(p, axis);
        return true;
    }

    Vec3f lo_, hi_;
    glint::IntersectMethod method_;
};

constexpr glint::ParamSpec kParams[] = {
    {"min", glint::ParamType::Point, "[-1, -1, -1]", "lower corner in object space"},
    {"max", glint::ParamType::Point, "[1, 1, 1]", "upper corner (each component > min's)"},
    {"method", glint::ParamType::String, "\"robust\"",
     "\"robust\" or \"naive\" (textbook float slab test)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Shape, "box", "axis-aligned box, a solid (POV-Ray box)", kParams,
             Box::create)
