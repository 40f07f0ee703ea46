// SPDX-License-Identifier: Apache-2.0
// The light BVH of plugins/integrators/common/light_bvh.h over random light bounds: its pmfs
// sum to one, less the chance that it chooses nothing, the pmf it reports is the frequency with
// which it picks each entry (chi-square), a one-sided light is never chosen behind itself and a
// spot only inside its cone.
#include "common/light_bvh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace {

using glint::LightBounds;
using glint::Vec3f;
using glint::integrators::LightBvh;

// Boxes up to 0.5 wide in [-5, 5]^3 of power 0.1 to 10, with cones from a single direction to
// every direction, one- and two-sided; every tenth has no power (and is never chosen).
std::vector<LightBounds> randomEntries(int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> uni(0.f, 1.f);
    std::vector<LightBounds> entries;
    for (int i = 0; i < count; ++i) {
        LightBounds b;
        Vec3f c{uni(rng) * 10 - 5, uni(rng) * 10 - 5, uni(rng) * 10 - 5};
        Vec3f h{uni(rng) * 0.25f, uni(rng) * 0.25f, uni(rng) * 0.25f};
        b.bounds = {c - h, c + h};
        b.phi = i % 10 == 9 ? 0 : 0.1f + 9.9f * uni(rng);
        b.w = glint::normalize(Vec3f{uni(rng) - 0.5f, uni(rng) - 0.5f, uni(rng) - 0.5f});
        const float cones[] = {1, 0.5f, -1};
        b.cosThetaO = cones[i % 3];
        b.twoSided = i % 4 == 0;
        entries.push_back(b);
    }
    return entries;
}

Vec3f randomDirection(std::mt19937& rng) {
    std::normal_distribution<float> g;
    return glint::normalize(Vec3f{g(rng), g(rng), g(rng)});
}

TEST(LightBvh, PmfsSumToOneWhereEveryLightReaches) {
    // Lights that emit every way, seen from points in a medium (no normal): no importance is
    // zero, so the choices at every node add to one. Each pmf is a product of one factor per
    // level (some 10 here), each rounded once, and the 300 terms' sum rounds 300 times: well
    // within 1e-5 of 1. A second child taken with c1 / c0 instead of c1 / (c0 + c1), or a level
    // skipped by the bit trail, misses by tenths.
    std::vector<LightBounds> entries = randomEntries(300, 1);
    for (LightBounds& b : entries) b.cosThetaO = -1;
    LightBvh bvh(entries);
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> uni(0.f, 1.f);
    for (int k = 0; k < 200; ++k) {
        Vec3f p{uni(rng) * 14 - 7, uni(rng) * 14 - 7, uni(rng) * 14 - 7};
        double sum = 0;
        for (uint32_t e = 0; e < entries.size(); ++e) {
            float pmf = bvh.pmf(p, {0, 0, 0}, e);
            if (entries[e].phi == 0) {
                EXPECT_EQ(pmf, 0.f) << "entry " << e;
            } else {
                EXPECT_GT(pmf, 0.f) << "entry " << e;
            }
            sum += pmf;
        }
        EXPECT_NEAR(sum, 1, 1e-5) << "point " << k;
    }
}

TEST(LightBvh, PmfsAndTheChanceOfNoChoiceSumToOne) {
    // With one-sided cones and surface normals a node's bound may reach a point that none of
    // its children's do: sample() then chooses nothing (as pbrt-v4's does; what no light there
    // can light is lost, without bias), and the pmfs sum to less than one. What they miss is
    // the measure of the u that choose nothing: on a grid of 2^16 values of u, each maximal run
    // of them is within 1/2^16 of its true length (u maps to entries by intervals), so the sum
    // is within (runs + 1) 2^-16 of one, plus rounding.
    const std::vector<LightBounds> entries = randomEntries(300, 1);
    LightBvh bvh(entries);
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> uni(0.f, 1.f);
    constexpr int grid = 1 << 16;
    int cut = 0;
    for (int k = 0; k < 40; ++k) {
        Vec3f p{uni(rng) * 14 - 7, uni(rng) * 14 - 7, uni(rng) * 14 - 7};
        Vec3f n = randomDirection(rng);
        double sum = 0;
        for (uint32_t e = 0; e < entries.size(); ++e) sum += bvh.pmf(p, n, e);
        int none = 0, runs = 0;
        bool previous = false;
        for (int g = 0; g < grid; ++g) {
            bool chose = bvh.sample(p, n, (float(g) + 0.5f) / grid).has_value();
            if (!chose) ++none;
            if (!chose && !previous) ++runs;
            previous = !chose;
        }
        if (none > 0) ++cut;
        EXPECT_NEAR(sum + double(none) / grid, 1, (runs + 1) / double(grid) + 1e-5)
            << "point " << k;
    }
    EXPECT_GT(cut, 0);  // the case this test is for occurs
}

TEST(LightBvh, PicksEachEntryWithThePmfItReports) {
    // 400000 choices at each of three points, against the pmfs: cells expected fewer than 5
    // times are pooled, and chi-square stays under the 0.9999 quantile of its degrees of
    // freedom (Wilson-Hilferty). The pmf a choice returns is the one pmf() gives for its
    // entry, to the bit. Descending by the wrong child's importance, or rescaling u wrongly
    // between levels, gives statistics in the tens of thousands.
    const std::vector<LightBounds> entries = randomEntries(120, 3);
    LightBvh bvh(entries);
    const Vec3f points[] = {{0, 0, 0}, {4, -3, 6}, {-6, 5, -1}};
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> uni(0.f, 1.f);
    for (const Vec3f& p : points) {
        Vec3f n = randomDirection(rng);
        constexpr int samples = 400000;
        std::vector<int> count(entries.size(), 0);
        for (int s = 0; s < samples; ++s) {
            auto c = bvh.sample(p, n, uni(rng));
            ASSERT_TRUE(c);
            ASSERT_EQ(c->pmf, bvh.pmf(p, n, c->entry));
            ++count[c->entry];
        }
        double chi2 = 0, pooledExpected = 0, pooledCount = 0;
        int cells = 0;
        for (uint32_t e = 0; e < entries.size(); ++e) {
            double expected = double(samples) * bvh.pmf(p, n, e);
            if (expected == 0) {
                EXPECT_EQ(count[e], 0) << "entry " << e;
                continue;
            }
            if (expected < 5) {
                pooledExpected += expected;
                pooledCount += count[e];
                continue;
            }
            chi2 += (count[e] - expected) * (count[e] - expected) / expected;
            ++cells;
        }
        if (pooledExpected > 0) {
            chi2 +=
                (pooledCount - pooledExpected) * (pooledCount - pooledExpected) / pooledExpected;
            ++cells;
        }
        double dof = cells - 1, z = 3.719;  // the 0.9999 quantile of the normal
        double quantile = dof * std::pow(1 - 2 / (9 * dof) + z * std::sqrt(2 / (9 * dof)), 3);
        EXPECT_LT(chi2, quantile) << "at " << p.x << ", " << p.y << ", " << p.z;
    }
}

TEST(LightBvh, ChoosesOneSidedLightsInFrontAndSpotsInsideTheirCones) {
    // A square lamp facing +z and a point lamp: below the square's plane only the point lamp
    // can be chosen; above it both, the nearer square more often from right over it.
    LightBounds square;
    square.bounds = {{-0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}};
    square.phi = 1;
    square.w = {0, 0, 1};
    square.cosThetaO = 1;
    LightBounds point;
    point.bounds = {{3, 0, 0}, {3, 0, 0}};
    point.phi = 1;
    LightBvh bvh({square, point});
    EXPECT_EQ(bvh.pmf({0, 0, -1}, {0, 0, 0}, 0), 0.f);
    EXPECT_EQ(bvh.pmf({0, 0, -1}, {0, 0, 0}, 1), 1.f);
    EXPECT_GT(bvh.pmf({0, 0, 1}, {0, 0, 0}, 0), 0.5f);
    EXPECT_NEAR(bvh.pmf({0, 0, 1}, {0, 0, 0}, 0) + bvh.pmf({0, 0, 1}, {0, 0, 0}, 1), 1, 1e-6);
    // A spot of hard edge (emission spread 0) 30 degrees wide, pointing down: chosen inside
    // its cone, not outside.
    LightBounds spot;
    spot.bounds = {{0, 5, 0}, {0, 5, 0}};
    spot.phi = 1;
    spot.w = {0, -1, 0};
    spot.cosThetaO = std::cos(glint::radians(30.f));
    spot.cosThetaE = 1;
    LightBvh spots({spot, point});
    EXPECT_GT(spots.pmf({0, 0, 1}, {0, 1, 0}, 0), 0.f);
    EXPECT_EQ(spots.pmf({5, 4, 0}, {0, 1, 0}, 0), 0.f);
    // Alone, and only behind it: nothing to choose.
    LightBvh alone({square});
    EXPECT_FALSE(alone.sample({0, 0, -1}, {0, 0, 1}, 0.5f));
    EXPECT_EQ(alone.pmf({0, 0, 1}, {0, 0, 1}, 0), 1.f);
}

}  // namespace
