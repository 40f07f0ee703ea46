// SPDX-License-Identifier: Apache-2.0
// glTF 2.0's metallic-roughness material (glTF 2.0 specification, Appendix B), two-sided, with
// KHR_materials_ior and KHR_materials_transmission (thin-walled: no KHR_materials_volume):
//
//   material       = mix(dielectric_brdf, metal_brdf, metallic)
//   metal_brdf     = conductor_fresnel(f0 = base_colour, specular_brdf(alpha))
//   dielectric     = fresnel_mix(ior, base = mix(diffuse_brdf(base_colour),
//                                                specular_btdf(alpha) * base_colour, transmission),
//                                layer = specular_brdf(alpha))
//
// with alpha = roughness^2, specular_brdf = D G / (4 |cos theta_o| |cos theta_i|) (GGX and the
// height-correlated Smith G), the Fresnel terms Schlick's at |V.H|, with f0 = base colour for
// the metal and ((ior - 1) / (ior + 1))^2 for the dielectric (KHR_materials_specular scales it by
// specular_colour and specular, and its grazing value 1 by specular), and specular_btdf the
// specular lobe mirrored through the tangent plane (thin-walled: the transmitted light leaves
// undeviated, so the half vector is that of wo and wi mirrored back above the surface). Schlick's
// term being linear in f0, the two specular layers are one lobe with f0 = mix(f0_dielectric, base,
// metallic):
//
//   f = (1 - F_d) (1 - metallic) (1 - transmission) base / pi + F(f0) specular   (reflection)
//   f = (1 - F_d) (1 - metallic) transmission base specular_btdf                 (transmission)
//
// The model is the specification's: it does not conserve energy exactly (the diffuse term is
// weighted by 1 - F at the half vector, not by what the specular lobe leaves).
//
// With energyCompensation, the metal part gets Kulla and Conty's multiple-scattering lobe
// (energy_compensation.h), the light its single-scattering specular lobe loses:
//
//   f += metallic tint(Favg) (1 - E(mu_o)) (1 - E(mu_i)) / (pi (1 - Eavg)),
//
// with Favg = f0 + (1 - f0) / 21 the hemispherical average of Schlick's term from f0 = base. The
// dielectric's specular layer gets none: fresnel_mix already weights the base by 1 - F at the half
// vector, more than the layer takes at grazing incidence, and returning the layer's loss on top
// would brighten what is already too bright there.
//
// Sampling picks a lobe with a probability proportional to an estimate of its albedo at wo,
// taking the microfacet normal to be the shading normal (V.H = cos theta_o): specular
// luminance(F(f0)), diffuse (1 - F_d) luminance((1 - metallic) (1 - transmission) base),
// transmission (1 - F_d) luminance((1 - metallic) transmission base), with F and F_d at
// cos theta_o, and the compensation lobe its albedo metallic luminance(tint) (1 - E(mu_o)).
// The specular lobes sample the visible normals; the diffuse and compensation ones the cosine.
// sample() returns the whole f and the mixture pdf of the lobes (one-sample MIS), so its f and
// pdf are eval()'s and pdf()'s; a smooth surface (alpha below TrowbridgeReitz::kSmoothAlpha)
// has delta specular lobes instead, which only sample() reaches.
#pragma once

#include <glint/bsdf.h>
#include <glint/fresnel.h>
#include <glint/math.h>
#include <glint/microfacet.h>
#include <glint/shading.h>
#include <algorithm>

#include "energy_compensation.h"
#include "sampling.h"

namespace glint::materials {

struct PbrParameters {
    Colour baseColour{0.8f, 0.8f, 0.8f};
    float metallic = 0;
    /// glTF's perceptual roughness: alpha = roughness^2.
    float roughness = 0.5f;
    /// Index of refraction of the dielectric part (KHR_materials_ior); >= 1.
    float ior = 1.5f;
    /// Share of the dielectric part's base that is transmitted (KHR_materials_transmission).
    float transmission = 0;
    /// KHR_materials_specular: the dielectric's Fresnel goes from
    /// f0 = min(dielectricF0(ior) specularColour, 1) specular to f90 = specular.
    float specular = 1;
    Colour specularColour{1, 1, 1};
    /// Kulla and Conty's multiple-scattering lobe for the metal part (the pbr plugin's default
    /// is on; here it is off, the specification's model).
    bool energyCompensation = false;
    /// KHR_materials_clearcoat: the coat's weight and perceptual roughness (common/clearcoat.h
    /// lays the coat over this lobe; Pbr itself does not read them).
    float clearcoat = 0;
    float clearcoatRoughness = 0;
};

/// Schlick's Fresnel from f0 to f90 (KHR_materials_specular's generalisation).
inline Colour fresnelSchlick(float cosTheta, const Colour& f0, const Colour& f90) {
    float m = std::clamp(1 - std::abs(cosTheta), 0.f, 1.f);
    float m2 = m * m, m5 = m2 * m2 * m;
    return {f0.r + (f90.r - f0.r) * m5, f0.g + (f90.g - f0.g) * m5, f0.b + (f90.b - f0.b) * m5};
}

class Pbr {
  public:
    explicit Pbr(const PbrParameters& p)
        : distrib_(roughnessToAlpha(p.roughness)),
          f0Dielectric_(dielectricSpecularF0(p)),
          f90Dielectric_(p.specular),
          f0_(f0Dielectric_ * (1 - p.metallic) + p.baseColour * p.metallic),
          f90_(Colour(f90Dielectric_ * (1 - p.metallic) + p.metallic)),
          diffuse_(p.baseColour * ((1 - p.metallic) * (1 - p.transmission))),
          transmitted_(p.baseColour * ((1 - p.metallic) * p.transmission)) {
        if (p.energyCompensation)
            metalCompensation_ =
                EnergyCompensation(distrib_, schlickAverage(p.baseColour, Colour(1)), p.metallic);
    }

    BsdfFlags flags() const {
        BsdfFlags f = BsdfFlags::Reflection |
                      (distrib_.effectivelySmooth() ? BsdfFlags::Specular : BsdfFlags::Glossy);
        if (!diffuse_.isBlack()) f = f | BsdfFlags::Diffuse;
        if (!transmitted_.isBlack()) f = f | BsdfFlags::Transmission;
        return f;
    }

    Colour eval(Vec3f wo, Vec3f wi) const {
        if (wo.z == 0 || wi.z == 0) return {};
        if (wo.z < 0) {
            wo = mirrorZ(wo);
            wi = mirrorZ(wi);
        }
        bool transmit = wi.z < 0;
        Vec3f wr = transmit ? mirrorZ(wi) : wi;
        Vec3f wm = normalize(wo + wr);
        float cosH = dot(wo, wm);
        float notFd = 1 - dielectricFresnel(cosH);
        float specular = distrib_.D(wm) * distrib_.G(wo, wr) / (4 * wo.z * wr.z);
        if (transmit) return transmitted_ * (notFd * specular);
        return diffuse_ * (notFd / kPi) + fresnelSchlick(cosH, f0_, f90_) * specular +
               metalCompensation_.eval(wo.z, wr.z);
    }

    bool sample(const Vec3f& wo, float uLobe, Vec2f u, BsdfSample* s) const {
        if (wo.z == 0) return false;
        Vec3f w = wo.z < 0 ? mirrorZ(wo) : wo;
        LobeProbabilities p = lobeProbabilities(w.z);
        float toTransmission = p.specular + p.diffuse + p.transmission;
        int lobe = uLobe < p.specular               ? 0
                   : uLobe < p.specular + p.diffuse ? 1
                   : uLobe < toTransmission         ? 2
                                                    : 3;
        // Rounding can leave uLobe past the sum of the others: it then means the last lobe.
        if (lobe == 3 && !(p.multiple > 0)) lobe = 2;
        if (lobe == 2 && !(p.transmission > 0)) lobe = p.diffuse > 0 ? 1 : 0;
        if (!(toTransmission + p.multiple > 0)) return false;
        *s = BsdfSample{};
        Vec3f wi;
        bool smooth = distrib_.effectivelySmooth();
        if (lobe == 1 || lobe == 3) {
            wi = sampleCosineHemisphere(u);
            s->flags = lobe == 1 ? BsdfFlags::DiffuseReflection : BsdfFlags::GlossyReflection;
        } else if (smooth) {
            if (lobe == 0) {
                wi = {-w.x, -w.y, w.z};
                s->f = fresnelSchlick(w.z, f0_, f90_) * (1 / w.z);
                s->pdf = p.specular;
                s->flags = BsdfFlags::SpecularReflection;
            } else {
                wi = -w;
                s->f = transmitted_ * ((1 - dielectricFresnel(w.z)) / w.z);
                s->pdf = p.transmission;
                s->flags = BsdfFlags::SpecularTransmission;
            }
            s->wi = wo.z < 0 ? mirrorZ(wi) : wi;
            return s->pdf > 0;
        } else {
            Vec3f wm = distrib_.sampleVisibleNormal(w, u);
            wi = reflect(w, wm);
            if (wi.z <= 0) return false;
            if (lobe == 2) wi = mirrorZ(wi);
            s->flags = lobe == 0 ? BsdfFlags::GlossyReflection : BsdfFlags::GlossyTransmission;
        }
        if (wi.z == 0) return false;  // on the horizon: no f, no density
        s->f = eval(w, wi);
        s->pdf = pdfUpper(w, wi, p);
        s->wi = wo.z < 0 ? mirrorZ(wi) : wi;
        return s->pdf > 0;
    }

    float pdf(Vec3f wo, Vec3f wi) const {
        if (wo.z == 0 || wi.z == 0) return 0;
        if (wo.z < 0) {
            wo = mirrorZ(wo);
            wi = mirrorZ(wi);
        }
        return pdfUpper(wo, wi, lobeProbabilities(wo.z));
    }

    /// The estimate of the lobes' albedo at cos theta_o that sampling weighs them by (see the
    /// top of this file): what a layer above weighs this one by against itself.
    float albedoEstimate(float cosO) const {
        float c = std::abs(cosO), notFd = 1 - dielectricFresnel(c);
        return luminance(fresnelSchlick(c, f0_, f90_)) +
               notFd * (luminance(diffuse_) + luminance(transmitted_));
    }

    /// Reflectance at normal incidence of the specular lobe, mix(f0_dielectric, base, metallic).
    const Colour& f0() const { return f0_; }
    const TrowbridgeReitz& distribution() const { return distrib_; }

  private:
    struct LobeProbabilities {
        float specular = 0, diffuse = 0, transmission = 0, multiple = 0;
    };

    LobeProbabilities lobeProbabilities(float cosO) const {
        float notFd = 1 - dielectricFresnel(cosO);
        LobeProbabilities p{luminance(fresnelSchlick(cosO, f0_, f90_)), notFd * luminance(diffuse_),
                            notFd * luminance(transmitted_),
                            luminance(metalCompensation_.albedo(cosO))};
        float sum = p.specular + p.diffuse + p.transmission + p.multiple;
        if (!(sum > 0)) return {};
        return {p.specular / sum, p.diffuse / sum, p.transmission / sum, p.multiple / sum};
    }

    // The density of the non-delta lobes' mixture, wo above the surface.
    float pdfUpper(const Vec3f& wo, const Vec3f& wi, const LobeProbabilities& p) const {
        bool transmit = wi.z < 0;
        float pdf = transmit ? 0 : (p.diffuse + p.multiple) * wi.z / kPi;
        if (distrib_.effectivelySmooth()) return pdf;
        Vec3f wr = transmit ? mirrorZ(wi) : wi;
        Vec3f wm = normalize(wo + wr);
        float cosM = dot(wo, wm);
        if (cosM <= 0) return pdf;
        return pdf + (transmit ? p.transmission : p.specular) * distrib_.pdf(wo, wm) / (4 * cosM);
    }

    static Colour dielectricSpecularF0(const PbrParameters& p) {
        Colour f0 = p.specularColour * dielectricF0(p.ior);
        return Colour(std::min(f0.r, 1.f), std::min(f0.g, 1.f), std::min(f0.b, 1.f)) * p.specular;
    }
    // The share of light the dielectric's specular layer takes from its base: the largest
    // channel of its Fresnel, as KHR_materials_specular weights the base (1 - max(F)).
    float dielectricFresnel(float cos) const {
        return fresnelSchlick(cos, f0Dielectric_, Colour(f90Dielectric_)).maxComponent();
    }

    TrowbridgeReitz distrib_;
    Colour f0Dielectric_;
    float f90Dielectric_;
    Colour f0_, f90_, diffuse_, transmitted_;
    EnergyCompensation metalCompensation_;
};

}  // namespace glint::materials
