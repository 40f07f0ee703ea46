// SPDX-License-Identifier: Apache-2.0
// KHR_materials_clearcoat: a clear dielectric coat (ior 1.5) over glTF's metallic-roughness
// material (pbr.h), as the extension's specification layers it:
//
//   coated   = mix(material, clearcoat_brdf, clearcoat F)
//   clearcoat_brdf = specular_brdf(normal = coat normal, alpha = clearcoat_roughness^2)
//   emission = emission (1 - clearcoat F(V.Nc))
//
// with F Schlick's Fresnel from f0 = 0.04. The specification takes F at V.Nc, which it calls an
// approximation of the microfacet's V.H that holds for smooth coats; here F is at the half vector
// of wo and wi (wi mirrored through the coat's plane where it was transmitted, as pbr.h's thin
// wall does), which is the same for a smooth coat's reflection and keeps f reciprocal, as the
// specification's form is not. Emission, seen along one direction only, takes F at V.Nc.
//
// The coat and the base may have normals of their own (normal maps): both are given in the
// shading frame, whose normal the integrator takes its cosines from, and each lobe is evaluated
// in its own frame with f scaled by |cos theta_i| in that frame over |cos theta_i| in the
// shading frame, so that f |cos theta_i| is what the lobe reflects (Cycles' convention for
// closures with their own normals). With both normals the shading normal nothing is scaled. A
// lobe that would reflect across the shading plane, or transmit without crossing it, is zero
// there (and not sampled): light does not leak through closed surfaces.
//
// Sampling picks the coat with probability w_c / (w_c + (1 - w_c) a_b): w_c = clearcoat
// F(|cos theta_o|) in the coat's frame, a_b the base's albedo estimate (Pbr::albedoEstimate);
// the coat samples its visible normals, or is a delta lobe when smooth, which only sample()
// reaches; sample() returns the whole f and the mixture pdf otherwise, as pbr.h does.
#pragma once

#include <glint/bsdf.h>
#include <glint/fresnel.h>
#include <glint/math.h>
#include <glint/microfacet.h>
#include <glint/shading.h>

#include "pbr.h"
#include "sampling.h"

#include <algorithm>
#include <cmath>

namespace glint::materials {

class CoatedPbr {
  public:
    /// The coat's reflectance at normal incidence: ior 1.5, as the specification fixes it.
    static constexpr float kCoatF0 = dielectricF0(1.5f);

    explicit CoatedPbr(const PbrParameters& p)
        : base_(p), coatDistrib_(roughnessToAlpha(p.clearcoatRoughness)), coat_(p.clearcoat) {}

    /// The base's and the coat's normals in the shading frame (unit, on its side): normal maps.
    /// Both are the shading normal, +z, unless set.
    void setNormals(const Vec3f& base, const Vec3f& coat) {
        baseTilted_ = !(base.x == 0 && base.y == 0);
        coatTilted_ = !(coat.x == 0 && coat.y == 0);
        baseFrame_ = Frame::fromNormal(base);
        coatFrame_ = Frame::fromNormal(coat);
    }

    BsdfFlags flags() const {
        BsdfFlags f = base_.flags();
        if (coat_ > 0)
            f = f | BsdfFlags::Reflection |
                (coatDistrib_.effectivelySmooth() ? BsdfFlags::Specular : BsdfFlags::Glossy);
        return f;
    }

    Colour eval(const Vec3f& wo, const Vec3f& wi) const {
        if (wo.z == 0 || wi.z == 0) return {};
        Vec3f wob = toBase(wo), wib = toBase(wi);
        Colour f = base_.eval(wob, wib);
        if (baseTilted_)
            f = consistent(wo, wi, wob, wib) ? f * (std::abs(wib.z) / std::abs(wi.z)) : Colour();
        if (!(coat_ > 0)) return f;
        Vec3f woc = toCoat(wo), wic = toCoat(wi);
        float weight = coat_ * coatFresnel(woc, wic);
        f = f * (1 - weight);
        if (!coatDistrib_.effectivelySmooth() && woc.z * wic.z > 0 &&
            (!coatTilted_ || wo.z * wi.z > 0)) {
            float c = weight * coatSpecular(woc, wic);
            f = f + Colour(coatTilted_ ? c * std::abs(wic.z) / std::abs(wi.z) : c);
        }
        return f;
    }

    bool sample(const Vec3f& wo, float uLobe, Vec2f u, BsdfSample* s) const {
        if (wo.z == 0) return false;
        Vec3f woc = toCoat(wo), wob = toBase(wo);
        float pCoat = coatProbability(woc, wob);
        Vec3f wi;
        BsdfFlags flags;
        if (uLobe < pCoat) {
            if (woc.z == 0) return false;
            Vec3f w = woc.z < 0 ? mirrorZ(woc) : woc, wic;
            if (coatDistrib_.effectivelySmooth()) {
                wic = {-w.x, -w.y, w.z};
                wi = fromCoat(woc.z < 0 ? mirrorZ(wic) : wic);
                if (wi.z == 0 || wo.z * wi.z < 0) return false;
                // The mirror's f |cos theta_i| is its reflectance, in any frame.
                *s = BsdfSample{};
                s->f = Colour(coat_ * schlick(w.z) / std::abs(wi.z));
                s->pdf = pCoat;
                s->wi = wi;
                s->flags = BsdfFlags::SpecularReflection;
                return s->pdf > 0;
            }
            wic = reflect(w, coatDistrib_.sampleVisibleNormal(w, u));
            if (wic.z <= 0) return false;
            wi = fromCoat(woc.z < 0 ? mirrorZ(wic) : wic);
            if (wo.z * wi.z < 0) return false;
            flags = BsdfFlags::GlossyReflection;
        } else {
            // The rest of [pCoat, 1) picks among the base's lobes, kept below 1 against rounding.
            float ub =
                pCoat > 0 ? std::min((uLobe - pCoat) / (1 - pCoat), kOneMinusEpsilon) : uLobe;
            if (!base_.sample(wob, ub, u, s)) return false;
            wi = fromBase(s->wi);
            if (wi.z == 0 || !consistent(wo, wi, wob, s->wi)) return false;
            if (s->isSpecular()) {
                float weight = coat_ > 0 ? coat_ * coatFresnel(woc, toCoat(wi)) : 0;
                float scale = baseTilted_ ? std::abs(s->wi.z) / std::abs(wi.z) : 1;
                s->f = s->f * ((1 - weight) * scale);
                s->pdf *= 1 - pCoat;
                s->wi = wi;
                return s->pdf > 0;
            }
            flags = s->flags;
        }
        if (wi.z == 0) return false;
        *s = BsdfSample{};
        s->f = eval(wo, wi);
        s->pdf = pdf(wo, wi);
        s->wi = wi;
        s->flags = flags;
        return s->pdf > 0;
    }

    float pdf(const Vec3f& wo, const Vec3f& wi) const {
        if (wo.z == 0 || wi.z == 0) return 0;
        Vec3f woc = toCoat(wo), wob = toBase(wo);
        float pCoat = coatProbability(woc, wob);
        Vec3f wib = toBase(wi);
        float p = consistent(wo, wi, wob, wib) ? (1 - pCoat) * base_.pdf(wob, wib) : 0;
        if (!(pCoat > 0) || coatDistrib_.effectivelySmooth() || woc.z == 0 || wo.z * wi.z < 0)
            return p;
        Vec3f wic = toCoat(wi);
        if (woc.z < 0) {
            woc = mirrorZ(woc);
            wic = mirrorZ(wic);
        }
        if (wic.z <= 0) return p;
        Vec3f wm = normalize(woc + wic);
        float cosM = dot(woc, wm);
        if (cosM <= 0) return p;
        return p + pCoat * coatDistrib_.pdf(woc, wm) / (4 * cosM);
    }

    /// What the coat lets through of the base's emission towards wo: 1 - clearcoat F(V.Nc).
    float emissionWeight(const Vec3f& wo) const {
        return coat_ > 0 ? 1 - coat_ * schlick(toCoat(wo).z) : 1;
    }

    const Pbr& base() const { return base_; }
    float clearcoat() const { return coat_; }

  private:
    static constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;

    static float schlick(float cosTheta) {
        float m = std::clamp(1 - std::abs(cosTheta), 0.f, 1.f);
        float m2 = m * m;
        return kCoatF0 + (1 - kCoatF0) * (m2 * m2 * m);
    }

    Vec3f toBase(const Vec3f& w) const { return baseTilted_ ? baseFrame_.toLocal(w) : w; }
    Vec3f toCoat(const Vec3f& w) const { return coatTilted_ ? coatFrame_.toLocal(w) : w; }
    Vec3f fromBase(const Vec3f& w) const { return baseTilted_ ? baseFrame_.fromLocal(w) : w; }
    Vec3f fromCoat(const Vec3f& w) const { return coatTilted_ ? coatFrame_.fromLocal(w) : w; }

    // Whether wo and wi are on one side of a lobe's plane (wol, wil: in its frame) just where
    // they are on one side of the shading plane. Where they are not, a lobe of its own normal
    // would reflect light into the surface or transmit it back out, which lets light leak through
    // closed surfaces; those directions are left out, of f and of sampling alike.
    static bool consistent(const Vec3f& wo, const Vec3f& wi, const Vec3f& wol, const Vec3f& wil) {
        return (wo.z * wi.z > 0) == (wol.z * wil.z > 0);
    }

    // Fresnel at the half vector of wo and wi in the coat's frame, wi mirrored through its
    // plane when it is on the other side: symmetric in the two.
    static float coatFresnel(const Vec3f& wo, const Vec3f& wi) {
        Vec3f wr = wo.z * wi.z < 0 ? mirrorZ(wi) : wi;
        Vec3f h = wo + wr;
        float len = length(h);
        return schlick(len > 0 ? dot(wo, h) / len : 1);
    }

    // D G / (4 |cos theta_o| |cos theta_i|), wo and wi on one side of the coat.
    float coatSpecular(Vec3f wo, Vec3f wi) const {
        if (wo.z < 0) {
            wo = mirrorZ(wo);
            wi = mirrorZ(wi);
        }
        Vec3f wm = normalize(wo + wi);
        return coatDistrib_.D(wm) * coatDistrib_.G(wo, wi) / (4 * wo.z * wi.z);
    }

    float coatProbability(const Vec3f& woc, const Vec3f& wob) const {
        if (!(coat_ > 0)) return 0;
        float wc = coat_ * schlick(woc.z), wb = (1 - wc) * base_.albedoEstimate(wob.z);
        return wc + wb > 0 ? wc / (wc + wb) : 0;
    }

    Pbr base_;
    TrowbridgeReitz coatDistrib_;
    float coat_;
    Frame baseFrame_, coatFrame_;
    bool baseTilted_ = false, coatTilted_ = false;
};

}  // namespace glint::materials
