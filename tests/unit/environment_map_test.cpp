// SPDX-License-Identifier: Apache-2.0
// The environment light with an equirectangular map (plugins/lights/environment.cpp): its
// direction convention pixel by pixel, sample/pdf/radiance agreeing with one another, the
// density integrating to one over the sphere, importance sampling against uniform sampling on a
// synthetic sun-like sky under the path tracer, and the errors bad maps and parameters give.
// Every map is written by the test itself, with OpenImageIO, into a temporary directory.
#include "test_support.h"

#include <OpenImageIO/imagebuf.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace {

using glint::Colour;
using glint::Vec3f;

constexpr double kPi = glint::kPiD;

// Writes a w x h RGB float image whose pixel (x, y), y = 0 the top row, is f(x, y).
void writeMap(const std::string& path, int w, int h, const std::function<Colour(int, int)>& f,
              const OIIO::TypeDesc& format = OIIO::TypeDesc::FLOAT) {
    OIIO::ImageBuf buf(OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::FLOAT));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            Colour c = f(x, y);
            float px[3] = {c.r, c.g, c.b};
            buf.setpixel(x, y, px);
        }
    buf.set_write_format(format);
    ASSERT_TRUE(buf.write(path)) << buf.geterror();
}

std::shared_ptr<glint::Object> makeLight(const std::string& paramsJson) {
    return glint::test::createObject(glint::Kind::Light, "environment", paramsJson);
}
const glint::Light& asLight(const std::shared_ptr<glint::Object>& o) {
    return dynamic_cast<const glint::Light&>(*o);
}

// The documented convention: (u, v) in [0, 1)^2, v = 0 at the top, to a direction.
Vec3f directionOf(double u, double v) {
    double phi = 2 * kPi * u, theta = kPi * v;
    return {float(std::sin(phi) * std::sin(theta)), float(std::cos(theta)),
            float(-std::cos(phi) * std::sin(theta))};
}

class EnvironmentMap : public ::testing::Test {
  protected:
    void SetUp() override { dir_ = glint::test::makeTempDir(); }
    std::string dir_;
};

// A distinct value per pixel: (x + 1) + 100 (y + 1) in red, 1 in green, 0.5 in blue.
Colour codeOf(int x, int y) {
    return {float(x + 1 + 100 * (y + 1)), 1, 0.5f};
}

TEST_F(EnvironmentMap, MapsDirectionsAsDocumented) {
    // 9 x 5, so that the axes fall in pixel interiors: +Z at the centre pixel (4, 2), +X a
    // quarter across (2, 2), -X three quarters (6, 2), -Z at the left edge (0, 2), +Y the top
    // row, -Y the bottom one. Colour and intensity multiply the map.
    std::string path = dir_ + "/code.exr";
    writeMap(path, 9, 5, codeOf);
    auto object =
        makeLight(R"({"file": ")" + path + R"(", "colour": [1, 2, 4], "intensity": 0.5})");
    const glint::Light& light = asLight(object);
    auto seen = [&](Vec3f d) { return light.radiance({{0, 0, 0}, d}); };
    auto expected = [](int x, int y) { return codeOf(x, y) * Colour{0.5f, 1, 2}; };
    EXPECT_EQ(seen({0, 0, 1}), expected(4, 2));
    EXPECT_EQ(seen({1, 0, 0}), expected(2, 2));
    EXPECT_EQ(seen({-1, 0, 0}), expected(6, 2));
    EXPECT_EQ(seen({0.01f, 0, -1}), expected(0, 2));
    EXPECT_EQ(seen({-0.01f, 0, -1}), expected(8, 2));
    EXPECT_EQ(seen({0, 1, 0.01f}).r, expected(4, 0).r);
    EXPECT_EQ(seen({0, -1, 0.01f}).r, expected(4, 4).r);
    // Not normalised: the ray's direction is normalised first.
    EXPECT_EQ(seen({0, 0, 7}), expected(4, 2));
    // Every pixel's centre, through the formula of the doc block.
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 9; ++x)
            EXPECT_EQ(seen(directionOf((x + 0.5) / 9, (y + 0.5) / 5)), expected(x, y))
                << x << ", " << y;

    // rotation 90 turns the map's +Z (its centre) to +X, and its +X to -Z.
    auto turned = makeLight(R"({"file": ")" + path + R"(", "rotation": 90})");
    const glint::Light& t = asLight(turned);
    EXPECT_EQ(t.radiance({{0, 0, 0}, {1, 0, 0}}), codeOf(4, 2));
    EXPECT_EQ(t.radiance({{0, 0, 0}, {0, 0, -1}}), codeOf(2, 2));
    EXPECT_EQ(t.radiance({{0, 0, 0}, {0, 0, 1}}), codeOf(6, 2));
}

// A 64 x 32 sky: a smooth gradient, a black band (rows 20-23, where the density must vanish),
// and a bright 2 x 2 spot.
Colour skyOf(int x, int y) {
    if (y >= 20 && y < 24) return {};
    if ((x == 10 || x == 11) && (y == 8 || y == 9)) return {500, 400, 300};
    return {0.2f + 0.01f * float(x), 0.5f, 0.1f + 0.02f * float(y)};
}

TEST_F(EnvironmentMap, SamplePdfAndRadianceAgree) {
    std::string path = dir_ + "/sky.exr";
    writeMap(path, 64, 32, skyOf);
    for (const char* extra : {"", R"(, "rotation": 30)", R"(, "sampling": "uniform")"}) {
        auto object = makeLight(R"({"file": ")" + path + R"(")" + extra + "}");
        const glint::Light& light = asLight(object);
        EXPECT_TRUE(light.isInfinite());
        std::mt19937 rng(3);
        std::uniform_real_distribution<float> uni(0.f, 1.f);
        constexpr int n = 200000;
        int failed = 0;
        double estimate = 0;  // of the luminance integrated over the sphere
        for (int i = 0; i < n; ++i) {
            Vec3f p{uni(rng) * 10 - 5, uni(rng) * 10 - 5, uni(rng) * 10 - 5};
            glint::LightSample s;
            if (!light.sample(p, {uni(rng), uni(rng)}, &s)) {
                ++failed;
                continue;
            }
            ASSERT_FALSE(s.delta);
            ASSERT_TRUE(std::isinf(s.distance));
            ASSERT_NEAR(glint::length(s.wi), 1.f, 1e-5f);
            ASSERT_TRUE(s.pdf > 0 && std::isfinite(s.pdf)) << s.pdf;
            ASSERT_EQ(light.pdf(p, s.wi), s.pdf) << extra;
            ASSERT_EQ(light.radiance({p, s.wi}), s.radiance) << extra;
            ASSERT_EQ(light.radiance({p, s.wi * 3.f}), s.radiance) << extra;
            estimate += glint::luminance(s.radiance) / s.pdf;
        }
        EXPECT_LT(failed, n / 1000) << extra;
        estimate /= n;
        // The luminance integral from the map itself: each pixel times its solid angle.
        double exact = 0;
        for (int y = 0; y < 32; ++y) {
            double omega = 2 * kPi / 64 * (std::cos(kPi * y / 32) - std::cos(kPi * (y + 1) / 32));
            for (int x = 0; x < 64; ++x) exact += glint::luminance(skyOf(x, y)) * omega;
        }
        // Importance sampling is nearly exact (its weight follows the luminance); uniform
        // sampling meets the bright spot rarely: its standard error here is about 3.5%.
        double tolerance = extra == std::string(R"(, "sampling": "uniform")") ? 0.12 : 0.005;
        EXPECT_NEAR(estimate / exact, 1.0, tolerance) << extra;
        // power(): that integral through the disc of the bounding sphere (radius sqrt 3 here).
        glint::Bounds3f b;
        b.extend(Vec3f{-1, -1, -1});
        b.extend(Vec3f{1, 1, 1});
        EXPECT_NEAR(light.power(b) / (exact * kPi * 3), 1.0, 1e-4) << extra;
    }
}

TEST_F(EnvironmentMap, DensityIntegratesToOneOverTheSphere) {
    // Jittered stratified Monte Carlo over the sphere, uniform in (z, phi): 1000 x 2000 strata.
    // The density has the spot's texels 1000 times above the sky's and zero on the black band,
    // so a density without its 1 / sin theta, or of the wrong pixels, is far from 1.
    std::string path = dir_ + "/sky.exr";
    writeMap(path, 64, 32, skyOf);
    auto object = makeLight(R"({"file": ")" + path + R"(", "rotation": -70})");
    const glint::Light& light = asLight(object);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    constexpr int nz = 1000, nphi = 2000;
    double sum = 0, band = 0;
    for (int i = 0; i < nz; ++i)
        for (int j = 0; j < nphi; ++j) {
            double z = -1 + 2 * (i + uni(rng)) / nz, phi = 2 * kPi * (j + uni(rng)) / nphi;
            double r = std::sqrt(std::max(0.0, 1 - z * z));
            Vec3f d{float(r * std::cos(phi)), float(z), float(r * std::sin(phi))};
            float pdf = light.pdf({0, 0, 0}, d);
            ASSERT_TRUE(pdf >= 0 && std::isfinite(pdf));
            sum += pdf;
            // y = z here; theta in the black band (rows 20-23 of 32): no density at all.
            double theta = std::acos(z);
            if (theta > kPi * 20.05 / 32 && theta < kPi * 23.95 / 32) band += pdf;
        }
    double integral = sum * 4 * kPi / (double(nz) * nphi);
    EXPECT_NEAR(integral, 1.0, 2e-3);
    EXPECT_EQ(band, 0.0);
    // The uniform light and uniform sampling: 1 / (4 pi) everywhere.
    auto uniform = makeLight(R"({"colour": 0.5})");
    EXPECT_FLOAT_EQ(asLight(uniform).pdf({}, {0, 1, 0}), float(1 / (4 * kPi)));
}

// The sun map: 256 x 128, a sky of radiance 0.1 and a 2 x 2-pixel sun of 10^4 at theta ~ 45
// degrees (rows 31-32).
constexpr int kSunW = 256, kSunH = 128;
Colour sunOf(int x, int y) {
    if ((x == 40 || x == 41) && (y == 31 || y == 32)) return Colour{1e4f};
    return Colour{0.1f};
}

// The irradiance on a surface facing +Y from the sun map, in closed form: each pixel of the
// upper hemisphere (the first 64 rows) times its integral of cos theta over its solid angle,
// dphi (sin^2 theta1 - sin^2 theta0) / 2.
double sunIrradiance() {
    double e = 0;
    for (int y = 0; y < kSunH / 2; ++y) {
        double s0 = std::sin(kPi * y / kSunH), s1 = std::sin(kPi * (y + 1) / kSunH);
        double cosOmega = 2 * kPi / kSunW * (s1 * s1 - s0 * s0) / 2;
        for (int x = 0; x < kSunW; ++x) e += double(sunOf(x, y).r) * cosOmega;
    }
    return e;
}

// The relative variance of one uniform-sphere sample of that irradiance, X = 4 pi L cos+,
// in closed form: E[X^2] / E^2 - 1 with E[X^2] = 4 pi sum L^2 dphi (cos^3 theta0 -
// cos^3 theta1) / 3. What 16 samples of uniform sampling really have, beyond the typical miss.
double sunUniformRelativeVariance() {
    double second = 0;
    for (int y = 0; y < kSunH / 2; ++y) {
        double c0 = std::cos(kPi * y / kSunH), c1 = std::cos(kPi * (y + 1) / kSunH);
        double cos2Omega = 2 * kPi / kSunW * (c0 * c0 * c0 - c1 * c1 * c1) / 3;
        for (int x = 0; x < kSunW; ++x) {
            double l = sunOf(x, y).r;
            second += 4 * kPi * l * l * cos2Omega;
        }
    }
    double e = sunIrradiance();
    return second / (e * e) - 1;
}

struct Estimate {
    double mean = 0;      // over the image's pixels
    double rmsError = 0;  // of single pixels against the reference, relative
};

// An 8 x 8 view straight down onto a white Lambert plane facing +Y under the sun map, with
// direct light only: every pixel estimates E / pi with `spp` samples of the strategy. World
// space is render space unless `space` says otherwise (nullopt: camera-relative).
Estimate renderSunPlane(const std::string& map, const char* strategy, const char* sampling, int spp,
                        double reference,
                        std::optional<glint::RenderSpace> space = glint::RenderSpace::World) {
    char buf[2048];
    std::snprintf(buf, sizeof buf, R"({"render": {"resolution": [8, 8], "spp": %d},
      "camera": {"type": "orthographic", "position": [0, 5, 0], "look_at": [0, 0, 0],
                 "up": [0, 0, -1], "height": 1},
      "integrator": {"type": "path", "max_depth": 1, "strategy": "%s"},
      "lights": [{"type": "environment", "file": "%s", "sampling": "%s"}],
      "materials": [{"name": "m", "type": "diffuse", "reflectance": 1}],
      "shapes": [{"type": "plane", "normal": [0, 1, 0], "material": "m"}]})",
                  spp, strategy, map.c_str(), sampling);
    glint::RenderResult r = glint::test::render(glint::test::loadScene(buf, ".", space));
    Estimate e;
    int n = r.image.width * r.image.height;
    for (int y = 0; y < r.image.height; ++y)
        for (int x = 0; x < r.image.width; ++x) {
            double v = glint::test::pixel(r.image, x, y).g;
            EXPECT_TRUE(std::isfinite(v));
            e.mean += v / n;
            e.rmsError += (v - reference) * (v - reference) / n;
        }
    e.rmsError = std::sqrt(e.rmsError) / reference;
    return e;
}

TEST_F(EnvironmentMap, ImportanceSamplingBeatsUniformOnASunMap) {
    std::string path = dir_ + "/sun.exr";
    writeMap(path, kSunW, kSunH, sunOf);
    double e = sunIrradiance();
    double reference = e / kPi;  // a white Lambert surface's radiance
    // The sun is most of it: the sky alone would give 0.1.
    ASSERT_GT(reference, 1.0);
    Estimate importance = renderSunPlane(path, "light", "importance", 16, reference);
    Estimate converged = renderSunPlane(path, "light", "importance", 256, reference);
    Estimate uniform = renderSunPlane(path, "light", "uniform", 16, reference);
    Estimate cosine = renderSunPlane(path, "bsdf", "importance", 16, reference);
    Estimate mis = renderSunPlane(path, "mis", "importance", 16, reference);
    std::printf(
        "sun map: reference %.5g; 16 spp relative RMS error per pixel: importance %.4g, "
        "uniform sphere %.4g, BSDF (cosine) %.4g, MIS %.4g; ratio uniform/importance "
        "%.3g, cosine/importance %.3g\n"
        "image means: importance %.5g (16 spp), %.5g (256 spp), uniform %.5g, cosine "
        "%.5g, MIS %.5g\n",
        reference, importance.rmsError, uniform.rmsError, cosine.rmsError, mis.rmsError,
        uniform.rmsError / importance.rmsError, cosine.rmsError / importance.rmsError,
        importance.mean, converged.mean, uniform.mean, cosine.mean, mis.mean);
    // (a) Importance sampling converges to the closed form: within 2% over the image at 16 spp
    // (its standard error there is about 0.8%), 0.6% at 256 (0.2%), each pixel within 10%.
    EXPECT_NEAR(importance.mean / reference, 1.0, 0.02);
    EXPECT_NEAR(converged.mean / reference, 1.0, 0.006);
    EXPECT_LT(importance.rmsError, 0.1);
    EXPECT_LT(converged.rmsError, importance.rmsError);
    EXPECT_NEAR(mis.mean / reference, 1.0, 0.02);
    // Camera-relative render space (the world translated by -(0, 5, 0)): the same directions.
    Estimate cameraSpace = renderSunPlane(path, "light", "importance", 16, reference, std::nullopt);
    EXPECT_NEAR(cameraSpace.mean / reference, 1.0, 0.02);
    EXPECT_LT(cameraSpace.rmsError, 0.1);
    // The variance of uniform sampling in closed form, per sample, against importance
    // sampling's as measured (16 spp per pixel): tens of thousands of times more samples for
    // the same error.
    double uniformVariance = sunUniformRelativeVariance();
    double importanceVariance = importance.rmsError * importance.rmsError * 16;
    std::printf(
        "per-sample relative variance: uniform %.4g (closed form), importance %.4g "
        "(measured): ratio %.3g\n",
        uniformVariance, importanceVariance, uniformVariance / importanceVariance);
    EXPECT_GT(uniformVariance, 1e4 * importanceVariance);
    // (b) At the same sample count, uniform sampling of the sphere (and the BSDF's cosine
    // sampling) rarely meets the sun (about once in 7000 samples): errors of the order of the
    // whole value, 15 times importance sampling's (measured 0.97 against 0.062).
    EXPECT_GT(uniform.rmsError, 0.5);
    EXPECT_GT(uniform.rmsError, 10 * importance.rmsError);
    EXPECT_GT(cosine.rmsError, 10 * importance.rmsError);
}

TEST_F(EnvironmentMap, BlackMapGivesNoLightAndNoNaN) {
    std::string path = dir_ + "/black.exr";
    writeMap(path, 16, 8, [](int, int) { return Colour{}; });
    auto object = makeLight(R"({"file": ")" + path + R"("})");
    const glint::Light& light = asLight(object);
    glint::Bounds3f b;
    b.extend(Vec3f{-1, -1, -1});
    b.extend(Vec3f{1, 1, 1});
    EXPECT_EQ(light.power(b), 0.f);
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> uni(0.f, 1.f);
    for (int i = 0; i < 1000; ++i) {
        glint::LightSample s;
        if (!light.sample({}, {uni(rng), uni(rng)}, &s)) continue;
        EXPECT_TRUE(s.radiance.isBlack());
        EXPECT_TRUE(std::isfinite(s.pdf));
    }
    Estimate r = renderSunPlane(path, "mis", "importance", 4, 1.0);
    EXPECT_EQ(r.mean, 0.0);
}

// A texture in place of a map: the radiance along a world direction is the texture at that
// direction taken as a world point (POV-Ray's sky_sphere), wherever render space is. A solid
// checker of unit cubes tells the octants (0, 0, 0) and (-1, 0, 0) apart.
TEST_F(EnvironmentMap, ATextureIsLookedUpAtTheWorldDirection) {
    for (auto space : {std::optional<glint::RenderSpace>(glint::RenderSpace::World),
                       std::optional<glint::RenderSpace>()}) {
        auto scene = glint::test::loadScene(R"({
          "camera": {"type": "perspective", "position": [10, 3, -7]},
          "lights": [{"type": "environment", "intensity": 2,
            "texture": {"type": "checker", "mapping": "solid", "scale": 1,
                        "colour_a": [1, 0.5, 0], "colour_b": [0, 0.25, 1]}}],
          "shapes": [{"type": "sphere"}]
        })",
                                            ".", space);
        ASSERT_EQ(scene.lights.size(), 1u);
        const glint::Light& sky = *scene.lights.front();
        glint::Ray up, west;
        up.d = glint::normalize(Vec3f(1, 1, 1));
        west.d = glint::normalize(Vec3f(-1, 1, 1));
        EXPECT_EQ(sky.radiance(up), Colour(2, 1, 0));
        EXPECT_EQ(sky.radiance(west), Colour(0, 0.5f, 2));
        // Sampled uniformly, with the radiance radiance() gives.
        glint::LightSample s;
        ASSERT_TRUE(sky.sample(Vec3f(0, 0, 0), {0.3f, 0.7f}, &s));
        glint::Ray along;
        along.d = s.wi;
        EXPECT_EQ(s.radiance, sky.radiance(along));
        EXPECT_FLOAT_EQ(s.pdf, 1 / (4 * glint::kPi));
    }
    std::string error = glint::test::errorOf([&] {
        makeLight(R"({"file": ")" + dir_ + R"(/x.exr", "texture": {"type": "constant"}})");
    });
    EXPECT_NE(error.find("parameter 'texture'"), std::string::npos) << error;
}

TEST_F(EnvironmentMap, BadMapsAndParametersNameTheParameter) {
    std::string sky = dir_ + "/sky.exr";
    writeMap(sky, 8, 4, [](int, int) { return Colour{1}; });
    std::string garbage = dir_ + "/garbage.exr";
    glint::test::writeFile(garbage, "this is not an OpenEXR file");
    std::string png = dir_ + "/sky.png";
    writeMap(
        png, 8, 4, [](int, int) { return Colour{0.5f}; }, OIIO::TypeDesc::UINT8);
    std::string nan = dir_ + "/nan.exr";
    writeMap(nan, 8, 4, [](int x, int y) { return x == 3 && y == 1 ? Colour{NAN} : Colour{1}; });
    struct Bad {
        std::string params, parameter, message;
    };
    for (const Bad& b : {
             Bad{R"({"file": ")" + dir_ + R"(/missing.exr"})", "file", "not a readable file"},
             Bad{R"({"file": ")" + dir_ + R"("})", "file", "not a readable file"},
             Bad{R"({"file": ")" + garbage + R"("})", "file", "cannot read"},
             Bad{R"({"file": ")" + png + R"("})", "file", "must be a float image"},
             Bad{R"({"file": ")" + nan + R"("})", "file", "NaN or infinite pixel at (3, 1)"},
             Bad{R"({"file": ")" + sky + R"(", "intensity": 0})", "intensity", "positive"},
             Bad{R"({"file": ")" + sky + R"(", "intensity": -2})", "intensity", "positive"},
             Bad{R"({"intensity": 0})", "intensity", "positive"},
             Bad{R"({"colour": [1, -1, 1]})", "colour", "not negative"},
             Bad{R"({"file": ")" + sky + R"(", "sampling": "cosine"})", "sampling", "cosine"},
             Bad{R"({"intensity": 1e30, "colour": 1e30})", "intensity", "overflows"},
         }) {
        std::string error = glint::test::errorOf([&] { makeLight(b.params); });
        EXPECT_NE(error.find("parameter '" + b.parameter + "'"), std::string::npos)
            << b.params << ": " << error;
        EXPECT_NE(error.find(b.message), std::string::npos) << b.params << ": " << error;
    }
}

}  // namespace
