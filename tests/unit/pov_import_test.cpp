// SPDX-License-Identifier: Apache-2.0
// The POV-Ray importer: the language (expressions, directives, macros, arrays, POV-Ray's rand()
// sequence, includes), its errors and warnings, the mapping of POV-Ray's left-handed world and
// camera into Glint's, and a whole scene against POV-Ray 3.7's own render of it. Expected values
// of the language were printed by POV-Ray 3.7.0.10 with #debug.
#include "pov_reference.h"
#include "scene/scene.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace {

namespace fs = std::filesystem;
using glint::test::errorOf;
using glint::test::writeFile;

const std::string kPovInclude = "/usr/share/povray-3.7/include/colors.inc";

// Writes `text` as scene.pov in a fresh folder and loads it (render space = Glint's world).
glint::SceneDescription loadPov(const std::string& text, glint::SceneOverrides o = {},
                                std::string* dirOut = nullptr) {
    std::string dir = glint::test::makeTempDir();
    writeFile(dir + "/scene.pov", text);
    if (dirOut) *dirOut = dir;
    o.renderSpace = glint::RenderSpace::World;
    return glint::loadScene(dir + "/scene.pov", glint::test::host(), o);
}

// What the scene's #debug directives print (the scene gets a sphere to be valid).
std::string debugOf(const std::string& text) {
    testing::internal::CaptureStderr();
    try {
        loadPov(text + "\nsphere { 0, 1 }\n");
    } catch (...) {
        testing::internal::GetCapturedStderr();
        throw;
    }
    return testing::internal::GetCapturedStderr();
}

std::string eval(const std::string& expr, int digits = 6) {
    return debugOf("#debug str(" + expr + ", 0, " + std::to_string(digits) + ")");
}

TEST(PovLanguage, OperatorsFollowPovRaysPrecedence) {
    EXPECT_EQ(eval("1 + 2 * 3 - 4 / 2"), "5.000000");
    EXPECT_EQ(eval("-2 * -3"), "6.000000");
    EXPECT_EQ(eval("2 < 3 & 3 < 2 | 1"), "1.000000");
    EXPECT_EQ(eval("(1 = 1 ? 7 : 8) + (0 ? 1 : 2)"), "9.000000");
    EXPECT_EQ(eval("!0 + !(2 > 1)"), "1.000000");
    EXPECT_EQ(eval("(<1, 2, 3> * 2 + 1).y"), "5.000000");
    // A float promotes to every component; '>' closes the vector unless parenthesised.
    EXPECT_EQ(eval("(<1, (2 > 1), 3> + 1).y"), "2.000000");
    EXPECT_EQ(eval("(3 * x + y).x"), "3.000000");
}

TEST(PovLanguage, BuiltInFunctionsAgreeWithPovRay) {
    EXPECT_EQ(eval("mod(-7, 3)"), "-1.000000");
    EXPECT_EQ(eval("int(-2.5)"), "-2.000000");
    EXPECT_EQ(eval("div(7, 2)"), "3.000000");
    EXPECT_EQ(eval("vlength(<3, 4, 0>)"), "5.000000");
    EXPECT_EQ(eval("vdot(<1, 2, 3>, <4, 5, 6>)"), "32.000000");
    EXPECT_EQ(eval("vcross(x, y).z"), "1.000000");
    EXPECT_EQ(eval("vrotate(x, <0, 0, 90>).y"), "1.000000");
    // POV-Ray's rotate <0, 90, 0> takes +x to -z (its left-handed rotation).
    EXPECT_EQ(eval("vrotate(x, <0, 90, 0>).z"), "-1.000000");
    EXPECT_EQ(eval("max(1, 5, 3) + min(4, -2)"), "3.000000");
    EXPECT_EQ(eval("select(-1, 10, 20) + select(1, 10, 20)"), "30.000000");
    EXPECT_EQ(eval("strlen(concat(\"ab\", \"cde\"))"), "5.000000");
    EXPECT_EQ(eval("pow(2, 10) + sqrt(16) + abs(-1)"), "1029.000000");
    EXPECT_EQ(eval("degrees(pi)"), "180.000000");
    // str(value, length, precision): negative length pads with zeros, negative precision is 6.
    EXPECT_EQ(debugOf("#debug concat(str(5,0,0), \"|\", str(1/3,5,2), \"|\", str(2.5,-5,1), "
                      "\"|\", str(7,0,-1))"),
              "5| 0.33|002.5|7.000000");
}

TEST(PovLanguage, RandFollowsPovRaysSequence) {
    // POV-Ray 3.7 printed 0.904772982212 0.995137868914 for these.
    EXPECT_EQ(debugOf("#declare S = seed(123);\n"
                      "#debug concat(str(rand(S),0,12), \" \", str(rand(S),0,12))"),
              "0.904772982212 0.995137868914");
}

TEST(PovLanguage, LoopsConditionalsAndSwitchRunAsInPovRay) {
    // #for includes the end within rounding: 0, 0.1, ..., 0.99999999999999989 (11 times).
    EXPECT_EQ(debugOf("#declare N = 0;\n#for (I, 0, 1, 0.1) #declare N = N + 1; #end\n"
                      "#debug str(N, 0, 0)"),
              "11");
    EXPECT_EQ(debugOf("#declare I = 0; #declare S = 0;\n"
                      "#while (I < 5) #declare S = S + I; #declare I = I + 1; #end\n"
                      "#debug str(S, 0, 0)"),
              "10");
    // A case falls through to #break, as POV-Ray printed "case1 case2 range".
    EXPECT_EQ(debugOf("#switch (1)\n#case (1) #debug \"case1 \"\n#case (2) #debug \"case2 \"\n"
                      "#range (0, 5) #debug \"range\"\n#break\n#else #debug \"else\"\n#end"),
              "case1 case2 range");
    EXPECT_EQ(debugOf("#switch (7)\n#case (1) #debug \"one\"\n#break\n#else #debug \"other\"\n"
                      "#end"),
              "other");
    EXPECT_EQ(debugOf("#declare A = 3;\n#if (A < 2) #debug \"a\" #elseif (A < 4) #debug \"b\" "
                      "#else #debug \"c\" #end\n#ifdef (A) #debug \"d\" #end\n"
                      "#ifndef (B) #debug \"e\" #end\n#undef A\n#ifdef (A) #debug \"f\" #end"),
              "bde");
    EXPECT_EQ(debugOf("#for (I, 0, 9) #if (I = 3) #break #end #debug str(I, 0, 0) #end"), "012");
}

TEST(PovLanguage, MacrosTakeParametersRecurseAndKeepLocalsLocal) {
    EXPECT_EQ(debugOf("#macro Fact(N) #if (N <= 1) 1 #else N * Fact(N - 1) #end #end\n"
                      "#debug str(Fact(5), 0, 0)"),
              "120");
    EXPECT_EQ(debugOf("#declare V = 1;\n#macro M(A) #local V = A * 10; #debug str(V, 0, 0) #end\n"
                      "M(4) #debug concat(\" \", str(V, 0, 0))"),
              "40 1");
    EXPECT_NE(errorOf([] {
                  debugOf("#macro M(A, B) A #end\n#declare X = M(1);");
              }).find("macro M takes 2 parameter(s), given 1"),
              std::string::npos);
    EXPECT_NE(errorOf([] {
                  debugOf("#macro R(N) R(N + 1) #end\n#declare X = R(0);");
              }).find("nested deeper than 100"),
              std::string::npos);
}

// POV-Ray 3.7 passes an identifier argument by reference: #declare on the parameter assigns
// the caller's identifier, through a macro that passes it on too; an expression argument is a
// copy, and the parameter's #declare stays in the macro (no global of its name). POV-Ray 3.7
// prints "5 5 5 - 2" for the same lines (language/macros/macro2.pov turns an object so).
TEST(PovLanguage, IdentifierArgumentsArePassedByReference) {
    EXPECT_EQ(debugOf("#macro M(P) #declare P = 5; #end\n#macro N(Q) M(Q) #end\n"
                      "#declare A = 1; M(A) #declare B = 1; N(B)\n"
                      "#debug concat(str(A, 0, 0), \" \", str(B, 0, 0))\n"
                      "M(3) #ifdef (P) #debug \" P\" #else #debug \" -\" #end\n"
                      "#declare C = 2; M(C + 0) #debug concat(\" \", str(C, 0, 0))"),
              "5 5 - 2");
    // An object's declaration ends with its '}', where the macro's body ends too: the object
    // still reaches the caller's identifier (macro2.pov: 19.8 dB before, 106 dB now).
    glint::SceneDescription s = loadPov(
        "#macro Grow(S) #declare S = sphere { 0, 2 } #end\n#declare O = sphere { 0, 1 }\n"
        "Grow(O)\nobject { O }\n");
    ASSERT_EQ(s.shapes.size(), 1u);
    const glint::ShapeRecord& rec = s.shapes[0];
    EXPECT_NEAR(rec.placements.at(0).renderFromObject.bounds(rec.shape->bounds(0)).upper.x, 2,
                1e-5);
    // #local on the parameter leaves the caller's identifier alone.
    EXPECT_EQ(debugOf("#macro L(P) #local P = 7; #end\n#declare D = 1; L(D)\n"
                      "#debug str(D, 0, 0)"),
              "1");
}

TEST(PovLanguage, ArraysAreIndexedCheckedAndCopiedOnDeclare) {
    EXPECT_EQ(debugOf("#declare A = array[3] {1, 2, 3};\n#declare A[1] = 5;\n"
                      "#declare B = A; #declare B[0] = 100;\n"
                      "#debug str(A[0] + A[1] + A[2] + dimension_size(A, 1), 0, 0)"),
              "12");
    EXPECT_EQ(debugOf("#declare M = array[2][2] {{1, 2}, {3, 4}};\n#debug str(M[1][0], 0, 0)"),
              "3");
    std::string e = errorOf([] { debugOf("#declare A = array[3];\n#declare X = A[3];"); });
    EXPECT_NE(e.find("scene.pov:2:"), std::string::npos) << e;
    EXPECT_NE(e.find("index 3 is out of range for 'A' (size 3)"), std::string::npos) << e;
    e = errorOf([] { debugOf("#declare A = array[3];\n#declare X = A[1];"); });
    EXPECT_NE(e.find("never assigned"), std::string::npos) << e;
}

TEST(PovLanguage, IncludesSearchTheSceneFolderThenPovRaysAndDetectLoops) {
    std::string dir = glint::test::makeTempDir();
    writeFile(dir + "/values.inc", "#declare Answer = 42;\n");
    writeFile(dir + "/scene.pov",
              "#include \"values.inc\"\n#debug str(Answer, 0, 0)\n"
              "sphere { 0, 1 }\n");
    testing::internal::CaptureStderr();
    glint::loadScene(dir + "/scene.pov", glint::test::host());
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "42");

    writeFile(dir + "/loop.inc", "#include \"loop.inc\"\n");
    writeFile(dir + "/loop.pov", "#include \"loop.inc\"\nsphere { 0, 1 }\n");
    std::string e = errorOf([&] { glint::loadScene(dir + "/loop.pov", glint::test::host()); });
    EXPECT_NE(e.find("#include loop"), std::string::npos) << e;

    writeFile(dir + "/missing.pov", "#include \"nowhere.inc\"\nsphere { 0, 1 }\n");
    e = errorOf([&] { glint::loadScene(dir + "/missing.pov", glint::test::host()); });
    EXPECT_NE(e.find("missing.pov:1:1"), std::string::npos) << e;
    EXPECT_NE(e.find("cannot find include file \"nowhere.inc\""), std::string::npos) << e;

    // --include-path is searched last.
    std::string other = glint::test::makeTempDir();
    writeFile(other + "/far.inc", "#declare Far = 7;\n");
    writeFile(dir + "/far.pov", "#include \"far.inc\"\n#debug str(Far, 0, 0)\nsphere {0, 1}\n");
    glint::SceneOverrides o;
    o.includePaths.push_back(other);
    testing::internal::CaptureStderr();
    glint::loadScene(dir + "/far.pov", glint::test::host(), o);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "7");

    if (!fs::exists(kPovInclude))
        GTEST_SKIP() << "povray-includes is not installed: " << kPovInclude;
    EXPECT_EQ(debugOf("#include \"colors.inc\"\n#debug str(Orange.red + Orange.green, 0, 2)"),
              "1.50");
}

TEST(PovLanguage, AnIncludeFileEditedBetweenImportsIsReadAgain) {
    // Include files' tokens are kept for the process; an edit that keeps the file's size (within
    // a timestamp's tick, as here) must still be seen by the next import.
    std::string dir = glint::test::makeTempDir();
    writeFile(dir + "/scene.pov", "#include \"value.inc\"\n#debug str(V, 0, 0)\nsphere { 0, 1 }\n");
    for (const char* value : {"41", "42", "43"}) {
        writeFile(dir + "/value.inc", std::string("#declare V = ") + value + ";\n");
        testing::internal::CaptureStderr();
        glint::loadScene(dir + "/scene.pov", glint::test::host());
        EXPECT_EQ(testing::internal::GetCapturedStderr(), value);
    }
}

TEST(PovErrors, AParseErrorNamesFileLineColumnWhatWasExpectedAndTheIncludeChain) {
    std::string dir = glint::test::makeTempDir();
    writeFile(dir + "/bad.inc", "// a comment\nsphere { <0, 0, 0> 1 pigment { colour Nope } }\n");
    writeFile(dir + "/scene.pov", "\n#include \"bad.inc\"\n");
    std::string e = errorOf([&] { glint::loadScene(dir + "/scene.pov", glint::test::host()); });
    EXPECT_NE(e.find("bad.inc:2:39: error: undeclared identifier 'Nope'"), std::string::npos) << e;
    EXPECT_NE(e.find("included from " + dir + "/scene.pov:2:1"), std::string::npos) << e;

    e = errorOf([] { loadPov("sphere { <0, 0, 0>, 1 pigment { color rgb <1, 0, 0> }"); });
    EXPECT_NE(e.find("scene.pov:1:54: error: expected '}', found end of file"), std::string::npos)
        << e;
    e = errorOf([] { loadPov("#declare A = 1\nsphere { 0, A }"); });
    EXPECT_NE(e.find("scene.pov:2:1: error: expected ';' after the declaration of A"),
              std::string::npos)
        << e;
    e = errorOf([] { loadPov("#if (1)\nsphere { 0, 1 }\n"); });
    EXPECT_NE(e.find("scene.pov:1:1: error: this block has no #end"), std::string::npos) << e;
    e = errorOf([] { loadPov("#error \"stop here\"\nsphere { 0, 1 }"); });
    EXPECT_NE(e.find("scene.pov:1:1: error: #error: stop here"), std::string::npos) << e;
}

TEST(PovErrors, ABadSceneExitsWithStatusTwoAndWritesNothing) {
    std::string dir = glint::test::makeTempDir();
    writeFile(dir + "/bad.pov", "sphere { 0, 1 pigment { colour Nope } }\n");
    writeFile(dir + "/out.png", "keep me");
    glint::test::CommandResult r =
        glint::test::runGlint("render '" + dir + "/bad.pov' -o '" + dir + "/out.png'");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("bad.pov:1:32: error: undeclared identifier 'Nope'"), std::string::npos)
        << r.output;
    EXPECT_EQ(glint::test::readFile(dir + "/out.png"), "keep me");
}

TEST(PovErrors, CsgOperandsTexturesThatGlintDropsAreAWarning) {
    // The difference has no texture: the first operand's is the whole shape's, the second's
    // is lost.
    glint::SceneDescription a = loadPov(
        "difference { box { -1, 1 pigment { rgb x } } sphere { 0, 1.2 pigment { rgb y } } "
        "}\n");
    ASSERT_EQ(a.warnings.size(), 1u);
    EXPECT_NE(a.warnings[0].find("scene.pov:1:46: warning: operands of difference with their own "
                                 "textures take the first one's"),
              std::string::npos)
        << a.warnings[0];
    // The texture comes from outside (incdemo/sundial.pov's grooves): the operand's is lost too.
    glint::SceneDescription b = loadPov(
        "union { difference { box { -1, 1 } sphere { 0, 1.2 pigment { rgb y } } } "
        "pigment { rgb 1 } }\n");
    ASSERT_EQ(b.warnings.size(), 1u);
    EXPECT_NE(b.warnings[0].find("take the difference's for now"), std::string::npos)
        << b.warnings[0];
    // Operands without textures of their own lose nothing.
    EXPECT_TRUE(loadPov("difference { box { -1, 1 } sphere { 0, 1.2 } pigment { rgb 1 } }\n")
                    .warnings.empty());
}

TEST(PovErrors, FilterOrTransmitPastOneIsClampedWithAWarning) {
    glint::SceneDescription s = loadPov(
        "sphere { 0, 1 pigment { rgb 0.5 transmit 100 } }\nsphere { x, 1 pigment { rgbt "
        "<1, 1, 1, 0.5> } }\n");
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_NE(s.warnings[0].find("scene.pov:1:23: warning: filter or transmit outside 0 to 1"),
              std::string::npos)
        << s.warnings[0];
}

TEST(PovErrors, AnUnsupportedFeatureWarnsOnceWithItsLocationAndStrictMakesItAnError) {
    const std::string text =
        "fog { distance 3 color rgb 1 }\nfog { distance 4 color rgb 1 }\n"
        "sphere { 0, 1 }\n";
    glint::SceneDescription s = loadPov(text);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_NE(s.warnings[0].find("scene.pov:1:1: warning: 'fog' is not supported"),
              std::string::npos)
        << s.warnings[0];
    EXPECT_EQ(s.shapes.size(), 1u);
    glint::SceneOverrides strict;
    strict.strict = true;
    std::string e = errorOf([&] { loadPov(text, strict); });
    EXPECT_NE(e.find("scene.pov:1:1: error: 'fog' is not supported (--strict)"), std::string::npos)
        << e;
}

TEST(PovErrors, ANormalsBadModifierIsAnErrorAtItsPlaceAndAMapOfNormalsAWarning) {
    std::string e = errorOf([] { loadPov("sphere { 0, 1 normal { bumps 0.5 accuracy 0 } }"); });
    EXPECT_NE(e.find("scene.pov:1:34: error: accuracy must be positive"), std::string::npos) << e;
    e = errorOf([] { loadPov("sphere { 0, 1 normal { bumps 0.5 frobnicate } }"); });
    EXPECT_NE(e.find("scene.pov:1:34: error: expected a pattern, an amount or a normal modifier"),
              std::string::npos)
        << e;
    glint::SceneDescription s =
        loadPov("sphere { 0, 1 normal { gradient x normal_map { [0 bumps] [1 dents] } } }");
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_NE(s.warnings[0].find("scene.pov:1:35: warning: 'normal_map' in a normal is not "
                                 "supported"),
              std::string::npos)
        << s.warnings[0];
    EXPECT_EQ(s.shapes.size(), 1u);
}

TEST(PovErrors, ATextureMapEntryThatIsNotATextureIsAnErrorAtItsPlace) {
    std::string e = errorOf([] {
        loadPov(
            "sphere { 0, 1 texture { gradient y texture_map { [0 rgb 1] [1 pigment { rgb 0 }] } } "
            "}");
    });
    EXPECT_NE(e.find("scene.pov:1:53: error: expected a texture in a texture_map entry"),
              std::string::npos)
        << e;
    // POV-Ray layers nothing over or under a patterned texture, nor gives one a pigment.
    e = errorOf([] {
        loadPov(
            "sphere { 0, 1 texture { checker texture { pigment { rgb 1 } } texture { pigment { rgb "
            "0 } } } "
            "texture { pigment { rgbt 0.5 } } }");
    });
    EXPECT_NE(e.find("scene.pov:1:95: error: cannot layer over a patterned texture"),
              std::string::npos)
        << e;
    e = errorOf([] {
        loadPov("sphere { 0, 1 texture { checker texture { } texture { } } pigment { rgb 1 } }");
    });
    EXPECT_NE(e.find("scene.pov:1:59: error: a patterned texture takes no pigment"),
              std::string::npos)
        << e;
    e = errorOf([] { loadPov("sphere { 0, 1 texture { checker texture_map { [0 ] } } }"); });
    EXPECT_NE(e.find("scene.pov:1:33: error: texture_map cannot be used with a block pattern"),
              std::string::npos)
        << e;
}

// ---- the scene ---------------------------------------------------------------------------------

// The centre of shape i's bounds in Glint's world.
glint::Vec3d centreOf(const glint::SceneDescription& s, size_t i) {
    const glint::ShapeRecord& rec = s.shapes.at(i);
    glint::Bounds3f b = rec.placements.at(0).renderFromObject.bounds(rec.shape->bounds(0));
    return {(double(b.lower.x) + b.upper.x) / 2, (double(b.lower.y) + b.upper.y) / 2,
            (double(b.lower.z) + b.upper.z) / 2};
}

TEST(PovScene, PovRaysLeftHandedWorldIsMirroredOnceSoNumbersKeepTheirMeaning) {
    glint::SceneDescription s = loadPov(
        "sphere { <1, 2, 3>, 1 }\nsphere { <1, 0, 0>, 0.5 rotate y*90 }\n"
        "sphere { 0, 0.5 translate <1, 0, 0> scale 2 }\n");
    ASSERT_EQ(s.shapes.size(), 3u);
    auto near = [](const glint::Vec3d& a, const glint::Vec3d& b) {
        // The bounds are float boxes, rounded outwards: a few ulps of 4.
        bool ok =
            std::abs(a.x - b.x) < 1e-5 && std::abs(a.y - b.y) < 1e-5 && std::abs(a.z - b.z) < 1e-5;
        if (!ok) ADD_FAILURE() << "(" << a.x << ", " << a.y << ", " << a.z << ")";
        return ok;
    };
    // POV-Ray's +z (into the screen) is Glint's -z.
    EXPECT_TRUE(near(centreOf(s, 0), {1, 2, -3}));
    // rotate y*90 takes POV-Ray's +x to its -z: Glint's +z.
    EXPECT_TRUE(near(centreOf(s, 1), {0, 0, 1}));
    // Transformations apply in the order written.
    EXPECT_TRUE(near(centreOf(s, 2), {2, 0, 0}));
}

TEST(PovScene, TheCameraLooksWhereItsLookAtSaysWithRightToTheRight) {
    glint::SceneDescription s = loadPov(
        "camera { location <0, 0, -5> look_at <0, 0, 0> "
        "right x*4/3 angle 90 }\nsphere { 0, 1 }\n");
    glint::Ray centre = s.camera->generateRay({320, 240}, 640, 480);
    EXPECT_NEAR(centre.d.z, -1, 1e-6);
    EXPECT_NEAR(centre.o.z, 5, 1e-5);
    // The right edge: angle 90 makes direction half as long as right, so the ray's x over z is
    // 2/3 / 0.666... = 1 at the image's right edge.
    glint::Ray edge = s.camera->generateRay({640, 240}, 640, 480);
    EXPECT_NEAR(edge.d.x / -edge.d.z, 1, 1e-5);
    EXPECT_GT(edge.d.x, 0);
    glint::Ray top = s.camera->generateRay({320, 0}, 640, 480);
    EXPECT_NEAR(top.d.y / -top.d.z, 0.75, 1e-5);
}

// POV-Ray 3.7 sizes an orthographic camera given an angle (or neither up nor right) as the
// perspective camera of that angle sees the plane through look_at (camera/orthographic.pov): 35
// degrees at 10 from look_at make the view 2 tan(17.5 deg) 10 = 6.31 wide.
TEST(PovScene, AnOrthographicCameraWithAnAngleSeesWhatAPerspectiveOneSeesAtLookAt) {
    auto halfWidth = [](const std::string& camera) {
        glint::SceneDescription s = loadPov(camera + "\nsphere { 0, 1 }\n");
        glint::Ray left = s.camera->generateRay({0, 240}, 640, 480);
        glint::Ray right = s.camera->generateRay({640, 240}, 640, 480);
        EXPECT_NEAR(left.d.x, right.d.x, 1e-6);  // parallel rays
        return 0.5 * std::abs(double(right.o.x) - double(left.o.x));
    };
    double h = std::tan(17.5 * 3.14159265358979 / 180) * 10;
    EXPECT_NEAR(halfWidth("camera { orthographic location <0, 0, -10> look_at 0 "
                          "right x*4/3 angle 35 }"),
                h, 1e-4);
    // Without an angle, right and up as given are the view's size; given neither, the default
    // right (1.33) grows by the distance to look_at over direction's length (1).
    EXPECT_NEAR(halfWidth("camera { orthographic location <0, 0, -10> look_at 0 right x*4/3 }"),
                2.0 / 3, 1e-5);
    EXPECT_NEAR(halfWidth("camera { orthographic location <0, 0, -10> look_at 0 }"), 0.665 * 10,
                1e-4);
}

// POV-Ray 3.7's other projections (its tracepixel.cpp), looking along POV-Ray's +z (Glint's -z)
// with right +x and up +y: rays at chosen pixels of a 640x480 image against the formulas'
// closed forms (tools/povcompare holds the whole images to POV-Ray's renders of
// scenes/camera/*.pov: 112 to 126 dB).
TEST(PovScene, TheNonPlanarCamerasAimAsPovRaysProjectionsDo) {
    auto ray = [](const std::string& camera, float px, float py) {
        glint::SceneDescription s =
            loadPov("camera { " + camera + " location 0 look_at z }\nsphere { 0, 1 }\n");
        return s.camera->generateRay({px, py}, 640, 480);
    };
    const double pi = 3.14159265358979;
    // Ultra wide angle: x a about up, y a |up| / |right| about right.
    glint::Ray r = ray("ultra_wide_angle right x*4/3 angle 180", 640, 240);
    EXPECT_NEAR(r.d.x, 1, 1e-6);
    r = ray("ultra_wide_angle right x*4/3 angle 180", 320, 0);
    EXPECT_NEAR(r.d.y / -r.d.z, std::tan(0.5 * pi * 0.75), 1e-4);
    EXPECT_NEAR(r.d.x, 0, 1e-6);
    // Cylinder 1: turned by x a about up, raised by y |up| (a cylinder of radius 1).
    r = ray("cylinder 1 up 2*y angle 90", 640, 0);
    EXPECT_NEAR(r.d.x / -r.d.z, 1, 1e-5);
    EXPECT_NEAR(r.d.y / std::hypot(r.d.x, r.d.z), 1, 1e-5);
    // Cylinder 2: turned by y a about right, moved by x |right| across.
    r = ray("cylinder 2 right 4*x angle 90", 640, 0);
    EXPECT_NEAR(r.d.y / -r.d.z, 1, 1e-5);
    EXPECT_NEAR(r.d.x / std::hypot(r.d.y, r.d.z), 2, 1e-5);
    // Cylinders 3 and 4: the rise (the move) is the origin's; the rays stay level (upright).
    r = ray("cylinder 3 up 20*y angle 200", 320, 0);
    EXPECT_NEAR(r.o.y, 10, 1e-5);
    EXPECT_NEAR(r.d.y, 0, 1e-6);
    EXPECT_NEAR(r.d.z, -1, 1e-6);
    r = ray("cylinder 4 right 30*x angle 200", 0, 240);
    EXPECT_NEAR(r.o.x, -15, 1e-5);
    EXPECT_NEAR(r.d.x, 0, 1e-6);
    // Panoramic: longitude (1/2 - x) pi over right and direction, tan(y pi) up.
    r = ray("panoramic right x*4/3", 0, 240);
    EXPECT_NEAR(r.d.x, -1, 1e-6);
    r = ray("panoramic right x*4/3", 320, 120);
    EXPECT_NEAR(r.d.y / -r.d.z, 1, 1e-5);
    // Spherical: longitude x angle about up, latitude y vertical angle about right.
    r = ray("spherical angle 360, 180", 480, 240);
    EXPECT_NEAR(r.d.x, 1, 1e-6);
    r = ray("spherical angle 360 120", 320, 120);
    EXPECT_NEAR(r.d.y / -r.d.z, std::tan(pi / 6), 1e-5);
    // The vertical angle is half the horizontal one when not given.
    r = ray("spherical angle 240", 320, 120);
    EXPECT_NEAR(r.d.y / -r.d.z, std::tan(pi / 6), 1e-5);
    // Fisheye: radius 1/2 on the circle (2 x 4/3 = 1/2 at x = 3/16) is a quarter of 180
    // degrees off the axis; outside the circle the camera sees nothing.
    r = ray("fisheye right x*4/3 angle 180", 440, 240);
    EXPECT_NEAR(r.d.x / -r.d.z, 1, 1e-5);
    EXPECT_NEAR(r.d.y, 0, 1e-6);
    r = ray("fisheye right x*4/3 angle 180", 2, 2);
    EXPECT_EQ(r.d.x, 0);
    EXPECT_EQ(r.d.y, 0);
    EXPECT_EQ(r.d.z, 0);
    // Omnimax with square vectors (right x, up y): the circle fills the image's height. The top
    // centre is at radius 1, where the lens is 1.411269 - 0.09439 + 0.25674 radians off the
    // axis; the bottom centre as far below it, which is more than 45 degrees: not seen.
    r = ray("omnimax right x", 320, 0);
    EXPECT_NEAR(r.d.x, 0, 1e-6);
    EXPECT_NEAR(std::atan2(double(r.d.y), -double(r.d.z)), 1.411269 - 0.09439 + 0.25674, 1e-4);
    r = ray("omnimax right x", 320, 479);
    EXPECT_EQ(r.d.z, 0);
    EXPECT_EQ(r.d.y, 0);
}

// Where a camera sees nothing the sample is black and transparent, whatever the background, as
// POV-Ray leaves it.
TEST(PovScene, AFisheyeSeesNothingOutsideItsCircle) {
    glint::SceneOverrides o;
    o.width = 12;
    o.height = 9;
    glint::SceneDescription s = loadPov(
        "camera { fisheye location 0 look_at z right x*4/3 angle 180 }\n"
        "background { rgb <0.2, 0.4, 0.6> }\nsphere { 5*z, 1 pigment { rgb 1 } }\n",
        o);
    glint::Image image = glint::test::render(s, 1).image;
    auto alpha = [&](int x, int y) { return image.rgba[4 * (size_t(y) * 12 + size_t(x)) + 3]; };
    EXPECT_EQ(glint::test::pixel(image, 0, 0).r, 0);
    EXPECT_EQ(alpha(0, 0), 0);
    // Inside the circle, off the sphere, the background: opaque.
    EXPECT_NEAR(glint::test::pixel(image, 3, 4).b, 0.6f, 1e-6);
    EXPECT_EQ(alpha(3, 4), 1);
}

TEST(PovErrors, CamerasGlintLacksAndBadAnglesAreErrorsAtTheirPlace) {
    std::string e = errorOf([] { loadPov("camera { mesh_camera { 1 0 } }\nsphere { 0, 1 }\n"); });
    EXPECT_NE(e.find("scene.pov:1:10: error: the mesh_camera camera is not supported"),
              std::string::npos)
        << e;
    e = errorOf([] { loadPov("camera { cylinder 5 }\nsphere { 0, 1 }\n"); });
    EXPECT_NE(e.find("scene.pov:1:19: error: a cylinder camera is of type 1, 2, 3 or 4"),
              std::string::npos)
        << e;
    e = errorOf([] { loadPov("camera { perspective angle 200 }\nsphere { 0, 1 }\n"); });
    EXPECT_NE(e.find("scene.pov:1:22: error: a camera's angle must be between 0 and 180"),
              std::string::npos)
        << e;
    // The other projections take wider angles.
    glint::SceneDescription s = loadPov("camera { cylinder 1 angle 200 }\nsphere { 0, 1 }\n");
    EXPECT_TRUE(s.camera);
    e = errorOf([] { loadPov("camera { spherical angle 360, -1 }\nsphere { 0, 1 }\n"); });
    EXPECT_NE(e.find("scene.pov:1:20: error: a spherical camera's angles must be positive"),
              std::string::npos)
        << e;
}

TEST(PovScene, CsgInverseAndUnionsMapOntoGlintsShapes) {
    glint::SceneDescription s = loadPov(
        "union { sphere { 0, 1 pigment { rgb x } } box { -1, 1 translate 3*x } }\n"
        "difference { box { -1, 1 } sphere { 0, 1.2 } }\n"
        "intersection { box { -1, 1 } sphere { 0, 1.2 inverse } }\n");
    // The union's operands are shapes of their own; the difference and the intersection with
    // an inverted operand are both Glint differences.
    ASSERT_EQ(s.shapes.size(), 4u);
    EXPECT_EQ(s.shapes[0].typeName, "sphere");
    EXPECT_EQ(s.shapes[1].typeName, "box");
    EXPECT_EQ(s.shapes[2].typeName, "difference");
    EXPECT_EQ(s.shapes[3].typeName, "difference");
    // Each operand of the union keeps its own texture: red, and POV-Ray's default black.
    glint::SurfaceHit hit;
    const glint::ClassicShading* red = s.shapes[0].placements[0].material->classicShading();
    const glint::ClassicShading* black = s.shapes[1].placements[0].material->classicShading();
    ASSERT_TRUE(red && black);
    EXPECT_EQ(red->classic(hit).pigment.r, 1);
    EXPECT_EQ(red->classic(hit).pigment.g, 0);
    EXPECT_EQ(black->classic(hit).pigment.r, 0);
}

TEST(PovScene, ArrayElementsNameTexturesPigmentsFinishesInteriorsAndMaterials) {
    glint::SceneDescription s = loadPov(
        "#declare T = array[2] { texture { pigment { rgb <1, 0, 0> } },\n"
        "                        texture { pigment { rgb <0, 0, 1> } } }\n"
        "#declare P = array[1] { pigment { rgb <0, 1, 0> } }\n"
        "#declare F = array[1] { finish { diffuse 0.25 } }\n"
        "#declare M = array[1] { material { texture { pigment { rgb 0.5 } } } }\n"
        "sphere { 0, 1 texture { T[1] } }\n"
        "sphere { 0, 1 pigment { P[0] } finish { F[0] } translate 3*x }\n"
        "sphere { 0, 1 material { M[0] } translate 6*x }\n");
    ASSERT_EQ(s.shapes.size(), 3u);
    glint::SurfaceHit hit;
    glint::ClassicFinish f[3];
    for (int i = 0; i < 3; ++i) {
        const glint::ClassicShading* c = s.shapes[i].placements[0].material->classicShading();
        ASSERT_TRUE(c);
        f[i] = c->classic(hit);
    }
    EXPECT_EQ(f[0].pigment, glint::Colour(0, 0, 1));
    EXPECT_EQ(f[1].pigment, glint::Colour(0, 1, 0));
    EXPECT_EQ(f[1].diffuse, 0.25f);
    EXPECT_EQ(f[2].pigment, glint::Colour(0.5f));
    std::string e = errorOf([] {
        loadPov("#declare P = array[1] { pigment { rgb 1 } }\nsphere { 0, 1 texture { P[0] } }");
    });
    EXPECT_NE(e.find("scene.pov:2:"), std::string::npos) << e;
    EXPECT_NE(e.find("is a pigment, not a texture"), std::string::npos) << e;
}

TEST(PovScene, ASceneRendersAsPovRayRendersIt) {
    // tools/pov-reference rendered reference.exr with POV-Ray 3.7 at 96x72, no antialiasing.
    if (!fs::exists(kPovInclude))
        GTEST_SKIP() << "povray-includes is not installed: " << kPovInclude;
    double p = glint::test::psnrAgainstPovRay("reference");
    // The target for scenes without noise patterns.
    EXPECT_GE(p, 40) << "PSNR " << p << " dB";
    RecordProperty("psnr_db", std::to_string(p));
}

}  // namespace

namespace {

TEST(PovScene, APigmentPatternBecomesAPatternTextureInPovRaysSpace) {
    glint::SceneDescription s = loadPov(
        "sphere { 0, 1 pigment { checker color rgb <1, 0, 0> color rgb <0, 0, 1> } }\n"
        "sphere { 0, 1 pigment { checker color rgb <1, 0, 0> color rgb <0, 0, 1> "
        "translate x } translate 5*y }\n");
    ASSERT_EQ(s.shapes.size(), 2u);
    const glint::ClassicShading* a = s.shapes[0].placements[0].material->classicShading();
    const glint::ClassicShading* b = s.shapes[1].placements[0].material->classicShading();
    ASSERT_TRUE(a && b);
    // POV-Ray's <0.5, 0.5, 0.5> is Glint's (0.5, 0.5, -0.5): the first checker colour; one cell
    // over in x, the second. The second sphere's pattern moved with it and by its own translate.
    glint::SurfaceHit h1, h2, h3;
    h1.p = {0.5f, 0.5f, -0.5f};
    h2.p = {1.5f, 0.5f, -0.5f};
    h3.p = {1.5f, 5.5f, -0.5f};
    EXPECT_EQ(a->classic(h1).pigment, glint::Colour(1, 0, 0));
    EXPECT_EQ(a->classic(h2).pigment, glint::Colour(0, 0, 1));
    EXPECT_EQ(b->classic(h3).pigment, glint::Colour(1, 0, 0));
}

// woods.inc's way: a declared pattern pigment without colours, given its colour_map and another
// turbulence where it is used. Both replace the declared pigment's (the scenes of
// incdemo/woods rendered the declared pigment's grey ramp while the colour map was dropped).
TEST(PovScene, ADeclaredPatternPigmentTakesTheColourMapAndModifiersWrittenAfterIt) {
    glint::SceneDescription s = loadPov(
        "#declare P = pigment { gradient x turbulence 0.5 }\n"
        "sphere { 0, 1 pigment { P color_map { [0 rgb <1, 0, 0>] [1 rgb <1, 0, 0>] } "
        "turbulence 0 } }\n"
        "sphere { 0, 1 pigment { P } translate 5*y }\n");
    ASSERT_EQ(s.shapes.size(), 2u);
    const glint::ClassicShading* mapped = s.shapes[0].placements[0].material->classicShading();
    const glint::ClassicShading* plain = s.shapes[1].placements[0].material->classicShading();
    ASSERT_TRUE(mapped && plain);
    glint::SurfaceHit h;
    h.p = {0.25f, 0.5f, -0.5f};
    EXPECT_EQ(mapped->classic(h).pigment, glint::Colour(1, 0, 0));
    // The declared pigment itself keeps POV-Ray's default map (black to white) and its own
    // turbulence: grey, not red.
    h.p = {0.25f, 5.5f, -0.5f};
    glint::Colour grey = plain->classic(h).pigment;
    EXPECT_EQ(grey.r, grey.g);
    EXPECT_GT(grey.g, 0.f);
}

}  // namespace

namespace {

TEST(PovScene, NoShadowLetsShadowRaysThrough) {
    auto centre = [](const std::string& sphereModifiers) {
        glint::SceneOverrides o;
        o.width = o.height = 9;
        glint::SceneDescription s = loadPov(
            "camera { location <0, 3, -3> look_at <0, 0, 0> }\n"
            "light_source { <0, 10, 0> color rgb 1 }\n"
            "plane { y, 0 pigment { rgb 1 } finish { ambient 0.1 diffuse 0.6 } }\n"
            "sphere { <0, 1, 0>, 0.3 pigment { rgb 1 } " +
                sphereModifiers + " }\n",
            o);
        return glint::test::pixel(glint::test::render(s, 1).image, 4, 4).r;
    };
    // Shadowed, the plane shows its ambient term; lit, ambient plus diffuse (the light is
    // straight above).
    EXPECT_NEAR(centre(""), 0.1f, 1e-6);
    EXPECT_NEAR(centre("no_shadow"), 0.7f, 1e-5);
}

}  // namespace
