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
 * | emissive          | colour | [0, 0, 0]       | emissiveFactor, each >= 0                    |
 * | emissive_strength | float  | 1               | KHR_materials_emissive_strength, >= 0        |
 *
 * With KHR_materials_ior, KHR_materials_transmission (thin-walled, as without
 * KHR_materials_volume) and KHR_materials_emissive_strength. The BRDF is that of the glTF 2.0
 * specification's Appendix B: a Lambert base of base_colour (1 -
 * metallic) under a GGX specular layer with height-correlated Smith G, mixed by Schlick's
 * Fresnel at the half vector (fresnel_mix for the dielectric, conductor_fresnel with f0 =
 * base_colour for the metal). transmission replaces that share of the dielectric's diffuse
 * base by the specular lobe transmitted through a thin wall (no refraction: the lobe mirrored
 * through the surface), tinted by base_colour. plugins/materials/common/pbr.h has the formulas
 * and how a lobe is chosen when sampling. Like the specification's, the model does not
 * conserve energy at grazing incidence. Two-sided; emits emissive * emissive_strength
 * from both sides; opaque to shadow rays (the path tracer samples the transmission instead).
 *
 * The defaults differ from glTF's factors (base colour 1, metallic 1, roughness 1), which
 * multiply textures; these describe a plain grey plastic.
 *
 * The Whitted integrator renders it with the classic finish pigment = base_colour (1 -
 * metallic) (1 - transmission), diffuse 1, ambient 0, reflection = f0 (1 - roughness) with
 * f0 = mix(((ior - 1) / (ior + 1))^2, base_colour, metallic), transmission = base_colour
 * (1 - metallic) transmission with ior 1 (straight through) and no Fresnel weighting, and a Phong
 * highlight of strength the luminance of f0 and phong_size (1 / alpha^2 - 1) / 2 (at least 1);
 * the emission is Material::emitted(), which the classic finish has no term for.
 */
#include <glint/glint.h>

#include "common/lobe_material.h"
#include "common/material_params.h"
#include "common/pbr.h"

#include <cmath>
#include <memory>

namespace {

namespace gm = glint::materials;
using glint::Colour;

class Pbr final : public gm::LobeMaterial<gm::Pbr> {
  public:
    Pbr(const gm::Pbr& lobe, const glint::ClassicFinish& finish, const Colour& emission)
        : LobeMaterial(lobe, finish), emission_(emission) {}

    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        gm::PbrParameters p;
        p.baseColour = gm::unitColour(params, "base_colour");
        p.metallic = gm::floatIn(params, "metallic", 0, 1);
        p.roughness = gm::floatIn(params, "roughness", 0, 1);
        p.ior = params.getFloat("ior");
        if (!(p.ior >= 1) || !std::isfinite(p.ior)) params.error("ior", "must be >= 1 and finite");
        p.transmission = gm::floatIn(params, "transmission", 0, 1);
        Colour emissive = gm::nonNegativeColour(params, "emissive");
        float strength = params.getFloat("emissive_strength");
        if (!(strength >= 0) || !std::isfinite(strength))
            params.error("emissive_strength", "must be non-negative and finite");

        gm::Pbr lobe(p);
        float dielectric = 1 - p.metallic;
        glint::ClassicFinish finish = gm::blankFinish();
        finish.pigment = p.baseColour * (dielectric * (1 - p.transmission));
        finish.diffuse = 1;
        finish.reflection = lobe.f0() * (1 - p.roughness);
        finish.transmission = p.baseColour * (dielectric * p.transmission);
        finish.ior = 1;
        gm::addHighlight(glint::roughnessToAlpha(p.roughness), glint::luminance(lobe.f0()),
                         &finish);
        return std::make_unique<Pbr>(lobe, finish, emissive * strength).release();
    }

    Colour emitted(const glint::SurfaceHit&, const glint::Vec3f&) const override {
        return emission_;
    }
    bool isEmissive() const override { return !emission_.isBlack(); }

  private:
    Colour emission_;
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
    {"emissive", glint::ParamType::Colour, "[0, 0, 0]", "emissiveFactor, each >= 0"},
    {"emissive_strength", glint::ParamType::Float, "1", "KHR_materials_emissive_strength, >= 0"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Material, "pbr", "glTF 2.0 metallic-roughness (Appendix B)", kParams,
             Pbr::create)
