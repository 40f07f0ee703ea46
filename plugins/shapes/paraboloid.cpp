// SPDX-License-Identifier: Apache-2.0
/**
 * paraboloid — paraboloid of revolution about +y, a named parameterisation of the quadric
 * intersector.
 *
 * | parameter | type   | default  | meaning                                                 |
 * |-----------|--------|----------|---------------------------------------------------------|
 * | radius    | float  | 1        | radius of the rim at y = height (> 0)                   |
 * | height    | float  | 1        | height of the rim above the vertex at the origin (> 0)  |
 * | closed    | bool   | true     | a flat cap at y = height closes it into a solid         |
 * | method    | string | "robust" | "robust" or "naive" (textbook float quadratic)          |
 *
 * x^2 + z^2 = (radius^2 / height) y for 0 <= y <= height: a bowl with its vertex at the origin.
 * Closed, the cap makes it a solid (a CSG operand); open, it is a surface whose normal points out
 * of the solid the cap would close (away from the axis, and down). Its coefficients are written
 * about (0, height/2, 0), the middle of the bowl, for the shared quadric solver
 * (common/quadric_surface.h). A ray along the axis makes the ray's quadratic linear; the
 * solver's linear branch takes it. uv: u = azimuth about +y / 2pi; v = y / height on the bowl,
 * distance from the axis / radius on the cap.
 */
#include "common/quadric_surface.h"

#include <glint/glint.h>

#include <cmath>

namespace {

using glint::Vec3d;
using glint::Vec3f;
using glint::shapes::QuadricShape;
using glint::shapes::QuadricSpec;

class Paraboloid final : public QuadricShape {
  public:
    Paraboloid(const QuadricSpec& spec, glint::IntersectMethod method, double radius, double height)
        : QuadricShape(spec, method), radius_(radius), height_(height) {}

    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        float radius = glint::shapes::positiveFloat(params, "radius");
        float height = glint::shapes::positiveFloat(params, "height");
        bool closed = params.getBool("closed");
        glint::IntersectMethod method = params.getMethod();
        double r = radius, h = height;
        QuadricSpec spec;
        // x^2 + z^2 - (r^2/h) y about (0, h/2, 0): x^2 + z^2 - (r^2/h) u_y - r^2/2.
        spec.origin = {0, h / 2, 0};
        spec.coefficients.k[0] = 1;
        spec.coefficients.k[2] = 1;
        spec.coefficients.k[7] = -(r * r) / h;
        spec.coefficients.k[9] = -(r * r) / 2;
        // Only the rim needs clipping: y >= 0 holds on the whole surface.
        spec.clipHi.y = height;
        spec.solid = closed;
        spec.bounds.extend(Vec3f{-radius, 0, -radius});
        spec.bounds.extend(Vec3f{radius, height, radius});
        return new Paraboloid(spec, method, r, h);
    }

  protected:
    glint::Vec2f uvAt(const Vec3d& u, int part) const override {
        float az = azimuth(u);
        if (part == glint::shapes::kSurface)
            return {az, float(std::clamp(u.y / height_ + 0.5, 0.0, 1.0))};
        return {az, float(std::min(std::hypot(u.x, u.z) / radius_, 1.0))};
    }

  private:
    double radius_, height_;
};

constexpr glint::ParamSpec kParams[] = {
    {"radius", glint::ParamType::Float, "1", "radius of the rim at y = height (> 0)"},
    {"height", glint::ParamType::Float, "1",
     "height of the rim above the vertex at the origin (> 0)"},
    {"closed", glint::ParamType::Bool, "true", "a flat cap at y = height closes it into a solid"},
    {"method", glint::ParamType::String, "\"robust\"",
     "\"robust\" or \"naive\" (textbook float quadratic)"},
};

}  // namespace

// Registered by the quadrics module (modules/quadrics.cpp).
GLINT_TYPE(kParaboloidType, glint::Kind::Shape, "paraboloid",
           "paraboloid of revolution (a named quadric)", kParams, Paraboloid::create)
