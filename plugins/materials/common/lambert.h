// SPDX-License-Identifier: Apache-2.0
// Lambert's diffuse reflection, two-sided: f = reflectance / pi on the side wo is on.
#pragma once

#include <glint/bsdf.h>
#include <glint/math.h>

#include "sampling.h"

namespace glint::materials {

class Lambert {
  public:
    /// reflectance in [0, 1] per channel: it is the lobe's directional albedo at every wo.
    explicit Lambert(const Colour& reflectance) : reflectance_(reflectance) {}

    const Colour& reflectance() const { return reflectance_; }
    BsdfFlags flags() const {
        return reflectance_.isBlack() ? BsdfFlags::None : BsdfFlags::DiffuseReflection;
    }
    Colour eval(const Vec3f& wo, const Vec3f& wi) const {
        if (!sameHemisphere(wo, wi)) return {};
        return reflectance_ * (1 / kPi);
    }
    /// Cosine-weighted, which makes f |cos| / pdf the reflectance itself. uLobe is not used.
    bool sample(const Vec3f& wo, float /*uLobe*/, Vec2f u, BsdfSample* s) const {
        if (reflectance_.isBlack()) return false;
        Vec3f wi = sampleCosineHemisphere(u);
        if (wo.z < 0) wi = mirrorZ(wi);
        float p = pdf(wo, wi);
        if (!(p > 0)) return false;
        *s = BsdfSample{};
        s->wi = wi;
        s->f = eval(wo, wi);
        s->pdf = p;
        s->flags = BsdfFlags::DiffuseReflection;
        return true;
    }
    float pdf(const Vec3f& wo, const Vec3f& wi) const {
        if (reflectance_.isBlack() || !sameHemisphere(wo, wi)) return 0;
        return absCosTheta(wi) / kPi;
    }

  private:
    Colour reflectance_;
};

}  // namespace glint::materials
