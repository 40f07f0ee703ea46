// SPDX-License-Identifier: Apache-2.0
// The Embree layer's hit-error numerics (accel/hit_error.h) checked against exact values,
// without building an Embree scene: each bound must cover the error it claims to cover.
#include "accel/hit_error.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

namespace {

using glint::Vec3d;
using glint::Vec3f;
namespace accel = glint::accel;

Vec3f randomUnit(std::mt19937& rng) {
    std::normal_distribution<float> n;
    for (;;) {
        Vec3f v{n(rng), n(rng), n(rng)};
        float len = glint::length(v);
        if (len > 1e-3f) return v / len;
    }
}

// ---- Curvature sag ----------------------------------------------------------------------------

// On a sphere of radius R, a point at chord distance c from a tangent point lies exactly
// c^2 / (2R) off the tangent plane; within the error box (diagonal |e|) the chord is at most |e|
// and the height at most 2R.
double trueSphereSag(double radius, double diagonal) {
    return std::min(diagonal * diagonal / (2 * radius), 2 * radius);
}

TEST(CurvatureSag, CoversASpheresTrueSagAcrossTheErrorBox) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> exponent(-8, 2);
    int checked = 0;
    for (float radius : {1e-4f, 0.05f, 1.f, 3e3f}) {
        for (int i = 0; i < 2000; ++i) {
            Vec3f e{std::pow(10.f, exponent(rng)), std::pow(10.f, exponent(rng)),
                    std::pow(10.f, exponent(rng))};
            Vec3f grown = accel::addCurvatureSag(e, radius);
            double sag = trueSphereSag(radius, glint::length(Vec3d(e)));
            for (int k = 0; k < 3; ++k) {
                ASSERT_GE(double(grown[k]) - double(e[k]), sag)
                    << "radius " << radius << ", error box " << e.x << " " << e.y << " " << e.z;
                ASSERT_GE(grown[k], e[k]);
            }
            ++checked;
        }
    }
    EXPECT_EQ(checked, 8000);
}

TEST(CurvatureSag, ASmallSphereFarAwayGetsMoreThanItsErrorBox) {
    // The case ShapeHit::curvatureRadius describes: a 0.05-radius sphere at 1e4, where the
    // hit's error box is a few ulps of 1e4 (1e-3) and the surface curves back within it.
    Vec3f e{2e-3f, 2e-3f, 2e-3f};
    Vec3f grown = accel::addCurvatureSag(e, 0.05f);
    EXPECT_GE(double(grown.x) - double(e.x), trueSphereSag(0.05, glint::length(Vec3d(e))));
    EXPECT_GT(grown.x, 1.0001f * e.x);
}

TEST(CurvatureSag, FlatSurfacesKeepTheirBoxExactly) {
    Vec3f e{1e-3f, 2e-5f, 0.f};
    EXPECT_EQ(accel::addCurvatureSag(e, std::numeric_limits<float>::infinity()), e);
}

// ---- Embree's plane tilt ----------------------------------------------------------------------

// Embree's geometric normal: e1 = v0 - v1, e2 = v2 - v0, Ng = e2 x e1 in float arithmetic,
// either with rounded products or fused (Embree's SIMD kernels use fused multiply-subtract).
Vec3f embreeNormal(const Vec3f& v0, const Vec3f& v1, const Vec3f& v2, bool fused) {
    Vec3f e1 = v0 - v1, e2 = v2 - v0;
    auto diff = [fused](float a, float b, float c, float d) {
        return fused ? std::fma(a, b, -(c * d)) : a * b - c * d;
    };
    return {diff(e2.y, e1.z, e2.z, e1.y), diff(e2.z, e1.x, e2.x, e1.z),
            diff(e2.x, e1.y, e2.y, e1.x)};
}

// How far the triangle's corners lie off the plane through v0 with Embree's float normal: the
// distance by which the plane Embree tests misses the true triangle.
double actualTilt(const Vec3f& v0, const Vec3f& v1, const Vec3f& v2, bool fused) {
    Vec3d n = glint::normalize(Vec3d(embreeNormal(v0, v1, v2, fused)));
    return std::max(std::abs(glint::dot(Vec3d(v1) - Vec3d(v0), n)),
                    std::abs(glint::dot(Vec3d(v2) - Vec3d(v0), n)));
}

// A long thin triangle (aspect `aspect`:1) at `centre`, oriented at random, with the corners
// rounded to float as a mesh would store them.
std::array<Vec3f, 3> sliver(std::mt19937& rng, const Vec3f& centre, float length, float aspect) {
    Vec3f along = randomUnit(rng);
    Vec3f across = glint::normalize(glint::cross(along, randomUnit(rng)));
    Vec3f a = centre - along * (0.5f * length), b = centre + along * (0.5f * length);
    Vec3f c = a + across * (length / aspect);
    return {a, b, c};
}

TEST(EmbreePlaneError, CoversTheTiltOfASliversFloatNormal) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1, 1);
    double largestTilt = 0;
    for (int i = 0; i < 20000; ++i) {
        float scale = std::pow(10.f, 2 * u(rng));
        Vec3f centre = Vec3f{u(rng), u(rng), u(rng)} * (10 * scale);
        auto v = sliver(rng, centre, scale, i % 2 ? 1900.f : 50.f);
        // As the scene build stores them, and in the order a mesh gave them.
        std::array<uint32_t, 3> tri{0, 1, 2};
        if (i % 4 < 2) accel::putWidestAngleFirst(v.data(), tri.data(), 1);
        const Vec3f &p0 = v[tri[0]], &p1 = v[tri[1]], &p2 = v[tri[2]];
        Vec3f grown = accel::addEmbreePlaneError({0, 0, 0}, p0, p1, p2);
        for (bool fused : {false, true}) {
            double tilt = actualTilt(p0, p1, p2, fused);
            largestTilt = std::max(largestTilt, tilt / scale);
            for (int k = 0; k < 3; ++k)
                ASSERT_GE(double(grown[k]), tilt)
                    << "triangle " << i << " at " << centre.x << " " << centre.y << " " << centre.z
                    << ", fused " << fused;
        }
    }
    // The check is not vacuous: float normals of these slivers do tilt.
    EXPECT_GT(largestTilt, 0);
}

TEST(EmbreePlaneError, DegenerateTrianglesKeepTheirBound) {
    Vec3f e{1e-6f, 1e-6f, 1e-6f};
    Vec3f p{1, 2, 3};
    EXPECT_EQ(accel::addEmbreePlaneError(e, p, p, p), e);
}

// ---- Widest angle first -----------------------------------------------------------------------

double cosineAt(const Vec3f* positions, const uint32_t* tri, int k) {
    Vec3d a(positions[tri[k]]), b(positions[tri[(k + 1) % 3]]), c(positions[tri[(k + 2) % 3]]);
    return glint::dot(b - a, c - a) / (glint::length(b - a) * glint::length(c - a));
}

TEST(PutWidestAngleFirst, RotatesTheCornersKeepingTheWinding) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1, 1);
    constexpr int kTriangles = 500;
    std::vector<Vec3f> positions;
    std::vector<uint32_t> indices;
    for (int t = 0; t < kTriangles; ++t) {
        for (int k = 0; k < 3; ++k) positions.push_back({u(rng), u(rng), u(rng)});
        // Shuffled vertex order, so that the widest angle is at every corner in turn.
        uint32_t b = uint32_t(3 * t);
        indices.insert(indices.end(), {b + t % 3, b + (t + 1) % 3, b + (t + 2) % 3});
    }
    std::vector<uint32_t> before = indices;
    accel::putWidestAngleFirst(positions.data(), indices.data(), kTriangles);
    int rotated = 0;
    for (int t = 0; t < kTriangles; ++t) {
        const uint32_t *was = &before[3 * t], *now = &indices[3 * t];
        int shift = -1;
        for (int s = 0; s < 3; ++s)
            if (now[0] == was[s] && now[1] == was[(s + 1) % 3] && now[2] == was[(s + 2) % 3])
                shift = s;
        ASSERT_GE(shift, 0) << "triangle " << t << " is not a rotation of itself: winding lost";
        rotated += shift != 0;
        for (int k = 1; k < 3; ++k)
            EXPECT_LE(cosineAt(positions.data(), now, 0), cosineAt(positions.data(), now, k))
                << "triangle " << t;
    }
    EXPECT_GT(rotated, kTriangles / 2);
}

TEST(PutWidestAngleFirst, LeavesDegenerateTrianglesAlone) {
    Vec3f positions[] = {{1, 1, 1}, {1, 1, 1}, {0, 0, 0}};
    uint32_t tri[] = {2, 0, 1};
    accel::putWidestAngleFirst(positions, tri, 1);
    EXPECT_EQ(tri[0], 2u);
    EXPECT_EQ(tri[1], 0u);
    EXPECT_EQ(tri[2], 1u);
}

// ---- Barycentric hit points -------------------------------------------------------------------

TEST(BarycentricPoint, BoundCoversTheExactPoint) {
    std::mt19937 rng(13);
    std::uniform_real_distribution<float> u(0, 1), s(-1, 1);
    int checked = 0;
    for (float offset : {0.f, 1.f, 1e4f, 3e6f}) {
        for (int i = 0; i < 5000; ++i) {
            Vec3f base = Vec3f{s(rng), s(rng), s(rng)} * offset;
            Vec3f p0 = base + Vec3f{s(rng), s(rng), s(rng)},
                  p1 = base + Vec3f{s(rng), s(rng), s(rng)},
                  p2 = base + Vec3f{s(rng), s(rng), s(rng)};
            float b1 = u(rng), b2 = u(rng) * (1 - b1), b0 = 1 - b1 - b2;
            accel::PointWithError pe = accel::barycentricPoint(p0, p1, p2, b0, b1, b2);
            for (int k = 0; k < 3; ++k) {
                // Each product of two floats is exact in long double, and so nearly the sum.
                long double exact =
                    (long double)b0 * p0[k] + (long double)b1 * p1[k] + (long double)b2 * p2[k];
                ASSERT_LE(std::abs((long double)pe.p[k] - exact), (long double)pe.pError[k])
                    << "offset " << offset << ", sample " << i << ", axis " << k;
            }
            ++checked;
        }
    }
    EXPECT_EQ(checked, 20000);
}

// ---- Settling an origin on a solid ------------------------------------------------------------

// The unit cube [-1, 1]^3, classified exactly (points on the boundary are outside).
bool insideCube(const Vec3d& p) {
    return std::abs(p.x) < 1 && std::abs(p.y) < 1 && std::abs(p.z) < 1;
}

TEST(SettleOnSide, KeepsAnOriginAlreadyOnTheRequestedSide) {
    Vec3f origin{0.5f, 1.001f, 0.5f}, ng{0, 1, 0}, d{0, 1, 0};  // leaving the top face
    Vec3f settled = accel::settleOnSide(origin, d, ng, {1e-6f, 1e-6f, 1e-6f}, 1e30f, insideCube);
    EXPECT_EQ(settled, origin);
}

TEST(SettleOnSide, AtAnEdgeMovesAlongTheRayOntoTheRequestedSide) {
    // A hit on the top face right at the edge x = 1: offset along -ng (into the cube) the
    // origin lies beyond the side face x = 1, outside. The ray goes in, so it must end up inside.
    Vec3f pError{1e-6f, 1e-6f, 1e-6f}, ng{0, 1, 0};
    Vec3f origin{1.0000005f, 1 - 2e-6f, 0.3f};
    Vec3f d = glint::normalize(Vec3f{-1, -1, 0});
    ASSERT_FALSE(insideCube(Vec3d(origin)));
    Vec3f settled = accel::settleOnSide(origin, d, ng, pError, 1e30f, insideCube);
    EXPECT_TRUE(insideCube(Vec3d(settled)));
    // On the ray, a few error boxes ahead of the origin.
    Vec3d moved = Vec3d(settled) - Vec3d(origin);
    EXPECT_GT(glint::dot(moved, Vec3d(d)), 0);
    EXPECT_LT(glint::length(glint::cross(moved, Vec3d(d))), 1e-6);
    EXPECT_LT(glint::length(moved), 300 * glint::length(Vec3d(pError)));
}

TEST(SettleOnSide, ReturnsAPointOnTheRequestedSideOrTheOriginalOrigin) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> u(-1, 1);
    int moved = 0, kept = 0;
    for (int i = 0; i < 20000; ++i) {
        // Origins scattered around an edge of the cube, rays in every direction.
        Vec3f origin{1 + 1e-5f * u(rng), 1 + 1e-5f * u(rng), u(rng)};
        Vec3f ng = i % 2 ? Vec3f{0, 1, 0} : Vec3f{1, 0, 0};
        Vec3f d = randomUnit(rng);
        Vec3f pError = Vec3f{1, 1, 1} * (1e-7f * (1 + 10 * (u(rng) + 1)));
        float reach = i % 3 ? 1e30f : 1e-5f;
        Vec3f settled = accel::settleOnSide(origin, d, ng, pError, reach, insideCube);
        bool wantInside = glint::dot(d, ng) < 0;
        if (settled == origin) {
            ++kept;
            continue;
        }
        ++moved;
        ASSERT_EQ(insideCube(Vec3d(settled)), wantInside) << "sample " << i;
        EXPECT_LT(glint::length(Vec3d(settled) - Vec3d(origin)), double(reach)) << "sample " << i;
    }
    EXPECT_GT(moved, 100);
    EXPECT_GT(kept, 100);
}

TEST(SettleOnSide, GivesUpOnASideItCannotReach) {
    Vec3f origin{2, 2, 2}, ng{0, 1, 0}, d{0, -1, 0};  // wants inside, the cube is far
    Vec3f settled = accel::settleOnSide(origin, d, ng, {1e-6f, 1e-6f, 1e-6f}, 1e30f, insideCube);
    EXPECT_EQ(settled, origin);
}

}  // namespace
