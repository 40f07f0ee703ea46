// SPDX-License-Identifier: Apache-2.0
/**
 * quadric — general quadric surface (POV-Ray's quadric), clipped by a box.
 *
 * | parameter    | type    | default    | meaning                                          |
 * |--------------|---------|------------|--------------------------------------------------|
 * | coefficients | float[] | (required) | A..J, in POV-Ray's order (see below)             |
 * | bounds_min   | vec3    | (required) | lower corner of the clip box                     |
 * | bounds_max   | vec3    | (required) | upper corner (each component > bounds_min's)     |
 * | closed       | bool    | false      | true: the solid Q < 0 within the box, closed     |
 * | method       | string  | "robust"   | "robust" or "naive" (textbook float quadratic)   |
 *
 * Q(x, y, z) = A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J.
 *
 * The surface Q(x, y, z) = 0 within the box. With `closed` false it is an open patch, not a
 * solid; its normal is +grad Q (towards Q > 0, "outside"). With `closed` true the shape is the
 * solid {Q < 0} within the box -- where the box faces lie inside Q < 0 they close it -- and it can
 * be a CSG operand. Flip the signs of all coefficients to swap inside and outside.
 *
 * The robust intersector (common/quadric_surface.h) recentres the coefficients about the box
 * centre, solves the ray's quadratic in double with the stable formula (a ray along the axis of
 * a cylinder, where the quadratic degenerates to linear, takes its linear branch), refines the
 * hit point onto Q = 0 with Newton steps along the gradient and bounds its error by the residual
 * over the gradient. Where the gradient vanishes on the surface (a cone's apex) the normal is
 * the ray's direction, oriented by whether the ray enters or leaves. uv: azimuth about the box
 * centre's +y axis / 2pi, and polar angle from +y / pi, as seen from the box centre.
 */
#include "common/quadric_surface.h"

#include <glint/glint.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

using glint::Vec3d;
using glint::Vec3f;
using glint::shapes::QuadricShape;
using glint::shapes::QuadricSpec;

class Quadric final : public QuadricShape {
  public:
    using QuadricShape::QuadricShape;

    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        std::vector<float> k = params.getFloats("coefficients");
        Vec3f lo = glint::shapes::finiteVec3(params, "bounds_min");
        Vec3f hi = glint::shapes::finiteVec3(params, "bounds_max");
        bool closed = params.getBool("closed");
        glint::IntersectMethod method = params.getMethod();
        if (k.size() != 10)
            params.error("coefficients",
                         "needs 10 numbers (A..J), got " + std::to_string(k.size()));
        glint::shapes::Coefficients q;
        bool anyVariable = false;
        for (size_t i = 0; i < 10; ++i) {
            if (!std::isfinite(k[i])) params.error("coefficients", "must be finite");
            q.k[i] = k[i];
            if (i < 9 && k[i] != 0) anyVariable = true;
        }
        if (!anyVariable)
            params.error("coefficients", "A..I are all zero: the equation has no surface");
        for (int i = 0; i < 3; ++i)
            if (!(hi[i] > lo[i]))
                params.error("bounds_max", "must exceed bounds_min in every component");
        QuadricSpec spec;
        // About the box centre (exact in double: a float sum, halved): the ray polynomial and
        // the residuals are then formed from coordinates of the size of the box.
        spec.origin = (Vec3d(lo) + Vec3d(hi)) * 0.5;
        spec.coefficients = q.recentred(spec.origin);
        // recentred() evaluates Q and its gradient at the centre: a few roundings of the terms'
        // magnitudes, which are largest at the box corner farthest from the world origin.
        Vec3d far = glint::max(glint::abs(Vec3d(lo)), glint::abs(Vec3d(hi)));
        spec.coefficientError = glint::gammaD(8) * q.magnitude(far);
        spec.clipLo = lo;
        spec.clipHi = hi;
        spec.solid = closed;
        spec.bounds.extend(lo);
        spec.bounds.extend(hi);
        return new Quadric(spec, method);
    }

  protected:
    glint::Vec2f uvAt(const Vec3d& u, int) const override { return sphericalUv(u); }
};

constexpr glint::ParamSpec kParams[] = {
    {"coefficients", glint::ParamType::FloatArray, nullptr,
     "A..J of A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J = 0"},
    {"bounds_min", glint::ParamType::Vec3, nullptr, "lower corner of the clip box"},
    {"bounds_max", glint::ParamType::Vec3, nullptr,
     "upper corner of the clip box (each component > min)"},
    {"closed", glint::ParamType::Bool, "false",
     "true: the solid Q < 0 within the box, closed by the box faces"},
    {"method", glint::ParamType::String, "\"robust\"",
     "\"robust\" or \"naive\" (textbook float quadratic)"},
};

}  // namespace

// Registered by the quadrics module (modules/quadrics.cpp).
GLINT_TYPE(kQuadricType, glint::Kind::Shape, "quadric", "general quadric surface clipped by a box",
           kParams, Quadric::create)
