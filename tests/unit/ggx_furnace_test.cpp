// SPDX-License-Identifier: Apache-2.0
// The white furnace for GGX reflection (issue 8): a sphere of a white rough metal in a uniform
// environment reflects, at each point, the directional albedo E(mu) of its lobe at the view's
// mu; single-scattering GGX loses 1 - E, which Kulla and Conty's compensation returns.
#include "test_support.h"

// The white lobe's albedo by quadrature of the lobe itself; the unit-test executable does not
// otherwise include the plugins' headers (tests/unit/bsdf_test.cpp tests this one).
#include "../../plugins/materials/common/energy_compensation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using glint::Colour;
using glint::test::loadScene;
using glint::test::pixel;
using glint::test::render;

// A unit sphere of `material` (JSON members) in a uniform environment of radiance 0.5, seen
// orthographically through the square [-0.6, 0.6]^2, which it covers (its corners are 0.85 from
// the centre). Box filter: the image's mean is the mean over the square.
std::string furnace(const std::string& material, int spp) {
    return R"({"render": {"resolution": [16, 16], "sampler": "sobol", "spp": )" +
           std::to_string(spp) + R"(},
      "camera": {"type": "orthographic", "position": [0, 0, 5], "look_at": [0, 0, 0], "height": 1.2},
      "integrator": {"type": "path", "max_depth": 64},
      "lights": [{"type": "environment", "colour": 0.5}],
      "materials": [{"name": "m", )" +
           material + R"(}],
      "shapes": [{"type": "sphere", "radius": 1, "material": "m"}]})";
}

struct Estimate {
    double mean = 0;
    /// Standard error of the mean, from the spread of the pixels about their neighbours: in each
    /// run of three along a row, b - (a + c) / 2 has 1.5 times a pixel's variance, plus the
    /// square of the curvature of E across the run (small: it errs on the large side).
    double sigma = 0;
};
Estimate imageMean(const glint::Image& image) {
    auto grey = [&](int x, int y) {
        Colour c = pixel(image, x, y);
        return (double(c.r) + c.g + c.b) / 3;
    };
    double sum = 0, deviations = 0;
    int runs = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) sum += grey(x, y);
        for (int x = 0; x + 2 < image.width; x += 3, ++runs) {
            double d = grey(x + 1, y) - (grey(x, y) + grey(x + 2, y)) / 2;
            deviations += d * d;
        }
    }
    double n = double(image.width) * image.height;
    double pixelVariance = deviations / runs / 1.5;
    return {sum / n, std::sqrt(pixelVariance / n)};
}

// The mean of E(mu) over the square: a point at distance rho from the centre sees the sphere at
// mu = sqrt(1 - rho^2), and rho's density over the square [-a, a]^2 is the length of the circle
// of radius rho inside it, 2 pi rho less 8 rho acos(a / rho) beyond a, over 4 a^2. Simpson on
// each side of the kink at rho = a, normalised by the same rule's integral of the density.
double meanAlbedoOverTheView(float roughness) {
    glint::TrowbridgeReitz d(glint::roughnessToAlpha(roughness));
    const double a = 0.6;
    auto density = [a](double rho) {
        double arc = 2 * glint::kPiD * rho;
        if (rho > a) arc -= 8 * rho * std::acos(std::min(1.0, a / rho));
        return std::max(0.0, arc) / (4 * a * a);
    };
    double sum = 0, norm = 0;
    constexpr int kPanels = 24;
    for (auto [lo, hi] : {std::pair{0.0, a}, std::pair{a, a * std::sqrt(2.0)}})
        for (int i = 0; i <= 2 * kPanels; ++i) {
            double rho = lo + (hi - lo) * i / (2 * kPanels);
            double w = (i == 0 || i == 2 * kPanels) ? 1 : (i % 2 == 1 ? 4 : 2);
            w *= (hi - lo) / (6 * kPanels) * density(rho);
            float mu = float(std::sqrt(std::max(0.0, 1 - rho * rho)));
            sum += w * glint::materials::whiteGgxAlbedo(d, mu, 128);
            norm += w;
        }
    return sum / norm;
}

// 16 x 16 pixels of 64 paths (256 with compensation from roughness 0.5 on), each of one bounce
// off the convex sphere, from the Sobol sampler: the image's mean has a standard error of at
// most 0.14% (estimated from the render itself, printed, and held below a third of the
// tolerance, so that 0.5% is a bound that noise does not reach by chance; the independent sampler
// at 64 paths gives 0.3% to 0.7%). The render is the same on every run and thread count.
constexpr int kSpp = 64;
constexpr int kCompensatedRoughSpp = 256;
constexpr double kTolerance = 0.005;

struct WhiteMetal {
    const char* name;
    std::string json;  // the material's members but energy_compensation
    std::vector<float> roughnesses;
};
// The conductor of index 1 + 10^4 i reflects 1 - 4e-8 at normal incidence and no less than
// 1 - 1e-4 at any angle (its least, near grazing): white but for far less than the tolerance.
// pbr's white metal is Schlick's term from f0 = 1, exactly 1.
const WhiteMetal kMetals[] = {
    {"conductor", R"("type": "conductor", "eta": 1, "k": 10000)", {0.1f, 0.3f, 0.6f, 1.f}},
    // The same lobe through pbr's code (its metal part): two roughnesses suffice.
    {"pbr", R"("type": "pbr", "base_colour": 1, "metallic": 1)", {0.3f, 1.f}},
};

TEST(GgxFurnace, SingleScatteringReturnsTheDirectionalAlbedo) {
    for (const WhiteMetal& m : kMetals)
        for (float r : m.roughnesses) {
            std::string material = m.json + R"(, "roughness": )" + std::to_string(r) +
                                   R"(, "energy_compensation": false)";
            Estimate seen = imageMean(render(loadScene(furnace(material, kSpp))).image);
            double expected = 0.5 * meanAlbedoOverTheView(r);
            std::printf(
                "%-9s roughness %.1f: furnace / environment %.4f, / directional albedo "
                "%.4f (standard error %.4f)\n",
                m.name, double(r), seen.mean / 0.5, seen.mean / expected, seen.sigma / expected);
            EXPECT_LT(3 * seen.sigma, kTolerance * expected) << m.name << " roughness " << r;
            EXPECT_NEAR(seen.mean / expected, 1, kTolerance) << m.name << " roughness " << r;
            if (r == 1.f) {
                EXPECT_LT(seen.mean, 0.5 * 0.75) << m.name;  // and it is visibly dark
            }
        }
}

TEST(GgxFurnace, CompensatedReturnsTheEnvironment) {
    for (const WhiteMetal& m : kMetals)
        for (float r : m.roughnesses) {
            std::string material = m.json + R"(, "roughness": )" + std::to_string(r) +
                                   R"(, "energy_compensation": true)";
            int spp = r < 0.5f ? kSpp : kCompensatedRoughSpp;
            Estimate seen = imageMean(render(loadScene(furnace(material, spp))).image);
            std::printf(
                "%-9s roughness %.1f, compensated: furnace / environment %.4f (standard "
                "error %.4f)\n",
                m.name, double(r), seen.mean / 0.5, seen.sigma / 0.5);
            EXPECT_LT(3 * seen.sigma, kTolerance * 0.5) << m.name << " roughness " << r;
            EXPECT_NEAR(seen.mean / 0.5, 1, kTolerance) << m.name << " roughness " << r;
        }
}

}  // namespace
