// SPDX-License-Identifier: Apache-2.0
// The polynomial helpers of roots.h that higher-degree surfaces (the torus' quartic, implicit
// surfaces) build on: Horner evaluation against its textbook error bound, and the safeguarded
// bracketed root search at simple, near-double and triple roots, with and without a usable
// derivative.
#include <glint/roots.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

// The double resolution of a problem of unit size, as the torus uses it.
constexpr double kTol = 4 * std::numeric_limits<double>::epsilon();

TEST(Horner, EvaluatesLowestCoefficientFirst) {
    const double c[4] = {1, -3, 0, 2};  // 1 - 3x + 2x^3
    EXPECT_EQ(glint::horner(c, 2.0), 11.0);
    EXPECT_EQ(glint::horner(c, -1.0), 2.0);
    EXPECT_EQ(glint::horner(c, 0.0), 1.0);
    const double constant[1] = {5};
    EXPECT_EQ(glint::horner(constant, 1e300), 5.0);
}

TEST(Horner, WithinItsRoundingBound) {
    // Horner's rule for degree n is backward stable: the computed value is within
    // gamma(2n) sum |c_i| |x|^i of the exact one (Higham, Accuracy and Stability, 5.1).
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 1000; ++trial) {
        double c[5];
        for (double& ci : c) ci = u(rng);
        double x = 2 * u(rng);
        long double exact = 0, magnitude = 0, power = 1;
        for (double ci : c) {
            exact += (long double)ci * power;
            magnitude += std::abs((long double)ci) * std::abs(power);
            power *= x;
        }
        double got = glint::horner(c, x);
        EXPECT_LE(std::abs((long double)got - exact), glint::gammaD(8) * magnitude)
            << "trial " << trial;
    }
}

TEST(BracketedRoot, SimpleRootEitherSign) {
    auto f = [](double x) { return x * x - 2; };
    auto df = [](double x) { return 2 * x; };
    double r = glint::bracketedRoot(f, df, 1, 2, true, kTol);
    EXPECT_NEAR(r, std::sqrt(2.0), kTol);
    // The same root with the function's sign turned round: negA says which side is negative.
    auto g = [](double x) { return 2 - x * x; };
    auto dg = [](double x) { return -2 * x; };
    EXPECT_NEAR(glint::bracketedRoot(g, dg, 1, 2, false, kTol), std::sqrt(2.0), kTol);
}

TEST(BracketedRoot, NearDoubleRoot) {
    // Two roots 2e-10 apart, as a ray grazing a surface gives: (x - c)^2 = 1e-20. Within
    // [c, 1] the sign of f is exact (x - c is exact near c, Sterbenz), so the upper one is found
    // to the interval's resolution.
    const double c = 0.3;
    auto f = [&](double x) { return (x - c) * (x - c) - 1e-20; };
    auto df = [&](double x) { return 2 * (x - c); };
    double r = glint::bracketedRoot(f, df, c, 1, true, kTol);
    EXPECT_NEAR(r, c + 1e-10, kTol);
    EXPECT_GT(r, c);
}

TEST(BracketedRoot, TripleRootWhereNewtonCrawls) {
    // f' vanishes at the root: each Newton step removes only a third of the error, so a last
    // step of at most the tolerance leaves at most twice that, (m - 1) tol for multiplicity m.
    const double c = 0.3;
    auto f = [&](double x) { return (x - c) * (x - c) * (x - c); };
    auto df = [&](double x) { return 3 * (x - c) * (x - c); };
    EXPECT_NEAR(glint::bracketedRoot(f, df, 0, 1, true, kTol), c, 2 * kTol);
}

TEST(BracketedRoot, ZeroDerivativeFallsBackToBisection) {
    // A derivative that gives no direction (0 everywhere) leaves only bisection, which must
    // still converge: only the sign of f shrinks the bracket.
    auto f = [](double x) { return x - 0.3; };
    auto none = [](double) { return 0.0; };
    EXPECT_NEAR(glint::bracketedRoot(f, none, 0, 1, true, kTol), 0.3, kTol);
}

TEST(BracketedRoot, QuarticFromExpandedCoefficients) {
    // (x - 0.1)(x - 0.4)(x - 0.7)(x - 0.9) expanded, as the torus solves its quartic: each root
    // of its own monotonic piece, to within the evaluation error over the slope there.
    const double roots[4] = {0.1, 0.4, 0.7, 0.9};
    double c[5] = {1, 0, 0, 0, 0};  // coefficients, lowest first: built up one factor at a time
    for (int k = 0; k < 4; ++k) {
        double next[5] = {};
        for (int i = 0; i < 5; ++i) {
            if (i > 0) next[i] += c[i - 1];
            next[i] -= roots[k] * c[i];
        }
        for (int i = 0; i < 5; ++i) c[i] = next[i];
    }
    const double dc[4] = {c[1], 2 * c[2], 3 * c[3], 4 * c[4]};
    auto f = [&](double x) { return glint::horner(c, x); };
    auto df = [&](double x) { return glint::horner(dc, x); };
    const double brackets[4][2] = {{0, 0.25}, {0.25, 0.55}, {0.55, 0.8}, {0.8, 1}};
    for (int k = 0; k < 4; ++k) {
        double a = brackets[k][0], b = brackets[k][1];
        double r = glint::bracketedRoot(f, df, a, b, f(a) < 0, kTol);
        double slope = std::abs(df(roots[k]));
        double magnitude = 0;
        for (int i = 4; i >= 0; --i) magnitude = magnitude * roots[k] + std::abs(c[i]);
        // The coefficients' own rounding and Horner's, each a few gammaD of the magnitude.
        double bound = kTol + glint::gammaD(16) * magnitude / slope;
        EXPECT_NEAR(r, roots[k], bound) << "root " << k;
    }
}

}  // namespace
