// SPDX-License-Identifier: Apache-2.0
// The physically based material plugins through the host: their factories' checks, that they
// hand the lobes the directions unchanged, what they show shadow rays, and the classic finish
// each gives the Whitted integrator (the mappings their doc blocks state). The lobes themselves
// are tested in bsdf_test.cpp.
#include "test_support.h"

#include <glint/glint.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

namespace {

using glint::Colour;
using glint::Vec3f;

std::shared_ptr<glint::Material> material(const std::string& type, const std::string& params) {
    return std::dynamic_pointer_cast<glint::Material>(
        glint::test::createObject(glint::Kind::Material, type, params));
}

std::string errorOf(const std::string& type, const std::string& params) {
    return glint::test::errorOf([&] { material(type, params); });
}

const glint::SurfaceHit kHit{};
const Vec3f kWo = glint::normalize(Vec3f{0.3f, -0.2f, 0.9f});
const Vec3f kWi = glint::normalize(Vec3f{-0.5f, 0.1f, 0.7f});

TEST(MaterialPlugins, RejectBadParameters) {
    struct Bad {
        const char* type;
        const char* params;
        const char* parameter;
    };
    for (const Bad& b : {Bad{"diffuse", R"({"reflectance": [0.5, 1.5, 0.5]})", "reflectance"},
                         Bad{"diffuse", R"({"reflectance": [-0.1, 0.5, 0.5]})", "reflectance"},
                         Bad{"conductor", R"({"eta": [0, 1, 1]})", "eta"},
                         Bad{"conductor", R"({"k": [1, -1, 1]})", "k"},
                         Bad{"conductor", R"({"roughness": 1.5})", "roughness"},
                         Bad{"dielectric", R"({"ior": 0})", "ior"},
                         Bad{"dielectric", R"({"roughness": -0.1})", "roughness"},
                         Bad{"pbr", R"({"base_colour": [2, 0, 0]})", "base_colour"},
                         Bad{"pbr", R"({"metallic": 1.1})", "metallic"},
                         Bad{"pbr", R"({"ior": 0.9})", "ior"},
                         Bad{"pbr", R"({"transmission": -1})", "transmission"},
                         Bad{"pbr", R"({"emissive": [-1, 0, 0]})", "emissive"},
                         Bad{"pbr", R"({"clearcoat": 1.5})", "clearcoat"},
                         Bad{"pbr", R"({"clearcoat_roughness": -0.1})", "clearcoat_roughness"},
                         Bad{"pbr", R"({"emissive_strength": -2})", "emissive_strength"},
                         Bad{"classic", R"({"filter": 1.5})", "filter"},
                         Bad{"classic", R"({"transmit": -0.1})", "transmit"},
                         Bad{"classic", R"({"ambient": [0.1, -1, 0]})", "ambient"},
                         Bad{"classic", R"({"emission": -1})", "emission"},
                         Bad{"classic", R"({"reflection_max": [0, 0, -1]})", "reflection_max"},
                         Bad{"classic", R"({"reflection_exponent": 0})", "reflection_exponent"},
                         Bad{"classic", R"({"reflection_falloff": -1})", "reflection_falloff"},
                         Bad{"classic", R"({"fade_distance": -1})", "fade_distance"},
                         Bad{"classic", R"({"fade_colour": [-1, 0, 0]})", "fade_colour"}}) {
        std::string error = errorOf(b.type, b.params);
        EXPECT_NE(error.find(std::string("parameter '") + b.parameter + "'"), std::string::npos)
            << b.type << " " << b.params << ": " << error;
    }
    EXPECT_NE(errorOf("pbr", R"({"metallic": 2})").find("must be from 0 to 1"), std::string::npos);
}

TEST(MaterialPlugins, DiffuseIsLambertAndItsOwnClassicFinish) {
    auto m = material("diffuse", R"({"reflectance": [0.2, 0.4, 0.6]})");
    ASSERT_TRUE(m);
    EXPECT_EQ(m->flags(), glint::BsdfFlags::DiffuseReflection);
    Colour f = m->eval(kHit, kWo, kWi);
    EXPECT_FLOAT_EQ(f.g, 0.4f / glint::kPi);
    EXPECT_FLOAT_EQ(m->pdf(kHit, kWo, kWi), kWi.z / glint::kPi);
    EXPECT_TRUE(m->eval(kHit, kWo, -kWi).isBlack());
    glint::BsdfSample s;
    ASSERT_TRUE(m->sample(kHit, kWo, 0.5f, {0.3f, 0.6f}, &s));
    EXPECT_GT(s.wi.z, 0);
    EXPECT_TRUE(m->shadowTransmission(kHit).isBlack());
    EXPECT_FALSE(m->mayTransmit());
    EXPECT_FALSE(m->isEmissive());
    ASSERT_TRUE(m->classicShading());
    glint::ClassicFinish c = m->classicShading()->classic(kHit);
    EXPECT_EQ(c.pigment, Colour(0.2f, 0.4f, 0.6f));
    EXPECT_EQ(c.diffuse, 1);
    EXPECT_EQ(c.ambient, Colour(0));
    EXPECT_EQ(c.phong, 0);
    EXPECT_TRUE(c.reflectionMin.isBlack());
    EXPECT_TRUE(c.reflectionMax.isBlack());
    EXPECT_TRUE(c.transmission.isBlack());
}

TEST(MaterialPlugins, ClassicReadsPovRaysFinishAndInterior) {
    auto m = material("classic", R"({"pigment": [0.5, 0.25, 1], "filter": 0.5, "transmit": 0.25,
        "ambient": [0.1, 0.2, 0.3], "emission": 0.5, "reflection": 0.2, "reflection_max": 0.8,
        "reflection_fresnel": true, "reflection_exponent": 2, "conserve_energy": true,
        "ior": 1.5, "fade_distance": 2, "fade_power": 1001, "fade_colour": [1, 0.5, 0]})");
    ASSERT_TRUE(m);
    glint::ClassicFinish c = m->classicShading()->classic(kHit);
    EXPECT_EQ(c.filter, 0.5f);
    EXPECT_EQ(c.transmit, 0.25f);
    EXPECT_EQ(c.ambient, Colour(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(c.emission, Colour(0.5f));
    // `reflection` sets both bounds; reflection_max then overrides its own.
    EXPECT_EQ(c.reflectionMin, Colour(0.2f));
    EXPECT_EQ(c.reflectionMax, Colour(0.8f));
    EXPECT_TRUE(c.reflectionFresnel);
    EXPECT_EQ(c.reflectionExponent, 2);
    EXPECT_TRUE(c.conserveEnergy);
    EXPECT_EQ(c.fadeDistance, 2);
    EXPECT_EQ(c.fadePower, 1001);
    EXPECT_EQ(c.fadeColour, Colour(1, 0.5f, 0));
    // A shadow ray keeps filter * pigment + transmit: (0.25, 0.125, 0.5) + 0.25.
    EXPECT_TRUE(m->mayTransmit());
    EXPECT_EQ(m->shadowTransmission(kHit), Colour(0.5f, 0.375f, 0.75f));
    auto opaque = material("classic", "{}");
    EXPECT_FALSE(opaque->mayTransmit());
    EXPECT_EQ(opaque->classicShading()->classic(kHit).ambient, Colour(0.1f));
}

TEST(MaterialPlugins, ClassicPigmentMayBeATextureLookedUpPerHit) {
    // A solid checker of unit cubes as the pigment: the finish and the path tracer's lobes
    // take the colour of the cube the hit is in; filter and transmit stay 0 (a checker has none).
    auto scene = glint::test::loadScene(R"({
      "camera": {"type": "perspective"},
      "materials": [{"name": "m", "type": "classic", "diffuse": 0.5,
        "pigment": {"type": "checker", "mapping": "solid", "scale": 1,
                    "colour_a": [1, 0, 0], "colour_b": [0, 0, 1]}}],
      "shapes": [{"type": "sphere", "material": "m"}]
    })");
    const glint::Material* m = scene.namedMaterials.at("m");
    glint::SurfaceHit a, b;
    a.p = {0.5f, 0.5f, 0.5f};
    b.p = {1.5f, 0.5f, 0.5f};
    glint::ClassicFinish fa = m->classicShading()->classic(a);
    glint::ClassicFinish fb = m->classicShading()->classic(b);
    EXPECT_EQ(fa.pigment, Colour(1, 0, 0));
    EXPECT_EQ(fb.pigment, Colour(0, 0, 1));
    EXPECT_EQ(fa.diffuse, 0.5f);
    EXPECT_EQ(fa.filter, 0);
    EXPECT_EQ(fa.transmit, 0);
    EXPECT_FLOAT_EQ(m->eval(a, kWo, kWi).r, 0.5f / glint::kPi);
    EXPECT_EQ(m->eval(a, kWo, kWi).b, 0);
    EXPECT_FLOAT_EQ(m->eval(b, kWo, kWi).b, 0.5f / glint::kPi);
    EXPECT_EQ(m->flags(), glint::BsdfFlags::DiffuseReflection);
}

TEST(MaterialPlugins, ConductorDefaultsToGold) {
    // Smooth gold: a mirror whose reflectance at normal incidence is ((n - 1)^2 + k^2) /
    // ((n + 1)^2 + k^2), about (0.97, 0.80, 0.32); Whitted mirrors with that colour.
    auto m = material("conductor", "{}");
    ASSERT_TRUE(m);
    EXPECT_EQ(m->flags(), glint::BsdfFlags::SpecularReflection);
    glint::BsdfSample s;
    ASSERT_TRUE(m->sample(kHit, {0, 0, 1}, 0.5f, {0.5f, 0.5f}, &s));
    auto f0 = [](double n, double k) {
        return ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
    };
    EXPECT_NEAR(s.f.r, f0(0.143119, 3.98316), 1e-5);
    EXPECT_NEAR(s.f.g, f0(0.374957, 2.385721), 1e-5);
    EXPECT_NEAR(s.f.b, f0(1.442479, 1.603215), 1e-5);
    EXPECT_GT(s.f.r, s.f.g);
    EXPECT_GT(s.f.g, s.f.b);
    glint::ClassicFinish c = m->classicShading()->classic(kHit);
    EXPECT_NEAR(c.reflectionMax.b, s.f.b, 1e-6);
    EXPECT_EQ(c.reflectionMin, c.reflectionMax);
    EXPECT_EQ(c.diffuse, 0);
    EXPECT_EQ(c.ambient, Colour(0));
    EXPECT_NEAR(c.phong, glint::luminance(c.reflectionMax), 1e-6);
    // Rough: glossy, and a wider highlight for Whitted.
    auto rough = material("conductor", R"({"roughness": 0.5})");
    EXPECT_EQ(rough->flags(), glint::BsdfFlags::GlossyReflection);
    EXPECT_GT(rough->eval(kHit, kWo, kWi).r, 0);
    EXPECT_GT(rough->pdf(kHit, kWo, kWi), 0);
    EXPECT_FLOAT_EQ(rough->classicShading()->classic(kHit).phongSize, (1 / 0.0625f - 1) / 2);
}

TEST(MaterialPlugins, DielectricRefractsAndWhittedRendersItAsFresnelGlass) {
    auto m = material("dielectric", R"({"ior": 1.33})");
    ASSERT_TRUE(m);
    EXPECT_EQ(m->flags(), glint::BsdfFlags::Reflection | glint::BsdfFlags::Transmission |
                              glint::BsdfFlags::Specular);
    glint::BsdfSample s;
    ASSERT_TRUE(m->sample(kHit, kWo, 0.999f, {0.5f, 0.5f}, &s));
    EXPECT_EQ(s.flags, glint::BsdfFlags::SpecularTransmission);
    EXPECT_FLOAT_EQ(s.eta, 1.33f);
    EXPECT_TRUE(m->shadowTransmission(kHit).isBlack());
    EXPECT_FALSE(m->mayTransmit());
    glint::ClassicFinish c = m->classicShading()->classic(kHit);
    EXPECT_EQ(c.transmission, Colour(1));
    EXPECT_FLOAT_EQ(c.ior, 1.33f);
    EXPECT_TRUE(c.fresnel);
    EXPECT_EQ(c.diffuse, 0);
    EXPECT_EQ(c.ambient, Colour(0));
    // Thin: straight through, for Whitted too (ior 1), with the sheet's fractions.
    auto thin = material("dielectric", R"({"thin": true})");
    ASSERT_TRUE(thin->sample(kHit, kWo, 0.999f, {0.5f, 0.5f}, &s));
    EXPECT_EQ(s.wi, -kWo);
    EXPECT_EQ(s.eta, 1);
    glint::ClassicFinish t = thin->classicShading()->classic(kHit);
    EXPECT_EQ(t.ior, 1);
    EXPECT_FALSE(t.fresnel);
    EXPECT_NEAR(t.reflectionMin.r, 1.0 / 13, 1e-6);  // 2 r / (1 + r), r = 0.04
    EXPECT_NEAR(t.transmission.r, 12.0 / 13, 1e-6);
    // Rough: glossy transmission.
    auto rough = material("dielectric", R"({"roughness": 0.4})");
    EXPECT_EQ(rough->flags(), glint::BsdfFlags::Reflection | glint::BsdfFlags::Transmission |
                                  glint::BsdfFlags::Glossy);
    EXPECT_GT(rough->eval(kHit, kWo, -kWo).r, 0);  // straight through: a likely microfacet
}

TEST(MaterialPlugins, PbrEmitsAndMapsMetallicRoughnessToTheClassicFinish) {
    auto m = material("pbr", R"({"base_colour": [0.8, 0.4, 0.2], "metallic": 0.5,
                                "roughness": 0.4, "transmission": 0.5,
                                "emissive": [1, 0.5, 0], "emissive_strength": 4})");
    ASSERT_TRUE(m);
    EXPECT_TRUE(m->isEmissive());
    EXPECT_EQ(m->emitted(kHit, kWo), Colour(4, 2, 0));
    EXPECT_EQ(m->emitted(kHit, -kWo), Colour(4, 2, 0));
    EXPECT_EQ(m->flags(), glint::BsdfFlags::Reflection | glint::BsdfFlags::Transmission |
                              glint::BsdfFlags::Diffuse | glint::BsdfFlags::Glossy);
    EXPECT_GT(m->eval(kHit, kWo, kWi).r, 0);
    EXPECT_GT(m->eval(kHit, kWo, -kWi).r, 0);
    EXPECT_FALSE(m->mayTransmit());
    glint::ClassicFinish c = m->classicShading()->classic(kHit);
    // pigment = base (1 - metallic) (1 - transmission); f0 = mix(0.04, base, metallic).
    EXPECT_NEAR(c.pigment.r, 0.8 * 0.5 * 0.5, 1e-6);
    EXPECT_EQ(c.diffuse, 1);
    EXPECT_EQ(c.ambient, Colour(0));
    EXPECT_NEAR(c.reflectionMin.g, (0.04 * 0.5 + 0.4 * 0.5) * (1 - 0.4), 1e-6);
    EXPECT_NEAR(c.transmission.b, 0.2 * 0.5 * 0.5, 1e-6);
    EXPECT_EQ(c.ior, 1);
    EXPECT_FLOAT_EQ(c.phongSize, (1 / 0.0256f - 1) / 2);
    auto plain = material("pbr", "{}");
    EXPECT_FALSE(plain->isEmissive());
    EXPECT_TRUE(plain->emitted(kHit, kWo).isBlack());
}

// A smooth coat over a base that reflects nothing, its coat and base normal maps constant
// textures of `coatNormal` and `baseNormal` (tangent-space rgb, or none where empty).
const glint::Material* coatedMaterial(glint::SceneDescription* scene, const std::string& coatNormal,
                                      const std::string& baseNormal) {
    std::string maps;
    if (!coatNormal.empty())
        maps +=
            R"(, "clearcoat_normal_texture": {"type": "constant", "value": )" + coatNormal + "}";
    if (!baseNormal.empty())
        maps += R"(, "normal_texture": {"type": "constant", "value": )" + baseNormal + "}";
    *scene = glint::test::loadScene(R"({"camera": {"type": "perspective"},
      "materials": [{"name": "m", "type": "pbr", "base_colour": 0, "specular": 0,
                     "emissive": [1, 1, 1], "clearcoat": 1, "clearcoat_roughness": 0)" +
                                    maps + R"(}],
      "shapes": [{"type": "sphere", "material": "m"}]})");
    return scene->namedMaterials.at("m");
}

TEST(MaterialPlugins, PbrCoatLiesOnItsOwnNormalMapOrTheInterpolatedNormal) {
    // A hit with the shading frame's axes as its tangents: the maps' tangent space is the frame.
    glint::SurfaceHit hit;
    hit.ng = hit.ns = {0, 0, 1};
    hit.dpdu = {1, 0, 0};
    hit.dpdv = {0, 1, 0};
    const Vec3f wo{0, 0, 1};
    glint::SceneDescription scene;
    // The coat's map (0.75, 0.5, 1) is the normal (0.5, 0, 1): the mirror about it.
    const glint::Material* m = coatedMaterial(&scene, "[0.75, 0.5, 1]", "");
    glint::SurfaceHit h = hit;
    m->perturbShading(&h);
    EXPECT_EQ(h.ns, hit.ns);
    glint::BsdfSample s;
    ASSERT_TRUE(m->sample(h, wo, 0.5f, {0.5f, 0.5f}, &s));
    Vec3f n = glint::normalize(Vec3f{0.5f, 0, 1});
    Vec3f expected = glint::reflect(wo, n);
    EXPECT_NEAR(s.wi.x, expected.x, 1e-6);
    EXPECT_NEAR(s.wi.z, expected.z, 1e-6);
    // Emission is dimmed by the coat's Fresnel at wo.n.
    double f = 0.04 + 0.96 * std::pow(1 - double(n.z), 5);
    EXPECT_NEAR(m->emitted(h, wo).r, 1 - f, 1e-6);
    // The base's map alone leaves the coat on the interpolated normal: straight back. The
    // shading normal is not replaced on a coated surface.
    m = coatedMaterial(&scene, "", "[0.75, 0.5, 1]");
    h = hit;
    m->perturbShading(&h);
    EXPECT_EQ(h.ns, hit.ns);
    ASSERT_TRUE(m->sample(h, wo, 0.5f, {0.5f, 0.5f}, &s));
    EXPECT_EQ(s.wi, wo);
    EXPECT_NEAR(m->emitted(h, wo).r, 0.96, 1e-6);
}

}  // namespace
