// SPDX-License-Identifier: Apache-2.0
// The POV-Ray importer's numerical objects: isosurface (its function translated into the
// implicit shape's syntax, user and functions.inc functions), blob, poly/cubic/quartic/
// polynomial and bicubic_patch. Each construct is checked through the shape it becomes (which
// points it holds inside, its bounds, whether it is a solid), its errors at file:line:col, and
// small scenes against POV-Ray 3.7's own renders (tests/data/pov, tools/pov-reference).
#include "pov_reference.h"
#include "scene/scene.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

namespace {

namespace fs = std::filesystem;
using glint::test::errorOf;
using glint::test::writeFile;

const std::string kPovInclude = "/usr/share/povray-3.7/include/functions.inc";

glint::SceneDescription loadPov(const std::string& text, glint::SceneOverrides o = {}) {
    std::string dir = glint::test::makeTempDir();
    writeFile(dir + "/scene.pov", text);
    o.renderSpace = glint::RenderSpace::World;
    return glint::loadScene(dir + "/scene.pov", glint::test::host(), o);
}

// The one shape a scene of one object makes.
const glint::Shape& only(const glint::SceneDescription& s) {
    EXPECT_EQ(s.shapes.size(), 1u);
    return *s.shapes.at(0).shape;
}

// Whether the object POV-Ray's `object` text describes holds each point (object space).
std::vector<bool> insides(const std::string& object, const std::vector<glint::Vec3d>& points) {
    glint::SceneDescription s = loadPov(object + "\n");
    const glint::Shape& shape = only(s);
    std::vector<bool> r(points.size());
    for (size_t i = 0; i < points.size(); ++i) r[i] = shape.inside(points[i]);
    return r;
}

// The implicit shape's bounds are its container padded outward by a few ulps for the hit
// points' error bounds (plugins/shapes/implicit/container.h).
void expectBound(float actual, float exact) {
    EXPECT_NEAR(actual, exact,
                16 * std::numeric_limits<float>::epsilon() * std::max(1.f, std::abs(exact)));
}

std::string iso(const std::string& function, const std::string& rest = "") {
    return "isosurface { function { " + function + " } " + rest + " }";
}

TEST(PovIsosurface, TheFunctionKeepsPovRaysPrecedence) {
    using V = std::vector<bool>;
    // f < 0 is inside. Left-associative minus: x - 1 - 1 + 2 is x.
    EXPECT_EQ(insides(iso("x - 1 - 1 + 2"), {{-0.5, 0, 0}, {0.5, 0, 0}}), V({true, false}));
    // * before +, unary minus, parentheses.
    EXPECT_EQ(insides(iso("-(x + 0.5) * 2 + 0.5"), {{0, 0, 0}, {-0.5, 0, 0}}), V({true, false}));
    // Comparisons give 1 or 0, & before |, ?: lowest, ! negates.
    EXPECT_EQ(insides(iso("x < 0 ? -1 : 1"), {{-0.5, 0, 0}, {0.5, 0, 0}}), V({true, false}));
    EXPECT_EQ(insides(iso("!(x < 0) - 0.5"), {{-0.5, 0, 0}, {0.5, 0, 0}}), V({true, false}));
    EXPECT_EQ(insides(iso("(x > 0 & y > 0 | z > 0.5) - 0.5"),
                      {{0.5, 0.5, 0}, {0.5, -0.5, 0}, {-0.5, -0.5, 0.7}}),
              V({false, true, false}));
}

TEST(PovIsosurface, BuiltInsTheImplicitLacksAreWrittenOut) {
    using V = std::vector<bool>;
    // ceil(0.3) - 0.5 = 0.5 (outside), ceil(-0.3) - 0.5 = -0.5 (inside).
    EXPECT_EQ(insides(iso("ceil(x) - 0.5"), {{-0.3, 0, 0}, {0.3, 0, 0}}), V({true, false}));
    // int truncates toward zero: int(-1.5) + 1 = 0 is not inside (< 0), floor's -1 would be.
    EXPECT_EQ(insides(iso("int(x) + 0.5"), {{-1.5 / 2, 0, 0}, {-0.9, 0, 0}}), V({false, false}));
    EXPECT_EQ(insides(iso("int(2*x) + 1.5"), {{-0.9, 0, 0}, {-0.6, 0, 0}}), V({false, false}));
    EXPECT_EQ(insides(iso("int(2*x) + 0.5"), {{-0.6, 0, 0}, {-0.4, 0, 0}}), V({true, false}));
    // degrees, radians, atan, tanh.
    EXPECT_EQ(insides(iso("degrees(x) - 45"), {{0.7, 0, 0}, {0.8, 0, 0}}), V({true, false}));
    EXPECT_EQ(insides(iso("atan(x) - 0.5"), {{0.5, 0, 0}, {0.6, 0, 0}}), V({true, false}));
    EXPECT_EQ(insides(iso("tanh(1000*x)"), {{-0.5, 0, 0}, {0.5, 0, 0}}), V({true, false}));
}

TEST(PovIsosurface, DeclaredFloatsAndFunctionsAreUsed) {
    using V = std::vector<bool>;
    glint::SceneDescription s = loadPov(
        "#declare K = 0.3;\n"
        "#declare V = <0.1, 0.2, 0.4>;\n"
        "#declare Ball = function(x, y, z, r) { sqrt(x*x + y*y + z*z) - r }\n"
        "#declare Moved = function { Ball(x - V.z, y, z, K) }\n"
        "isosurface { function { min(Moved(x, y, z), Ball(x, y, z, V.x)) } }\n");
    const glint::Shape& shape = only(s);
    // Balls of radius 0.3 at x = 0.4 and 0.1 at the origin.
    EXPECT_TRUE(shape.inside({0.65, 0, 0}));
    EXPECT_FALSE(shape.inside({0.75, 0, 0}));
    EXPECT_TRUE(shape.inside({0.05, 0, 0}));
    EXPECT_FALSE(shape.inside({0, 0.15, 0}));
    EXPECT_TRUE(s.warnings.empty());
    // A function redeclared keeps what its callers saw.
    EXPECT_EQ(insides("#declare F = function { x - 0.5 }\n#declare G = function { F(x, y, z) }\n"
                      "#declare F = function { x + 0.5 }\n" +
                          iso("max(G(x, y, z), F(x, y, z))"),
                      {{-0.6, 0, 0}, {0, 0, 0}}),
              V({true, false}));
}

TEST(PovIsosurface, FunctionsIncBuiltIns) {
    if (!fs::exists(kPovInclude)) GTEST_SKIP() << "povray-includes is not installed";
    using V = std::vector<bool>;
    std::string inc = "#include \"functions.inc\"\n";
    EXPECT_EQ(insides(inc + iso("f_sphere(x, y, z, 0.5)"), {{0.45, 0, 0}, {0.55, 0, 0}}),
              V({true, false}));
    // Torus about y: major radius 0.6, minor 0.2.
    EXPECT_EQ(insides(inc + iso("f_torus(x, y, z, 0.6, 0.2)"),
                      {{0.6, 0, 0}, {0, 0, 0.75}, {0, 0, 0}, {0.6, 0.25, 0}}),
              V({true, true, false, false}));
    // Rounded box 0.5 x 0.3 x 0.2 with corners of radius 0.1: the edge's corner is cut round.
    EXPECT_EQ(insides(inc + iso("f_rounded_box(x, y, z, 0.1, 0.5, 0.3, 0.2)"),
                      {{0.49, 0, 0}, {0.51, 0, 0}, {0, 0.29, 0}, {0.49, 0.29, 0.19}}),
              V({true, false, true, false}));
}

TEST(PovIsosurface, ContainerThresholdOpenAndTransforms) {
    glint::SceneDescription s = loadPov(iso("x*x + y*y + z*z",
                                            "threshold 0.25 contained_by { sphere { <0, 0.1, 0>, "
                                            "0.9 } } max_gradient 3 accuracy 0.0001 open"));
    const glint::Shape& shape = only(s);
    glint::Bounds3f b = shape.bounds(0);
    EXPECT_NEAR(b.lower.y, 0.1f - 0.9f, 1e-6);
    EXPECT_NEAR(b.upper.x, 0.9f, 1e-6);
    EXPECT_FALSE(shape.isSolid());
    EXPECT_TRUE(shape.inside({0.45, 0, 0}));
    EXPECT_FALSE(shape.inside({0.55, 0, 0}));
    // Without open it is a solid, placed by its transformations; contained_by box sorted.
    glint::SceneDescription t =
        loadPov(iso("x", "contained_by { box { <1, 2, 3>, <-1, -2, -3> } } translate <5, 0, 0>"));
    const glint::Shape& box = only(t);
    EXPECT_TRUE(box.isSolid());
    expectBound(box.bounds(0).lower.z, -3.f);
    expectBound(box.bounds(0).upper.y, 2.f);
    // The mirrored world: POV-Ray's x = 5 is Glint's x = 5.
    glint::Vec3d p = t.shapes[0].placements[0].renderFromObject.point(glint::Vec3d{0, 0, 0});
    EXPECT_EQ(p.x, 5);
}

TEST(PovIsosurface, FunctionsIncNoiseIsTheImplicitsNoise) {
    // f_noise3d is internal(76); the implicit evaluates POV-Ray's noise itself, under the name
    // functions.inc declares too.
    glint::SceneDescription s = loadPov(
        "#declare f_noise3d = function { internal(76) }\n"
        "isosurface { function { sqrt(x*x + y*y + z*z) - 0.5 - 0.2 * f_noise3d(4*x, 4*y, 4*z) } "
        "}\n");
    ASSERT_EQ(s.shapes.size(), 1u);
    EXPECT_TRUE(s.warnings.empty());
    const glint::Shape& shape = *s.shapes[0].shape;
    // Inside at the centre; outside beyond 0.5 + 0.2 (the noise is at most 1).
    EXPECT_TRUE(shape.inside(glint::Vec3d{0, 0, 0}));
    EXPECT_FALSE(shape.inside(glint::Vec3d{0.71, 0, 0}));
    EXPECT_TRUE(shape.inside(glint::Vec3d{0.49, 0, 0}));
}

TEST(PovIsosurface, WhatGlintCannotEvaluateIsOneWarningOrAStrictError) {
    std::string text =
        "#declare N = function { internal(0) }\n"
        "sphere { 0, 1 }\n"
        "isosurface { function { N(x, y, z) - 0.5 } }\n"
        "isosurface { function { N(x, y, z) - 0.4 } }\n";
    glint::SceneDescription s = loadPov(text);
    // The isosurfaces are left out; the sphere renders.
    ASSERT_EQ(s.shapes.size(), 1u);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_NE(s.warnings[0].find("scene.pov:3:1: warning: 'N' (functions.inc's internal(0)) in "
                                 "an isosurface is not supported"),
              std::string::npos)
        << s.warnings[0];
    glint::SceneOverrides strict;
    strict.strict = true;
    std::string e = errorOf([&] { loadPov(text, strict); });
    EXPECT_NE(e.find("scene.pov:3:1: error: 'N' (functions.inc's internal(0)) in an"),
              std::string::npos)
        << e;
    // A pattern function, skipped whole, braces and all.
    glint::SceneDescription p = loadPov("#declare P = function { pattern { bozo scale 0.2 } }\n" +
                                        iso("P(x, y, z)") + "\nsphere { 0, 1 }\n");
    ASSERT_EQ(p.warnings.size(), 1u);
    EXPECT_NE(p.warnings[0].find("a 'pattern' function in an isosurface"), std::string::npos)
        << p.warnings[0];
    // evaluate is read and warned about; the isosurface renders.
    glint::SceneDescription ev = loadPov(iso("x", "evaluate 5, 1.2, 0.95"));
    EXPECT_EQ(ev.shapes.size(), 1u);
    ASSERT_EQ(ev.warnings.size(), 1u);
    EXPECT_NE(ev.warnings[0].find("scene.pov:1:29: warning: isosurface's 'evaluate'"),
              std::string::npos)
        << ev.warnings[0];
}

TEST(PovIsosurface, BadFunctionsAreErrorsAtTheirPlace) {
    auto error = [](const std::string& text) { return errorOf([&] { loadPov(text); }); };
    EXPECT_NE(error(iso("x + q"))
                  .find("scene.pov:1:29: error: undeclared identifier 'q' in a "
                        "function"),
              std::string::npos);
    EXPECT_NE(error("#declare F = function(a, b) { a * b }\n" + iso("F(x, y, z)"))
                  .find("scene.pov:2:25: error: 'F' takes 2 arguments, not 3"),
              std::string::npos);
    EXPECT_NE(error(iso("sqrt(x, y)")).find("scene.pov:1:25: error: 'sqrt' takes 1 arguments"),
              std::string::npos);
    EXPECT_NE(error("#declare F = function(a) { x }\n")
                  .find("scene.pov:1:28: error: 'x' is not a parameter of this function"),
              std::string::npos);
    EXPECT_NE(error("#declare F = function { x }\n#declare A = F(1, 2, 3);\nsphere { 0, A }")
                  .find("scene.pov:2:14: error: 'F' is a function: Glint evaluates functions "
                        "only in isosurfaces"),
              std::string::npos);
    EXPECT_NE(error("isosurface { threshold 1 }")
                  .find("scene.pov:1:1: error: an isosurface "
                        "needs a function { }"),
              std::string::npos);
    EXPECT_NE(error(iso("x + ")).find("scene.pov:1:30: error: expected a function expression"),
              std::string::npos);
    EXPECT_NE(error(iso("x", "contained_by { box { -1, 1 rotate y*30 } }"))
                  .find("contained_by's box or sphere cannot be rotated"),
              std::string::npos);
}

TEST(PovBlob, SphereComponentsBecomeTheBuiltInBlob) {
    using V = std::vector<bool>;
    // One component of strength 1, radius 1: the field 1 - r^2 squared exceeds the threshold
    // 0.25 where r < sqrt(1 - 0.5) = 0.7071.
    EXPECT_EQ(insides("blob { threshold 0.25 sphere { 0, 1, 1 } }", {{0.70, 0, 0}, {0.72, 0, 0}}),
              V({true, false}));
    // POV-Ray's default threshold is 1: a component of strength 2 reaches it where
    // (1 - r^2)^2 = 0.5, r = 0.5412; a negative component takes the middle out; the third,
    // moved by its own translate and scaled by 2, reaches further.
    EXPECT_EQ(insides("blob { sphere { 0, 1, strength 2 } }", {{0.53, 0, 0}, {0.55, 0, 0}}),
              V({true, false}));
    EXPECT_EQ(
        insides("blob { sphere { 0, 1, 2 } sphere { 0, 0.3, -2 } }", {{0, 0, 0}, {0.4, 0, 0}}),
        V({false, true}));
    EXPECT_EQ(insides("blob { sphere { 0, 1, 2 scale 2 translate 3*x } }",
                      {{3 + 1.06, 0, 0}, {3 + 1.10, 0, 0}}),
              V({true, false}));
    // The container: the components' spheres of influence.
    glint::SceneDescription s = loadPov(
        "blob { sphere { <1, 0, 0>, 0.5, 1 } "
        "component 1, 0.25, <0, 2, 0> }\n");
    glint::Bounds3f b = only(s).bounds(0);
    expectBound(b.lower.x, -0.25f);
    expectBound(b.upper.x, 1.5f);
    expectBound(b.upper.y, 2.25f);
    expectBound(b.lower.y, -0.5f);
}

TEST(PovBlob, CylindersAndStretchedComponentsAreWrittenOut) {
    using V = std::vector<bool>;
    // A cylinder from -x to +x, radius 1, strength 1, threshold 0.25: a capsule of radius
    // 0.7071 around its axis segment, with round ends (flat ends at x = 1 would leave out
    // the last point).
    EXPECT_EQ(insides("blob { threshold 0.25 cylinder { -x, x, 1, 1 } }",
                      {{0.9, 0.70, 0}, {0.9, 0.72, 0}, {1.70, 0, 0}, {1.72, 0, 0}, {1.45, 0.5, 0}}),
              V({true, false, true, false, true}));
    // A sphere component stretched by 2 along y.
    EXPECT_EQ(insides("blob { threshold 0.25 sphere { 0, 1, 1 scale <1, 2, 1> } }",
                      {{0, 1.40, 0}, {0, 1.44, 0}, {0.72, 0, 0}}),
              V({true, false, false}));
}

TEST(PovBlob, BadBlobsAndComponentTextures) {
    EXPECT_NE(errorOf([] {
                  loadPov("blob { threshold 0.5 }");
              }).find("scene.pov:1:1: error: a blob needs at least one component"),
              std::string::npos);
    EXPECT_NE(errorOf([] {
                  loadPov("blob { sphere { 0, -1, 1 } }");
              }).find("scene.pov:1:8: error: a blob component's radius must be positive"),
              std::string::npos);
    glint::SceneDescription s =
        loadPov("blob { sphere { 0, 1, 1 pigment { rgb 1 } } sphere { x, 1, 1 } }\n");
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_NE(s.warnings[0].find("scene.pov:1:25: warning: textures of blob components"),
              std::string::npos)
        << s.warnings[0];
}

TEST(PovPoly, CoefficientsFollowPovRaysTermOrder) {
    using V = std::vector<bool>;
    // cubic: x^3 (term 0), x (term 9), z (term 18): x^3 - x - z < 0 inside.
    std::string cubic = "cubic { <1, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0> }";
    EXPECT_EQ(insides(cubic, {{0, 0, 0.5}, {0, 0, -0.5}, {2, 0, 0}, {-2, 0, 0}, {0, 9, 0.1}}),
              V({true, false, false, true, true}));
    // The order's own words: xyz terms, in poly and polynomial alike: y^2 (poly's term 7 of
    // order 2: x^2, xy, xz, x, y^2, yz, y, z^2, z, 1 -> index 4).
    // No comma after the order, nor between some coefficients, as shipped scenes write them.
    EXPECT_EQ(insides("poly { 2 <1, 0, 0, 0, 4 0, 0, 1, 0, -1> }",
                      {{0.9, 0, 0}, {0, 0.45, 0}, {0, 0.55, 0}, {0, 0, 0.9}}),
              V({true, true, false, true}));
    EXPECT_EQ(insides("polynomial { 2, xyz(2, 0, 0): 1, xyz(0, 2, 0): 4, xyz(0, 0, 2): 1, "
                      "xyz(0, 0, 0): -1 }",
                      {{0.9, 0, 0}, {0, 0.45, 0}, {0, 0.55, 0}, {0, 0, 1.1}}),
              V({true, true, false, false}));
    // A torus as a quartic (POV-Ray's documentation's coefficients), radii 0.7 and 0.25.
    double a = 0.7 * 0.7 + 0.25 * 0.25, b = 0.7 * 0.7 - 0.25 * 0.25;
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "quartic { <1, 0, 0, 0, 2, 0, 0, 2, 0, %.17g, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, "
                  "1, 0, 0, 2, 0, %.17g, 0, 0, 0, 0, 1, 0, %.17g, 0, %.17g> }",
                  -2 * a, 2 * b, -2 * a, b * b);
    EXPECT_EQ(insides(buf, {{0.7, 0, 0}, {0, 0, 0.7}, {0, 0, 0}, {0.7, 0.3, 0}, {0, 0.1, -0.9}}),
              V({true, true, false, false, true}));
}

TEST(PovPoly, TheContainerComesFromItsBound) {
    // Unbounded: a large box, open (no caps), still a solid for CSG.
    glint::SceneDescription u = loadPov(
        "quadric { <1, 1, 1>, 0, 0, -1 }\n"
        "poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0, -1> }\n");
    ASSERT_EQ(u.shapes.size(), 2u);
    expectBound(u.shapes[1].shape->bounds(0).upper.x, 1e6f);
    // bounded_by a sphere: the container.
    glint::SceneDescription s =
        loadPov("poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0, -1> bounded_by { sphere { 0, 1.5 } } }");
    expectBound(only(s).bounds(0).upper.z, 1.5f);
    EXPECT_TRUE(s.warnings.empty());
    // clipped_by a box: the container, with no caps and no warning (POV-Ray's clip).
    glint::SceneDescription c = loadPov(
        "poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0, -1> translate x "
        "clipped_by { box { <0, -2, -2>, <3, 2, 2> } } }");
    const glint::Shape& clipped = only(c);
    EXPECT_TRUE(c.warnings.empty()) << c.warnings.front();
    // The box in the poly's own axes (it was translated before the clip).
    expectBound(clipped.bounds(0).lower.x, -1.f);
    expectBound(clipped.bounds(0).upper.x, 2.f);
    EXPECT_FALSE(clipped.isSolid());
    // As a CSG operand the bounded poly is closed by its container.
    glint::SceneDescription d = loadPov(
        "difference { box { -1, 1 } poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0, -0.25> "
        "bounded_by { box { -2, 2 } } } }");
    EXPECT_EQ(d.shapes.at(0).typeName, "difference");
    EXPECT_TRUE(d.warnings.empty()) << d.warnings.front();
    EXPECT_FALSE(only(d).inside({0, 0, 0}));
    EXPECT_TRUE(only(d).inside({0.9, 0.9, 0.9}));
}

TEST(PovPoly, BadPolys) {
    auto error = [](const std::string& text) { return errorOf([&] { loadPov(text); }); };
    EXPECT_NE(error("cubic { <1, 2, 3> }")
                  .find("scene.pov:1:17: error: a cubic of order 3 needs 20 coefficients"),
              std::string::npos);
    EXPECT_NE(error("poly { 17, <1> }").find("scene.pov:1:8: error: a poly's order must be"),
              std::string::npos);
    EXPECT_NE(error("polynomial { 2, xyz(3, 0, 0): 1 }")
                  .find("scene.pov:1:17: error: this term's degree exceeds the polynomial's "
                        "order 2"),
              std::string::npos);
    EXPECT_NE(error("poly { 2, <0, 0, 0, 0, 0, 0, 0, 0, 0, 0> }")
                  .find("scene.pov:1:8: error: every coefficient of this poly is zero"),
              std::string::npos);
}

TEST(PovBicubicPatch, PointsAndSettingsGoToTheShape) {
    std::string points;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            points += (points.empty() ? "" : ", ") + std::string("<") + std::to_string(i) + ", " +
                      std::to_string((i == 1 || i == 2) && (j == 1 || j == 2) ? 1 : 0) + ", " +
                      std::to_string(j) + ">";
    glint::SceneDescription s =
        loadPov("bicubic_patch { type 1 flatness 0.01 u_steps 4 v_steps 12 " + points +
                " uv_vectors <0, 0>, <1, 0>, <1, 1>, <0, 1> }\n");
    const glint::Shape& patch = only(s);
    EXPECT_EQ(s.shapes[0].typeName, "bicubic_patch");
    EXPECT_FALSE(patch.isSolid());
    glint::Bounds3f b = patch.bounds(0);
    EXPECT_GE(b.upper.x, 3.f);
    EXPECT_LE(b.lower.z, 0.f);
    // steps above Glint's 10 and uv_vectors: a warning each.
    ASSERT_EQ(s.warnings.size(), 2u);
    EXPECT_NE(s.warnings[0].find("steps above 10"), std::string::npos) << s.warnings[0];
    EXPECT_NE(s.warnings[1].find("uv_vectors"), std::string::npos) << s.warnings[1];
    // A ray straight down through the middle meets the raised centre: the net's middle points
    // at height 1 make the surface's centre 9/16 high (the Bernstein weights of 1/2 and 1/2).
    glint::Ray ray{{1.5f, 5, 1.5f}, {0, -1, 0}};
    glint::ShapeHit hit;
    ASSERT_TRUE(patch.intersect(0, ray, 0, 100, &hit));
    EXPECT_NEAR(hit.p.y, 9.f / 16, 1e-5);
    auto error = [&](const std::string& text) { return errorOf([&] { loadPov(text); }); };
    EXPECT_NE(error("bicubic_patch { type 3 " + points + " }")
                  .find("scene.pov:1:22: error: a bicubic_patch's type must be 0 or 1"),
              std::string::npos);
    EXPECT_NE(error("bicubic_patch { type 1 <0, 0, 0>, <1, 0, 0> }").find("scene.pov:1:"),
              std::string::npos);
}

// Glint and POV-Ray find the same surfaces: blob and poly agree to the references' half-float
// rounding (about 110 dB measured), the isosurfaces to 65 dB (a few silhouette pixels where
// POV-Ray's bisection on max_gradient stops elsewhere). The issue asks 40 dB of whole scenes;
// at 96x72 one pixel half a unit off in one channel alone brings PSNR to 49 dB.
constexpr double kMinPsnr = 60;

using glint::test::psnrAgainstPovRay;

TEST(PovShapesScene, IsosurfacesRenderAsPovRayRendersThem) {
    if (!fs::exists(kPovInclude)) GTEST_SKIP() << "povray-includes is not installed";
    double p = psnrAgainstPovRay("isosurface");
    EXPECT_GE(p, kMinPsnr) << "PSNR " << p << " dB";
    RecordProperty("psnr_db", std::to_string(p));
}

TEST(PovShapesScene, BlobsRenderAsPovRayRendersThem) {
    double p = psnrAgainstPovRay("blob");
    EXPECT_GE(p, kMinPsnr) << "PSNR " << p << " dB";
    RecordProperty("psnr_db", std::to_string(p));
}

TEST(PovShapesScene, PolynomialSurfacesRenderAsPovRayRendersThem) {
    double p = psnrAgainstPovRay("poly");
    EXPECT_GE(p, kMinPsnr) << "PSNR " << p << " dB";
    RecordProperty("psnr_db", std::to_string(p));
}

TEST(PovShapesScene, SuperellipsoidsRenderAsPovRayRendersThem) {
    double p = psnrAgainstPovRay("superellipsoid");
    EXPECT_GE(p, kMinPsnr) << "PSNR " << p << " dB";
    RecordProperty("psnr_db", std::to_string(p));
}

TEST(PovShapesScene, ABicubicPatchRendersAsPovRayRendersIt) {
    double p = psnrAgainstPovRay("bicubic");
    // POV-Ray renders a patch as flat triangles (2^u_steps x 2^v_steps pairs at most), Glint
    // intersects the surface itself: silhouettes and the shadow's edge move by a pixel in
    // places (41.4 dB measured), so this one is held to the 40 dB.
    EXPECT_GE(p, 40) << "PSNR " << p << " dB";
    RecordProperty("psnr_db", std::to_string(p));
}

}  // namespace
