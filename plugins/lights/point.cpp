// SPDX-License-Identifier: Apache-2.0
/**
 * point — point light (POV-Ray light_source).
 *
 * | parameter     | type   | default   | meaning                                                 |
 * |---------------|--------|-----------|---------------------------------------------------------|
 * | position      | vec3   | [0, 0, 0] | light position                                          |
 * | colour        | colour | [1, 1, 1] | emitted colour                                          |
 * | intensity     | float  | 1         | multiplier of colour                                    |
 * | fade_distance | float  | 0         | 0: no falloff (POV-Ray default); else see fade_power    |
 * | fade_power    | float  | 2         | attenuation 2 / (1 + (d / fade_distance)^fade_power)    |
 * | inverse_square | bool  | false     | physical falloff: intensity in W/sr, 1/d^2              |
 * | shadowless    | bool   | false     | trace no shadow rays                                    |
 * | area_axis1    | vec3   | [0, 0, 0] | area_light: the shadow grid's first side (zero: none)   |
 * | area_axis2    | vec3   | [0, 0, 0] | area_light: its second side                             |
 * | area_size1    | int    | 1         | area_light: points along area_axis1 (1 to 1024)         |
 * | area_size2    | int    | 1         | area_light: points along area_axis2 (1 to 1024)         |
 * | area_adaptive | int    | 0         | area_light: levels subdivided before corners must differ |
 * | area_circular | bool   | false     | area_light: the grid squeezed into a disc               |
 * | area_orient   | bool   | false     | area_light: the grid turned square to each lit point    |
 *
 * Like POV-Ray, a light without fade_distance does not fall off with distance, and its colour is
 * the brightness a white matte surface facing it shows. With inverse_square it is a physical
 * point light of radiant intensity colour * intensity (W/sr): the irradiance at distance d is
 * intensity / d^2 (fading then does not apply). Both integrators read it the same way.
 *
 * The area_* parameters are POV-Ray's `area_light axis1, axis2, size1, size2` with `adaptive`,
 * `circular` and `orient`: the shadow is sampled on that grid of points about the position,
 * POV-Ray's way (glint/area_grid.h: the corners first, quarters subdivided where neighbouring
 * corners differ by more than 0.1 or while `area_adaptive` levels remain), while the shading
 * (direction, falloff, highlights) comes from the position, as POV-Ray's does without
 * `area_illumination`.
 */
#include <glint/glint.h>
#include <glint/light_parts.h>

#include "common/area_grid_params.h"

#include <memory>
#include <optional>

#include <cmath>

namespace {

class PointLight final : public glint::Light, public glint::LightParts {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto l = std::make_unique<PointLight>();
        l->position_ = params.getRenderPoint("position");
        l->radiance_ = params.getColour("colour") * params.getFloat("intensity");
        l->fadeDistance_ = params.getFloat("fade_distance");
        l->fadePower_ = params.getFloat("fade_power");
        l->shadowless_ = params.getBool("shadowless");
        l->grid_ = glint::lights::readAreaGrid(params, l->position_);
        l->inverseSquare_ = params.getBool("inverse_square");
        if (l->inverseSquare_ && l->fadeDistance_ > 0)
            params.error("fade_distance", "does not apply with inverse_square");
        if (l->fadeDistance_ < 0) params.error("fade_distance", "must not be negative");
        return l.release();
    }

    bool sample(const glint::Vec3f& p, glint::Vec2f, glint::LightSample* s) const override {
        glint::Vec3f d = position_ - p;
        float dist = glint::length(d);
        if (!(dist > 0)) return false;
        s->wi = d / dist;
        s->distance = dist;
        s->radiance = radiance_;
        s->pdf = 1;
        s->delta = true;
        s->grid = grid_ ? &*grid_ : nullptr;
        if (inverseSquare_) {
            // LightSample::radiance of a delta light is its irradiance over pi.
            s->radiance *= 1 / (glint::kPi * dist * dist);
        } else if (fadeDistance_ > 0) {
            s->radiance *= 2 / (1 + std::pow(dist / fadeDistance_, fadePower_));
        }
        return true;
    }
    float power(const glint::Bounds3f&) const override {
        // Radiant intensity over the sphere; a POV-Ray light's intensity is pi times its colour.
        float intensity = glint::luminance(radiance_) * (inverseSquare_ ? 1 : glint::kPi);
        return 4 * glint::kPi * intensity;
    }
    bool castsShadows() const override { return !shadowless_; }

    // For a light BVH: a point emitting in every direction.
    uint32_t partCount() const override { return 1; }
    glint::LightBounds partBounds(uint32_t) const override {
        glint::LightBounds b;
        b.bounds = {position_, position_};
        b.phi = power({});
        return b;
    }
    bool samplePart(uint32_t, const glint::Vec3f& p, glint::Vec2f u,
                    glint::LightSample* s) const override {
        return sample(p, u, s);
    }
    uint32_t partOf(const glint::SurfaceHit&) const override { return 0; }
    float pdfOfHitInPart(const glint::Vec3f&, const glint::SurfaceHit&) const override { return 0; }

  private:
    glint::Vec3f position_;
    glint::Colour radiance_;
    float fadeDistance_ = 0, fadePower_ = 2;
    bool shadowless_ = false, inverseSquare_ = false;
    std::optional<glint::AreaGrid> grid_;
};

constexpr glint::ParamSpec kParams[] = {
    {"position", glint::ParamType::Vec3, "[0, 0, 0]", "light position"},
    {"colour", glint::ParamType::Colour, "[1, 1, 1]", "emitted colour"},
    {"intensity", glint::ParamType::Float, "1", "multiplier of colour"},
    {"fade_distance", glint::ParamType::Float, "0", "distance of POV-Ray fading (0: none)"},
    {"fade_power", glint::ParamType::Float, "2", "exponent of POV-Ray fading"},
    {"inverse_square", glint::ParamType::Bool, "false",
     "physical falloff: intensity in W/sr, irradiance intensity / d^2"},
    {"shadowless", glint::ParamType::Bool, "false", "trace no shadow rays"},
    GLINT_AREA_GRID_PARAMS,
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Light, "point", "point light (POV-Ray light_source)", kParams,
             PointLight::create)
