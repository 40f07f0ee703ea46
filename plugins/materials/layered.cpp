// SPDX-License-Identifier: Apache-2.0
/**
 * layered — POV-Ray's layered texture: materials stacked on one surface, each seen through the
 * ones above it.
 *
 * | parameter | type        | default  | meaning                                          |
 * |-----------|-------------|----------|--------------------------------------------------|
 * | layers    | reference[] | required | the layers' materials, top first (POV-Ray's last |
 * |           |             |          | texture written is the top), each named before   |
 * |           |             |          | this material; 1 to 64 of them                   |
 *
 * Each layer is a material with a classic finish of its own (a `classic`: pigment with filter
 * and transmit, normal, finish), not itself layered or a blend. The Whitted integrator shades
 * the stack as POV-Ray 3.7's ComputeLightedTexture does (plugins/integrators/whitted.cpp): each
 * layer's ambient, emission, diffuse and highlights with its own normal, dimmed by what the
 * layers above let through (the product of their filter * pigment + transmit), down to the
 * first layer after which that falls below min_weight; each of those layers' mirror rays about
 * its own normal, at its full reflection; one refracted ray through them all, with the top
 * layer's normal and interior (ior, fade), filtered by every layer. A shadow ray keeps the
 * product of every layer's filter * pigment + transmit, as POV-Ray's shadow rays do.
 *
 * The shading normal is the top layer's (its perturbShading); the Whitted integrator bends each
 * layer's normal afresh from the unbent one. The path tracer sees a mixture of the layers'
 * BSDFs in the top layer's shading frame: layer i weighs t_i (1 - p_i), the bottom one t_i, with
 * p_i POV-Ray's greyscale of what layer i lets through (at most 1) and t_i the product of the
 * p of the layers above it. The weights sum to one, so the mixture conserves energy; a layer
 * that lets everything through (a varnish of transmit 1) weighs nothing there.
 */
#include "common/classic_terms.h"
#include "common/mix_material.h"

#include <glint/glint.h>

#include <algorithm>
#include <memory>

namespace {

namespace gm = glint::materials;
using glint::Colour;
using glint::SurfaceHit;
using glint::Vec3f;

class Layered final : public gm::MixMaterial {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto m = std::make_unique<Layered>();
        m->readParts(params, "layers", gm::kMaxShares);
        for (const glint::ClassicShading* c : m->classic_)
            if (c->layered())
                params.error("layers",
                             "a layer must be a single finish, not a layered or blend material "
                             "(list its layers here instead)");
        for (const glint::Material* p : m->parts_)
            m->transmits_ = m->transmits_ && p->mayTransmit();
        return m.release();
    }

    glint::ClassicFinish classic(const SurfaceHit& hit) const override {
        return classic_.front()->classic(hit);
    }

    void classicLayers(const SurfaceHit& hit, const Vec3f& unbent, float weight,
                       glint::ClassicLayers* out) const override {
        out->beginStack(weight);
        // The hit is the top layer's already (perturbShading); the others bend the unbent normal.
        out->add(classic_.front()->classic(hit), hit.ns);
        for (uint32_t i = 1; i < parts_.size(); ++i) {
            SurfaceHit h = preparedFor(i, hit, unbent);
            out->add(classic_[i]->classic(h), h.ns);
        }
    }

    void perturbShading(SurfaceHit* hit) const override { parts_.front()->perturbShading(hit); }

    Colour shadowTransmission(const SurfaceHit& hit) const override {
        Colour t(1);
        for (const glint::Material* p : parts_) {
            t *= p->shadowTransmission(hit);
            if (t.isBlack()) break;
        }
        return t;
    }
    // One layer that never lets light through stops every shadow ray.
    bool mayTransmit() const override { return transmits_; }

  private:
    gm::Shares shares(const SurfaceHit& hit) const override {
        gm::Shares s;
        float through = 1;
        uint32_t last = uint32_t(parts_.size()) - 1;
        for (uint32_t i = 0; i < last && through > 0; ++i) {
            float p = std::clamp(gm::povGreyscale(parts_[i]->shadowTransmission(hit)), 0.f, 1.f);
            s.add(i, through * (1 - p));
            through *= p;
        }
        s.add(last, through);
        return s;
    }

    bool transmits_ = true;
};

constexpr glint::ParamSpec kParams[] = {
    {"layers", glint::ParamType::ReferenceArray, nullptr,
     "the layers' materials, top first, each named before this one"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Material, "layered", "POV-Ray layered texture: materials stacked",
             kParams, Layered::create)
