// SPDX-License-Identifier: Apache-2.0
/**
 * emissive — a surface that emits light and reflects none (a lamp, a light panel).
 *
 * | parameter | type   | default   | meaning                                           |
 * |-----------|--------|-----------|---------------------------------------------------|
 * | radiance  | colour | [1, 1, 1] | emitted radiance                                  |
 * | intensity | float  | 1         | multiplier of radiance                            |
 * | two_sided | bool   | false     | emit from both sides (else only along the normal) |
 *
 * Triangle meshes made of it are area lights: the path tracer samples them directly and weights
 * what its paths hit against that (multiple importance sampling). One-sided emission leaves along
 * the geometric normal (counter-clockwise winding, or outward for solids). The Whitted integrator
 * shows it as a flat colour (its classic finish: pigment = radiance, ambient 1, nothing else),
 * and does not light other surfaces with it.
 */
#include <glint/glint.h>

#include <cmath>
#include <memory>

namespace {

using glint::Colour;
using glint::Vec3f;

class Emissive final : public glint::Material, public glint::ClassicShading {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto m = std::make_unique<Emissive>();
        m->radiance_ = params.getColour("radiance") * params.getFloat("intensity");
        m->twoSided_ = params.getBool("two_sided");
        const Colour& c = m->radiance_;
        if (!(c.r >= 0 && c.g >= 0 && c.b >= 0) || !std::isfinite(c.maxComponent()))
            params.error("radiance", "radiance times intensity must be finite and not negative");
        return m.release();
    }

    glint::BsdfFlags flags() const override { return glint::BsdfFlags::None; }
    Colour eval(const glint::SurfaceHit&, const Vec3f&, const Vec3f&) const override { return {}; }
    bool sample(const glint::SurfaceHit&, const Vec3f&, float, glint::Vec2f,
                glint::BsdfSample*) const override {
        return false;
    }
    float pdf(const glint::SurfaceHit&, const Vec3f&, const Vec3f&) const override { return 0; }

    bool isEmissive() const override { return !radiance_.isBlack(); }
    Colour emitted(const glint::SurfaceHit&, const Vec3f& wo) const override {
        // wo is local to the shading frame, whose normal ns is on the geometric normal's side.
        if (!twoSided_ && wo.z <= 0) return {};
        return radiance_;
    }

    Colour shadowTransmission(const glint::SurfaceHit&) const override { return {}; }
    bool mayTransmit() const override { return false; }

    const glint::ClassicShading* classicShading() const override { return this; }
    glint::ClassicFinish classic(const glint::SurfaceHit&) const override {
        glint::ClassicFinish f;
        f.pigment = radiance_;
        f.ambient = 1;
        f.diffuse = 0;
        return f;
    }

  private:
    Colour radiance_;
    bool twoSided_ = false;
};

constexpr glint::ParamSpec kParams[] = {
    {"radiance", glint::ParamType::Colour, "[1, 1, 1]", "emitted radiance"},
    {"intensity", glint::ParamType::Float, "1", "multiplier of radiance"},
    {"two_sided", glint::ParamType::Bool, "false", "emit from both sides"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Material, "emissive", "surface that emits light and reflects none",
             kParams, Emissive::create)
