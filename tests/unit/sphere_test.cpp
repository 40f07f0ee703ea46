// SPDX-License-Identifier: Apache-2.0
// The sphere intersector against a long-double closed form: random rays from outside and
// inside, grazing rays, and origins up to 1e5 away.
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using glint::Vec3f;
using Real = long double;

struct Reference {
    bool hit = false;
    Real t = 0;
    Real px = 0, py = 0, pz = 0;
};

// The closest root above tMin of |o + t d - c|^2 = r^2 in long double: the conditioning is good
// enough there that the reference is exact to far below float resolution.
Reference closedForm(const glint::Ray& ray, Vec3f c, float r, float tMin) {
    Real fx = Real(ray.o.x) - c.x, fy = Real(ray.o.y) - c.y, fz = Real(ray.o.z) - c.z;
    Real dx = ray.d.x, dy = ray.d.y, dz = ray.d.z;
    Real a = dx * dx + dy * dy + dz * dz;
    Real b = fx * dx + fy * dy + fz * dz;
    Real cc = fx * fx + fy * fy + fz * fz - Real(r) * r;
    Real disc = b * b - a * cc;
    Reference ref;
    if (disc < 0) return ref;
    Real s = std::sqrt(disc);
    Real q = -(b + (b < 0 ? -s : s));
    Real t0 = q != 0 ? cc / q : 0, t1 = q / a;
    if (t0 > t1) std::swap(t0, t1);
    for (Real t : {t0, t1})
        if (t > tMin) {
            ref.hit = true;
            ref.t = t;
            ref.px = Real(ray.o.x) + t * dx;
            ref.py = Real(ray.o.y) + t * dy;
            ref.pz = Real(ray.o.z) + t * dz;
            return ref;
        }
    return ref;
}

std::shared_ptr<glint::Shape> makeSphere(Vec3f c, float r) {
    char buf[200];
    std::snprintf(buf, sizeof buf, R"({"center": [%.9g, %.9g, %.9g], "radius": %.9g})", c.x, c.y,
                  c.z, r);
    return std::dynamic_pointer_cast<glint::Shape>(
        glint::test::createObject(glint::Kind::Shape, "sphere", buf));
}

using glint::test::randomUnit;

// Relative error bound on t: the intersector solves in double and rounds t to float once, so
// its t is within a few float ulps of the exact root (4 ulps = 2^-22 leaves room for the
// rounding of the ray itself into object space).
constexpr Real kRelativeTBound = 0x1p-22L;

struct Counts {
    int rays = 0, hits = 0;
};

void checkRay(const glint::Shape& s, Vec3f c, float r, const glint::Ray& ray, Counts* counts) {
    const float tMin = 0;
    Reference ref = closedForm(ray, c, r, tMin);
    glint::ShapeHit hit;
    bool got = s.intersect(0, ray, tMin, std::numeric_limits<float>::infinity(), &hit);
    ++counts->rays;
    ASSERT_EQ(got, ref.hit) << "origin " << ray.o.x << "," << ray.o.y << "," << ray.o.z;
    if (!got) return;
    ++counts->hits;
    EXPECT_LE(std::abs(Real(hit.t) - ref.t), kRelativeTBound * ref.t)
        << "t " << hit.t << " vs " << double(ref.t);
    // The hit point lies on the exact sphere within its own stated error bound.
    Real dx = Real(hit.p.x) - c.x, dy = Real(hit.p.y) - c.y, dz = Real(hit.p.z) - c.z;
    Real dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    Real errNorm = std::sqrt(Real(hit.pError.x) * hit.pError.x + Real(hit.pError.y) * hit.pError.y +
                             Real(hit.pError.z) * hit.pError.z);
    EXPECT_LE(std::abs(dist - r), errNorm);
    // And it is the point the ray reaches, within the bound plus the float resolution of t.
    EXPECT_LE(std::abs(Real(hit.p.x) - ref.px),
              hit.pError.x + 2 * kRelativeTBound * ref.t * std::abs(ray.d.x) + 1e-30L);
    // Unit normal = (p - c) / r, exact to float precision.
    Real nx = (ref.px - c.x) / r, ny = (ref.py - c.y) / r, nz = (ref.pz - c.z) / r;
    Real dn = std::abs(hit.ng.x - nx) + std::abs(hit.ng.y - ny) + std::abs(hit.ng.z - nz);
    EXPECT_LE(dn, 1e-5L);
    EXPECT_EQ(hit.ng, hit.ns);
}

TEST(Sphere, RandomRaysFromOutsideAndInsideMatchClosedForm) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1, 1);
    Counts counts;
    for (int trial = 0; trial < 20; ++trial) {
        Vec3f c{u(rng) * 10, u(rng) * 10, u(rng) * 10};
        float r = std::pow(10.f, u(rng) * 2);  // radii 0.01 .. 100
        auto s = makeSphere(c, r);
        for (int i = 0; i < 1000; ++i) {
            // Origins at distances from inside the sphere up to 1e5.
            float dist = r * std::pow(10.f, u(rng) * 0.5f - 0.5f) +
                         (i % 3 == 0 ? std::pow(10.f, std::abs(u(rng)) * 5) : 0);
            Vec3f o = c + randomUnit(rng) * dist;
            // Aim near the sphere so that most rays hit.
            Vec3f target = c + randomUnit(rng) * (r * std::abs(u(rng)) * 1.2f);
            glint::Ray ray{o, glint::normalize(target - o)};
            checkRay(*s, c, r, ray, &counts);
            if (::testing::Test::HasFatalFailure()) return;
        }
    }
    EXPECT_GT(counts.hits, counts.rays / 2);
}

TEST(Sphere, GrazingRaysNeverMissInsideTheSilhouette) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0, 1);
    const Vec3f c{0.25f, -0.5f, 1.0f};
    const float r = 2.0f;
    auto s = makeSphere(c, r);
    Counts counts;
    for (int i = 0; i < 20000; ++i) {
        // A ray from far away whose closest approach to the centre is r (1 - delta), delta down to
        // 1e-7: just inside the silhouette.
        Vec3f dir = randomUnit(rng);
        Vec3f side, up;
        glint::coordinateSystem(dir, &side, &up);
        float delta = std::pow(10.f, -7 + 6 * u(rng));
        float distance = std::pow(10.f, 1 + 4 * u(rng));  // 10 .. 1e5 away
        Vec3f o = c + side * (r * (1 - delta)) - dir * distance;
        glint::Ray ray{o, dir};
        checkRay(*s, c, r, ray, &counts);
        if (::testing::Test::HasFatalFailure()) return;
    }
    // Hit or miss is decided against the reference for every ray (checkRay). Most of these rays
    // hit; the rest start so far away that rounding their float origin moved them outside.
    EXPECT_GT(counts.hits, counts.rays * 8 / 10);
}

TEST(Sphere, RayFromInsideHitsTheFarSide) {
    auto s = makeSphere({0, 0, 0}, 1);
    glint::ShapeHit hit;
    ASSERT_TRUE(s->intersect(0, {{0.5f, 0, 0}, {1, 0, 0}}, 0, 1e30f, &hit));
    EXPECT_FLOAT_EQ(hit.t, 0.5f);
    EXPECT_FLOAT_EQ(hit.ng.x, 1.f);
    ASSERT_TRUE(s->intersect(0, {{0.5f, 0, 0}, {-1, 0, 0}}, 0, 1e30f, &hit));
    EXPECT_FLOAT_EQ(hit.t, 1.5f);
    EXPECT_FLOAT_EQ(hit.ng.x, -1.f);
}

TEST(Sphere, RespectsTheRayInterval) {
    auto s = makeSphere({0, 0, -5}, 1);
    glint::ShapeHit hit;
    EXPECT_FALSE(s->intersect(0, {{0, 0, 0}, {0, 0, -1}}, 0, 3.9f, &hit));
    ASSERT_TRUE(s->intersect(0, {{0, 0, 0}, {0, 0, -1}}, 4.5f, 1e30f, &hit));
    EXPECT_FLOAT_EQ(hit.t, 6.f);
    EXPECT_FALSE(s->occluded(0, {{0, 0, 0}, {0, 0, 1}}, 0, 1e30f));
}

TEST(Sphere, RejectsNonPositiveRadius) {
    try {
        glint::test::createObject(glint::Kind::Shape, "sphere", R"({"radius": -1})");
        FAIL() << "expected an error";
    } catch (const glint::Error& e) {
        EXPECT_NE(std::string(e.what()).find("radius"), std::string::npos);
        EXPECT_EQ(e.loc().line, 1);
    }
}

}  // namespace
