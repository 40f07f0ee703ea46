// SPDX-License-Identifier: Apache-2.0
// The POV-Ray importer's limits (PovLimits, and the fixed ones of scene/pov/parser.h): a scene
// that loops forever, recurses without end, nests past the parser's stack or grows a string,
// an array or an object tree without bound is one error at the file:line:col where the limit
// was passed, naming it and how to raise it; a scene within the limits is untouched by them.
#include "scene/scene.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <string>

namespace {

using glint::test::errorOf;
using glint::test::writeFile;

struct Loaded {
    std::string dir, error;
};

// Writes `text` as scene.pov in a fresh folder, loads it and returns the error ("" if none).
Loaded load(const std::string& text, const glint::SceneOverrides& overrides = {}) {
    Loaded r;
    r.dir = glint::test::makeTempDir();
    writeFile(r.dir + "/scene.pov", text);
    glint::SceneOverrides o = overrides;
    o.renderSpace = glint::RenderSpace::World;
    r.error = errorOf([&] { glint::loadScene(r.dir + "/scene.pov", glint::test::host(), o); });
    return r;
}

// `r` failed with `message` at scene.pov:`at` (line:col).
void expectError(const Loaded& r, const std::string& at, const std::string& message) {
    EXPECT_NE(r.error.find(r.dir + "/scene.pov:" + at + ": error: " + message), std::string::npos)
        << r.error;
}

glint::SceneOverrides limited(uint64_t glint::PovLimits::*field, uint64_t value) {
    glint::SceneOverrides o;
    o.povLimits.*field = value;
    return o;
}

TEST(PovLimits, AnEndlessWhileStopsAtTheIterationLimitWhereTheLoopStarts) {
    Loaded r = load("sphere { 0, 1 }\n  #while (1) #end\n");
    expectError(r, "2:3",
                "#while and #for loops run (all of the scene's together; an endless loop?): more "
                "than the limit of 1000000 (--pov-limit iterations=N raises it)");
}

TEST(PovLimits, IterationsCountEveryLoopOfTheSceneTogether) {
    // Two loops of 6 passes each: 12 passes in all.
    const std::string text =
        "#for (I, 1, 6) #end\n#declare J = 0;\n#while (J < 6) #declare J = J + 1; #end\n"
        "sphere { 0, 1 }\n";
    EXPECT_EQ(load(text, limited(&glint::PovLimits::iterations, 12)).error, "no error");
    Loaded r = load(text, limited(&glint::PovLimits::iterations, 11));
    expectError(r, "3:1", "#while and #for loops run");
    EXPECT_NE(r.error.find("more than the limit of 11 (--pov-limit iterations=N"),
              std::string::npos)
        << r.error;
    r = load("sphere { 0, 1 }\n#for (I, 0, 1e300) #end\n");
    expectError(r, "2:1", "#while and #for loops run");
}

TEST(PovLimits, TheTokenLimitCountsLoopBodiesAndSkippedBranchesAtEveryPass) {
    // Ten passes over a body whose #if branch is skipped: its tokens count all the same.
    const std::string text =
        "#for (I, 1, 10)\n#if (0) sphere { 0, 1 } sphere { 0, 1 } #end\n#end\nsphere { 0, 1 }\n";
    Loaded r = load(text, limited(&glint::PovLimits::tokens, 100));
    expectError(r, "2:6",
                "the scene reads tokens (loops and macros counted at every pass): more than the "
                "limit of 100 (--pov-limit tokens=N raises it)");
    EXPECT_EQ(load(text, limited(&glint::PovLimits::tokens, 1000)).error, "no error");
}

TEST(PovLimits, MacroRecursionStopsAtItsFixedDepthWithTheCallChain) {
    Loaded r = load("#macro R(N)\n  R(N + 1)\n#end\nsphere { 0, 1 }\nR(0)\n");
    expectError(r, "2:3",
                "macro calls nested deeper than 100 (endless recursion? Glint's fixed limit)");
    EXPECT_NE(r.error.find("in macro R called from " + r.dir + "/scene.pov:5:1"), std::string::npos)
        << r.error;
}

TEST(PovLimits, DeepNestingIsAnErrorNotAStackOverflow) {
    const std::string tail =
        " (parentheses, operators, objects, textures, directives and macro arguments "
        "together; Glint's fixed limit)";
    Loaded r = load("#declare X = " + std::string(100000, '(') + "1" + std::string(100000, ')') +
                    ";\nsphere { 0, 1 }\n");
    // The declaration's value is the first level, so the 200th parenthesis opens the 201st.
    expectError(r, "1:213", "nested deeper than 200 levels" + tail);
    r = load("#declare X = " + std::string(100000, '-') + "1;\nsphere { 0, 1 }\n");
    EXPECT_NE(r.error.find("nested deeper than 200 levels"), std::string::npos) << r.error;
    std::string csg;
    for (int i = 0; i < 5000; ++i) csg += "union {\n";
    r = load(csg + "sphere { 0, 1 }" + std::string(5000, '}'));
    // 200 unions nest; the 201st is one too many.
    expectError(r, "201:1", "nested deeper than 200 levels");
    // A directive inside another's head is a level: the fuzzer's loop reopening a #declare at
    // every pass (tests/fuzz/corpus/pov/crash-3ca6...) overflowed the stack.
    r = load("#for (I, 1, 100000)\n#declare #declare J = I;\n X #end\n#end\nsphere { 0, 1 }\n");
    EXPECT_NE(r.error.find("nested deeper than 200 levels"), std::string::npos) << r.error;
    // 190 levels are fine.
    EXPECT_EQ(load("#declare X = " + std::string(190, '(') + "1" + std::string(190, ')') +
                   ";\nsphere { 0, 1 }\n")
                  .error,
              "no error");
}

TEST(PovLimits, ObjectsDeclaredInsideThemselvesStopAtTheHeightAndNodeLimits) {
    // Each pass wraps the last: a chain 1000 deep, past the hand-over's recursion.
    Loaded r = load(
        "#declare A = sphere { 0, 1 }\n#for (I, 1, 1000)\n"
        "  #declare A = union { object { A } sphere { 0, 1 } }\n#end\nobject { A }\n");
    expectError(r, "3:24",
                "objects nested deeper than 200 (CSG inside CSG, declared objects included; "
                "Glint's fixed limit)");
    // Each pass doubles the tree: 2^64 nodes unless the copies are counted, node by node.
    const std::string doubling =
        "#declare A = sphere { 0, 1 }\n#for (I, 1, 64)\n"
        "  #declare A = union { object { A } object { A } }\n#end\nobject { A }\n";
    r = load(doubling, limited(&glint::PovLimits::objects, 2000));
    // At the second copy of A in the pass that goes past 2000.
    expectError(r, "3:46",
                "the scene makes objects (copies counted node by node): more than the limit of "
                "2000 (--pov-limit objects=N raises it)");
}

TEST(PovLimits, AStringDoubledInALoopStopsAtTheStringLimit) {
    Loaded r = load(
        "#declare S = \"ab\";\n#for (I, 1, 64)\n  #declare S = concat(S, S);\n#end\n"
        "sphere { 0, 1 }\n");
    expectError(r, "3:16",
                "a string of 2097152 characters: more than the limit of 1048576 (--pov-limit "
                "string=N raises it)");
    // str()'s width and precision only need to be defined: the text is what fits.
    EXPECT_EQ(load("#declare S = str(1, 1e300, 1e300);\n#declare C = chr(1e300);\n"
                   "sphere { 0, 1 }\n")
                  .error,
              "no error");
}

TEST(PovLimits, ArraysAreBoundedInElementsDimensionsAndCopies) {
    Loaded r = load("#declare A = array[100000][100000];\nsphere { 0, 1 }\n");
    expectError(r, "1:14",
                "an array of 10000000000 or more elements: more than the limit of 1000000 "
                "(--pov-limit array=N raises it)");
    r = load("#declare A = array[1][1][1][1][1][1];\nsphere { 0, 1 }\n");
    expectError(r, "1:34", "an array has at most 5 dimensions (POV-Ray's limit)");
    // A copy costs a token per element: 20 copies of 1000 elements pass a limit of 10000.
    const std::string copies =
        "#declare A = array[1000];\n#for (I, 1, 20)\n  #declare B = A;\n#end\nsphere { 0, 1 }\n";
    r = load(copies, limited(&glint::PovLimits::tokens, 10000));
    expectError(r, "3:16", "the scene reads tokens");
    EXPECT_EQ(load(copies, limited(&glint::PovLimits::tokens, 100000)).error, "no error");
    // An index past int's range is out of range, not undefined behaviour.
    r = load("#declare A = array[3];\n#declare B = A[1e300];\nsphere { 0, 1 }\n");
    expectError(r, "2:15", "index ");
}

TEST(PovLimits, IncludeReadsOnlyRegularFilesInsideTheFoldersItSearches) {
    Loaded r = load("#include \"/dev/zero\"\nsphere { 0, 1 }\n");
    expectError(r, "1:1",
                "#include \"/dev/zero\" names a file outside the folders searched "
                "(--allow-external-files reads it)");
    r = load("#include \"../../../../../../dev/zero\"\nsphere { 0, 1 }\n");
    expectError(r, "1:1", "#include \"../../../../../../dev/zero\" names a file outside");
    // Allowed outside, a device is still not a file to read.
    glint::SceneOverrides o;
    o.allowExternalFiles = true;
    r = load("#include \"/dev/zero\"\nsphere { 0, 1 }\n", o);
    expectError(r, "1:1", "cannot find include file \"/dev/zero\"");
    // A name that climbs out and back in stays inside.
    r = load("");
    writeFile(r.dir + "/values.inc", "#declare V = 1;\n");
    writeFile(r.dir + "/scene.pov", "#include \"sub/../values.inc\"\nsphere { 0, V }\n");
    EXPECT_EQ(errorOf([&] { glint::loadScene(r.dir + "/scene.pov", glint::test::host()); }),
              "no error");
}

TEST(PovLimits, AFileIncludedInALoopIsReadOnceAndItsTokensCounted) {
    Loaded r = load("");
    writeFile(r.dir + "/add.inc", "#declare N = N + 1;\n");
    writeFile(r.dir + "/scene.pov",
              "#declare N = 0;\n#for (I, 1, 50) #include \"add.inc\" #end\n"
              "#if (N != 50) #error \"not 50\" #end\nsphere { 0, 1 }\n");
    EXPECT_EQ(errorOf([&] { glint::loadScene(r.dir + "/scene.pov", glint::test::host()); }),
              "no error");
}

TEST(PovLimits, FunctionsCallingFunctionsStopAtTheirFixedDepth) {
    Loaded r = load(
        "#declare F = function { x }\n#for (I, 1, 300)\n"
        "  #declare F = function { F(x, y, z) + 1 }\n#end\nsphere { 0, 1 }\n");
    expectError(r, "3:27", "functions calling functions deeper than 200 (Glint's fixed limit)");
}

TEST(PovLimits, PovLimitOnTheCommandLineRaisesALimitAndABadOneIsAUsageError) {
    std::string dir = glint::test::makeTempDir();
    writeFile(dir + "/loop.pov", "#for (I, 1, 20) #end\nsphere { 0, 1 }\n");
    glint::test::CommandResult r =
        glint::test::runGlint("info '" + dir + "/loop.pov' --pov-limit iterations=10");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("loop.pov:1:1: error: #while and #for loops run"), std::string::npos)
        << r.output;
    r = glint::test::runGlint("info '" + dir + "/loop.pov' --pov-limit iterations=20");
    EXPECT_EQ(r.status, 0) << r.output;
    r = glint::test::runGlint("info '" + dir + "/loop.pov' --pov-limit loops=20");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("--pov-limit needs NAME=N with NAME one of iterations, tokens, "
                            "objects, string, array; not 'loops=20'"),
              std::string::npos)
        << r.output;
    r = glint::test::runGlint("info '" + dir + "/loop.pov' --pov-limit tokens=0");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("--pov-limit tokens needs a whole number from 1"), std::string::npos)
        << r.output;
}

}  // namespace
