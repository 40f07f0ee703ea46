// SPDX-License-Identifier: Apache-2.0
/**
 * environment — light arriving from every direction at infinity, of one radiance.
 *
 * | parameter | type   | default   | meaning                   |
 * |-----------|--------|-----------|---------------------------|
 * | colour    | colour | [1, 1, 1] | radiance from every angle |
 * | intensity | float  | 1         | multiplier of colour      |
 *
 * A ray that leaves the scene sees it (the path tracer weights what it sees against sampling it,
 * and the scene's background is not added where an environment is). It is sampled uniformly
 * over the sphere of directions: for a constant radiance every direction is as bright as every
 * other, and the BSDF's own sampling covers what the cosine favours, through MIS.
 */
#include <glint/glint.h>

#include <cmath>
#include <limits>
#include <memory>

namespace {

using glint::Colour;
using glint::Vec3f;

class EnvironmentLight final : public glint::Light {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto l = std::make_unique<EnvironmentLight>();
        l->radiance_ = params.getColour("colour") * params.getFloat("intensity");
        const Colour& c = l->radiance_;
        if (!(c.r >= 0 && c.g >= 0 && c.b >= 0) || !std::isfinite(c.maxComponent()))
            params.error("colour", "colour times intensity must be finite and not negative");
        return l.release();
    }

    bool sample(const Vec3f&, glint::Vec2f u, glint::LightSample* s) const override {
        float z = 1 - 2 * u.x;
        float r = std::sqrt(std::max(0.f, 1 - z * z));
        float phi = 2 * glint::kPi * u.y;
        s->wi = {r * std::cos(phi), r * std::sin(phi), z};
        s->distance = std::numeric_limits<float>::infinity();
        s->radiance = radiance_;
        s->pdf = 1 / (4 * glint::kPi);
        s->delta = false;
        return true;
    }
    float pdf(const Vec3f&, const Vec3f&) const override { return 1 / (4 * glint::kPi); }
    bool isInfinite() const override { return true; }
    Colour radiance(const glint::Ray&) const override { return radiance_; }
    // pbrt-v4's UniformInfiniteLight::Phi: the radiance over the sphere of directions, through
    // the disc of the scene's bounding sphere.
    float power(const glint::Bounds3f& sceneBounds) const override {
        float radius = 0;
        if (!sceneBounds.empty()) radius = glint::length(sceneBounds.upper - sceneBounds.lower) / 2;
        return 4 * glint::kPi * glint::kPi * radius * radius * glint::luminance(radiance_);
    }

  private:
    Colour radiance_;
};

constexpr glint::ParamSpec kParams[] = {
    {"colour", glint::ParamType::Colour, "[1, 1, 1]", "radiance from every angle"},
    {"intensity", glint::ParamType::Float, "1", "multiplier of colour"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Light, "environment", "uniform light from every direction", kParams,
             EnvironmentLight::create)
