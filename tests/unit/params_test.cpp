// SPDX-License-Identifier: Apache-2.0
// The JSON reader's positions and the typed parameter checks the scene loader relies on.
#include "scene/json.h"
#include "scene/json_values.h"
#include "scene/param_builder.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace {

using glint::ParamSpec;
using glint::ParamType;

using glint::test::errorOf;

TEST(Json, KeepsLineAndColumnOfValuesAndKeys) {
    auto v = glint::json::parse("{\n  \"a\": [1, 2.5e3],\n    \"b\": \"x\\u00e9\"\n}", "f.json");
    ASSERT_TRUE(v.isObject());
    EXPECT_EQ(v.object[0].keyLoc.line, 2);
    EXPECT_EQ(v.object[0].keyLoc.column, 3);
    EXPECT_EQ(v.object[0].value.array[1].loc.column, 12);
    EXPECT_DOUBLE_EQ(v.object[0].value.array[1].number, 2500);
    EXPECT_TRUE(v.object[0].value.array[0].isInteger);
    EXPECT_FALSE(v.object[0].value.array[1].isInteger);
    EXPECT_EQ(v.object[1].keyLoc.line, 3);
    EXPECT_EQ(v.object[1].value.string, "x\xc3\xa9");
}

TEST(Json, ErrorsNameFileLineAndColumn) {
    EXPECT_EQ(errorOf([] { glint::json::parse("{\"a\": 1,\n \"a\": 2}", "f.json"); }),
              "f.json:2:2: error: duplicate key 'a' (first at line 1)");
    EXPECT_EQ(errorOf([] { glint::json::parse("[1, 2", "f.json"); }),
              "f.json:1:6: error: unexpected end of file, expected ',' or ']'");
    EXPECT_EQ(errorOf([] { glint::json::parse("[01x]", "f.json"); }),
              "f.json:1:3: error: expected ',' or ']'");
    EXPECT_EQ(errorOf([] { glint::json::parse("{\"a\": tru}", "f.json"); }),
              "f.json:1:10: error: invalid literal, expected 'true'");
    EXPECT_EQ(errorOf([] { glint::json::parse("[1e999]", "f.json"); }),
              "f.json:1:2: error: number '1e999' is out of range");
    EXPECT_NE(errorOf([] {
                  glint::json::parse(std::string(100000, '['), "f.json");
              }).find("nesting deeper"),
              std::string::npos);
}

constexpr ParamSpec kSchema[] = {
    {"radius", ParamType::Float, "1", "radius"},
    {"count", ParamType::Int, nullptr, "required"},
    {"colour", ParamType::Colour, "[1, 0.5, 0]", "colour"},
    {"points", ParamType::Vec3Array, "[]", "points"},
    {"unread", ParamType::String, "\"x\"", "never read by the 'plugin' below"},
};

glint::ParamDict build(const std::string& text) {
    // The dictionary copies what it needs: the JSON may go away.
    glint::json::Value v = glint::json::parse(text, "p.json");
    glint::ObjectDesc desc = glint::objectFromJson(v, "thing", {}, false);
    return glint::buildParams(desc.params, desc.loc, "thing", kSchema, {});
}

TEST(Params, DefaultsTypesAndGivenValues) {
    glint::ParamDict p = build(R"({"type": "thing", "count": 3, "points": [1, 2, 3, 4, 5, 6]})");
    EXPECT_EQ(p.getFloat("radius"), 1.f);
    EXPECT_FALSE(p.given("radius"));
    EXPECT_EQ(p.getInt("count"), 3);
    EXPECT_TRUE(p.given("count"));
    EXPECT_EQ(p.getColour("colour"), glint::Colour(1, 0.5f, 0));
    ASSERT_EQ(p.getVec3s("points").size(), 2u);
    EXPECT_EQ(p.getVec3s("points")[1], glint::Vec3f(4, 5, 6));
}

TEST(Params, SchemaViolationsAreErrorsAtTheValue) {
    EXPECT_EQ(errorOf([] { build(R"({"count": 1.5})"); }),
              "p.json:1:11: error: parameter 'count': expected int, got a non-integer number");
    EXPECT_EQ(errorOf([] { build(R"({"count": 1, "colour": [1, 2]})"); }),
              "p.json:1:24: error: parameter 'colour': expected colour, got an array of 2 values, "
              "need 3");
    EXPECT_EQ(errorOf([] { build(R"({"count": 1, "radus": 2})"); }),
              "p.json:1:14: error: unknown parameter 'radus' for 'thing' (known: radius, count, "
              "colour, points, unread)");
    EXPECT_EQ(errorOf([] { build(R"({"radius": 2})"); }),
              "p.json:1:1: error: 'thing' needs parameter 'count' (int)");
    EXPECT_EQ(errorOf([] { build(R"({"count": 1, "points": [1, 2]})"); }),
              "p.json:1:24: error: parameter 'points': expected vec3[], a flat array needs a "
              "multiple of 3 numbers, got 2");
}

TEST(Params, AParameterGivenButNeverReadIsAnError) {
    glint::ParamDict p = build(R"({"count": 1,
      "unread": "set"})");
    p.getFloat("radius");
    p.getInt("count");
    EXPECT_EQ(errorOf([&] { glint::reportUnread(p, "thing"); }),
              "p.json:2:17: error: parameter 'unread' of 'thing' was given but never used");
    p.getString("unread");
    EXPECT_EQ(errorOf([&] { glint::reportUnread(p, "thing"); }), "no error");
}

TEST(Params, TransformsApplyInTheOrderWritten) {
    auto v = glint::json::parse(R"([{"scale": 2}, {"rotate_z": 90}, {"translate": [1, 0, 0]}])",
                                "t.json");
    glint::Transform t = glint::transformFromValue(glint::fromJson(v));
    glint::Vec3d p = t.point(glint::Vec3d{1, 0, 0});  // scale -> (2,0,0), rotate -> (0,2,0), +x
    EXPECT_NEAR(p.x, 1, 1e-12);
    EXPECT_NEAR(p.y, 2, 1e-12);
    glint::Vec3d back = t.inverse().point(p);
    EXPECT_NEAR(back.x, 1, 1e-12);
    EXPECT_NEAR(back.y, 0, 1e-12);
}

// Numbers (a front end's bulk arrays) go through the same schema checks as lists, reported at the
// array's location; a whole number is an integer.
constexpr ParamSpec kArrays[] = {
    {"floats", ParamType::FloatArray, "[]", ""},  {"ints", ParamType::IntArray, "[]", ""},
    {"points", ParamType::Vec3Array, "[]", ""},   {"at", ParamType::Vec3, "[0, 0, 0]", ""},
    {"tint", ParamType::Colour, "[1, 1, 1]", ""}, {"names", ParamType::StringArray, "[]", ""},
    {"place", ParamType::Transform, "[]", ""}};

glint::ParamDict buildNumbers(const std::string& name, std::vector<double> values) {
    glint::FileLoc at{"bulk.data", 7, 3};
    glint::ParamSet params;
    params.add(name, at, glint::ParamValue::ofNumbers(std::move(values), at));
    return glint::buildParams(params, at, "arrays", kArrays, {});
}

TEST(Params, NumbersReadAsListsOfNumbers) {
    EXPECT_EQ(buildNumbers("floats", {0.5, -2, 1e30}).getFloats("floats"),
              (std::vector<float>{0.5f, -2.f, 1e30f}));
    EXPECT_EQ(buildNumbers("ints", {0, 7, -3}).getInts("ints"), (std::vector<int>{0, 7, -3}));
    EXPECT_EQ(buildNumbers("points", {1, 2, 3, 4, 5, 6}).getVec3ds("points"),
              (std::vector<glint::Vec3d>{{1, 2, 3}, {4, 5, 6}}));
    EXPECT_EQ(buildNumbers("at", {1, 2, 3}).getVec3d("at"), glint::Vec3d(1, 2, 3));
    EXPECT_EQ(buildNumbers("tint", {0.25, 0.5, 1}).getColour("tint"),
              glint::Colour(0.25f, 0.5f, 1));

    EXPECT_EQ(errorOf([] {
                  buildNumbers("ints", {1, 2.5});
              }),
              "bulk.data:7:3: error: parameter 'ints': expected int[], got a non-integer number");
    EXPECT_EQ(errorOf([] { buildNumbers("ints", {3e9}); }),
              "bulk.data:7:3: error: parameter 'ints': expected int[], value is out of int range");
    EXPECT_EQ(errorOf([] { buildNumbers("floats", {1e300}); }),
              "bulk.data:7:3: error: parameter 'floats': expected float[], value is out of float "
              "range");
    EXPECT_EQ(errorOf([] { buildNumbers("floats", {std::nan("")}); }),
              "bulk.data:7:3: error: parameter 'floats': expected float[], value is not a number");
    EXPECT_EQ(errorOf([] {
                  buildNumbers("points", {1, 2, 3, 4});
              }),
              "bulk.data:7:3: error: parameter 'points': expected vec3[], a flat array needs a "
              "multiple of 3 numbers, got 4");
    EXPECT_EQ(errorOf([] {
                  buildNumbers("at", {1, 2});
              }),
              "bulk.data:7:3: error: parameter 'at': expected vec3, got an array of 2 values, "
              "need 3");
    EXPECT_EQ(errorOf([] { buildNumbers("names", {1}); }),
              "bulk.data:7:3: error: parameter 'names': expected string[], got an array of "
              "numbers");
    EXPECT_EQ(errorOf([] {
                  buildNumbers("place", {1, 2, 3});
              }),
              "bulk.data:7:3: error: a transform is an operation object or an array of them, not "
              "of numbers");
}

TEST(Params, NumbersAndAListOfTheSameNumbersAreTheSameValue) {
    glint::FileLoc at{"f", 1, 1};
    const double xyz[] = {1, 2, 3};
    glint::ParamValue numbers = glint::ParamValue::ofNumbers(xyz, at);
    std::vector<glint::ParamValue> items;
    for (double x : xyz) items.push_back(glint::ParamValue::ofNumber(x, at));
    EXPECT_TRUE(glint::sameValue(numbers, glint::ParamValue::ofList(items, at)));
    items[2] = glint::ParamValue::ofNumber(4, at);
    EXPECT_FALSE(glint::sameValue(numbers, glint::ParamValue::ofList(items, at)));
    EXPECT_TRUE(glint::sameValue(numbers, glint::ParamValue::ofNumbers(xyz, at)));
}

// A matrix operation's numbers may come as Numbers too (a front end's own transforms).
TEST(Params, TransformOperationsReadNumbers) {
    glint::FileLoc at{"f", 1, 1};
    auto op = std::make_shared<glint::ObjectDesc>();
    const double m[] = {1, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1};
    op->params.add("matrix", at, glint::ParamValue::ofNumbers(m, at));
    glint::ParamValue v;
    v.type = glint::ParamValue::Type::Object;
    v.loc = at;
    v.object = op;
    EXPECT_EQ(glint::transformFromValue(v).point(glint::Vec3d{0, 0, 0}), glint::Vec3d(5, 6, 7));
}

}  // namespace
