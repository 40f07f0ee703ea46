// SPDX-License-Identifier: Apache-2.0
/**
 * classic — POV-Ray's classic pigment + finish, shaded by the Whitted integrator.
 *
 * | parameter    | type   | default         | meaning                                         |
 * |--------------|--------|-----------------|-------------------------------------------------|
 * | pigment      | colour | [0.8, 0.8, 0.8] | surface colour (POV-Ray's default is black)     |
 * | ambient      | float  | 0.1             | ambient term, times ambient_light and pigment   |
 * | diffuse      | float  | 0.6             | Lambert term                                    |
 * | brilliance   | float  | 1               | exponent on the diffuse cosine                  |
 * | phong        | float  | 0               | Phong highlight strength                        |
 * | phong_size   | float  | 40              | Phong exponent                                  |
 * | specular     | float  | 0               | Blinn highlight strength                        |
 * | roughness    | float  | 0.05            | Blinn exponent is 1 / roughness                 |
 * | reflection   | colour | 0               | mirror reflection weight                        |
 * | transmission | colour | 0               | refraction weight (POV-Ray transmit)            |
 * | ior          | float  | 1               | index of refraction of the interior             |
 * | fresnel      | bool   | false           | weight reflection/refraction by Fresnel         |
 *
 * Finish defaults are POV-Ray 3.7's, so POV-Ray scenes map onto it one to one; only the
 * pigment default differs (a black default makes unpainted Glint objects invisible).
 */
#include <glint/glint.h>

#include <memory>

namespace {

class Classic final : public glint::Material {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto m = std::make_unique<Classic>();
        glint::ClassicFinish& f = m->finish_;
        f.pigment = params.getColour("pigment");
        f.ambient = params.getFloat("ambient");
        f.diffuse = params.getFloat("diffuse");
        f.brilliance = params.getFloat("brilliance");
        f.phong = params.getFloat("phong");
        f.phongSize = params.getFloat("phong_size");
        f.specular = params.getFloat("specular");
        f.roughness = params.getFloat("roughness");
        f.reflection = params.getColour("reflection");
        f.transmission = params.getColour("transmission");
        f.ior = params.getFloat("ior");
        f.fresnel = params.getBool("fresnel");
        auto nonNegative = [&](const char* name, const glint::Colour& c) {
            if (c.r < 0 || c.g < 0 || c.b < 0) params.error(name, "must not be negative");
        };
        nonNegative("pigment", f.pigment);
        nonNegative("reflection", f.reflection);
        nonNegative("transmission", f.transmission);
        for (auto [name, v] : {std::pair{"ambient", f.ambient},
                               {"diffuse", f.diffuse},
                               {"phong", f.phong},
                               {"specular", f.specular}})
            if (v < 0) params.error(name, "must not be negative");
        if (!(f.brilliance > 0)) params.error("brilliance", "must be positive");
        if (!(f.phongSize > 0)) params.error("phong_size", "must be positive");
        if (!(f.roughness > 0)) params.error("roughness", "must be positive");
        if (!(f.ior > 0)) params.error("ior", "must be positive");
        return m.release();
    }

    glint::ClassicFinish classic(const glint::SurfaceHit&) const override { return finish_; }
    glint::Colour shadowTransmission(const glint::SurfaceHit&) const override {
        return finish_.transmission;
    }
    bool mayTransmit() const override { return !finish_.transmission.isBlack(); }

  private:
    glint::ClassicFinish finish_;
};

constexpr glint::ParamSpec kParams[] = {
    {"pigment", glint::ParamType::Colour, "[0.8, 0.8, 0.8]", "surface colour"},
    {"ambient", glint::ParamType::Float, "0.1", "ambient term"},
    {"diffuse", glint::ParamType::Float, "0.6", "Lambert term"},
    {"brilliance", glint::ParamType::Float, "1", "exponent on the diffuse cosine"},
    {"phong", glint::ParamType::Float, "0", "Phong highlight strength"},
    {"phong_size", glint::ParamType::Float, "40", "Phong exponent"},
    {"specular", glint::ParamType::Float, "0", "Blinn highlight strength"},
    {"roughness", glint::ParamType::Float, "0.05", "Blinn exponent is 1/roughness"},
    {"reflection", glint::ParamType::Colour, "0", "mirror reflection weight"},
    {"transmission", glint::ParamType::Colour, "0", "refraction weight (POV-Ray transmit)"},
    {"ior", glint::ParamType::Float, "1", "index of refraction of the interior"},
    {"fresnel", glint::ParamType::Bool, "false", "weight reflection and refraction by Fresnel"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Material, "classic", "POV-Ray classic pigment and finish", kParams,
             Classic::create)
