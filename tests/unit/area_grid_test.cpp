// SPDX-License-Identifier: Apache-2.0
// POV-Ray's area_light grid (glint/area_grid.h): where its points lie, how its adaptive walk
// weighs them, and the lights' area_* parameters. tests/unit/pov_shading_test.cpp ("area")
// compares whole renders with POV-Ray's own.
#include "test_support.h"

#include <glint/area_grid.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

namespace {

using glint::AreaGrid;
using glint::Colour;
using glint::Vec3f;

AreaGrid squareGrid(uint32_t size, uint32_t adaptive) {
    AreaGrid g;
    g.centre = Vec3f(0, 10, 0);
    g.axis1 = Vec3f(2, 0, 0);
    g.axis2 = Vec3f(0, 0, 2);
    g.size1 = g.size2 = size;
    g.adaptive = adaptive;
    return g;
}

// The grid index (u, v) of a point of squareGrid(size).
std::pair<int, int> indexOf(const Vec3f& q, uint32_t size) {
    float step = 2.f / float(size - 1);
    return {int(std::lround((q.x + 1) / step)), int(std::lround((q.z + 1) / step))};
}

TEST(AreaGrid, PointsSpanTheAxesCentredOnTheLight) {
    AreaGrid g = squareGrid(5, 0);
    Vec3f corner = g.point(0, 0, g.axis1, g.axis2), far = g.point(4, 4, g.axis1, g.axis2);
    Vec3f middle = g.point(2, 2, g.axis1, g.axis2), edge = g.point(1, 4, g.axis1, g.axis2);
    EXPECT_EQ(corner, Vec3f(-1, 10, -1));
    EXPECT_EQ(far, Vec3f(1, 10, 1));
    EXPECT_EQ(middle, Vec3f(0, 10, 0));
    EXPECT_EQ(edge, Vec3f(-0.5f, 10, 1));
    // One point along an axis sits on the centre line.
    g.size2 = 1;
    EXPECT_EQ(g.point(4, 0, g.axis1, g.axis2), Vec3f(1, 10, 0));
}

TEST(AreaGrid, CircularPushesEachRingOutToItsRadius) {
    AreaGrid g = squareGrid(5, 0);
    g.circular = true;
    // POV-Ray's mapping: (ju, jv) = index / 4 - 0.5 + 0.001, scaled by max(|ju|, |jv|) / |(ju,
    // jv)|, so every point of the outer ring lies at radius max(|ju|, |jv|) of the unit axes (x2
    // here).
    for (uint32_t u = 0; u < 5; ++u)
        for (uint32_t v = 0; v < 5; ++v) {
            double ju = u / 4.0 - 0.5 + 0.001, jv = v / 4.0 - 0.5 + 0.001;
            double ring = std::max(std::fabs(ju), std::fabs(jv));
            Vec3f q = g.point(u, v, g.axis1, g.axis2) - g.centre;
            EXPECT_NEAR(std::hypot(q.x, q.z), 2 * ring, 1e-6) << u << ", " << v;
            // The direction is the square grid's own.
            EXPECT_NEAR(std::atan2(q.z, q.x), std::atan2(jv, ju), 1e-6) << u << ", " << v;
        }
}

TEST(AreaGrid, OrientTurnsTheGridSquareToTheLitPoint) {
    AreaGrid g = squareGrid(3, 0);
    g.axis1 = Vec3f(3, 0, 0);
    g.orient = true;
    Vec3f wi = glint::normalize(Vec3f(1, 2, -2));
    Vec3f a1, a2;
    g.axesFor(wi, &a1, &a2);
    EXPECT_NEAR(glint::dot(a1, wi), 0, 1e-6);
    EXPECT_NEAR(glint::dot(a2, wi), 0, 1e-6);
    EXPECT_NEAR(glint::dot(a1, a2), 0, 1e-5);
    // Both as long as axis1, whatever axis2 was.
    EXPECT_NEAR(glint::length(a1), 3, 1e-5);
    EXPECT_NEAR(glint::length(a2), 3, 1e-5);
}

// A point lit only from the grid's middle point: POV-Ray's walk sees the four corners agree (all
// dark) and stops, unless `adaptive` makes it subdivide; then each quarter averages its own four
// corners, one of them the middle, and the walk weighs the middle 1/4.
TEST(AreaGrid, AdaptiveWalkWeighsPointsAsPovRaysDoes) {
    for (uint32_t adaptive : {0u, 1u, 2u}) {
        AreaGrid g = squareGrid(3, adaptive);
        std::map<std::pair<int, int>, int> calls;
        auto arrival = [&](const Vec3f& q) {
            auto uv = indexOf(q, 3);
            ++calls[uv];
            return uv == std::make_pair(1, 1) ? Colour(1) : Colour(0);
        };
        Colour c = glint::sampleAreaGrid(g, Vec3f(0, -1, 0), arrival);
        float expected = adaptive == 0 ? 0.f : 0.25f;
        EXPECT_FLOAT_EQ(c.r, expected) << "adaptive " << adaptive;
        // Every point the walk needs is traced once, however many regions share it.
        for (const auto& [uv, n] : calls) EXPECT_EQ(n, 1) << uv.first << ", " << uv.second;
        EXPECT_EQ(calls.size(), adaptive == 0 ? 4u : 9u) << "adaptive " << adaptive;
    }
}

// Corners that differ by more than 0.1 (the sum over the channels) subdivide by themselves, with
// no adaptive level asked for.
TEST(AreaGrid, DisagreeingCornersSubdivide) {
    AreaGrid g = squareGrid(5, 0);
    auto lit = [&](const Vec3f& q) { return indexOf(q, 5).second < 2 ? Colour(1) : Colour(0); };
    Colour c = glint::sampleAreaGrid(g, Vec3f(0, -1, 0), lit);
    // Level 0 corners: v = 0 lit, v = 4 dark: split into [0,2] x [0,2] ... For the regions with
    // v in [0, 2]: corners v = 0 (lit) and v = 2 (dark) differ, split into v [0, 1] (lit: 1) and
    // v [1, 2] (corners lit and dark: 0.5), each u half alike: (1 + 1 + 0.5 + 0.5) / 4 = 0.75. The
    // regions with v in [2, 4] are dark: 0. The whole: (0.75 + 0.75 + 0 + 0) / 4 = 0.375.
    EXPECT_FLOAT_EQ(c.r, 0.375f);
    // A difference of 0.1 or less does not split: rows 0.96 and 1.0 average their corners only.
    auto faint = [&](const Vec3f& q) {
        return indexOf(q, 5).second == 4 ? Colour(0.9f + 0.05f, 1, 1) : Colour(1);
    };
    EXPECT_FLOAT_EQ(glint::sampleAreaGrid(g, Vec3f(0, -1, 0), faint).r,
                    (1 + 1 + 0.95f + 0.95f) / 4);
}

TEST(AreaGrid, LightsRefuseBadGrids) {
    using glint::test::errorOf;
    auto point = [](const std::string& params) {
        return errorOf([&] { glint::test::createObject(glint::Kind::Light, "point", params); });
    };
    EXPECT_NE(point(R"({"area_size1": 0})").find("area_size1"), std::string::npos);
    EXPECT_NE(point(R"({"area_size2": 1025})").find("area_size2"), std::string::npos);
    EXPECT_NE(point(R"({"area_adaptive": -1})").find("area_adaptive"), std::string::npos);
    std::string spot = errorOf(
        [] { glint::test::createObject(glint::Kind::Light, "spot", R"({"area_size1": -3})"); });
    EXPECT_NE(spot.find("area_size1"), std::string::npos) << spot;
}

TEST(AreaGrid, LightsHandTheirGridToEachSample) {
    auto object = glint::test::createObject(
        glint::Kind::Light, "point",
        R"({"position": [0, 4, 0], "area_axis1": [1, 0, 0], "area_axis2": [0, 0, 1],
            "area_size1": 3, "area_size2": 2, "area_adaptive": 1, "area_circular": true})");
    auto* light = dynamic_cast<const glint::Light*>(object.get());
    ASSERT_NE(light, nullptr);
    glint::LightSample s;
    ASSERT_TRUE(light->sample(Vec3f(0, 0, 0), {0.5f, 0.5f}, &s));
    ASSERT_NE(s.grid, nullptr);
    EXPECT_EQ(s.grid->centre, Vec3f(0, 4, 0));
    EXPECT_EQ(s.grid->size1, 3u);
    EXPECT_EQ(s.grid->size2, 2u);
    EXPECT_EQ(s.grid->adaptive, 1u);
    EXPECT_TRUE(s.grid->circular);
    EXPECT_FALSE(s.grid->orient);
    // The shading still comes from the centre.
    EXPECT_EQ(s.wi, Vec3f(0, 1, 0));
    EXPECT_FLOAT_EQ(s.distance, 4);
    // Without area_* parameters a light has no grid.
    auto plain =
        glint::test::createObject(glint::Kind::Light, "point", R"({"position": [0, 4, 0]})");
    glint::LightSample p;
    ASSERT_TRUE(
        dynamic_cast<const glint::Light*>(plain.get())->sample(Vec3f(0, 0, 0), {0.5f, 0.5f}, &p));
    EXPECT_EQ(p.grid, nullptr);
}

}  // namespace
