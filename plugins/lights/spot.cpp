// SPDX-License-Identifier: Apache-2.0
/**
 * spot — spotlight (POV-Ray spotlight).
 *
 * | parameter  | type   | default    | meaning                                              |
 * |------------|--------|------------|------------------------------------------------------|
 * | position   | vec3   | [0, 0, 0]  | light position                                       |
 * | point_at   | vec3   | [0, -1, 0] | point the cone's axis passes through                 |
 * | colour     | colour | [1, 1, 1]  | emitted colour                                       |
 * | intensity  | float  | 1          | multiplier of colour                                 |
 * | radius     | float  | 30         | half-angle (degrees) of the fully lit cone, <= 180   |
 * | falloff    | float  | 45         | half-angle where the light reaches zero (radius-180) |
 * | tightness  | float  | 0          | extra cos(angle)^tightness attenuation               |
 * | fade_distance | float | 0        | 0: no falloff (POV-Ray default); else see fade_power |
 * | fade_power | float  | 2          | attenuation 2 / (1 + (d / fade_distance)^fade_power) |
 * | inverse_square | bool | false    | physical falloff: intensity in W/sr, 1/d^2           |
 * | shadowless | bool   | false      | trace no shadow rays                                 |
 * | area_axis1 | vec3   | [0, 0, 0]  | area_light: the shadow grid's first side (zero: none)|
 * | area_axis2 | vec3   | [0, 0, 0]  | area_light: its second side                          |
 * | area_size1 | int    | 1          | area_light: points along area_axis1 (1 to 1024)      |
 * | area_size2 | int    | 1          | area_light: points along area_axis2 (1 to 1024)      |
 * | area_adaptive | int | 0          | area_light: levels subdivided before corners must differ |
 * | area_circular | bool | false     | area_light: the grid squeezed into a disc            |
 * | area_orient | bool  | false      | area_light: the grid turned square to each lit point |
 *
 * Between radius and falloff the intensity follows a smooth Hermite step in the cosine, as
 * POV-Ray's does; as POV-Ray's, a spotlight lights nothing more than 90 degrees off its axis,
 * even with a falloff past 90.
 * Like POV-Ray's, a spotlight does not fall off with distance unless fade_distance is given
 * (POV-Ray's fading, as the point light's) or inverse_square makes it a physical one (glTF's spot
 * lights are). The area_* parameters give it POV-Ray's area_light, as for the point light.
 */
#include <glint/glint.h>
#include <glint/light_parts.h>

#include "common/area_grid_params.h"

#include <algorithm>
#include <memory>
#include <optional>

#include <cmath>

namespace {

class SpotLight final : public glint::Light, public glint::LightParts {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto l = std::make_unique<SpotLight>();
        l->position_ = params.getRenderPoint("position");
        glint::Vec3f axis = params.getRenderPoint("point_at") - l->position_;
        if (!(glint::length(axis) > 0)) params.error("point_at", "must differ from position");
        l->axis_ = glint::normalize(axis);
        l->radiance_ = params.getColour("colour") * params.getFloat("intensity");
        float radius = params.getFloat("radius"), falloff = params.getFloat("falloff");
        // Cones wider than a hemisphere are POV-Ray's too: the step is in the cosine.
        if (!(radius >= 0 && radius <= 180))
            params.error("radius", "must be from 0 to 180 degrees");
        if (!(falloff >= radius && falloff <= 180))
            params.error("falloff", "must be from radius to 180 degrees");
        l->cosRadius_ = std::cos(glint::radians(radius));
        l->cosFalloff_ = std::cos(glint::radians(falloff));
        l->tightness_ = params.getFloat("tightness");
        if (l->tightness_ < 0) params.error("tightness", "must not be negative");
        l->shadowless_ = params.getBool("shadowless");
        l->grid_ = glint::lights::readAreaGrid(params, l->position_);
        l->inverseSquare_ = params.getBool("inverse_square");
        l->fadeDistance_ = params.getFloat("fade_distance");
        l->fadePower_ = params.getFloat("fade_power");
        if (l->fadeDistance_ < 0) params.error("fade_distance", "must not be negative");
        if (l->inverseSquare_ && l->fadeDistance_ > 0)
            params.error("fade_distance", "does not apply with inverse_square");
        return l.release();
    }

    bool sample(const glint::Vec3f& p, glint::Vec2f, glint::LightSample* s) const override {
        glint::Vec3f d = position_ - p;
        float dist = glint::length(d);
        if (!(dist > 0)) return false;
        s->wi = d / dist;
        float cosAngle = glint::dot(-s->wi, axis_);
        // POV-Ray's spotlights light nothing behind them, whatever their falloff.
        if (cosAngle <= std::max(cosFalloff_, 0.f)) return false;
        float k = 1;
        if (cosAngle < cosRadius_) {
            float t = (cosAngle - cosFalloff_) / (cosRadius_ - cosFalloff_);
            k = t * t * (3 - 2 * t);
        }
        if (tightness_ > 0) k *= std::pow(cosAngle, tightness_);
        s->distance = dist;
        s->radiance = radiance_ * k;
        // LightSample::radiance of a delta light is its irradiance over pi.
        if (inverseSquare_)
            s->radiance *= 1 / (glint::kPi * dist * dist);
        else if (fadeDistance_ > 0)
            s->radiance *= 2 / (1 + std::pow(dist / fadeDistance_, fadePower_));
        s->pdf = 1;
        s->delta = true;
        s->grid = grid_ ? &*grid_ : nullptr;
        return true;
    }
    float power(const glint::Bounds3f&) const override {
        // The solid angle out to halfway through the falloff, at the light's radiant intensity (a
        // POV-Ray light's is pi times its colour): an estimate for choosing lights, not a
        // measure.
        float cosMid = (cosRadius_ + cosFalloff_) / 2;
        float intensity = glint::luminance(radiance_) * (inverseSquare_ ? 1 : glint::kPi);
        return 2 * glint::kPi * (1 - cosMid) * intensity;
    }
    bool castsShadows() const override { return !shadowless_; }

    // For a light BVH (pbrt-v4's SpotLight::Bounds): a point whose "normals" are the fully lit
    // cone, from whose edge light spreads out to the falloff angle.
    uint32_t partCount() const override { return 1; }
    glint::LightBounds partBounds(uint32_t) const override {
        glint::LightBounds b;
        b.bounds = {position_, position_};
        b.phi = power({});
        b.w = glint::normalize(axis_);
        b.cosThetaO = cosRadius_;
        b.cosThetaE = std::cos(std::acos(std::clamp(cosFalloff_, -1.f, 1.f)) -
                               std::acos(std::clamp(cosRadius_, -1.f, 1.f)));
        return b;
    }
    bool samplePart(uint32_t, const glint::Vec3f& p, glint::Vec2f u,
                    glint::LightSample* s) const override {
        return sample(p, u, s);
    }
    uint32_t partOf(const glint::SurfaceHit&) const override { return 0; }
    float pdfOfHitInPart(const glint::Vec3f&, const glint::SurfaceHit&) const override { return 0; }

  private:
    glint::Vec3f position_, axis_;
    glint::Colour radiance_;
    float cosRadius_ = 1, cosFalloff_ = 0, tightness_ = 0, fadeDistance_ = 0, fadePower_ = 2;
    bool shadowless_ = false, inverseSquare_ = false;
    std::optional<glint::AreaGrid> grid_;
};

constexpr glint::ParamSpec kParams[] = {
    {"position", glint::ParamType::Vec3, "[0, 0, 0]", "light position"},
    {"point_at", glint::ParamType::Vec3, "[0, -1, 0]", "point the cone's axis passes through"},
    {"colour", glint::ParamType::Colour, "[1, 1, 1]", "emitted colour"},
    {"intensity", glint::ParamType::Float, "1", "multiplier of colour"},
    {"radius", glint::ParamType::Float, "30", "half-angle of the fully lit cone, degrees"},
    {"falloff", glint::ParamType::Float, "45", "half-angle where the light reaches zero, degrees"},
    {"tightness", glint::ParamType::Float, "0", "extra cos(angle)^tightness attenuation"},
    {"fade_distance", glint::ParamType::Float, "0", "distance of POV-Ray fading (0: none)"},
    {"fade_power", glint::ParamType::Float, "2", "exponent of POV-Ray fading"},
    {"inverse_square", glint::ParamType::Bool, "false",
     "physical falloff: intensity in W/sr, irradiance intensity / d^2"},
    {"shadowless", glint::ParamType::Bool, "false", "trace no shadow rays"},
    GLINT_AREA_GRID_PARAMS,
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Light, "spot", "spotlight (POV-Ray spotlight)", kParams,
             SpotLight::create)
