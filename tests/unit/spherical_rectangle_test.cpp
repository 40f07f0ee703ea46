// SPDX-License-Identifier: Apache-2.0
// The spherical rectangle sampling of plugins/shapes/common/spherical_rectangle.h: its solid
// angle against an independent formula (two spherical triangles by Van Oosterom and Strackee),
// its density integrated over the rectangle, a chi-square test of where its samples land, and
// the criterion under which it hands over to area sampling.
#include "common/spherical_rectangle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

using glint::Vec3d;
using glint::shapes::SphericalRectangle;

struct Rect {
    const char* what;
    Vec3d ref, corner, ex, ey;
};

// Seen from above its middle, from far off to its side, a rotated one from behind its normal,
// and one so close and large that it fills most of the hemisphere.
const Rect kRects[] = {
    {"above", {0, 0, 0}, {-0.5, -0.3, 1}, {1, 0, 0}, {0, 0.6, 0}},
    {"oblique", {0, 0, 0}, {2, 1, 0.3}, {1.5, 0, 0}, {0, 2, 0}},
    {"rotated, behind",
     {0.1, 0.2, -0.4},
     {0.3, -0.2, 0.5},
     Vec3d{1, 2, 2} * (0.8 / 3),
     Vec3d{2, 1, -2} * (1.2 / 3)},
    {"close and large", {0, 0, 0}, {-7, -13, 0.05}, {20, 0, 0}, {0, 20, 0}},
};

// The solid angle of the triangle (a, b, c) seen from the origin, stable at every size.
double triangleSolidAngle(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
    double la = glint::length(a), lb = glint::length(b), lc = glint::length(c);
    double num = std::abs(glint::dot(a, glint::cross(b, c)));
    double den =
        la * lb * lc + glint::dot(a, b) * lc + glint::dot(a, c) * lb + glint::dot(b, c) * la;
    return 2 * std::atan2(num, den);
}

// The solid angle of the part [a0, a1] x [b0, b1] of the rectangle's parameters.
double cellSolidAngle(const Rect& r, double a0, double a1, double b0, double b1) {
    auto at = [&](double a, double b) { return r.corner + r.ex * a + r.ey * b - r.ref; };
    Vec3d p00 = at(a0, b0), p10 = at(a1, b0), p11 = at(a1, b1), p01 = at(a0, b1);
    return triangleSolidAngle(p00, p10, p11) + triangleSolidAngle(p00, p11, p01);
}

TEST(SphericalRectangle, SolidAngleMatchesTwoSphericalTriangles) {
    // Both in double; they differ by the rounding of a few angle sums (1e-15 of 2 pi). A
    // rectangle measured with one angle too many or the wrong sign of z0 is off by order 1.
    for (const Rect& r : kRects) {
        auto s = SphericalRectangle::seenFrom(r.ref, r.corner, r.ex, r.ey);
        ASSERT_TRUE(s) << r.what;
        EXPECT_NEAR(s->solidAngle(), cellSolidAngle(r, 0, 1, 0, 1), 1e-12) << r.what;
        EXPECT_TRUE(s->exact()) << r.what;
    }
}

TEST(SphericalRectangle, DensityIntegratesToOneOverTheRectangle) {
    // The density 1 / solid angle per unit solid angle is |cos| / d^2 / solid angle per unit
    // area: its midpoint sum over a 400 x 400 grid of the rectangle errs by O((h / d)^2), under
    // 1e-6 for these three (measured: 800 x 800 quarters it). A solid angle off by 1e-3 sr
    // misses by 2e-3 to 4e-2. The close
    // and large rectangle is left to the solid angle test, its integrand too sharp for a grid.
    constexpr int n = 400;
    for (const Rect& r : kRects) {
        if (std::string(r.what) == "close and large") continue;
        auto s = SphericalRectangle::seenFrom(r.ref, r.corner, r.ex, r.ey);
        ASSERT_TRUE(s);
        Vec3d normal = glint::normalize(glint::cross(r.ex, r.ey));
        double cellArea = glint::length(r.ex) * glint::length(r.ey) / (n * n);
        double sum = 0;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                Vec3d d = r.corner + r.ex * ((i + 0.5) / n) + r.ey * ((j + 0.5) / n) - r.ref;
                double d2 = glint::dot(d, d);
                sum += std::abs(glint::dot(normal, d)) / (d2 * std::sqrt(d2)) * cellArea /
                       s->solidAngle();
            }
        EXPECT_NEAR(sum, 1, 1e-5) << r.what;
    }
}

TEST(SphericalRectangle, SamplesAreUniformInSolidAngle) {
    // 8 x 8 cells of the rectangle's parameters, each expected to receive its share of the solid
    // angle (by the triangle formula, not the sampler's own): chi-square with 63 degrees of
    // freedom stays under 114 with probability 0.9999 (these give 62 to 87). Sampling uniformly
    // by area instead gives 2000 to 5e7, and the second coordinate squeezed by 1% towards
    // the rectangle's near side 150 to 370.
    constexpr int cells = 8, n = 200000;
    for (const Rect& r : kRects) {
        auto s = SphericalRectangle::seenFrom(r.ref, r.corner, r.ex, r.ey);
        ASSERT_TRUE(s);
        std::mt19937 rng(5);
        std::uniform_real_distribution<float> uni(0.f, 1.f);
        std::vector<int> count(cells * cells, 0);
        double exl2 = glint::dot(r.ex, r.ex), eyl2 = glint::dot(r.ey, r.ey);
        for (int k = 0; k < n; ++k) {
            Vec3d p = s->sample({uni(rng), uni(rng)});
            Vec3d q = p - r.corner;
            double a = glint::dot(q, r.ex) / exl2, b = glint::dot(q, r.ey) / eyl2;
            // On the rectangle, up to the rounding of the point.
            ASSERT_GE(a, -1e-12) << r.what;
            ASSERT_LE(a, 1 + 1e-12) << r.what;
            ASSERT_GE(b, -1e-12) << r.what;
            ASSERT_LE(b, 1 + 1e-12) << r.what;
            ASSERT_NEAR(glint::dot(q, glint::cross(r.ex, r.ey)), 0, 1e-12) << r.what;
            int i = std::clamp(int(a * cells), 0, cells - 1),
                j = std::clamp(int(b * cells), 0, cells - 1);
            ++count[size_t(j) * cells + size_t(i)];
        }
        double chi2 = 0;
        for (int j = 0; j < cells; ++j)
            for (int i = 0; i < cells; ++i) {
                double expected = n *
                                  cellSolidAngle(r, double(i) / cells, double(i + 1) / cells,
                                                 double(j) / cells, double(j + 1) / cells) /
                                  s->solidAngle();
                double c = count[size_t(j) * cells + size_t(i)];
                chi2 += (c - expected) * (c - expected) / expected;
            }
        EXPECT_LT(chi2, 114) << r.what;
    }
}

TEST(SphericalRectangle, HandsOverToAreaSamplingWhereItsAnglesAreTooCoarse) {
    // A unit square 2000 away subtends 2.5e-7 sr, just above the 1.9e-7 where the angles'
    // rounding (gammaD(8) 4 pi) exceeds 2^-24 of the solid angle; 3000 away, 1.1e-7, below it.
    // In the plane of the rectangle there is nothing to sample.
    auto near = SphericalRectangle::seenFrom({0.5, 0.5, 2000}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    auto far = SphericalRectangle::seenFrom({0.5, 0.5, 3000}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    ASSERT_TRUE(near);
    ASSERT_TRUE(far);
    EXPECT_TRUE(near->exact());
    EXPECT_FALSE(far->exact());
    EXPECT_NEAR(near->solidAngle(), 1 / (2000.0 * 2000.0), 1e-3 / (2000.0 * 2000.0));
    EXPECT_FALSE(SphericalRectangle::seenFrom({3, 0.5, 0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
}

}  // namespace
