// SPDX-License-Identifier: Apache-2.0
/**
 * conductor — a metal: Fresnel reflection from a complex index of refraction, smooth or rough.
 *
 * | parameter | type   | default                        | meaning                                |
 * |-----------|--------|--------------------------------|----------------------------------------|
 * | eta       | colour | [0.143119, 0.374957, 1.442479] | real part n of the index, per channel  |
 * | k         | colour | [3.98316, 2.385721, 1.603215]  | imaginary part k (absorption), per     |
 * |           |        |                                | channel                                |
 * | roughness | float  | 0                              | glTF perceptual roughness, 0..1: GGX   |
 * |           |        |                                | alpha = roughness^2; 0: a mirror       |
 * | energy_compensation | bool | true                 | add Kulla-Conty's multiple-scattering  |
 * |           |        |                                | lobe, which returns the energy the     |
 * |           |        |                                | single-scattering lobe loses           |
 *
 * The defaults are gold: the RGB reduction of measured n and k that Mitsuba and other renderers
 * give for Au, relative to air. Reflectance is Fresnel's for the complex index n + i k per
 * channel (pbrt-v4's conductor), at normal incidence ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2).
 * With roughness, it is Torrance-Sparrow microfacet reflection with the Trowbridge-Reitz (GGX)
 * distribution and height-correlated Smith shadowing, sampled through the visible normals; below
 * an alpha of 10^-3 (roughness 0.0316) it is a perfect mirror. Two-sided; opaque to shadow rays.
 *
 * That lobe reflects each ray once, and the light that would reflect again among the microfacets
 * is lost: a white rough metal comes out dark (at roughness 1 it reflects 31% of the light at
 * normal incidence). energy_compensation adds Kulla and Conty's lobe for that light (their
 * SIGGRAPH 2017 course; common/energy_compensation.h): (1 - E(mu_o)) (1 - E(mu_i)) /
 * (pi (1 - Eavg)), E the single-scattering lobe's white directional albedo, computed numerically
 * when first needed, times their Fresnel factor Favg^2 Eavg / (1 - Favg (1 - Eavg)), Favg this
 * index's Fresnel reflectance averaged over the hemisphere; a white furnace then returns the
 * environment. It is on by default, as a new Principled BSDF in Cycles (and its Conductor BSDF)
 * is "Multiscatter GGX", which likewise returns the single-scattering loss: a metal should not
 * darken as it roughens. Mitsuba 3's roughconductor and pbrt-v4's conductor have no such term;
 * false gives their lobe, for comparisons with them.
 *
 * The Whitted integrator renders it with the classic finish reflection = the reflectance at
 * normal incidence, diffuse 0, ambient 0, and a Phong highlight of strength the luminance of
 * that reflectance and phong_size (1 / alpha^2 - 1) / 2 (at least 1) standing in for the lobe.
 */
#include <glint/glint.h>

#include "common/conductor.h"
#include "common/lobe_material.h"
#include "common/material_params.h"

#include <memory>

namespace {

namespace gm = glint::materials;

glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
    glint::Colour eta = gm::nonNegativeColour(params, "eta", /*positive=*/true);
    glint::Colour k = gm::nonNegativeColour(params, "k");
    float alpha = glint::roughnessToAlpha(gm::floatIn(params, "roughness", 0, 1));
    gm::ConductorFresnel fresnel{eta, k};
    glint::ClassicFinish finish = gm::blankFinish();
    finish.setReflection(fresnel(1));
    gm::addHighlight(alpha, glint::luminance(finish.reflectionMax), &finish);
    gm::Conductor lobe(glint::TrowbridgeReitz(alpha), fresnel,
                       params.getBool("energy_compensation"));
    return std::make_unique<gm::LobeMaterial<gm::Conductor>>(lobe, finish).release();
}

constexpr glint::ParamSpec kParams[] = {
    {"eta", glint::ParamType::Colour, "[0.143119, 0.374957, 1.442479]",
     "real part n of the index of refraction, per channel (default: gold)"},
    {"k", glint::ParamType::Colour, "[3.98316, 2.385721, 1.603215]",
     "imaginary part k of the index (absorption), per channel (default: gold)"},
    {"roughness", glint::ParamType::Float, "0",
     "glTF perceptual roughness 0..1 (GGX alpha = roughness^2); 0: a mirror"},
    {"energy_compensation", glint::ParamType::Bool, "true",
     "add Kulla-Conty's multiple-scattering lobe (a white rough metal loses no energy)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Material, "conductor", "metal: complex Fresnel, smooth or GGX rough",
             kParams, create)
