// SPDX-License-Identifier: Apache-2.0
// A dielectric boundary (glass, water), two-sided, of relative index eta = n_inside / n_outside,
// where "inside" is below the surface (wo.z < 0): pbrt-v4's DielectricBxDF, smooth or rough, and
// a thin-walled sheet (pbrt-v4's ThinDielectricBxDF, made rough here).
//
// Transport convention: f is that of pbrt-v4's TransportMode::Radiance without its factor
// 1 / eta'^2 on transmission (eta' the relative index crossed, BsdfSample::eta). That factor is
// the compression of radiance into the narrower cone of the denser medium; without it f
// conserves energy (smooth: the reflected and transmitted fractions are R and 1 - R), and a path
// that enters a medium and leaves it again, as every camera path through a closed object does,
// carries exactly what it would with the factor (eta'^2 on the way in, 1 / eta'^2 on the way
// out). The integrator applies nothing extra; only radiance seen or emitted from inside a medium
// (a camera or a light under water) lacks the factor. Without it f(wo, wi) = eta'^2 f(wi, wo)
// across the boundary, eta' that of wo -> wi.
#pragma once

#include <glint/bsdf.h>
#include <glint/math.h>
#include <glint/microfacet.h>
#include <glint/shading.h>

#include "sampling.h"

#include <cmath>

namespace glint::materials {

/// fresnelDielectric for a boundary of relative index eta (inside over outside) seen from either
/// side: cosThetaI against the upper normal, negative from inside (pbrt-v4 FrDielectric).
inline float fresnelDielectricTwoSided(float cosThetaI, float eta) {
    return cosThetaI < 0 ? fresnelDielectric(-cosThetaI, 1 / eta)
                         : fresnelDielectric(cosThetaI, eta);
}

/// refract() for wo on either side of the boundary with normal n (on the outside) and relative
/// index eta: *etap is the relative index crossed, n_transmitted / n_incident.
inline bool refractTwoSided(const Vec3f& wo, Vec3f n, float eta, Vec3f* wt, float* etap) {
    if (dot(wo, n) < 0) {
        eta = 1 / eta;
        n = -n;
    }
    *etap = eta;
    return refract(wo, n, eta, wt);
}

class Dielectric {
  public:
    /// eta > 0; eta = 1 is no boundary: the light passes straight through.
    Dielectric(float eta, const TrowbridgeReitz& distribution)
        : eta_(eta), distrib_(distribution) {}

    bool isSpecular() const { return eta_ == 1 || distrib_.effectivelySmooth(); }

    BsdfFlags flags() const {
        BsdfFlags f =
            eta_ == 1 ? BsdfFlags::Transmission : BsdfFlags::Reflection | BsdfFlags::Transmission;
        return f | (isSpecular() ? BsdfFlags::Specular : BsdfFlags::Glossy);
    }

    Colour eval(const Vec3f& wo, const Vec3f& wi) const {
        Vec3f wm;
        float etap;
        if (!halfVector(wo, wi, &wm, &etap)) return {};
        float cosO = wo.z, cosI = wi.z;
        float F = fresnelDielectricTwoSided(dot(wo, wm), eta_);
        float dg = distrib_.D(wm) * distrib_.G(wo, wi);
        if (etap == 1) return Colour(dg * F / std::abs(4 * cosI * cosO));
        float denom = sqr(dot(wi, wm) + dot(wo, wm) / etap) * cosI * cosO;
        if (denom == 0) return {};
        return Colour(dg * (1 - F) * std::abs(dot(wi, wm) * dot(wo, wm) / denom));
    }

    /// Picks reflection with probability R, the Fresnel reflectance (of the microfacet wm that it
    /// samples first when rough), transmission otherwise: f |cos| / pdf is then 1 for a smooth
    /// boundary and G(wo, wi) / G1(wo) for a rough one.
    bool sample(const Vec3f& wo, float uLobe, Vec2f u, BsdfSample* s) const {
        if (wo.z == 0) return false;
        *s = BsdfSample{};
        if (isSpecular()) {
            float R = fresnelDielectricTwoSided(wo.z, eta_), T = 1 - R;
            if (uLobe < R) {
                s->wi = {-wo.x, -wo.y, wo.z};
                s->f = Colour(R / absCosTheta(s->wi));
                s->pdf = R;
                s->flags = BsdfFlags::SpecularReflection;
                return true;
            }
            if (!refractTwoSided(wo, {0, 0, 1}, eta_, &s->wi, &s->eta) || s->wi.z == 0)
                return false;
            s->f = Colour(T / absCosTheta(s->wi));
            s->pdf = T;
            s->flags = BsdfFlags::SpecularTransmission;
            return true;
        }
        Vec3f wm = distrib_.sampleVisibleNormal(wo, u);
        float cosOM = dot(wo, wm);
        float R = fresnelDielectricTwoSided(cosOM, eta_), T = 1 - R;
        float cosO = wo.z;
        if (uLobe < R) {
            Vec3f wi = reflect(wo, wm);
            if (!sameHemisphere(wo, wi) || cosOM == 0) return false;
            s->wi = wi;
            s->pdf = distrib_.pdf(wo, wm) / (4 * std::abs(cosOM)) * R;
            s->f = Colour(distrib_.D(wm) * distrib_.G(wo, wi) * R / std::abs(4 * wi.z * cosO));
            s->flags = BsdfFlags::GlossyReflection;
        } else {
            Vec3f wi;
            float etap;
            if (!refractTwoSided(wo, wm, eta_, &wi, &etap)) return false;
            if (sameHemisphere(wo, wi) || wi.z == 0) return false;
            float cosIM = dot(wi, wm);
            float denom = sqr(cosIM + cosOM / etap);
            if (denom == 0) return false;
            s->wi = wi;
            s->pdf = distrib_.pdf(wo, wm) * (std::abs(cosIM) / denom) * T;
            s->f = Colour(T * distrib_.D(wm) * distrib_.G(wo, wi) *
                          std::abs(cosIM * cosOM / (wi.z * cosO * denom)));
            s->flags = BsdfFlags::GlossyTransmission;
            s->eta = etap;
        }
        return s->pdf > 0;
    }

    float pdf(const Vec3f& wo, const Vec3f& wi) const {
        Vec3f wm;
        float etap;
        if (!halfVector(wo, wi, &wm, &etap)) return 0;
        float cosOM = dot(wo, wm), cosIM = dot(wi, wm);
        float R = fresnelDielectricTwoSided(cosOM, eta_), T = 1 - R;
        if (etap == 1) return cosOM == 0 ? 0 : distrib_.pdf(wo, wm) / (4 * std::abs(cosOM)) * R;
        float denom = sqr(cosIM + cosOM / etap);
        if (denom == 0) return 0;
        return distrib_.pdf(wo, wm) * (std::abs(cosIM) / denom) * T;
    }

    float eta() const { return eta_; }
    const TrowbridgeReitz& distribution() const { return distrib_; }

  private:
    static float sqr(float x) { return x * x; }

    // The microfacet normal that takes wo to wi (the generalised half vector wo + etap wi, on
    // the upper side) and the relative index etap crossed, 1 for reflection; false when none
    // does, or it faces away from either direction (pbrt-v4 discards those), or the boundary is
    // specular (no density).
    bool halfVector(const Vec3f& wo, const Vec3f& wi, Vec3f* wm, float* etap) const {
        if (isSpecular()) return false;
        float cosO = wo.z, cosI = wi.z;
        if (cosO == 0 || cosI == 0) return false;
        *etap = cosO * cosI > 0 ? 1 : (cosO > 0 ? eta_ : 1 / eta_);
        Vec3f m = wi * *etap + wo;
        if (dot(m, m) == 0) return false;
        *wm = faceForward(normalize(m), Vec3f{0, 0, 1});
        return dot(*wm, wi) * cosI >= 0 && dot(*wm, wo) * cosO >= 0;
    }

    float eta_;
    TrowbridgeReitz distrib_;
};

/// A thin sheet of dielectric (a window pane, a soap film, glTF's thin-walled transmission): two
/// boundaries so close that light leaves where it entered, undeviated. Its reflectance counts
/// every bounce between them, incoherently: R = r + t^2 r / (1 - r^2) = 2 r / (1 + r) for the
/// reflectance r of one boundary, t = 1 - r; T = 1 - R (pbrt-v4 ThinDielectricBxDF). When rough,
/// the sheet reflects as a microfacet lobe of the same roughness on both faces, and transmits
/// that lobe mirrored through the tangent plane: straight through when smooth. Both faces see the
/// same outside medium, so the sheet is symmetric and reciprocal, and BsdfSample::eta is 1.
class ThinDielectric {
  public:
    ThinDielectric(float eta, const TrowbridgeReitz& distribution)
        : eta_(eta), distrib_(distribution) {}

    bool isSpecular() const { return eta_ == 1 || distrib_.effectivelySmooth(); }

    BsdfFlags flags() const {
        if (eta_ == 1) return BsdfFlags::SpecularTransmission;
        return BsdfFlags::Reflection | BsdfFlags::Transmission |
               (isSpecular() ? BsdfFlags::Specular : BsdfFlags::Glossy);
    }

    /// Reflectance of the sheet at incidence cosTheta on one face.
    float reflectance(float cosTheta) const {
        float r = fresnelDielectric(std::abs(cosTheta), eta_);
        return 2 * r / (1 + r);
    }

    Colour eval(Vec3f wo, Vec3f wi) const {
        if (isSpecular() || wo.z == 0 || wi.z == 0) return {};
        if (wo.z < 0) {
            wo = mirrorZ(wo);
            wi = mirrorZ(wi);
        }
        bool transmit = wi.z < 0;
        Vec3f wr = transmit ? mirrorZ(wi) : wi;
        Vec3f wm = normalize(wo + wr);
        float R = reflectance(dot(wo, wm));
        return Colour((transmit ? 1 - R : R) * distrib_.D(wm) * distrib_.G(wo, wr) /
                      (4 * wo.z * wr.z));
    }

    bool sample(const Vec3f& wo, float uLobe, Vec2f u, BsdfSample* s) const {
        if (wo.z == 0) return false;
        Vec3f w = wo.z < 0 ? mirrorZ(wo) : wo;
        *s = BsdfSample{};
        Vec3f wi;
        if (isSpecular()) {
            float R = reflectance(w.z);
            if (uLobe < R) {
                wi = {-w.x, -w.y, w.z};
                s->f = Colour(R / w.z);
                s->pdf = R;
                s->flags = BsdfFlags::SpecularReflection;
            } else {
                wi = -w;
                s->f = Colour((1 - R) / w.z);
                s->pdf = 1 - R;
                s->flags = BsdfFlags::SpecularTransmission;
            }
        } else {
            Vec3f wm = distrib_.sampleVisibleNormal(w, u);
            Vec3f wr = reflect(w, wm);
            float cosM = dot(w, wm);
            if (wr.z <= 0 || cosM <= 0) return false;
            float R = reflectance(cosM);
            float lobe = distrib_.D(wm) * distrib_.G(w, wr) / (4 * w.z * wr.z);
            float pdfLobe = distrib_.pdf(w, wm) / (4 * cosM);
            if (uLobe < R) {
                wi = wr;
                s->f = Colour(R * lobe);
                s->pdf = R * pdfLobe;
                s->flags = BsdfFlags::GlossyReflection;
            } else {
                wi = mirrorZ(wr);
                s->f = Colour((1 - R) * lobe);
                s->pdf = (1 - R) * pdfLobe;
                s->flags = BsdfFlags::GlossyTransmission;
            }
        }
        s->wi = wo.z < 0 ? mirrorZ(wi) : wi;
        return s->pdf > 0;
    }

    float pdf(Vec3f wo, Vec3f wi) const {
        if (isSpecular() || wo.z == 0 || wi.z == 0) return 0;
        if (wo.z < 0) {
            wo = mirrorZ(wo);
            wi = mirrorZ(wi);
        }
        bool transmit = wi.z < 0;
        Vec3f wr = transmit ? mirrorZ(wi) : wi;
        Vec3f wm = normalize(wo + wr);
        float cosM = dot(wo, wm);
        if (cosM <= 0) return 0;
        float R = reflectance(cosM);
        return (transmit ? 1 - R : R) * distrib_.pdf(wo, wm) / (4 * cosM);
    }

    float eta() const { return eta_; }
    const TrowbridgeReitz& distribution() const { return distrib_; }

  private:
    float eta_;
    TrowbridgeReitz distrib_;
};

}  // namespace glint::materials
