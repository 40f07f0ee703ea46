// SPDX-License-Identifier: Apache-2.0
// The JSON reader's positions and the typed parameter checks the scene loader relies on.
#include "scene/json.h"
#include "scene/json_values.h"
#include "scene/param_builder.h"

#include "test_support.h"

#include <gtest/gtest.h>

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

}  // namespace
