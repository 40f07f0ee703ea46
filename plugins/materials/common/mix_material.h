// SPDX-License-Identifier: Apache-2.0
// A material made of other materials, its parts (POV-Ray's layered textures and texture_map:
// the `layered` and `blend` materials). The Whitted integrator shades the parts as POV-Ray does,
// through ClassicShading::classicLayers, which each material defines; the path tracer sees a
// mixture of the parts' BSDFs, each part weighted by its share at the hit (the shares sum to
// one, so the mixture conserves energy if the parts do), all in the shading frame the material's
// perturbShading sets.
#pragma once

#include <glint/glint.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace glint::materials {

/// At most this many parts weigh in at one hit (a layered material's layers).
inline constexpr uint32_t kMaxShares = 64;

/// The parts that show at a hit and their weights, summing to one.
struct Shares {
    struct Share {
        uint32_t part;
        float weight;
    };
    std::array<Share, kMaxShares> items{};
    uint32_t count = 0;

    void add(uint32_t part, float weight) {
        if (weight > 0 && count < kMaxShares) items[count++] = {part, weight};
    }
    const Share* begin() const { return items.data(); }
    const Share* end() const { return items.data() + count; }
};

class MixMaterial : public Material, public ClassicShading {
  public:
    BsdfFlags flags() const override { return flags_; }

    Colour eval(const SurfaceHit& hit, const Vec3f& wo, const Vec3f& wi) const override {
        Colour f;
        for (const Shares::Share& s : shares(hit))
            f += parts_[s.part]->eval(hit, wo, wi) * s.weight;
        return f;
    }

    // One part chosen by its weight with the first of uLobe, which is then rescaled for the
    // part's own choice of lobe. A specular sample keeps the chosen part's value, scaled by its
    // weight; any other has the whole mixture's value and density.
    bool sample(const SurfaceHit& hit, const Vec3f& wo, float uLobe, Vec2f u,
                BsdfSample* s) const override {
        Shares sh = shares(hit);
        if (sh.count == 0) return false;
        const Shares::Share* pick = &sh.items[sh.count - 1];
        float below = 0;
        for (const Shares::Share& c : sh)
            if (uLobe < below + c.weight || &c == pick) {
                pick = &c;
                break;
            } else {
                below += c.weight;
            }
        float rescaled = std::clamp((uLobe - below) / pick->weight, 0.f, kOneMinusEpsilon);
        if (!parts_[pick->part]->sample(hit, wo, rescaled, u, s)) return false;
        if (s->isSpecular()) {
            s->f *= pick->weight;
            s->pdf *= pick->weight;
            return s->pdf > 0;
        }
        Colour f;
        float pdf = 0;
        for (const Shares::Share& c : sh) {
            f += parts_[c.part]->eval(hit, wo, s->wi) * c.weight;
            pdf += parts_[c.part]->pdf(hit, wo, s->wi) * c.weight;
        }
        s->f = f;
        s->pdf = pdf;
        return pdf > 0;
    }

    float pdf(const SurfaceHit& hit, const Vec3f& wo, const Vec3f& wi) const override {
        float p = 0;
        for (const Shares::Share& s : shares(hit)) p += parts_[s.part]->pdf(hit, wo, wi) * s.weight;
        return p;
    }

    Colour emitted(const SurfaceHit& hit, const Vec3f& wo) const override {
        Colour e;
        for (const Shares::Share& s : shares(hit)) e += parts_[s.part]->emitted(hit, wo) * s.weight;
        return e;
    }
    bool isEmissive() const override { return emissive_; }

    Colour albedo(const SurfaceHit& hit, const Vec3f& wo) const override {
        Colour a;
        for (const Shares::Share& s : shares(hit)) a += parts_[s.part]->albedo(hit, wo) * s.weight;
        return a;
    }

    /// The interior is the first part's (a layered texture's top layer; POV-Ray gives the
    /// object one interior, which every part carries).
    float interiorIor() const override { return parts_.front()->interiorIor(); }

    const ClassicShading* classicShading() const override { return this; }
    bool layered() const override { return true; }

  protected:
    /// Reads the ReferenceArray `key` into parts_: at least one, at most `most`, each a material
    /// with a classic finish.
    void readParts(const ParamDict& params, const char* key, size_t most) {
        std::vector<Object*> parts = params.getReferences(key);
        if (parts.empty()) params.error(key, "needs at least one material");
        if (parts.size() > most)
            params.error(key, "takes at most " + std::to_string(most) + " materials");
        for (Object* o : parts) {
            const auto* m = dynamic_cast<const Material*>(o);
            const ClassicShading* c = m ? m->classicShading() : nullptr;
            if (!c) params.error(key, "every part must be a material with a classic finish");
            parts_.push_back(m);
            classic_.push_back(c);
            flags_ = flags_ | m->flags();
            emissive_ = emissive_ || m->isEmissive();
        }
    }

    /// The parts that show at `hit` and their weights, which sum to one.
    virtual Shares shares(const SurfaceHit& hit) const = 0;

    /// `hit` as part `part` is prepared for it: the shading normal `unbent` bent by the part.
    SurfaceHit preparedFor(uint32_t part, const SurfaceHit& hit, const Vec3f& unbent) const {
        SurfaceHit h = hit;
        h.ns = unbent;
        parts_[part]->perturbShading(&h);
        return h;
    }

    std::vector<const Material*> parts_;          // owned by the scene
    std::vector<const ClassicShading*> classic_;  // parts_' classic finishes

  private:
    static constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;
    BsdfFlags flags_ = BsdfFlags::None;
    bool emissive_ = false;
};

}  // namespace glint::materials
