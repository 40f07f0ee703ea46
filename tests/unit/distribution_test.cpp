// SPDX-License-Identifier: Apache-2.0
// The piecewise-constant distributions of plugins/lights/common/distribution_2d.h: exact
// inverse-CDF values worked out by hand on a 4x3 function, a chi-square test of where samples
// land, the density at every sampled point against the one returned, and degenerate functions.
#include "common/distribution_2d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

using glint::Vec2f;
using glint::lights::Distribution1D;
using glint::lights::Distribution2D;

// Four columns, three rows; row 1 is empty and so is cell (1, 2). Sum 18, mean 1.5.
const std::vector<float> kF = {1, 2, 3, 4,  //
                               0, 0, 0, 0,  //
                               5, 0, 1, 2};

TEST(Distribution2D, InvertsItsCdfsExactly) {
    Distribution2D d(kF, 4, 3);
    EXPECT_DOUBLE_EQ(d.integral(), 1.5);
    // Marginal: row means 2.5, 0, 2 over a total of 4.5 -> CDF 0, 5/9, 5/9, 1. u.y = 0.25 falls
    // in row 0 at 0.25 / (5/9) = 0.45 of it: y = 0.45 / 3. Row 0's CDF is 0, .1, .3, .6, 1, so
    // u.x = 0.45 is in column 2, half-way: x = 2.5 / 4. Density f / mean = 3 / 1.5.
    float pdf = 0;
    int column = -1, row = -1;
    Vec2f p = d.sample({0.45f, 0.25f}, &pdf, &column, &row);
    EXPECT_EQ(column, 2);
    EXPECT_EQ(row, 0);
    EXPECT_NEAR(p.x, 0.625f, 1e-6f);
    EXPECT_NEAR(p.y, 0.15f, 1e-6f);
    EXPECT_FLOAT_EQ(pdf, 2.f);
    // u.y = 0.8: row 2 at (0.8 - 5/9) / (4/9) = 0.55; its CDF 0, .625, .625, .75, 1 puts
    // u.x = 0.7 in column 2 (column 1 is empty) at 0.6 of it. Density 1 / 1.5.
    p = d.sample({0.7f, 0.8f}, &pdf, &column, &row);
    EXPECT_EQ(column, 2);
    EXPECT_EQ(row, 2);
    EXPECT_NEAR(p.x, 2.6f / 4, 1e-6f);
    EXPECT_NEAR(p.y, 2.55f / 3, 1e-6f);
    EXPECT_FLOAT_EQ(pdf, 1 / 1.5f);
    // The densities of every cell: f / mean, zero where f is.
    for (int v = 0; v < 3; ++v)
        for (int u = 0; u < 4; ++u) {
            float expected = kF[size_t(v) * 4 + size_t(u)] / 1.5f;
            EXPECT_FLOAT_EQ(d.pdfOfCell(u, v), expected) << u << ", " << v;
            EXPECT_FLOAT_EQ(d.pdf({(u + 0.5f) / 4, (v + 0.5f) / 3}), expected) << u << ", " << v;
        }
    // The ends of [0, 1): the first non-empty cell's lower corner, and inside the last one.
    p = d.sample({0, 0}, &pdf, &column, &row);
    EXPECT_EQ(column, 0);
    EXPECT_EQ(row, 0);
    EXPECT_EQ(p.x, 0.f);
    EXPECT_EQ(p.y, 0.f);
    float almostOne = std::nextafter(1.f, 0.f);
    p = d.sample({almostOne, almostOne}, &pdf, &column, &row);
    EXPECT_EQ(column, 3);
    EXPECT_EQ(row, 2);
    EXPECT_LT(p.x, 1.f);
    EXPECT_LT(p.y, 1.f);
}

TEST(Distribution2D, SamplesInProportionToTheFunction) {
    // A histogram of 180000 samples over the 12 cells against N f / 18: chi-square with 8
    // degrees of freedom (9 non-empty cells) stays under 27 with probability 0.9993; empty
    // cells get no sample at all. A wrong marginal (rows by their largest value, say) or a
    // conditional shifted by one cell gives a statistic in the thousands.
    Distribution2D d(kF, 4, 3);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> uni(0.f, 1.f);
    constexpr int n = 180000;
    std::vector<int> count(12, 0);
    for (int i = 0; i < n; ++i) {
        Vec2f p = d.sample({uni(rng), uni(rng)});
        int u = std::min(int(p.x * 4), 3), v = std::min(int(p.y * 3), 2);
        ++count[size_t(v) * 4 + size_t(u)];
    }
    double chi2 = 0;
    for (size_t c = 0; c < 12; ++c) {
        double expected = n * kF[c] / 18.0;
        if (expected == 0) {
            EXPECT_EQ(count[c], 0) << "cell " << c;
            continue;
        }
        chi2 += (count[c] - expected) * (count[c] - expected) / expected;
    }
    EXPECT_LT(chi2, 27.0);
}

TEST(Distribution2D, DensityAtEverySampledPointIsTheOneReturned) {
    // A 37x19 function of random values, a fifth of them zero: every sample lies in the cell
    // it reports, in [0, 1)^2, never in an empty cell, and pdf() there is the density returned.
    // Inside a cell the sample is uniform: the mean offset within its cell is 1/2.
    constexpr int nu = 37, nv = 19;
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> uni(0.f, 1.f);
    std::vector<float> f(nu * nv);
    for (float& v : f) v = uni(rng) < 0.2f ? 0.f : uni(rng) * 100;
    Distribution2D d(f, nu, nv);
    double offsetSum = 0;
    constexpr int n = 100000;
    for (int i = 0; i < n; ++i) {
        float pdf = 0;
        int column = -1, row = -1;
        Vec2f p = d.sample({uni(rng), uni(rng)}, &pdf, &column, &row);
        ASSERT_GE(p.x, 0.f);
        ASSERT_LT(p.x, 1.f);
        ASSERT_GE(p.y, 0.f);
        ASSERT_LT(p.y, 1.f);
        ASSERT_EQ(std::min(int(p.x * nu), nu - 1), column);
        ASSERT_EQ(std::min(int(p.y * nv), nv - 1), row);
        ASSERT_GT(f[size_t(row) * nu + size_t(column)], 0.f);
        ASSERT_EQ(d.pdf(p), pdf);
        ASSERT_GT(pdf, 0.f);
        offsetSum += p.x * nu - column;
    }
    EXPECT_NEAR(offsetSum / n, 0.5, 0.005);
    // The densities integrate to 1 over the unit square.
    double integral = 0;
    for (int v = 0; v < nv; ++v)
        for (int u = 0; u < nu; ++u) integral += d.pdfOfCell(u, v) / double(nu * nv);
    EXPECT_NEAR(integral, 1.0, 1e-5);
}

TEST(Distribution2D, ZeroFunctionSamplesUniformlyWithoutNaN) {
    std::vector<float> zero(6, 0.f);
    Distribution2D d(zero, 3, 2);
    EXPECT_EQ(d.integral(), 0.0);
    for (float u : {0.f, 0.3f, 0.999f}) {
        float pdf = -1;
        Vec2f p = d.sample({u, u}, &pdf);
        EXPECT_EQ(pdf, 1.f);
        EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
        EXPECT_NEAR(p.x, u, 1e-6f);
        EXPECT_NEAR(p.y, u, 1e-6f);
    }
    // NaN and negative values count as zero.
    std::vector<float> bad = {std::nanf(""), -1.f, 2.f, 0.f};
    Distribution1D d1(bad);
    EXPECT_DOUBLE_EQ(d1.integral(), 0.5);
    float pdf = 0;
    int cell = -1;
    float x = d1.sample(0.5f, &pdf, &cell);
    EXPECT_EQ(cell, 2);
    EXPECT_FLOAT_EQ(pdf, 4.f);
    EXPECT_NEAR(x, 0.625f, 1e-6f);
    EXPECT_EQ(d1.pdf(0.1f), 0.f);
}

}  // namespace
