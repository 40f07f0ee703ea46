// SPDX-License-Identifier: Apache-2.0
/**
 * ellipsoid — axis-aligned ellipsoid, a named parameterisation of the quadric intersector.
 *
 * | parameter | type   | default   | meaning                                       |
 * |-----------|--------|-----------|-----------------------------------------------|
 * | center    | point  | [0, 0, 0] | centre in object space                        |
 * | radii     | vec3   | [1, 1, 1] | semi-axes along x, y and z (each > 0)         |
 * | method    | string | "robust"  | "robust" or "naive" (textbook float quadratic) |
 *
 * (x-cx)^2/rx^2 + (y-cy)^2/ry^2 + (z-cz)^2/rz^2 = 1: a closed solid (a CSG operand), intersected
 * by the shared quadric solver (common/quadric_surface.h) with its coefficients written about the
 * centre, so that an ellipsoid far from the origin is as well conditioned as one at it. Rotate
 * or shear it with the shape's transform. uv: those of a unit sphere on (x/rx, y/ry, z/rz):
 * u = azimuth about +y / 2pi, v = polar angle from +y / pi.
 */
#include "common/quadric_surface.h"

#include <glint/glint.h>

#include <cmath>

namespace {

using glint::Vec3d;
using glint::Vec3f;
using glint::shapes::QuadricShape;
using glint::shapes::QuadricSpec;

class Ellipsoid final : public QuadricShape {
  public:
    Ellipsoid(const QuadricSpec& spec, glint::IntersectMethod method, Vec3d radii)
        : QuadricShape(spec, method), radii_(radii) {}

    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        Vec3f center = glint::shapes::finiteVec3(params, "center");
        Vec3f radii = glint::shapes::finiteVec3(params, "radii");
        glint::IntersectMethod method = params.getMethod();
        if (!(radii.x > 0 && radii.y > 0 && radii.z > 0))
            params.error("radii", "each radius must be positive");
        QuadricSpec spec;
        spec.origin = Vec3d(center);
        Vec3d r(radii);
        spec.coefficients.k[0] = 1 / (r.x * r.x);
        spec.coefficients.k[1] = 1 / (r.y * r.y);
        spec.coefficients.k[2] = 1 / (r.z * r.z);
        spec.coefficients.k[9] = -1;
        spec.solid = true;  // bounded by itself: no clip box
        for (int i = 0; i < 3; ++i) {
            spec.bounds.lower[i] = glint::nextFloatDown(float(double(center[i]) - r[i]));
            spec.bounds.upper[i] = glint::nextFloatUp(float(double(center[i]) + r[i]));
        }
        return new Ellipsoid(spec, method, r);
    }

  protected:
    glint::Vec2f uvAt(const Vec3d& u, int) const override {
        return sphericalUv({u.x / radii_.x, u.y / radii_.y, u.z / radii_.z});
    }

  private:
    Vec3d radii_;
};

constexpr glint::ParamSpec kParams[] = {
    {"center", glint::ParamType::Point, "[0, 0, 0]", "centre in object space"},
    {"radii", glint::ParamType::Vec3, "[1, 1, 1]", "semi-axes along x, y and z (each > 0)"},
    {"method", glint::ParamType::String, "\"robust\"",
     "\"robust\" or \"naive\" (textbook float quadratic)"},
};

}  // namespace

// Registered by the quadrics module (modules/quadrics.cpp).
GLINT_TYPE(kEllipsoidType, glint::Kind::Shape, "ellipsoid",
           "axis-aligned ellipsoid (a named quadric)", kParams, Ellipsoid::create)
