// SPDX-License-Identifier: Apache-2.0
/**
 * directional — light at infinity (parallel rays).
 *
 * | parameter  | type   | default    | meaning                              |
 * |------------|--------|------------|--------------------------------------|
 * | direction  | vec3   | [0, -1, 0] | direction the light travels          |
 * | colour     | colour | [1, 1, 1]  | emitted colour                       |
 * | intensity  | float  | 1          | multiplier of colour                 |
 * | shadowless | bool   | false      | trace no shadow rays                 |
 */
#include <glint/glint.h>

#include <memory>

#include <limits>

namespace {

class DirectionalLight final : public glint::Light {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto l = std::make_unique<DirectionalLight>();
        glint::Vec3f d = params.getRenderVector("direction");
        if (!(glint::length(d) > 0)) params.error("direction", "must not be zero");
        l->towardsLight_ = -glint::normalize(d);
        l->radiance_ = params.getColour("colour") * params.getFloat("intensity");
        l->shadowless_ = params.getBool("shadowless");
        return l.release();
    }

    bool sample(const glint::Vec3f&, glint::Vec2f, glint::LightSample* s) const override {
        s->wi = towardsLight_;
        s->distance = std::numeric_limits<float>::infinity();
        s->radiance = radiance_;
        s->pdf = 1;
        s->delta = true;
        return true;
    }
    float power(const glint::Bounds3f& sceneBounds) const override {
        // Irradiance (pi times the colour) through the disc of the scene's bounding sphere.
        float r =
            sceneBounds.empty() ? 0 : glint::length(sceneBounds.upper - sceneBounds.lower) / 2;
        return glint::kPi * r * r * glint::kPi * glint::luminance(radiance_);
    }
    bool castsShadows() const override { return !shadowless_; }

  private:
    glint::Vec3f towardsLight_;
    glint::Colour radiance_;
    bool shadowless_ = false;
};

constexpr glint::ParamSpec kParams[] = {
    {"direction", glint::ParamType::Vec3, "[0, -1, 0]", "direction the light travels"},
    {"colour", glint::ParamType::Colour, "[1, 1, 1]", "emitted colour"},
    {"intensity", glint::ParamType::Float, "1", "multiplier of colour"},
    {"shadowless", glint::ParamType::Bool, "false", "trace no shadow rays"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Light, "directional", "light at infinity (parallel rays)", kParams,
             DirectionalLight::create)
