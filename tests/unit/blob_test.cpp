// SPDX-License-Identifier: Apache-2.0
// The blob shape plugin: crossings at known t for sphere, cylinder and transformed components,
// the field's value and normal, every crossing agreeing with the implicit shape's interval
// subdivision of the same field (its builtin "blob", an independent root finder) on random rays,
// rays from far away, crossings stepped by tMin, and parameter errors at the key.
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

using glint::Vec3f;
using Real = long double;
constexpr float kInf = std::numeric_limits<float>::infinity();

std::shared_ptr<glint::Shape> makeShape(const char* type, const std::string& json) {
    return std::dynamic_pointer_cast<glint::Shape>(
        glint::test::createObject(glint::Kind::Shape, type, json));
}
std::shared_ptr<glint::Shape> makeBlob(const std::string& json) {
    return makeShape("blob", json);
}

using glint::test::crossingsAlong;

// The hit's error box holds the exact point `exact` on the ray, and is a few ulps, not a
// tolerance.
void expectAt(const glint::ShapeHit& h, const Vec3f& exact, const std::string& what) {
    for (int i = 0; i < 3; ++i)
        EXPECT_LE(std::abs(Real(h.p[i]) - Real(exact[i])), Real(h.pError[i]))
            << what << " axis " << i << ": " << h.p[i] << " against " << exact[i];
    EXPECT_LT(glint::maxComponent(h.pError), 1e-5f) << what;
}

TEST(Blob, OneSphereComponentMeetsItsThresholdWhereTheFieldSaysSo) {
    // strength 1, radius 1: (1 - r^2)^2 = 0.25 at r = sqrt(0.5).
    auto s = makeBlob(R"({"centers": [[0, 0, 0]], "radii": [1], "strengths": [1],
                          "threshold": 0.25})");
    std::vector<glint::ShapeHit> hs = crossingsAlong(*s, {{-3, 0, 0}, {1, 0, 0}});
    ASSERT_EQ(hs.size(), 2u);
    float r = float(std::sqrt(0.5L));
    expectAt(hs[0], {-r, 0, 0}, "entry");
    expectAt(hs[1], {r, 0, 0}, "exit");
    EXPECT_NEAR(hs[0].ng.x, -1, 1e-6);
    EXPECT_NEAR(hs[1].ng.x, 1, 1e-6);
    EXPECT_TRUE(s->inside({0, 0, 0}));
    EXPECT_TRUE(s->inside({0.70, 0, 0}));
    EXPECT_FALSE(s->inside({0.72, 0, 0}));
    // Strength 2 at POV-Ray's default threshold 1: (1 - r^2)^2 = 1/2 at r^2 = 1 - sqrt(1/2).
    auto s2 = makeBlob(R"({"centers": [[0, 0, 0]], "radii": [1], "strengths": [2]})");
    glint::ShapeHit h;
    ASSERT_TRUE(s2->intersect(0, {{0, 0, -5}, {0, 0, 1}}, 0, kInf, &h));
    expectAt(h, {0, 0, -float(std::sqrt(1 - std::sqrt(0.5L)))}, "strength 2");
}

TEST(Blob, TwoComponentsMeltTogether) {
    // Spheres at x = -0.5 and 0.5, radius 1, strength 1, threshold 0.5: on the y axis the
    // field is 2 (1 - 0.25 - y^2)^2 = 0.5 where y^2 = 0.75 - 0.5, y = 0.5 -- a neck between
    // the two that neither component alone reaches (alone each gives 0.5 only at r^2 =
    // 1 - sqrt(0.5) = 0.29 < 0.25 + 0.25).
    auto s = makeBlob(R"({"centers": [[-0.5, 0, 0], [0.5, 0, 0]], "radii": [1, 1],
                          "strengths": [1, 1], "threshold": 0.5})");
    std::vector<glint::ShapeHit> hs = crossingsAlong(*s, {{0, -3, 0}, {0, 1, 0}});
    ASSERT_EQ(hs.size(), 2u);
    expectAt(hs[0], {0, -0.5f, 0}, "neck entry");
    expectAt(hs[1], {0, 0.5f, 0}, "neck exit");
    EXPECT_NEAR(hs[0].ng.y, -1, 1e-6);
    // A negative component in the middle cuts the neck: its field -1 (1 - r^2 / 0.36)^2 takes
    // the centre below threshold.
    auto cut = makeBlob(R"({"centers": [[-0.5, 0, 0], [0.5, 0, 0], [0, 0, 0]],
                            "radii": [1, 1, 0.6], "strengths": [1, 1, -1], "threshold": 0.5})");
    EXPECT_FALSE(cut->inside({0, 0, 0}));
    EXPECT_TRUE(s->inside({0, 0, 0}));
    EXPECT_EQ(crossingsAlong(*cut, {{0, -3, 0}, {0, 1, 0}}).size(), 0u);
    EXPECT_EQ(crossingsAlong(*cut, {{-3, 0, 0}, {1, 0, 0}}).size(), 4u);
}

TEST(Blob, CylinderComponentsAreCapsules) {
    // Axis from -x to x, radius 1, strength 1, threshold 0.25: a capsule of radius sqrt(0.5).
    auto s = makeBlob(R"({"cylinder_starts": [[-1, 0, 0]], "cylinder_ends": [[1, 0, 0]],
                          "cylinder_radii": [1], "cylinder_strengths": [1],
                          "threshold": 0.25})");
    float r = float(std::sqrt(0.5L));
    glint::ShapeHit h;
    // Across the body.
    ASSERT_TRUE(s->intersect(0, {{0.9f, -3, 0}, {0, 1, 0}}, 0, kInf, &h));
    expectAt(h, {0.9f, -r, 0}, "body");
    EXPECT_NEAR(h.ng.y, -1, 1e-6);
    // Along the axis, into the round end.
    ASSERT_TRUE(s->intersect(0, {{-4, 0, 0}, {1, 0, 0}}, 0, kInf, &h));
    expectAt(h, {-1 - r, 0, 0}, "cap");
    // Parallel to the axis, off it by 0.3: the cap is met where (x + 1)^2 + 0.09 = 0.5.
    ASSERT_TRUE(s->intersect(0, {{-4, 0.3f, 0}, {1, 0, 0}}, 0, kInf, &h));
    expectAt(h, {float(-1 - std::sqrt(0.5L - Real(0.3f) * Real(0.3f))), 0.3f, 0}, "cap, off axis");
    // Slanted through body and caps: two crossings, the field's own sign between.
    std::vector<glint::ShapeHit> hs =
        crossingsAlong(*s, {{-3, -1, 0.1f}, glint::normalize(Vec3f{3, 1, 0})});
    ASSERT_EQ(hs.size(), 2u);
    EXPECT_TRUE(s->inside(glint::Vec3d(0.5f * (hs[0].p + hs[1].p))));
}

TEST(Blob, TransformedComponentsAreStretched) {
    // A unit sphere component scaled by 2 along y and moved to x = 3 (the transform's columns:
    // images of x, y, z, then the origin): the threshold 0.25 is met at y = 2 sqrt(0.5).
    auto s = makeBlob(R"({"centers": [[0, 0, 0]], "radii": [1], "strengths": [1],
                          "threshold": 0.25,
                          "sphere_transforms": [[1, 0, 0], [0, 2, 0], [0, 0, 1], [3, 0, 0]]})");
    glint::ShapeHit h;
    ASSERT_TRUE(s->intersect(0, {{3, -5, 0}, {0, 1, 0}}, 0, kInf, &h));
    expectAt(h, {3, -2 * float(std::sqrt(0.5L)), 0}, "stretched");
    ASSERT_TRUE(s->intersect(0, {{-5, 0, 0}, {1, 0, 0}}, 0, kInf, &h));
    expectAt(h, {3 - float(std::sqrt(0.5L)), 0, 0}, "unstretched axis");
    glint::Bounds3f b = s->bounds(0);
    EXPECT_LE(b.lower.y, -2.0f);
    EXPECT_GE(b.upper.y, 2.0f);
    EXPECT_LE(b.lower.x, 2.0f);
    EXPECT_LT(b.upper.x, 4.001f);
}

// Every crossing of random rays through a blob of spheres (one negative, overlapping) and a
// cylinder agrees with the implicit shape's interval subdivision of the same field, a root
// finder that shares none of the blob's piecewise quartics: the same number of crossings, at
// the same points within both hits' error bounds.
TEST(Blob, AgreesWithIntervalSubdivisionOfTheSameField) {
    const std::string spheres = R"("centers": [[0.5, 0, 0], [-0.25, 0.43, 0], [-0.25, -0.43, 0],
                                                [0, 0, -0.4]],
                                   "radii": [1, 1, 1, 0.5], "strengths": [1, 1, 1, -0.8],
                                   "threshold": 0.6)";
    auto blob = makeBlob("{" + spheres + "}");
    auto reference = makeShape("implicit", R"({"builtin": "blob", "method": "interval",
        "container_min": [-1.5, -1.5, -1.5], "container_max": [1.5, 1.5, 1.5], )" +
                                               spheres + "}");
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1, 1);
    int rays = 0, hits = 0;
    for (int i = 0; i < 400; ++i) {
        Vec3f o{3 * u(rng), 3 * u(rng), -4};
        Vec3f target{0.9f * u(rng), 0.9f * u(rng), 0.5f * u(rng)};
        glint::Ray ray{o, glint::normalize(target - o)};
        std::vector<glint::ShapeHit> a = crossingsAlong(*blob, ray),
                                     b = crossingsAlong(*reference, ray);
        ++rays;
        ASSERT_EQ(a.size(), b.size()) << "ray " << i;
        for (size_t k = 0; k < a.size(); ++k) {
            ++hits;
            for (int axis = 0; axis < 3; ++axis)
                EXPECT_LE(std::abs(a[k].p[axis] - b[k].p[axis]),
                          a[k].pError[axis] + b[k].pError[axis])
                    << "ray " << i << " crossing " << k;
            EXPECT_NEAR(glint::dot(a[k].ng, b[k].ng), 1, 1e-4) << "ray " << i;
        }
    }
    EXPECT_GT(hits, rays);  // most rays cross twice or more
}

TEST(Blob, FarAwayRaysKeepTheirAccuracy) {
    // From 1e4 away the crossing is still where the field says, to a few ulps of the point:
    // the quartic is formed about each stretch's middle, not about the ray's origin.
    auto s = makeBlob(R"({"centers": [[0, 0, 0]], "radii": [1], "strengths": [1],
                          "threshold": 0.25})");
    glint::ShapeHit h;
    ASSERT_TRUE(s->intersect(0, {{-1e4f, 0, 0}, {1, 0, 0}}, 0, kInf, &h));
    float r = float(std::sqrt(0.5L));
    for (int i = 0; i < 3; ++i)
        EXPECT_LE(std::abs(Real(h.p[i]) - Real(i == 0 ? -r : 0)), Real(h.pError[i]));
    EXPECT_LT(h.pError.x, 2e-3f);  // t is 1e4: its float resolution is 1e-3
}

TEST(Blob, BadParametersAreErrorsAtTheKey) {
    auto error = [](const std::string& json) {
        try {
            makeBlob(json);
        } catch (const glint::Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(error("{}").find("'centers'"), std::string::npos);
    EXPECT_NE(error(R"({"centers": [[0, 0, 0]], "radii": [1, 2], "strengths": [1]})")
                  .find("parameter 'radii' of 'blob': must hold one entry per sphere"),
              std::string::npos);
    EXPECT_NE(error(R"({"centers": [[0, 0, 0]], "radii": [-1], "strengths": [1]})")
                  .find("parameter 'radii' of 'blob': must be positive"),
              std::string::npos);
    EXPECT_NE(error(R"({"centers": [[0, 0, 0]], "radii": [1], "strengths": [1],
                        "threshold": 0})")
                  .find("parameter 'threshold' of 'blob': must be positive"),
              std::string::npos);
    EXPECT_NE(error(R"({"cylinder_starts": [[0, 0, 0]], "cylinder_ends": [[0, 0, 0]],
                        "cylinder_radii": [1], "cylinder_strengths": [1]})")
                  .find("parameter 'cylinder_ends' of 'blob': a cylinder's ends must differ"),
              std::string::npos);
    EXPECT_NE(error(R"({"centers": [[0, 0, 0]], "radii": [1], "strengths": [1],
                        "sphere_transforms": [[1, 0, 0], [0, 0, 0], [0, 0, 1], [0, 0, 0]]})")
                  .find("parameter 'sphere_transforms' of 'blob': must be finite and invertible"),
              std::string::npos);
    EXPECT_NE(error(R"({"centers": [[0, 0, 0]], "radii": [1], "strengths": [1],
                        "sphere_transforms": [[1, 0, 0]]})")
                  .find("must hold 4 vectors per component"),
              std::string::npos);
}

}  // namespace
