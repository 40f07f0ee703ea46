// SPDX-License-Identifier: Apache-2.0
// The `layered` and `blend` materials (POV-Ray's layered textures and texture_map) through the
// host: their factories' checks, the stacks of layers they hand the Whitted integrator (each
// layer's own finish and normal), what shadow rays keep through them, and the mixture the path
// tracer sees. How Whitted shades the stacks is held to POV-Ray's renders in
// pov_shading_test.cpp (layered.pov, texture_map.pov).
#include "test_support.h"

#include <glint/glint.h>

#include <gtest/gtest.h>

#include <string>

namespace {

using glint::Colour;
using glint::Vec3f;

// A scene whose materials are `materials` (JSON objects), on one sphere of the last.
glint::SceneDescription sceneWith(const std::string& materials) {
    return glint::test::loadScene(R"({"camera": {"type": "perspective"}, "materials": [)" +
                                  materials +
                                  R"(], "shapes": [{"type": "sphere", "material": "top"}]})");
}

// Two classic layers under `top`: a red pigment letting 0.25 through (transmit), over a
// green one with a bumpy normal of its own.
const std::string kLayers =
    R"({"name": "coat", "type": "classic", "pigment": [1, 0, 0], "transmit": 0.25,
        "phong": 0.5},
       {"name": "base", "type": "classic", "pigment": [0, 1, 0], "transmit": 0.5,
        "normal": {"type": "pattern", "pattern": "bumps", "normal": true, "bump_size": 2}})";

glint::SurfaceHit hitAt(const Vec3f& p) {
    glint::SurfaceHit hit;
    hit.p = p;
    hit.ng = hit.ns = {0, 0, 1};
    hit.setFootprint({0, 0, -1}, 0);
    return hit;
}

TEST(LayeredMaterial, BadPartsAreErrorsAtTheirParameter) {
    std::string e = glint::test::errorOf([] {
        sceneWith(kLayers + R"(, {"name": "stack", "type": "layered", "layers": ["coat", "base"]},
                  {"name": "top", "type": "layered", "layers": ["stack", "base"]})");
    });
    EXPECT_NE(e.find("parameter 'layers' of 'layered': a layer must be a single finish"),
              std::string::npos)
        << e;
    e = glint::test::errorOf(
        [] { sceneWith(R"({"name": "top", "type": "layered", "layers": []})"); });
    EXPECT_NE(e.find("parameter 'layers' of 'layered': needs at least one material"),
              std::string::npos)
        << e;
    // A part must be named before the material that names it.
    e = glint::test::errorOf([] {
        sceneWith(R"({"name": "top", "type": "layered", "layers": ["later"]},
                  {"name": "later", "type": "classic"})");
    });
    EXPECT_NE(e.find("no material named 'later'"), std::string::npos) << e;
    e = glint::test::errorOf([] {
        sceneWith(kLayers + R"(, {"name": "top", "type": "blend", "materials": ["coat", 3],
                  "index": {"type": "constant", "value": 0}})");
    });
    EXPECT_NE(e.find("'materials'"), std::string::npos) << e;
}

TEST(LayeredMaterial, GivesItsLayersTopFirstEachWithItsOwnNormal) {
    glint::SceneDescription s =
        sceneWith(kLayers + R"(, {"name": "top", "type": "layered", "layers": ["coat", "base"]})");
    const glint::Material* m = s.namedMaterials.at("top");
    const glint::ClassicShading* c = m->classicShading();
    ASSERT_TRUE(c && c->layered());
    glint::SurfaceHit hit = hitAt({0.3f, 0.7f, 0.2f});
    Vec3f unbent = hit.ns;
    m->perturbShading(&hit);
    // The top layer has no normal of its own: the shading normal stays.
    EXPECT_EQ(hit.ns, unbent);
    glint::ClassicLayers out;
    c->classicLayers(hit, unbent, 0.5f, &out);
    ASSERT_EQ(out.stacks.size(), 1u);
    EXPECT_EQ(out.stacks[0].weight, 0.5f);
    ASSERT_EQ(out.layers.size(), 2u);
    EXPECT_EQ(out.layers[0].finish.pigment, Colour(1, 0, 0));
    EXPECT_EQ(out.layers[0].finish.phong, 0.5f);
    EXPECT_EQ(out.layers[0].ns, unbent);
    EXPECT_EQ(out.layers[1].finish.pigment, Colour(0, 1, 0));
    // The base's bumps bend its own normal, as the base alone bends it.
    glint::SurfaceHit alone = hitAt(hit.p);
    s.namedMaterials.at("base")->perturbShading(&alone);
    EXPECT_NE(alone.ns, unbent);
    EXPECT_EQ(out.layers[1].ns, alone.ns);
    // classic() is the top layer's.
    EXPECT_EQ(c->classic(hit).pigment, Colour(1, 0, 0));
}

TEST(LayeredMaterial, ShadowRaysKeepTheProductOfTheLayersAndThePathTracerAMixture) {
    glint::SceneDescription s =
        sceneWith(kLayers + R"(, {"name": "top", "type": "layered", "layers": ["coat", "base"]})");
    const glint::Material* m = s.namedMaterials.at("top");
    const glint::Material* coat = s.namedMaterials.at("coat");
    const glint::Material* base = s.namedMaterials.at("base");
    glint::SurfaceHit hit = hitAt({0.3f, 0.7f, 0.2f});
    m->perturbShading(&hit);
    EXPECT_TRUE(m->mayTransmit());
    EXPECT_EQ(m->shadowTransmission(hit), Colour(0.25f * 0.5f));
    // The coat lets POV-Ray's greyscale of 0.25 through: it weighs 0.75 and the base the rest.
    const float p = 0.25f * (0.297f + 0.589f + 0.114f);
    const Vec3f wo = glint::normalize(Vec3f{0.3f, -0.2f, 0.9f});
    const Vec3f wi = glint::normalize(Vec3f{-0.5f, 0.1f, 0.7f});
    Colour expected = coat->eval(hit, wo, wi) * (1 - p) + base->eval(hit, wo, wi) * p;
    Colour f = m->eval(hit, wo, wi);
    EXPECT_FLOAT_EQ(f.r, expected.r);
    EXPECT_FLOAT_EQ(f.g, expected.g);
    EXPECT_GT(f.g, 0);
    EXPECT_FLOAT_EQ(m->pdf(hit, wo, wi),
                    coat->pdf(hit, wo, wi) * (1 - p) + base->pdf(hit, wo, wi) * p);
    // A sampled direction carries the mixture's value and density.
    glint::BsdfSample bs;
    ASSERT_TRUE(m->sample(hit, wo, 0.9f, {0.3f, 0.6f}, &bs));
    if (!bs.isSpecular()) {
        EXPECT_FLOAT_EQ(bs.pdf, m->pdf(hit, wo, bs.wi));
        EXPECT_FLOAT_EQ(bs.f.g, m->eval(hit, wo, bs.wi).g);
    }
}

TEST(BlendMaterial, WeighsTheTwoMaterialsAroundItsIndex) {
    glint::SceneDescription s = sceneWith(kLayers + R"(,
        {"name": "stack", "type": "layered", "layers": ["coat", "base"]},
        {"name": "top", "type": "blend", "materials": ["coat", "stack", "base"],
         "index": {"type": "constant", "value": [1.25, 0, 0]}})");
    const glint::Material* m = s.namedMaterials.at("top");
    const glint::ClassicShading* c = m->classicShading();
    ASSERT_TRUE(c && c->layered());
    glint::SurfaceHit hit = hitAt({0.3f, 0.7f, 0.2f});
    Vec3f unbent = hit.ns;
    m->perturbShading(&hit);
    glint::ClassicLayers out;
    c->classicLayers(hit, unbent, 1, &out);
    // Index 1.25: the layered material (two layers) weighs 0.75, the base 0.25, with its
    // own bent normal.
    ASSERT_EQ(out.stacks.size(), 2u);
    EXPECT_EQ(out.stacks[0].weight, 0.75f);
    EXPECT_EQ(out.stacks[0].end - out.stacks[0].begin, 2u);
    EXPECT_EQ(out.stacks[1].weight, 0.25f);
    ASSERT_EQ(out.stacks[1].end - out.stacks[1].begin, 1u);
    const glint::ClassicLayer& base = out.layers[out.stacks[1].begin];
    EXPECT_EQ(base.finish.pigment, Colour(0, 1, 0));
    EXPECT_NE(base.ns, unbent);
    // Shadow rays keep the blend of what each lets through.
    EXPECT_FLOAT_EQ(m->shadowTransmission(hit).r, 0.75f * 0.125f + 0.25f * 0.5f);
    // classic() is the heavier one's: the layered material's top layer.
    EXPECT_EQ(c->classic(hit).pigment, Colour(1, 0, 0));
}

}  // namespace
