// SPDX-License-Identifier: Apache-2.0
/**
 * pbr — glTF 2.0's metallic-roughness material.
 *
 * | parameter         | type   | default         | meaning                                      |
 * |-------------------|--------|-----------------|----------------------------------------------|
 * | base_colour       | colour | [0.8, 0.8, 0.8] | baseColorFactor: diffuse albedo of the       |
 * |                   |        |                 | dielectric, f0 of the metal; each 0..1       |
 * | metallic          | float  | 0               | metallicFactor, 0..1                         |
 * | roughness         | float  | 0.5             | roughnessFactor, 0..1: GGX alpha =           |
 * |                   |        |                 | roughness^2                                  |
 * | ior               | float  | 1.5             | KHR_materials_ior, >= 1: dielectric f0 =     |
 * |                   |        |                 | ((ior - 1) / (ior + 1))^2                    |
 * | transmission      | float  | 0               | KHR_materials_transmission factor, 0..1      |
 * | specular          | float  | 1               | KHR_materials_specular specularFactor, 0..1: |
 * |                   |        |                 | the dielectric's Fresnel runs from f0 times  |
 * |                   |        |                 | it to it (0: no specular layer)              |
 * | specular_colour   | colour | [1, 1, 1]       | specularColorFactor, >= 0: tints f0          |
 * | emissive          | colour | [0, 0, 0]       | emissiveFactor, each >= 0                    |
 * | emissive_strength | float  | 1               | KHR_materials_emissive_strength, >= 0        |
 * | two_sided_emission| bool   | true            | emit from the back face too (Cycles does;    |
 * |                   |        |                 | Mitsuba's area emitters do not)              |
 * | base_colour_texture | texture | null          | baseColorTexture: its rgb multiplies         |
 * |                   |        |                 | base_colour (colour textures are sRGB)       |
 * | metallic_roughness_texture | texture | null   | metallicRoughnessTexture: blue multiplies    |
 * |                   |        |                 | metallic, green roughness (raw data)         |
 * | emissive_texture  | texture | null           | emissiveTexture: multiplies emissive         |
 * | normal_texture    | texture | null           | normalTexture: tangent-space normals, raw    |
 * | normal_scale      | float  | 1               | normalTexture.scale: scales the map's x, y   |
 * | clearcoat         | float  | 0               | KHR_materials_clearcoat clearcoatFactor,     |
 * |                   |        |                 | 0..1: the coat's weight (0: no coat)         |
 * | clearcoat_roughness | float | 0              | clearcoatRoughnessFactor, 0..1: GGX alpha =  |
 * |                   |        |                 | clearcoat_roughness^2                        |
 * | clearcoat_texture | texture | null           | clearcoatTexture: red multiplies clearcoat   |
 * | clearcoat_roughness_texture | texture | null  | clearcoatRoughnessTexture: green multiplies  |
 * |                   |        |                 | clearcoat_roughness                          |
 * | clearcoat_normal_texture | texture | null     | clearcoatNormalTexture: the coat's normals,  |
 * |                   |        |                 | raw (without it the coat is not mapped)      |
 * | clearcoat_normal_scale | float | 1           | clearcoatNormalTexture.scale                 |
 * | alpha             | float  | 1               | coverage: baseColorFactor's alpha, times the |
 * |                   |        |                 | base colour texture's, 0..1                  |
 * | alpha_mode        | string | "opaque"        | glTF's alphaMode: "opaque", "mask" or        |
 * |                   |        |                 | "blend"                                      |
 * | alpha_cutoff      | float  | 0.5             | alphaCutoff of "mask", 0..1                  |
 * | energy_compensation | bool | true            | Kulla-Conty's multiple-scattering lobe for   |
 * |                   |        |                 | the metal part (see below)                   |
 *
 * A mesh's vertex colours (glTF's COLOR_0, SurfaceHit::vertexColour) multiply base_colour and
 * its texture, and its vertex alphas the coverage, as glTF's base colour is
 * baseColorFactor x baseColorTexture x COLOR_0; Whitted's pigment follows.
 *
 * Textures are looked up at the hit's uv over its footprint (glint/texture.h). Products are
 * clamped to [0, 1] where the parameter is a reflectance or fraction. The normal map's frame is
 * glTF's: on a mesh with tangents (glTF's TANGENT, or the MikkTSpace ones the importer makes
 * for a normal map), the interpolated tangent made orthogonal to the shading normal and the
 * bitangent cross(normal, tangent) * its sign; elsewhere the tangent is dp/du made orthogonal
 * to the shading normal, the bitangent the normal crossed with it, pointing up the image
 * (along dp/dv: Glint's v grows upwards; a mirrored layout flips it). The map's
 * (2 rgb - 1) (scale, scale, 1) is the normal in that frame. A mapped normal that would turn away
 * from the geometric normal is not used.
 *
 * On triangle meshes, "mask" removes the surface where alpha < alpha_cutoff and "blend" removes
 * it with probability 1 - alpha (stochastic transparency, the same rays on every thread), for
 * camera, bounce and shadow rays alike, through Embree filters (Material::cutsOut); alpha is
 * looked up unfiltered there, before the hit is shaded.
 *
 * With KHR_materials_ior, KHR_materials_specular, KHR_materials_transmission (thin-walled, as
 * without KHR_materials_volume), KHR_materials_emissive_strength and KHR_materials_clearcoat. The
 * BRDF is that of the glTF 2.0 specification's Appendix B: a Lambert base of base_colour (1 -
 * metallic) under a GGX specular layer with height-correlated Smith G, mixed by Schlick's Fresnel
 * at the half vector (fresnel_mix for the dielectric, conductor_fresnel with f0 = base_colour for
 * the metal). transmission replaces that share of the dielectric's diffuse base by the specular
 * lobe transmitted through a thin wall (no refraction: the lobe mirrored through the surface),
 * tinted by base_colour. plugins/materials/common/pbr.h has the formulas and how a lobe is chosen
 * when sampling. Like the specification's, the model does not conserve energy at grazing incidence.
 *
 * The specification's specular lobe scatters once, and loses the light that would reflect again
 * among the microfacets: a white metal at roughness 1 reflects 31% of the light at normal
 * incidence. energy_compensation adds Kulla and Conty's lobe for that light to the metal part
 * (common/energy_compensation.h: (1 - E(mu_o)) (1 - E(mu_i)) / (pi (1 - Eavg)), E the lobe's
 * white directional albedo computed numerically when first needed, times metallic and their
 * Fresnel factor for Schlick's term from base_colour), so that a white metal in a white furnace
 * returns the environment; the dielectric's specular layer is left as the specification has it
 * (common/pbr.h says why). It is on by default because Cycles' Principled BSDF, which Blender's
 * glTF importer builds, defaults to "Multiscatter GGX", which returns that loss too; false gives
 * the specification's single-scattering model, which Mitsuba 3's and pbrt-v4's GGX lobes share.
 * Two-sided; emits emissive * emissive_strength from both sides, or only along the normal without
 * two_sided_emission; opaque to shadow rays (the path tracer samples the transmission instead).
 *
 * clearcoat lays KHR_materials_clearcoat's coat over all of that: a GGX lobe of alpha
 * clearcoat_roughness^2 with Schlick's Fresnel of ior 1.5 (f0 0.04), mixed in by clearcoat F
 * (coated = mix(material, coat, clearcoat F)), F at the half vector, which is the
 * specification's V.Nc for a smooth coat (plugins/materials/common/clearcoat.h says why), and
 * the emission dimmed by 1 - clearcoat F(V.Nc). The coat lies on the interpolated normal, or on
 * clearcoat_normal_texture's, never on normal_texture's: a coated surface keeps the interpolated
 * normal as its shading normal and evaluates the base on its mapped normal and the coat on its
 * own, each with the cosine of its own normal (so Whitted, which shades with the shading
 * normal, does not see normal_texture on a coated surface).
 *
 * The defaults differ from glTF's factors (base colour 1, metallic 1, roughness 1), which
 * multiply textures; these describe a plain grey plastic.
 *
 * The Whitted integrator renders it with the classic finish pigment = base_colour (1 -
 * metallic) (1 - transmission), diffuse 1, ambient 0, reflection = f0 (1 - roughness) with
 * f0 = mix(((ior - 1) / (ior + 1))^2, base_colour, metallic), transmission = base_colour
 * (1 - metallic) transmission with ior 1 (straight through) and no Fresnel weighting, and a Phong
 * highlight of strength the luminance of f0 and phong_size (1 / alpha^2 - 1) / 2 (at least 1);
 * a coat takes c = 0.04 clearcoat off pigment, transmission and that reflection and adds
 * c (1 - clearcoat_roughness) to the reflection;
 * the emission is Material::emitted(), which the classic finish has no term for.
 */
#include <glint/glint.h>

#include "common/clearcoat.h"
#include "common/lobe_material.h"
#include "common/lookup_cache.h"
#include "common/material_params.h"
#include "common/pbr.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

namespace {

namespace gm = glint::materials;
using glint::Colour;
using glint::SurfaceHit;
using glint::Vec3f;

// The classic finish the Whitted integrator renders the material with (see the doc block).
glint::ClassicFinish classicOf(const gm::PbrParameters& p, const gm::CoatedPbr& lobe) {
    float dielectric = 1 - p.metallic;
    const Colour& f0 = lobe.base().f0();
    // What the coat reflects head-on is taken off the rest and mirrored by itself.
    float coat = gm::CoatedPbr::kCoatF0 * p.clearcoat;
    glint::ClassicFinish finish = gm::blankFinish();
    finish.pigment = p.baseColour * (dielectric * (1 - p.transmission) * (1 - coat));
    finish.diffuse = 1;
    finish.setReflection(f0 * ((1 - p.roughness) * (1 - coat)) +
                         Colour(coat * (1 - p.clearcoatRoughness)));
    finish.transmission = p.baseColour * (dielectric * p.transmission * (1 - coat));
    finish.ior = 1;
    gm::addHighlight(glint::roughnessToAlpha(p.roughness), glint::luminance(f0), &finish);
    return finish;
}

// The tangent-space normal `texel` of a normal map at `hit`, scaled by `scale`, in render
// space; nothing where the hit has no uv frame or the normal would turn away from ng.
std::optional<Vec3f> mappedNormal(const SurfaceHit& hit, const Colour& texel, float scale) {
    Vec3f local{(2 * texel.r - 1) * scale, (2 * texel.g - 1) * scale, 2 * texel.b - 1};
    Vec3f n = hit.ns;
    // glTF's frame: the mesh's (interpolated) vertex tangent, Gram-Schmidt against the normal,
    // and its sign for the bitangent, as the map was baked; without one, dp/du, the bitangent
    // on dp/dv's side.
    auto orthogonal = [&](const Vec3f& t) -> std::optional<Vec3f> {
        Vec3f o = t - n * glint::dot(n, t);
        float len = glint::length(o);
        if (!(len > 0) || !std::isfinite(len)) return std::nullopt;
        return o / len;
    };
    std::optional<Vec3f> tangent;
    Vec3f bitangent;
    if (hit.tangentSign != 0) tangent = orthogonal(hit.tangent);
    if (tangent) {
        bitangent = glint::cross(n, *tangent) * hit.tangentSign;
    } else {
        tangent = orthogonal(hit.dpdu);
        if (!tangent) return std::nullopt;
        bitangent = glint::cross(n, *tangent);
        if (glint::dot(bitangent, hit.dpdv) < 0) bitangent = -bitangent;
    }
    Vec3f mapped = *tangent * local.x + bitangent * local.y + n * local.z;
    float mappedLength = glint::length(mapped);
    if (!(mappedLength > 0) || !std::isfinite(mappedLength)) return std::nullopt;
    mapped = mapped / mappedLength;
    if (glint::dot(mapped, hit.ng) <= 0) return std::nullopt;
    return mapped;
}

class Pbr final : public glint::Material, public glint::ClassicShading {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        gm::PbrParameters p;
        p.baseColour = gm::unitColour(params, "base_colour");
        p.metallic = gm::floatIn(params, "metallic", 0, 1);
        p.roughness = gm::floatIn(params, "roughness", 0, 1);
        p.ior = params.getFloat("ior");
        if (!(p.ior >= 1) || !std::isfinite(p.ior)) params.error("ior", "must be >= 1 and finite");
        p.transmission = gm::floatIn(params, "transmission", 0, 1);
        p.specular = gm::floatIn(params, "specular", 0, 1);
        p.specularColour = gm::nonNegativeColour(params, "specular_colour");
        p.clearcoat = gm::floatIn(params, "clearcoat", 0, 1);
        p.clearcoatRoughness = gm::floatIn(params, "clearcoat_roughness", 0, 1);
        p.energyCompensation = params.getBool("energy_compensation");
        Colour emissive = gm::nonNegativeColour(params, "emissive");
        float strength = params.getFloat("emissive_strength");
        if (!(strength >= 0) || !std::isfinite(strength))
            params.error("emissive_strength", "must be non-negative and finite");

        auto m = std::make_unique<Pbr>(p);
        m->emission_ = emissive * strength;
        m->twoSidedEmission_ = params.getBool("two_sided_emission");
        m->baseColourTexture_ = params.getTexture("base_colour_texture");
        m->metallicRoughnessTexture_ = params.getTexture("metallic_roughness_texture");
        m->emissiveTexture_ = params.getTexture("emissive_texture");
        m->normalTexture_ = params.getTexture("normal_texture");
        m->normalScale_ = params.getFloat("normal_scale");
        m->clearcoatTexture_ = params.getTexture("clearcoat_texture");
        m->clearcoatRoughnessTexture_ = params.getTexture("clearcoat_roughness_texture");
        m->clearcoatNormalTexture_ = params.getTexture("clearcoat_normal_texture");
        m->clearcoatNormalScale_ = params.getFloat("clearcoat_normal_scale");
        m->alpha_ = gm::floatIn(params, "alpha", 0, 1);
        m->alphaCutoff_ = gm::floatIn(params, "alpha_cutoff", 0, 1);
        std::string mode = params.getString("alpha_mode");
        if (mode == "opaque")
            m->alphaMode_ = AlphaMode::Opaque;
        else if (mode == "mask")
            m->alphaMode_ = AlphaMode::Mask;
        else if (mode == "blend")
            m->alphaMode_ = AlphaMode::Blend;
        else
            params.error("alpha_mode",
                         "must be \"opaque\", \"mask\" or \"blend\", not \"" + mode + "\"");
        if (!std::isfinite(m->normalScale_)) params.error("normal_scale", "must be finite");
        if (!std::isfinite(m->clearcoatNormalScale_))
            params.error("clearcoat_normal_scale", "must be finite");
        return m.release();
    }

    explicit Pbr(const gm::PbrParameters& p)
        : base_(p), lobe_(p), finish_(classicOf(p, lobe_)), coated_(p.clearcoat > 0) {}

    glint::BsdfFlags flags() const override {
        glint::BsdfFlags f = lobe_.flags();
        // A texture can make any point rough or diffuse: the union over the surface.
        if (metallicRoughnessTexture_)
            f = f | glint::BsdfFlags::Glossy | glint::BsdfFlags::Specular |
                glint::BsdfFlags::Diffuse;
        if (coated_ && clearcoatRoughnessTexture_)
            f = f | glint::BsdfFlags::Glossy | glint::BsdfFlags::Specular;
        return f;
    }
    Colour eval(const SurfaceHit& hit, const Vec3f& wo, const Vec3f& wi) const override {
        return variesAt(hit) ? lobeAt(hit).eval(wo, wi) : lobe_.eval(wo, wi);
    }
    bool sample(const SurfaceHit& hit, const Vec3f& wo, float uLobe, glint::Vec2f u,
                glint::BsdfSample* s) const override {
        return variesAt(hit) ? lobeAt(hit).sample(wo, uLobe, u, s) : lobe_.sample(wo, uLobe, u, s);
    }
    float pdf(const SurfaceHit& hit, const Vec3f& wo, const Vec3f& wi) const override {
        return variesAt(hit) ? lobeAt(hit).pdf(wo, wi) : lobe_.pdf(wo, wi);
    }

    Colour emitted(const SurfaceHit& hit, const Vec3f& wo) const override {
        // wo is local to the shading frame, whose normal is on the geometric normal's side.
        if (!twoSidedEmission_ && wo.z <= 0) return {};
        Colour e = emission_;
        if (emissiveTexture_) e = e * emissiveTexture_->eval(hit.textureQuery()).rgb;
        if (coated_) e = e * (variesAt(hit) ? lobeAt(hit) : lobe_).emissionWeight(wo);
        return e;
    }
    bool isEmissive() const override { return !emission_.isBlack(); }

    Colour shadowTransmission(const SurfaceHit&) const override { return {}; }
    bool mayTransmit() const override { return false; }

    // Any point may be cut out where the mesh has vertex alphas, which the material cannot see
    // beforehand.
    bool hasCutouts() const override { return alphaMode_ != AlphaMode::Opaque; }
    bool cutsOut(const SurfaceHit& hit, float u) const override {
        float a = alpha_ * hit.vertexAlpha;
        if (baseColourTexture_) {
            glint::TextureQuery q;
            q.uv = hit.uv;
            q.uv1 = hit.hasUv1 ? hit.uv1 : hit.uv;
            a *= baseColourTexture_->eval(q).a;
        }
        // MASK: glTF's cutoff; BLEND: absent as often as transparent (stochastic transparency).
        return alphaMode_ == AlphaMode::Mask ? a < alphaCutoff_ : u >= a;
    }

    // A coated surface keeps the interpolated normal as its shading normal: the coat is on it
    // unless it has a normal map of its own, and both lobes' normals are mapped from it
    // (lobeAt).
    void perturbShading(SurfaceHit* hit) const override {
        if (!normalTexture_ || coated_) return;
        Colour t = normalTexture_->eval(hit->textureQuery()).rgb;
        if (std::optional<Vec3f> n = mappedNormal(*hit, t, normalScale_)) hit->ns = *n;
    }

    const glint::ClassicShading* classicShading() const override { return this; }
    glint::ClassicFinish classic(const SurfaceHit& hit) const override {
        if (!variesAt(hit)) return finish_;
        gm::PbrParameters p = lookupAt(hit).p;
        return classicOf(p, gm::CoatedPbr(p));
    }

  private:
    enum class AlphaMode { Opaque, Mask, Blend };

    // The parameters at a query, and the texels of the normal maps a coated surface applies in
    // its lobes (the shading normal is left as it is for it: perturbShading).
    struct Lookup {
        gm::PbrParameters p;
        Colour normal, coatNormal;
    };

    bool coatNormalMapped() const { return coated_ && (normalTexture_ || clearcoatNormalTexture_); }
    bool textured() const {
        return baseColourTexture_ || metallicRoughnessTexture_ ||
               (coated_ && (clearcoatTexture_ || clearcoatRoughnessTexture_)) || coatNormalMapped();
    }
    bool variesAt(const SurfaceHit& hit) const {
        return textured() || hit.vertexColour != Colour(1);
    }

    Lookup lookupAt(const SurfaceHit& hit) const {
        Lookup l{base_, {}, {}};
        if (textured()) {
            // Several calls at one hit look up the same texels: once per thread and query.
            thread_local gm::LookupCache<Lookup> cache;
            l = cache.get(lookupKey_, hit.textureQuery(),
                          [this](const glint::TextureQuery& q) { return lookUp(q); });
        }
        l.p.baseColour = gm::clampUnit(l.p.baseColour * hit.vertexColour);
        return l;
    }
    Lookup lookUp(const glint::TextureQuery& q) const {
        Lookup l{base_, {}, {}};
        gm::PbrParameters& p = l.p;
        if (baseColourTexture_)
            p.baseColour = gm::clampUnit(p.baseColour * baseColourTexture_->eval(q).rgb);
        if (metallicRoughnessTexture_) {
            Colour mr = metallicRoughnessTexture_->eval(q).rgb;
            p.roughness = std::clamp(p.roughness * mr.g, 0.f, 1.f);
            p.metallic = std::clamp(p.metallic * mr.b, 0.f, 1.f);
        }
        if (coated_) {
            if (clearcoatTexture_)
                p.clearcoat = std::clamp(p.clearcoat * clearcoatTexture_->eval(q).rgb.r, 0.f, 1.f);
            if (clearcoatRoughnessTexture_)
                p.clearcoatRoughness = std::clamp(
                    p.clearcoatRoughness * clearcoatRoughnessTexture_->eval(q).rgb.g, 0.f, 1.f);
            if (normalTexture_) l.normal = normalTexture_->eval(q).rgb;
            if (clearcoatNormalTexture_) l.coatNormal = clearcoatNormalTexture_->eval(q).rgb;
        }
        return l;
    }
    gm::CoatedPbr lobeAt(const SurfaceHit& hit) const {
        Lookup l = lookupAt(hit);
        gm::CoatedPbr lobe(l.p);
        if (coatNormalMapped()) {
            // In the frame the host hands directions in; a map that gives no normal leaves it.
            glint::Frame frame = glint::Frame::fromNormal(hit.ns);
            auto local = [&](const glint::Texture* t, const Colour& texel, float scale) {
                std::optional<Vec3f> n = t ? mappedNormal(hit, texel, scale) : std::nullopt;
                return n ? glint::normalize(frame.toLocal(*n)) : Vec3f{0, 0, 1};
            };
            lobe.setNormals(local(normalTexture_, l.normal, normalScale_),
                            local(clearcoatNormalTexture_, l.coatNormal, clearcoatNormalScale_));
        }
        return lobe;
    }

    gm::PbrParameters base_;
    gm::CoatedPbr lobe_;
    glint::ClassicFinish finish_;
    bool coated_ = false;
    Colour emission_;
    bool twoSidedEmission_ = true;
    const glint::Texture* baseColourTexture_ = nullptr;
    const glint::Texture* metallicRoughnessTexture_ = nullptr;
    const glint::Texture* emissiveTexture_ = nullptr;
    const glint::Texture* normalTexture_ = nullptr;
    float normalScale_ = 1;
    const glint::Texture* clearcoatTexture_ = nullptr;
    const glint::Texture* clearcoatRoughnessTexture_ = nullptr;
    const glint::Texture* clearcoatNormalTexture_ = nullptr;
    float clearcoatNormalScale_ = 1;
    float alpha_ = 1, alphaCutoff_ = 0.5f;
    AlphaMode alphaMode_ = AlphaMode::Opaque;
    uint64_t lookupKey_ = gm::newLookupKey();
};

constexpr glint::ParamSpec kParams[] = {
    {"base_colour", glint::ParamType::Colour, "[0.8, 0.8, 0.8]",
     "baseColorFactor: diffuse albedo of the dielectric, f0 of the metal; each 0..1"},
    {"metallic", glint::ParamType::Float, "0", "metallicFactor, 0..1"},
    {"roughness", glint::ParamType::Float, "0.5",
     "roughnessFactor, 0..1 (GGX alpha = roughness^2)"},
    {"ior", glint::ParamType::Float, "1.5", "KHR_materials_ior, >= 1"},
    {"transmission", glint::ParamType::Float, "0",
     "KHR_materials_transmission factor (thin-walled), 0..1"},
    {"specular", glint::ParamType::Float, "1",
     "KHR_materials_specular specularFactor, 0..1: scales the dielectric's Fresnel"},
    {"specular_colour", glint::ParamType::Colour, "[1, 1, 1]",
     "KHR_materials_specular specularColorFactor, >= 0: tints its f0"},
    {"emissive", glint::ParamType::Colour, "[0, 0, 0]", "emissiveFactor, each >= 0"},
    {"emissive_strength", glint::ParamType::Float, "1", "KHR_materials_emissive_strength, >= 0"},
    {"two_sided_emission", glint::ParamType::Bool, "true",
     "emit from the back face too (else only along the normal)"},
    {"base_colour_texture", glint::ParamType::Texture, "null",
     "baseColorTexture: rgb multiplies base_colour"},
    {"metallic_roughness_texture", glint::ParamType::Texture, "null",
     "metallicRoughnessTexture: blue multiplies metallic, green roughness"},
    {"emissive_texture", glint::ParamType::Texture, "null", "emissiveTexture: multiplies emissive"},
    {"normal_texture", glint::ParamType::Texture, "null", "normalTexture: tangent-space normals"},
    {"normal_scale", glint::ParamType::Float, "1", "normalTexture.scale"},
    {"clearcoat", glint::ParamType::Float, "0", "KHR_materials_clearcoat clearcoatFactor, 0..1"},
    {"clearcoat_roughness", glint::ParamType::Float, "0",
     "clearcoatRoughnessFactor, 0..1 (GGX alpha = clearcoat_roughness^2)"},
    {"clearcoat_texture", glint::ParamType::Texture, "null",
     "clearcoatTexture: red multiplies clearcoat"},
    {"clearcoat_roughness_texture", glint::ParamType::Texture, "null",
     "clearcoatRoughnessTexture: green multiplies clearcoat_roughness"},
    {"clearcoat_normal_texture", glint::ParamType::Texture, "null",
     "clearcoatNormalTexture: the coat's tangent-space normals"},
    {"clearcoat_normal_scale", glint::ParamType::Float, "1", "clearcoatNormalTexture.scale"},
    {"alpha", glint::ParamType::Float, "1", "coverage (baseColorFactor's alpha), 0..1"},
    {"alpha_mode", glint::ParamType::String, "\"opaque\"",
     "\"opaque\", \"mask\" (absent where alpha < alpha_cutoff) or \"blend\""},
    {"alpha_cutoff", glint::ParamType::Float, "0.5", "alphaCutoff of \"mask\", 0..1"},
    {"energy_compensation", glint::ParamType::Bool, "true",
     "Kulla-Conty's multiple-scattering lobe for the metal part (a white rough metal loses no "
     "energy)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Material, "pbr", "glTF 2.0 metallic-roughness (Appendix B)", kParams,
             Pbr::create)
