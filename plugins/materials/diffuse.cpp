// SPDX-License-Identifier: Apache-2.0
/**
 * diffuse — Lambertian reflection: a matte surface.
 *
 * | parameter   | type   | default         | meaning                                        |
 * |-------------|--------|-----------------|------------------------------------------------|
 * | reflectance | colour | [0.8, 0.8, 0.8] | fraction of light reflected, each channel 0..1 |
 * | reflectance_texture | texture | null  | multiplies reflectance (clamped to 0..1)       |
 *
 * f = reflectance / pi on either side of the surface, sampled by the cosine. Opaque to shadow
 * rays.
 *
 * The Whitted integrator renders it with the classic finish pigment = reflectance, diffuse 1,
 * ambient 0 and nothing else: its Lambert term is then this one's.
 */
#include <glint/glint.h>

#include "common/lambert.h"
#include "common/lobe_material.h"
#include "common/lookup_cache.h"
#include "common/material_params.h"

#include <algorithm>
#include <memory>

namespace {

namespace gm = glint::materials;
using glint::Colour;
using glint::SurfaceHit;
using glint::Vec3f;

class Diffuse final : public glint::Material, public glint::ClassicShading {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        return std::make_unique<Diffuse>(gm::unitColour(params, "reflectance"),
                                         params.getTexture("reflectance_texture"))
            .release();
    }
    Diffuse(const Colour& reflectance, const glint::Texture* texture)
        : reflectance_(reflectance), texture_(texture) {}

    glint::BsdfFlags flags() const override {
        return reflectance_.isBlack() ? glint::BsdfFlags::None
                                      : glint::BsdfFlags::DiffuseReflection;
    }
    Colour eval(const SurfaceHit& hit, const Vec3f& wo, const Vec3f& wi) const override {
        return lobeAt(hit).eval(wo, wi);
    }
    bool sample(const SurfaceHit& hit, const Vec3f& wo, float uLobe, glint::Vec2f u,
                glint::BsdfSample* s) const override {
        return lobeAt(hit).sample(wo, uLobe, u, s);
    }
    float pdf(const SurfaceHit& hit, const Vec3f& wo, const Vec3f& wi) const override {
        return lobeAt(hit).pdf(wo, wi);
    }
    Colour albedo(const SurfaceHit& hit, const Vec3f&) const override { return reflectanceAt(hit); }
    Colour shadowTransmission(const SurfaceHit&) const override { return {}; }
    bool mayTransmit() const override { return false; }

    const glint::ClassicShading* classicShading() const override { return this; }
    glint::ClassicFinish classic(const SurfaceHit& hit) const override {
        glint::ClassicFinish finish = gm::blankFinish();
        finish.pigment = reflectanceAt(hit);
        finish.diffuse = 1;
        return finish;
    }

  private:
    Colour reflectanceAt(const SurfaceHit& hit) const {
        if (!texture_) return reflectance_;
        // Several calls at one hit look up the same texels: once per thread and query.
        thread_local gm::LookupCache<Colour> cache;
        return cache.get(lookupKey_, hit.textureQuery(), [this](const glint::TextureQuery& q) {
            return gm::clampUnit(reflectance_ * texture_->eval(q).rgb);
        });
    }
    gm::Lambert lobeAt(const SurfaceHit& hit) const { return gm::Lambert(reflectanceAt(hit)); }

    Colour reflectance_;
    const glint::Texture* texture_;
    uint64_t lookupKey_ = gm::newLookupKey();
};

constexpr glint::ParamSpec kParams[] = {
    {"reflectance", glint::ParamType::Colour, "[0.8, 0.8, 0.8]",
     "fraction of light reflected, each channel 0..1"},
    {"reflectance_texture", glint::ParamType::Texture, "null",
     "multiplies reflectance (clamped to 0..1)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Material, "diffuse", "Lambertian reflection (matte)", kParams,
             Diffuse::create)
