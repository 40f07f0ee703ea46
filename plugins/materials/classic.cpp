// SPDX-License-Identifier: Apache-2.0
/**
 * classic — POV-Ray's classic pigment, finish and interior, shaded by the Whitted integrator.
 *
 * | parameter           | type   | default         | meaning                                  |
 * |---------------------|--------|-----------------|------------------------------------------|
 * | pigment             | colour/texture | [0.8, 0.8, 0.8] | surface colour (POV-Ray's default |
 * |                     |        |                 | is black), or a texture object looked up |
 * |                     |        |                 | at every hit                             |
 * | filter              | float  | 0               | pigment filter channel, 0..1             |
 * | transmit            | float  | 0               | pigment transmit channel, 0..1           |
 * | normal              | texture | null           | bends the shading normal at every hit    |
 * |                     |        |                 | (POV-Ray's normal { }: a `pattern` with  |
 * |                     |        |                 | `normal` true)                           |
 * | ambient             | colour | 0.1             | ambient term, times ambient_light and    |
 * |                     |        |                 | pigment (a number is grey)               |
 * | emission            | colour | 0               | emitted light, times pigment             |
 * | diffuse             | float  | 0.6             | Lambert term                             |
 * | brilliance          | float  | 1               | exponent on the diffuse cosine           |
 * | phong               | float  | 0               | Phong highlight strength                 |
 * | phong_size          | float  | 40              | Phong exponent                           |
 * | specular            | float  | 0               | Blinn highlight strength                 |
 * | roughness           | float  | 0.05            | Blinn exponent is 1 / roughness          |
 * | metallic            | float  | 0               | highlights take the pigment's colour     |
 * | reflection          | colour | 0               | mirror reflection at every angle (sets   |
 * |                     |        |                 | both of the next two)                    |
 * | reflection_min      | colour | 0               | mirror reflection head-on (when given;   |
 * |                     |        |                 | reflection otherwise)                    |
 * | reflection_max      | colour | 0               | mirror reflection at grazing incidence   |
 * |                     |        |                 | (when given; reflection otherwise)       |
 * | reflection_fresnel  | bool   | false           | blend min to max by the Fresnel term of  |
 * |                     |        |                 | ior (POV-Ray's reflection { fresnel })   |
 * | reflection_falloff  | float  | 1               | blend by (1 - cos)^falloff otherwise     |
 * | reflection_exponent | float  | 1               | reflected colour raised to 1 / this      |
 * | reflection_metallic | float  | 0               | reflection takes the pigment's colour    |
 * | conserve_energy     | bool   | false           | reflected light is taken off what passes |
 * |                     |        |                 | through                                  |
 * | transmission        | colour | 0               | refraction weight that leaves the        |
 * |                     |        |                 | surface's own terms undimmed (Glint's)   |
 * | ior                 | float  | 1               | index of refraction of the interior      |
 * | fresnel             | bool   | false           | move the Fresnel share of transmission   |
 * |                     |        |                 | to the mirror ray (Glint's)              |
 * | fade_distance       | float  | 0               | interior fade distance; 0: no fade       |
 * | fade_power          | float  | 0               | interior fade power (1000 and up:        |
 * |                     |        |                 | exponential)                             |
 * | fade_colour         | colour | 0               | colour light fades to inside             |
 *
 * Finish and interior defaults are POV-Ray 3.7's, so POV-Ray scenes map onto it one to one;
 * only the pigment default differs (a black default makes unpainted Glint objects invisible).
 * POV-Ray's pigment rgbft <r, g, b, f, t> is pigment [r, g, b], filter f, transmit t. What
 * passes through the surface is filter * pigment + transmit, plus `transmission`: the last is
 * Glint's own, for materials whose light through does not dim the surface (dielectric, pbr);
 * `fresnel` weights that share by the dielectric Fresnel term, where POV-Ray's own Fresnel is
 * reflection_fresnel together with conserve_energy.
 *
 * A texture pigment (a POV-Ray pattern, an image) is looked up at every hit; its filter and
 * transmit channels replace the filter and transmit parameters there.
 *
 * A `normal` texture perturbs the shading normal once per hit (Texture::perturbNormal), before
 * anything is shaded, so that diffuse, highlights, reflection and refraction all see the bent
 * normal, as in POV-Ray. POV-Ray first turns the surface normal towards the ray and then bends
 * it; so does this material, handing the integrator the bent normal on the side it was bent on.
 *
 * The Whitted integrator shades all of it as POV-Ray 3.7 does (plugins/integrators/whitted.cpp
 * says how). The path tracer reads it as an energy-conserving BSDF: Lambert of albedo pigment *
 * diffuse * (1 - filter - transmit), phong and specular as normalised Phong lobes,
 * reflection_max as a mirror, and filter * pigment + transmit + transmission as a smooth
 * dielectric of index ior (Fresnel-weighted with fresnel), all scaled down together where they
 * would add up to more than one; it ignores ambient, emission, metallic, the other reflection
 * terms, conserve_energy and the fade (plugins/materials/common/classic_bsdf.h says how).
 */
#include "common/classic_bsdf.h"
#include "common/lookup_cache.h"

#include <glint/glint.h>

#include <cmath>
#include <memory>
#include <optional>

namespace {

using glint::materials::ClassicBsdf;

class Classic final : public glint::Material, public glint::ClassicShading {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto m = std::make_unique<Classic>();
        glint::ClassicFinish& f = m->finish_;
        m->pigment_ = params.getTexture("pigment");
        m->normal_ = params.getTexture("normal");
        if (!m->pigment_) f.pigment = params.getColour("pigment");
        f.filter = params.getFloat("filter");
        f.transmit = params.getFloat("transmit");
        f.ambient = params.getColour("ambient");
        f.emission = params.getColour("emission");
        f.diffuse = params.getFloat("diffuse");
        f.brilliance = params.getFloat("brilliance");
        f.phong = params.getFloat("phong");
        f.phongSize = params.getFloat("phong_size");
        f.specular = params.getFloat("specular");
        f.roughness = params.getFloat("roughness");
        f.metallic = params.getFloat("metallic");
        f.setReflection(params.getColour("reflection"));
        if (params.given("reflection_min")) f.reflectionMin = params.getColour("reflection_min");
        if (params.given("reflection_max")) f.reflectionMax = params.getColour("reflection_max");
        f.reflectionFresnel = params.getBool("reflection_fresnel");
        f.reflectionFalloff = params.getFloat("reflection_falloff");
        f.reflectionExponent = params.getFloat("reflection_exponent");
        f.reflectionMetallic = params.getFloat("reflection_metallic");
        f.conserveEnergy = params.getBool("conserve_energy");
        f.transmission = params.getColour("transmission");
        f.ior = params.getFloat("ior");
        f.fresnel = params.getBool("fresnel");
        f.fadeDistance = params.getFloat("fade_distance");
        f.fadePower = params.getFloat("fade_power");
        f.fadeColour = params.getColour("fade_colour");
        auto nonNegative = [&](const char* name, const glint::Colour& c) {
            if (!(c.r >= 0 && c.g >= 0 && c.b >= 0) || !std::isfinite(c.maxComponent()))
                params.error(name, "must not be negative");
        };
        nonNegative("pigment", f.pigment);
        nonNegative("ambient", f.ambient);
        nonNegative("emission", f.emission);
        nonNegative("reflection", params.getColour("reflection"));
        nonNegative("reflection_min", f.reflectionMin);
        nonNegative("reflection_max", f.reflectionMax);
        nonNegative("transmission", f.transmission);
        nonNegative("fade_colour", f.fadeColour);
        for (auto [name, v] : {std::pair{"diffuse", f.diffuse},
                               {"phong", f.phong},
                               {"specular", f.specular},
                               {"metallic", f.metallic},
                               {"reflection_falloff", f.reflectionFalloff},
                               {"reflection_metallic", f.reflectionMetallic},
                               {"fade_distance", f.fadeDistance},
                               {"fade_power", f.fadePower}})
            if (!(v >= 0) || !std::isfinite(v)) params.error(name, "must not be negative");
        for (auto [name, v] : {std::pair{"filter", f.filter}, {"transmit", f.transmit}})
            if (!(v >= 0 && v <= 1)) params.error(name, "must be from 0 to 1");
        if (!(f.brilliance > 0)) params.error("brilliance", "must be positive");
        if (!(f.phongSize > 0)) params.error("phong_size", "must be positive");
        if (!(f.roughness > 0)) params.error("roughness", "must be positive");
        if (!(f.reflectionExponent > 0) || !std::isfinite(f.reflectionExponent))
            params.error("reflection_exponent", "must be positive");
        if (!(f.ior > 0)) params.error("ior", "must be positive");
        m->passThrough_ = f.transmission + f.pigment * f.filter + glint::Colour(f.transmit);
        // With a texture the lobes are set per hit; the flags are those of a white pigment.
        glint::ClassicFinish lobes = f;
        if (m->pigment_) lobes.pigment = glint::Colour(1);
        m->bsdf_.emplace(lobes);
        return m.release();
    }

    glint::ClassicFinish classic(const glint::SurfaceHit& hit) const override {
        return pigment_ ? finishAt(hit) : finish_;
    }
    const glint::ClassicShading* classicShading() const override { return this; }

    glint::BsdfFlags flags() const override { return bsdf_->flags(); }
    // A textured pigment keeps the flags of the untextured finish: the texture changes only
    // the colours, and a black one still has a (black) diffuse lobe.
    glint::Colour eval(const glint::SurfaceHit& hit, const glint::Vec3f& wo,
                       const glint::Vec3f& wi) const override {
        return pigment_ ? ClassicBsdf(finishAt(hit)).eval(wo, wi) : bsdf_->eval(wo, wi);
    }
    bool sample(const glint::SurfaceHit& hit, const glint::Vec3f& wo, float uLobe, glint::Vec2f u,
                glint::BsdfSample* s) const override {
        return pigment_ ? ClassicBsdf(finishAt(hit)).sample(wo, uLobe, u, s)
                        : bsdf_->sample(wo, uLobe, u, s);
    }
    float pdf(const glint::SurfaceHit& hit, const glint::Vec3f& wo,
              const glint::Vec3f& wi) const override {
        return pigment_ ? ClassicBsdf(finishAt(hit)).pdf(wo, wi) : bsdf_->pdf(wo, wi);
    }
    // POV-Ray's filtered shadow: a shadow ray keeps filter * pigment + transmit of the light at
    // each crossing (coloured glass casts a coloured shadow), and Glint's transmission on top.
    glint::Colour shadowTransmission(const glint::SurfaceHit& hit) const override {
        if (!pigment_) return passThrough_;
        glint::ClassicFinish f = finishAt(hit);
        return f.transmission + f.pigment * f.filter + glint::Colour(f.transmit);
    }
    // A texture may have filter or transmit anywhere: shadow rays ask at every crossing.
    bool mayTransmit() const override { return pigment_ || !passThrough_.isBlack(); }

    void perturbShading(glint::SurfaceHit* hit) const override {
        if (!normal_) return;
        // POV-Ray bends the normal turned towards the ray; the side is undone afterwards so
        // that the integrator's own turn towards the viewer gives the bent normal back.
        float side = glint::dot(hit->ns, hit->footprintDirection) > 0 ? -1.f : 1.f;
        hit->ns = normal_->perturbNormal(hit->textureQuery(), hit->ns * side) * side;
    }

  private:
    // The finish with the pigment texture's value at the hit.
    glint::ClassicFinish finishAt(const glint::SurfaceHit& hit) const {
        // Whitted and the path tracer ask several times at one hit: look the texture up once.
        thread_local glint::materials::LookupCache<glint::ClassicFinish> cache;
        return cache.get(lookupKey_, hit.textureQuery(), [this](const glint::TextureQuery& q) {
            glint::Rgba v = pigment_->eval(q);
            glint::ClassicFinish f = finish_;
            f.pigment = v.rgb;
            f.filter = v.filter;
            f.transmit = v.transmit;
            return f;
        });
    }

    glint::ClassicFinish finish_;
    glint::Colour passThrough_;
    std::optional<ClassicBsdf> bsdf_;          // built from finish_ once it is read
    const glint::Texture* pigment_ = nullptr;  // owned by the scene
    const glint::Texture* normal_ = nullptr;   // owned by the scene
    uint64_t lookupKey_ = glint::materials::newLookupKey();
};

constexpr glint::ParamSpec kParams[] = {
    {"pigment", glint::ParamType::ColourOrTexture, "[0.8, 0.8, 0.8]",
     "surface colour, or a texture object looked up per hit"},
    {"filter", glint::ParamType::Float, "0", "pigment filter channel, 0..1"},
    {"transmit", glint::ParamType::Float, "0", "pigment transmit channel, 0..1"},
    {"normal", glint::ParamType::Texture, "null", "bends the shading normal (POV-Ray's normal)"},
    {"ambient", glint::ParamType::Colour, "0.1", "ambient term (a number is grey)"},
    {"emission", glint::ParamType::Colour, "0", "emitted light, times pigment"},
    {"diffuse", glint::ParamType::Float, "0.6", "Lambert term"},
    {"brilliance", glint::ParamType::Float, "1", "exponent on the diffuse cosine"},
    {"phong", glint::ParamType::Float, "0", "Phong highlight strength"},
    {"phong_size", glint::ParamType::Float, "40", "Phong exponent"},
    {"specular", glint::ParamType::Float, "0", "Blinn highlight strength"},
    {"roughness", glint::ParamType::Float, "0.05", "Blinn exponent is 1/roughness"},
    {"metallic", glint::ParamType::Float, "0", "highlights take the pigment's colour"},
    {"reflection", glint::ParamType::Colour, "0", "mirror reflection at every angle"},
    {"reflection_min", glint::ParamType::Colour, "0", "mirror reflection head-on"},
    {"reflection_max", glint::ParamType::Colour, "0", "mirror reflection at grazing incidence"},
    {"reflection_fresnel", glint::ParamType::Bool, "false",
     "blend reflection min to max by the Fresnel term of ior"},
    {"reflection_falloff", glint::ParamType::Float, "1", "blend by (1 - cos)^falloff"},
    {"reflection_exponent", glint::ParamType::Float, "1", "reflected colour raised to 1 / this"},
    {"reflection_metallic", glint::ParamType::Float, "0", "reflection takes the pigment's colour"},
    {"conserve_energy", glint::ParamType::Bool, "false",
     "reflected light is taken off what passes through"},
    {"transmission", glint::ParamType::Colour, "0",
     "refraction weight that leaves the surface's own terms undimmed"},
    {"ior", glint::ParamType::Float, "1", "index of refraction of the interior"},
    {"fresnel", glint::ParamType::Bool, "false",
     "move the Fresnel share of transmission to the mirror ray"},
    {"fade_distance", glint::ParamType::Float, "0", "interior fade distance; 0: no fade"},
    {"fade_power", glint::ParamType::Float, "0", "interior fade power; 1000 and up: exponential"},
    {"fade_colour", glint::ParamType::Colour, "0", "colour light fades to inside"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Material, "classic", "POV-Ray classic pigment and finish", kParams,
             Classic::create)
