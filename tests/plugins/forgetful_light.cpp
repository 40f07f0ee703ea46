// SPDX-License-Identifier: Apache-2.0
// A light whose schema declares a parameter its factory never reads, so that a scene giving it
// must fail with the host's "was given but never used" error (kept out of the plugin directory).
#include <glint/glint.h>

#include <limits>

namespace {

class ForgetfulLight final : public glint::Light {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto* light = new ForgetfulLight;
        light->radiance_ = glint::Colour(params.getFloat("intensity"));
        return light;  // "forgotten" is never read
    }
    bool sample(const glint::Vec3f&, glint::Vec2f, glint::LightSample* s) const override {
        s->wi = {0, 1, 0};
        s->distance = std::numeric_limits<float>::infinity();
        s->radiance = radiance_;
        return true;
    }
    float power(const glint::Bounds3f&) const override { return glint::luminance(radiance_); }

  private:
    glint::Colour radiance_;
};

constexpr glint::ParamSpec kParams[] = {
    {"intensity", glint::ParamType::Float, "1", "read by the factory"},
    {"forgotten", glint::ParamType::Float, "0", "declared, never read"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Light, "forgetful_light", "light that never reads one parameter", kParams,
             ForgetfulLight::create)
