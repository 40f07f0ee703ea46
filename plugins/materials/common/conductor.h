// SPDX-License-Identifier: Apache-2.0
// Reflection from a conductor, two-sided (pbrt-v4 ConductorBxDF): a perfect mirror when the
// distribution is effectively smooth, otherwise Torrance-Sparrow microfacet reflection,
//   f = F(wo.wm) D(wm) G(wo, wi) / (4 |cos theta_o| |cos theta_i|),  wm = (wo + wi) / |wo + wi|,
// sampled through the normals visible from wo (VNDF): pdf = D(wo, wm) / (4 wo.wm), the last
// factor the Jacobian of the reflection wi = reflect(wo, wm). Optionally with Kulla and Conty's
// energy compensation (energy_compensation.h): f + f_ms tint, tint from F averaged over the
// hemisphere, sampled as a mixture of the visible normals and the cosine, chosen with
// probabilities in proportion to estimates of the two lobes' albedos at wo, luminance(F(cos
// theta_o)) E(mu_o) and luminance(tint) (1 - E(mu_o)); sample() then returns the whole f and the
// mixture's pdf, so that they are eval()'s and pdf()'s.
#pragma once

#include <glint/bsdf.h>
#include <glint/fresnel.h>
#include <glint/math.h>
#include <glint/microfacet.h>
#include <glint/shading.h>

#include "energy_compensation.h"
#include "sampling.h"

namespace glint::materials {

/// A conductor's Fresnel reflectance from its complex index eta + i k, per channel.
struct ConductorFresnel {
    Colour eta, k;
    Colour operator()(float cosThetaI) const { return fresnelConductor(cosThetaI, eta, k); }
};

/// `Fresnel` maps cos(theta) of the incidence on a microfacet (in [0, 1]) to a reflectance
/// colour: ConductorFresnel for metals; the tests give it others (a reflectance of 1, to measure
/// what the microfacet model alone loses).
template <typename Fresnel>
class MicrofacetConductor {
  public:
    MicrofacetConductor(const TrowbridgeReitz& distribution, const Fresnel& fresnel,
                        bool energyCompensation = false)
        : distrib_(distribution), fresnel_(fresnel) {
        if (energyCompensation)
            compensation_ = EnergyCompensation(distrib_, hemisphericalAverage(fresnel_));
    }

    BsdfFlags flags() const {
        return distrib_.effectivelySmooth() ? BsdfFlags::SpecularReflection
                                            : BsdfFlags::GlossyReflection;
    }

    Colour eval(Vec3f wo, Vec3f wi) const {
        if (distrib_.effectivelySmooth() || !sameHemisphere(wo, wi)) return {};
        if (wo.z < 0) {
            wo = mirrorZ(wo);
            wi = mirrorZ(wi);
        }
        // wo and wi are both above the surface, so wo + wi is not zero.
        Vec3f wm = normalize(wo + wi);
        Colour f =
            fresnel_(dot(wo, wm)) * (distrib_.D(wm) * distrib_.G(wo, wi) / (4 * wo.z * wi.z));
        return f + compensation_.eval(wo.z, wi.z);
    }

    bool sample(const Vec3f& wo, float uLobe, Vec2f u, BsdfSample* s) const {
        if (wo.z == 0) return false;
        if (compensation_.active()) return sampleCompensated(wo, uLobe, u, s);
        Vec3f w = wo.z < 0 ? mirrorZ(wo) : wo;
        Vec3f wi;
        *s = BsdfSample{};
        if (distrib_.effectivelySmooth()) {
            wi = {-w.x, -w.y, w.z};
            s->f = fresnel_(w.z) * (1 / w.z);
            s->pdf = 1;
            s->flags = BsdfFlags::SpecularReflection;
        } else {
            Vec3f wm = distrib_.sampleVisibleNormal(w, u);
            wi = reflect(w, wm);
            float cosM = dot(w, wm);
            if (wi.z <= 0 || cosM <= 0) return false;  // reflected into the surface
            s->pdf = distrib_.pdf(w, wm) / (4 * cosM);
            if (!(s->pdf > 0)) return false;
            s->f = fresnel_(cosM) * (distrib_.D(wm) * distrib_.G(w, wi) / (4 * w.z * wi.z));
            s->flags = BsdfFlags::GlossyReflection;
        }
        s->wi = wo.z < 0 ? mirrorZ(wi) : wi;
        return true;
    }

    float pdf(Vec3f wo, Vec3f wi) const {
        if (distrib_.effectivelySmooth() || !sameHemisphere(wo, wi)) return 0;
        if (wo.z < 0) {
            wo = mirrorZ(wo);
            wi = mirrorZ(wi);
        }
        return pdfUpper(wo, wi, compensatedProbability(wo.z));
    }

    const TrowbridgeReitz& distribution() const { return distrib_; }
    const Fresnel& fresnel() const { return fresnel_; }
    const EnergyCompensation& compensation() const { return compensation_; }

  private:
    // The probability of sampling the compensation lobe at cos theta_o (see the header comment).
    float compensatedProbability(float cosO) const {
        if (!compensation_.active()) return 0;
        float lost = compensation_.lost(cosO);
        float single = luminance(fresnel_(cosO)) * (1 - lost);
        float multiple = luminance(compensation_.albedo(cosO));
        return multiple > 0 ? multiple / (single + multiple) : 0;
    }

    // The mixture's density, wo and wi above the surface.
    float pdfUpper(const Vec3f& wo, const Vec3f& wi, float pMultiple) const {
        Vec3f wm = normalize(wo + wi);
        float cosM = dot(wo, wm);
        float single = cosM > 0 ? distrib_.pdf(wo, wm) / (4 * cosM) : 0;
        return (1 - pMultiple) * single + pMultiple * wi.z / kPi;
    }

    bool sampleCompensated(const Vec3f& wo, float uLobe, Vec2f u, BsdfSample* s) const {
        Vec3f w = wo.z < 0 ? mirrorZ(wo) : wo;
        float p = compensatedProbability(w.z);
        Vec3f wi =
            uLobe < p ? sampleCosineHemisphere(u) : reflect(w, distrib_.sampleVisibleNormal(w, u));
        if (wi.z <= 0) return false;  // reflected into the surface, or on the horizon
        *s = BsdfSample{};
        s->f = eval(w, wi);
        s->pdf = pdfUpper(w, wi, p);
        s->flags = BsdfFlags::GlossyReflection;
        s->wi = wo.z < 0 ? mirrorZ(wi) : wi;
        return s->pdf > 0;
    }

    TrowbridgeReitz distrib_;
    Fresnel fresnel_;
    EnergyCompensation compensation_;
};

using Conductor = MicrofacetConductor<ConductorFresnel>;

}  // namespace glint::materials
