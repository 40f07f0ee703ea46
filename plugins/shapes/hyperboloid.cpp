// SPDX-License-Identifier: Apache-2.0
/**
 * hyperboloid — hyperboloid of revolution about +y, of one or two sheets, a named
 * parameterisation of the quadric intersector.
 *
 * | parameter | type   | default  | meaning                                                   |
 * |-----------|--------|----------|-----------------------------------------------------------|
 * | sheets    | int    | 1        | 1 (a waisted tube) or 2 (two bowls facing away)           |
 * | radius    | float  | 1        | a: the waist radius (1 sheet) or the asymptotes' scale (2) |
 * | half_axis | float  | 1        | c: the asymptotes' slope is a / c; 2 sheets: the vertices' y |
 * | height    | float  | 1        | clipped to abs(y) <= height (2 sheets: > half_axis)       |
 * | closed    | bool   | false    | caps at abs(y) = height close it into a solid              |
 * | method    | string | "robust" | "robust" or "naive" (textbook float quadratic)            |
 *
 * One sheet: (x^2 + z^2)/a^2 - y^2/c^2 = 1; two sheets: y^2/c^2 - (x^2 + z^2)/a^2 = 1. Both are
 * clipped to abs(y) <= height. Closed, the one-sheet hyperboloid is the solid around the axis
 * capped at y = +-height, and the two-sheet one is the two bowls, each capped: solids, so CSG
 * operands. Open, the surface's normal points away from that solid (away from the axis for one
 * sheet, towards the gap between the sheets for two). Intersected by the shared quadric solver
 * (common/quadric_surface.h). uv: u = azimuth about +y / 2pi; v = (y + height) / (2 height) on the
 * surface, distance from the axis / the cap's radius on the caps.
 */
#include "common/quadric_surface.h"

#include <glint/glint.h>

#include <cmath>

namespace {

using glint::Vec3d;
using glint::Vec3f;
using glint::shapes::QuadricShape;
using glint::shapes::QuadricSpec;

class Hyperboloid final : public QuadricShape {
  public:
    Hyperboloid(const QuadricSpec& spec, glint::IntersectMethod method, double height,
                double capRadius)
        : QuadricShape(spec, method), height_(height), capRadius_(capRadius) {}

    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        int sheets = params.getInt("sheets");
        float radius = glint::shapes::positiveFloat(params, "radius");
        float halfAxis = glint::shapes::positiveFloat(params, "half_axis");
        float height = glint::shapes::positiveFloat(params, "height");
        bool closed = params.getBool("closed");
        glint::IntersectMethod method = params.getMethod();
        if (sheets != 1 && sheets != 2) params.error("sheets", "must be 1 or 2");
        if (sheets == 2 && !(height > halfAxis))
            params.error("height",
                         "must exceed half_axis for two sheets (the vertices are at y = "
                         "+-half_axis)");
        double a = radius, c = halfAxis, h = height;
        QuadricSpec spec;
        spec.origin = {0, 0, 0};
        // The solid is Q < 0: for one sheet the region around the axis; for two sheets the
        // bowls, so that equation's sign is flipped: (x^2 + z^2)/a^2 - y^2/c^2 + 1 < 0.
        spec.coefficients.k[0] = 1 / (a * a);
        spec.coefficients.k[2] = 1 / (a * a);
        spec.coefficients.k[1] = -1 / (c * c);
        spec.coefficients.k[9] = sheets == 1 ? -1 : 1;
        spec.clipLo.y = -height;
        spec.clipHi.y = height;
        spec.solid = closed;
        double hc = h / c;
        double capRadius = a * std::sqrt(sheets == 1 ? 1 + hc * hc : (hc - 1) * (hc + 1));
        float rb = glint::nextFloatUp(float(capRadius));
        spec.bounds.extend(Vec3f{-rb, -height, -rb});
        spec.bounds.extend(Vec3f{rb, height, rb});
        return new Hyperboloid(spec, method, h, capRadius);
    }

  protected:
    glint::Vec2f uvAt(const Vec3d& u, int part) const override {
        float az = azimuth(u);
        if (part == glint::shapes::kSurface)
            return {az, float(std::clamp((u.y + height_) / (2 * height_), 0.0, 1.0))};
        return {az, float(std::min(std::hypot(u.x, u.z) / capRadius_, 1.0))};
    }

  private:
    double height_, capRadius_;
};

constexpr glint::ParamSpec kParams[] = {
    {"sheets", glint::ParamType::Int, "1", "1 (a waisted tube) or 2 (two bowls facing away)"},
    {"radius", glint::ParamType::Float, "1",
     "a: the waist radius (1 sheet) or the asymptotes' scale (2)"},
    {"half_axis", glint::ParamType::Float, "1",
     "c: the asymptotes' slope is a / c; 2 sheets: the vertices' y"},
    {"height", glint::ParamType::Float, "1", "clipped to |y| <= height (2 sheets: > half_axis)"},
    {"closed", glint::ParamType::Bool, "false", "caps at |y| = height close it into a solid"},
    {"method", glint::ParamType::String, "\"robust\"",
     "\"robust\" or \"naive\" (textbook float quadratic)"},
};

}  // namespace

// Registered by the quadrics module (modules/quadrics.cpp).
GLINT_TYPE(kHyperboloidType, glint::Kind::Shape, "hyperboloid",
           "hyperboloid of one or two sheets (a named quadric)", kParams, Hyperboloid::create)
