// SPDX-License-Identifier: Apache-2.0
/**
 * diffuse — Lambertian reflection: a matte surface.
 *
 * | parameter   | type   | default         | meaning                                        |
 * |-------------|--------|-----------------|------------------------------------------------|
 * | reflectance | colour | [0.8, 0.8, 0.8] | fraction of light reflected, each channel 0..1 |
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
#include "common/material_params.h"

#include <memory>

namespace {

namespace gm = glint::materials;

glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
    glint::Colour reflectance = gm::unitColour(params, "reflectance");
    glint::ClassicFinish finish = gm::blankFinish();
    finish.pigment = reflectance;
    finish.diffuse = 1;
    return std::make_unique<gm::LobeMaterial<gm::Lambert>>(gm::Lambert(reflectance), finish)
        .release();
}

constexpr glint::ParamSpec kParams[] = {
    {"reflectance", glint::ParamType::Colour, "[0.8, 0.8, 0.8]",
     "fraction of light reflected, each channel 0..1"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Material, "diffuse", "Lambertian reflection (matte)", kParams, create)
