// SPDX-License-Identifier: Apache-2.0
// The samplers: Sobol pairs are (0, m, 2)-nets at every power-of-two prefix after scrambling and
// shuffling, the shuffle is a permutation, and a render with the Sobol sampler converges faster
// than with independent numbers on a smooth integrand.
#include "render/samplers.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

namespace {

using glint::SobolSampler;

// True when every elementary interval of area 1/n (2^k by 2^(m-k) cells, every k) holds exactly
// one of the n = 2^m points: the definition of a (0, m, 2)-net in base 2.
bool isZeroNet(const std::vector<glint::Vec2f>& points) {
    int n = int(points.size());
    int m = 0;
    while ((1 << m) < n) ++m;
    for (int k = 0; k <= m; ++k) {
        int nx = 1 << k, ny = 1 << (m - k);
        std::vector<int> count(size_t(n), 0);
        for (const glint::Vec2f& p : points) {
            int cx = std::min(int(p.x * float(nx)), nx - 1),
                cy = std::min(int(p.y * float(ny)), ny - 1);
            ++count[size_t(cy) * size_t(nx) + size_t(cx)];
        }
        for (int c : count)
            if (c != 1) return false;
    }
    return true;
}

TEST(Sampler, SobolPairsAreZeroNetsAtEveryPowerOfTwoPrefix) {
    for (int spp : {4, 16, 64, 256}) {
        SobolSampler sampler(7, spp);
        for (uint64_t pixel : {0ull, 1ull, 12345ull}) {
            // Dimensions 0-1 (the pixel position), and a pair further down the path.
            for (int pair = 0; pair < 3; ++pair) {
                std::vector<glint::Vec2f> points;
                for (int i = 0; i < spp; ++i) {
                    sampler.startPixelSample(pixel, uint32_t(i));
                    for (int skip = 0; skip < pair; ++skip) (void)sampler.get2D();
                    points.push_back(sampler.get2D());
                }
                EXPECT_TRUE(isZeroNet(points))
                    << spp << " spp, pixel " << pixel << ", pair " << pair;
            }
        }
    }
}

TEST(Sampler, SobolValuesAreInTheUnitInterval) {
    for (uint32_t a : {0u, 1u, 0xffffffffu})
        for (int d : {0, 1})
            for (uint32_t scramble : {0u, 0xdeadbeefu, 0xffffffffu}) {
                float v = glint::sobolOwen(a, d, scramble);
                EXPECT_GE(v, 0.f);
                EXPECT_LT(v, 1.f);
            }
}

TEST(Sampler, PermutationElementIsAPermutation) {
    for (uint32_t n : {1u, 2u, 5u, 16u, 17u, 1000u})
        for (uint32_t p : {0u, 1u, 0x9e3779b9u}) {
            std::set<uint32_t> seen;
            for (uint32_t i = 0; i < n; ++i) {
                uint32_t e = glint::permutationElement(i, n, p);
                EXPECT_LT(e, n);
                seen.insert(e);
            }
            EXPECT_EQ(seen.size(), n) << "n " << n << " p " << p;
        }
}

TEST(Sampler, DifferentPairsAndPixelsAreScrambledDifferently) {
    // Without per-dimension hashing every pair would repeat the first one.
    SobolSampler sampler(7, 16);
    sampler.startPixelSample(3, 5);
    glint::Vec2f a = sampler.get2D(), b = sampler.get2D();
    EXPECT_NE(a.x, b.x);
    sampler.startPixelSample(4, 5);
    EXPECT_NE(sampler.get2D().x, a.x);
}

// The area-light plane of path_test: a smooth integrand, where a low-discrepancy sampler beats
// independent numbers. Mean absolute error over 64 pixels (each an independent estimate of the
// same, nearly constant, value) at 64 spp.
double meanError(const char* sampler) {
    char buf[2048];
    std::snprintf(buf, sizeof buf, R"({"render": {"resolution": [8, 8], "spp": 64, "sampler": "%s"},
      "camera": {"type": "orthographic", "position": [4, 2, 0], "look_at": [0, 0, 0], "height": 0.001},
      "integrator": {"type": "path", "max_depth": 1, "strategy": "light"},
      "materials": [{"name": "lamp", "type": "emissive", "radiance": 10},
                    {"name": "m", "type": "classic", "pigment": 0.5, "ambient": 0, "diffuse": 1}],
      "shapes": [{"type": "mesh", "material": "lamp",
                  "positions": [[-1, 1, -1], [1, 1, -1], [1, 1, 1], [-1, 1, 1]],
                  "indices": [0, 1, 2, 0, 2, 3]},
                 {"type": "mesh", "material": "m",
                  "positions": [[-10, 0, -10], [10, 0, -10], [10, 0, 10], [-10, 0, 10]],
                  "indices": [0, 2, 1, 0, 3, 2]}]})",
                  sampler);
    glint::RenderResult r = glint::test::render(glint::test::loadScene(buf));
    double s = std::sqrt(2.0), expected = 0.5 / glint::kPiD * 4 * 10 * (1 / s) * std::atan(1 / s);
    double sum = 0;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) sum += std::abs(glint::test::pixel(r.image, x, y).r - expected);
    return sum / 64;
}

TEST(Sampler, SobolConvergesFasterThanIndependentOnASmoothIntegrand) {
    double independent = meanError("independent"), sobol = meanError("sobol");
    // At 64 spp on this 2D integrand a (0, 6, 2)-net is several times more accurate.
    EXPECT_LT(sobol, 0.5 * independent) << "sobol " << sobol << ", independent " << independent;
    std::printf("mean absolute error at 64 spp: independent %.5f, sobol %.5f (ratio %.3f)\n",
                independent, sobol, sobol / independent);
}

}  // namespace
