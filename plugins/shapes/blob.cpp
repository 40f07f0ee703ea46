// SPDX-License-Identifier: Apache-2.0
/**
 * blob — POV-Ray's blob: the solid where the summed field of spherical and cylindrical components
 * exceeds a threshold, intersected exactly (a quartic per stretch of the ray between components'
 * ends).
 *
 * | parameter           | type    | default | meaning                                          |
 * |---------------------|---------|---------|--------------------------------------------------|
 * | threshold           | float   | 1       | the surface is field = threshold (> 0)           |
 * | centers             | vec3[]  | []      | sphere components' centres                       |
 * | radii               | float[] | []      | sphere components' radii                         |
 * | strengths           | float[] | []      | sphere components' strengths                     |
 * | sphere_transforms   | vec3[]  | []      | 4 per sphere, or none (see below)                |
 * | cylinder_starts     | vec3[]  | []      | cylinder components' axis ends                   |
 * | cylinder_ends       | vec3[]  | []      | cylinder components' other axis ends             |
 * | cylinder_radii      | float[] | []      | cylinder components' radii                       |
 * | cylinder_strengths  | float[] | []      | cylinder components' strengths                   |
 * | cylinder_transforms | vec3[]  | []      | 4 per cylinder, or none                          |
 *
 * A component of radius R and strength s adds s (1 - r^2 / R^2)^2 where r, its distance from the
 * centre (a sphere) or from the axis segment (a cylinder, whose ends are so rounded), is below R,
 * in the component's own coordinates; a transform takes those to the blob's as the images of
 * its x, y and z axes, then of its origin (any invertible affine map: POV-Ray's per-component
 * scale, rotate and matrix). Negative strengths take away. Along a ray r^2 is a quadratic on
 * each piece of a component (a sphere; a cylinder's body and its two caps), so between the
 * pieces' ends the field is one quartic, solved about that stretch's middle; the quartic's
 * monotonic pieces bracket the crossings, whose signs and refinement come from the field itself
 * (blob/blob_field.h). That is POV-Ray's method, and it finds every crossing the quartic has,
 * with none of the stepping of the `implicit` shape's builtin "blob" (the same field through a
 * general root finder, kept to compare against). Normals are the field's gradient; the hit's
 * error bound is the bracket's width along the ray plus the field's evaluation error over its
 * gradient. A tangent touch that does not cross is not a hit. The field is zero outside the
 * components, so the solid is bounded and a CSG operand; its box is the components' boxes.
 */
#include <glint/glint.h>

#include "blob/blob_field.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {

using glint::Vec3d;
using glint::Vec3f;
namespace bl = glint::blob;

// The components of one kind, checked at their parameters.
void readComponents(const glint::ParamDict& params, bool cylinders,
                    std::vector<bl::Component>* out) {
    const char* positions = cylinders ? "cylinder_starts" : "centers";
    const char* radiiName = cylinders ? "cylinder_radii" : "radii";
    const char* strengthsName = cylinders ? "cylinder_strengths" : "strengths";
    const char* transformsName = cylinders ? "cylinder_transforms" : "sphere_transforms";
    std::vector<Vec3d> a = params.getVec3ds(positions);
    std::vector<Vec3d> b = cylinders ? params.getVec3ds("cylinder_ends") : a;
    std::vector<float> radii = params.getFloats(radiiName);
    std::vector<float> strengths = params.getFloats(strengthsName);
    std::vector<Vec3d> transforms = params.getVec3ds(transformsName);
    size_t n = a.size();
    std::string each = std::string("must hold one entry per ") +
                       (cylinders ? "cylinder" : "sphere") + " (" + std::to_string(n) + ", as " +
                       positions + ")";
    if (b.size() != n) params.error("cylinder_ends", each);
    if (radii.size() != n) params.error(radiiName, each);
    if (strengths.size() != n) params.error(strengthsName, each);
    if (!transforms.empty() && transforms.size() != 4 * n)
        params.error(transformsName,
                     "must hold 4 vectors per component (the images of its x, y "
                     "and z axes and of its origin), or none");
    for (size_t i = 0; i < n; ++i) {
        std::string which = " (component " + std::to_string(i + 1) + ")";
        bl::Component c;
        c.cylinder = cylinders;
        c.a = a[i];
        c.b = b[i];
        c.radius = double(radii[i]);
        c.strength = double(strengths[i]);
        if (!std::isfinite(c.a.x + c.a.y + c.a.z))
            params.error(positions, "must be finite" + which);
        if (!std::isfinite(c.b.x + c.b.y + c.b.z))
            params.error("cylinder_ends", "must be finite" + which);
        if (!(c.radius > 0) || std::isinf(c.radius))
            params.error(radiiName, "must be positive and finite" + which);
        if (!std::isfinite(c.strength)) params.error(strengthsName, "must be finite" + which);
        if (cylinders && !(glint::dot(c.b - c.a, c.b - c.a) > 0))
            params.error("cylinder_ends", "a cylinder's ends must differ" + which);
        if (!transforms.empty()) {
            for (int col = 0; col < 4; ++col)
                for (int row = 0; row < 3; ++row)
                    c.blobFromComponent.m[row][col] = transforms[4 * i + size_t(col)][row];
            bl::Affine inverse;
            bool finite = true;
            for (int k = 0; k < 4; ++k) {
                const Vec3d& v = transforms[4 * i + size_t(k)];
                finite = finite && std::isfinite(v.x + v.y + v.z);
            }
            if (!finite || !c.blobFromComponent.inverse(&inverse))
                params.error(transformsName, "must be finite and invertible" + which);
        }
        out->push_back(c);
    }
}

class Blob final : public glint::Shape {
  public:
    explicit Blob(bl::Field field) : field_(std::move(field)) {
        constexpr double big = std::numeric_limits<double>::max();
        Vec3d lo{big, big, big}, hi{-big, -big, -big};
        for (const bl::Component& c : field_.components()) {
            // The component's box (its ends grown by its radius), through its transform: the
            // 8 corners' images bound the image.
            for (const Vec3d& e : {c.a, c.cylinder ? c.b : c.a})
                for (int corner = 0; corner < 8; ++corner) {
                    Vec3d q{e.x + (corner & 1 ? c.radius : -c.radius),
                            e.y + (corner & 2 ? c.radius : -c.radius),
                            e.z + (corner & 4 ? c.radius : -c.radius)};
                    Vec3d w = c.blobFromComponent.point(q);
                    for (int k = 0; k < 3; ++k) {
                        lo[k] = std::min(lo[k], w[k]);
                        hi[k] = std::max(hi[k], w[k]);
                    }
                }
        }
        // Rounded outward, and grown by the rounding of the corners' images.
        for (int k = 0; k < 3; ++k) {
            double slack = glint::gammaD(4) * std::max(std::abs(lo[k]), std::abs(hi[k]));
            bounds_.lower[k] = glint::nextFloatDown(float(lo[k] - slack));
            bounds_.upper[k] = glint::nextFloatUp(float(hi[k] + slack));
            extent_ = std::max(extent_, hi[k] - lo[k]);
        }
    }

    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        double threshold = params.getDouble("threshold");
        if (!(threshold > 0) || std::isinf(threshold))
            params.error("threshold",
                         "must be positive and finite (outside the components the "
                         "field is 0)");
        std::vector<bl::Component> components;
        readComponents(params, false, &components);
        readComponents(params, true, &components);
        if (components.empty()) params.error("centers", "a blob needs at least one component");
        return new Blob(bl::Field(std::move(components), threshold));
    }

    bool isSolid() const override { return true; }
    bool inside(const Vec3d& p) const override { return field_.value(p) > field_.threshold(); }
    glint::Bounds3f bounds(uint32_t) const override { return bounds_; }

    void reportCounters(glint::CounterSink& sink) const override {
        auto c = counters_.sum();
        sink.add("blob", "quartic", "queries", c[kQueries]);
        sink.add("blob", "quartic", "segments", c[kSegments]);
    }

    bool intersect(uint32_t, const glint::Ray& ray, float tMin, float tMax,
                   glint::ShapeHit* hit) const override {
        Found f;
        if (!first(ray, tMin, tMax, &f)) return false;
        fill(f, hit);
        return true;
    }
    bool occluded(uint32_t, const glint::Ray& ray, float tMin, float tMax) const override {
        Found f;
        return first(ray, tMin, tMax, &f);
    }

  private:
    struct Found {
        Vec3d o, d;
        glint::implicit::Crossing c;
    };

    // The first crossing whose float t is in (tMin, tMax). As in the implicit shape, crossings
    // are enumerated from a fixed start (the ray's origin, or tMin when below it), never from
    // tMin: a search from the float t of a crossing a CSG walk just stepped to would find it
    // again whenever its exact root lies above its rounded t.
    bool first(const glint::Ray& ray, float tMin, float tMax, Found* out) const {
        Vec3d o(ray.o), d(ray.d);
        auto& counts = counters_.local();
        ++counts[kQueries];
        if (!(glint::dot(d, d) > 0)) return false;
        out->o = o;
        out->d = d;
        bool found = false;
        long segments = 0;
        field_.crossings(
            o, d, std::min(0.0, double(tMin)), double(tMax),
            [&](const glint::implicit::Crossing& c) {
                if (!(float(c.t) < tMax)) return false;
                if (!(float(c.t) > tMin)) return true;
                out->c = c;
                found = true;
                return false;
            },
            &segments);
        counts[kSegments] += segments;
        return found;
    }

    void fill(const Found& f, glint::ShapeHit* hit) const {
        Vec3d p = f.o + f.d * f.c.t;
        Vec3d grad;
        double g = field_.gradient(p, &grad);
        double gl = glint::length(grad);
        // |g| at the hit, with the rounding of its evaluation, over |grad g|: the distance to
        // the surface to first order.
        double across =
            gl > 0 && std::isfinite(gl) ? (std::abs(g) + field_.evaluationError(p)) / gl : extent_;
        Vec3d err = glint::implicit::crossingError(f.c, f.d, p, across, extent_);
        // g < 0 inside, so grad g points out of the solid.
        Vec3d n = glint::implicit::crossingNormal(grad, f.d, !f.c.negativeBefore);
        glint::implicit::writeCrossingHit(f.c.t, p, err, n, hit);
    }

    enum Counter { kQueries, kSegments, kCounters };

    bl::Field field_;
    glint::Bounds3f bounds_;
    double extent_ = 0;
    glint::ThreadCounters<kCounters> counters_;
};

constexpr glint::ParamSpec kParams[] = {
    {"threshold", glint::ParamType::Float, "1", "the surface is field = threshold (> 0)"},
    {"centers", glint::ParamType::Vec3Array, "[]", "sphere components' centres"},
    {"radii", glint::ParamType::FloatArray, "[]", "sphere components' radii"},
    {"strengths", glint::ParamType::FloatArray, "[]", "sphere components' strengths"},
    {"sphere_transforms", glint::ParamType::Vec3Array, "[]", "4 per sphere, or none"},
    {"cylinder_starts", glint::ParamType::Vec3Array, "[]", "cylinder components' axis ends"},
    {"cylinder_ends", glint::ParamType::Vec3Array, "[]", "cylinder components' other axis ends"},
    {"cylinder_radii", glint::ParamType::FloatArray, "[]", "cylinder components' radii"},
    {"cylinder_strengths", glint::ParamType::FloatArray, "[]", "cylinder components' strengths"},
    {"cylinder_transforms", glint::ParamType::Vec3Array, "[]", "4 per cylinder, or none"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Shape, "blob",
             "POV-Ray's blob: spherical and cylindrical field components, intersected exactly",
             kParams, Blob::create)
