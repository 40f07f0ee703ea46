// SPDX-License-Identifier: Apache-2.0
// The Whitted integrator against POV-Ray 3.7's own renders. Each case is a small scene written
// twice in tests/data/pov_shading: NAME.pov, which tools/pov-shading-reference rendered with
// POV-Ray to NAME.exr (linear half floats, no antialiasing: one ray through each pixel centre),
// and NAME.json, its hand translation for Glint (z negated). Glint's image must match the
// reference pixel by pixel, to the half-float rounding of the reference plus the float
// arithmetic Glint does where POV-Ray uses double (kAbsolute), except at silhouette pixels
// whose centre grazes an edge (see kEdgePixels).
#include "scene/scene.h"
#include "test_support.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace {

using glint::test::loadScene;
using glint::test::readFile;
using glint::test::render;

const std::string kDir = std::string(GLINT_SOURCE_DIR) + "/tests/data/pov_shading/";

// Half floats keep 11 significant bits: a value v is stored within |v| 2^-11 of itself.
constexpr float kHalfRounding = 1.f / 2048;
// Float against double over a few dozen operations per pixel (pow, acos, exp, sqrt of a
// Fresnel term), on values of order one.
constexpr float kAbsolute = 2e-4f;
// A pixel whose centre ray passes within float rounding of a silhouette may hit in one renderer
// and miss in the other; a 48 x 36 image of two spheres has a handful of such pixels.
constexpr int kEdgePixels = 4;

struct Reference {
    int width = 0, height = 0;
    std::vector<float> rgb;  // row 0 at the top
};

Reference readReference(const std::string& path) {
    Reference ref;
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        ADD_FAILURE() << "cannot open " << path;
        return ref;
    }
    const OIIO::ImageSpec& spec = in->spec();
    ref.width = spec.width;
    ref.height = spec.height;
    std::vector<float> all(size_t(spec.width) * spec.height * spec.nchannels);
    EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data()));
    for (size_t i = 0; i < size_t(spec.width) * spec.height; ++i)
        for (int c = 0; c < 3; ++c) ref.rgb.push_back(all[i * spec.nchannels + c]);
    return ref;
}

struct Comparison {
    int mismatched = 0;
    float worst = 0;  // the largest difference over the pixels that match
    std::string first;
    double squaredError = 0;  // summed over every channel of every pixel
    size_t values = 0;
    /// PSNR in dB for a peak of 1 (linear values, as the references hold them).
    double psnr() const {
        double mse = squaredError / double(std::max<size_t>(values, 1));
        return mse > 0 ? -10 * std::log10(mse) : std::numeric_limits<double>::infinity();
    }
};

// NAME.json, or with `imported` NAME.pov itself through the SDL importer (at the reference's
// size, in POV-Ray's world space), against NAME.exr.
// NAME.pov read by the importer at the reference's size, in Glint's world; it must warn of nothing.
glint::SceneDescription importAtSizeOf(const std::string& name, const Reference& ref) {
    glint::SceneOverrides o;
    o.width = ref.width;
    o.height = ref.height;
    o.renderSpace = glint::RenderSpace::World;
    glint::SceneDescription s = glint::loadScene(kDir + name + ".pov", glint::test::host(), o);
    EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
    return s;
}

Comparison compareWithPov(const std::string& name, bool imported = false) {
    Comparison cmp;
    Reference ref = readReference(kDir + name + ".exr");
    glint::RenderResult r;
    if (imported) {
        r = render(importAtSizeOf(name, ref), 1);
    } else {
        r = render(loadScene(readFile(kDir + name + ".json"), kDir));
    }
    EXPECT_EQ(r.image.width, ref.width);
    EXPECT_EQ(r.image.height, ref.height);
    if (r.image.width != ref.width || r.image.height != ref.height) return cmp;
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x) {
            glint::Colour g = glint::test::pixel(r.image, x, y);
            const float* p = &ref.rgb[(size_t(y) * ref.width + x) * 3];
            float gv[3] = {g.r, g.g, g.b};
            bool ok = true;
            for (int c = 0; c < 3; ++c) {
                float d = std::abs(gv[c] - p[c]);
                cmp.squaredError += double(d) * d;
                ++cmp.values;
                if (d > std::abs(p[c]) * kHalfRounding + kAbsolute)
                    ok = false;
                else
                    cmp.worst = std::max(cmp.worst, d);
            }
            if (!ok && cmp.mismatched++ == 0)
                cmp.first = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + "): glint " +
                            std::to_string(g.r) + " " + std::to_string(g.g) + " " +
                            std::to_string(g.b) + ", POV-Ray " + std::to_string(p[0]) + " " +
                            std::to_string(p[1]) + " " + std::to_string(p[2]);
        }
    return cmp;
}

class PovShading : public testing::TestWithParam<const char*> {};

TEST_P(PovShading, MatchesPovRaysRender) {
    Comparison cmp = compareWithPov(GetParam());
    EXPECT_LE(cmp.mismatched, kEdgePixels) << cmp.first;
}

// The same scenes read by the importer rather than translated by hand.
TEST_P(PovShading, ImportedMatchesPovRaysRender) {
    Comparison cmp = compareWithPov(GetParam(), true);
    EXPECT_LE(cmp.mismatched, kEdgePixels) << cmp.first;
}

// transmit: the sphere, rgbt <1, 1, 1, 0.9> with diffuse 0.1 (its ambient and diffuse
// dimmed by 1 - transmit, its highlight not). glass_shadow: a red filter sphere's coloured
// shadow beside an opaque sphere's black one. reflect: reflection { fresnel metallic } with
// metallic highlights, and reflection { falloff exponent }. fade: interior fade, power 2 and
// exponential. trace1, trace2: max_trace_level 1 and 2 between two mirrors. adc: adc_bailout
// ending a chain of dim reflections. conserve: conserve_energy with plain and Fresnel
// reflection. emission: emission, colour ambient and ambient_light. area: area_light soft
// shadows, a rectangular grid subdivided adaptively and a circular one turned to each point.
INSTANTIATE_TEST_SUITE_P(Cases, PovShading,
                         testing::Values("transmit", "glass_shadow", "reflect", "fade", "trace1",
                                         "trace2", "adc", "conserve", "emission", "area"),
                         [](const testing::TestParamInfo<const char*>& p) {
                             return std::string(p.param);
                         });

// Scenes with no hand translation, read by the importer only. sky: a declared sky_sphere (a
// gradient with a colour map under the sky's rotations), seen directly and in a mirror.
// csg_union: unions as operands of a difference and an intersection. spot_angles: spotlight
// radius and falloff as POV-Ray reads them, by their cosines. looks_like: objects drawn at two
// lights (one declared and moved where it is used), casting no shadows. pigment_map: entries
// that are plain colours (one a #declared pigment), under gradient and marble. layered: layered
// textures, each layer with its own pigment, normal and finish (a clear reflective coat over a
// checker, a declared bumpy filter coat over a reflective gradient, a layer over a declared
// object's texture, a coloured shadow through two see-through layers). texture_map: a
// gradient's texture_map of declared, layered and in-place entries with their own normals,
// reflection and transmission, and checkers of textures, one of them a wood texture_map.
// image_map: a 16 x 12 PNG with alpha, planar repeating (no interpolation), planar once
// (bilinear), spherical (normalized distance), cylindrical once (bicubic) and uv_mapping on a
// sphere.
class PovShadingImported : public testing::TestWithParam<const char*> {};

TEST_P(PovShadingImported, MatchesPovRaysRender) {
    Comparison cmp = compareWithPov(GetParam(), true);
    EXPECT_LE(cmp.mismatched, kEdgePixels) << cmp.first;
}

INSTANTIATE_TEST_SUITE_P(Cases, PovShadingImported,
                         testing::Values("sky", "csg_union", "spot_angles", "looks_like",
                                         "pigment_map", "layered", "texture_map", "image_map"),
                         [](const testing::TestParamInfo<const char*>& p) {
                             return std::string(p.param);
                         });

// gamma: a 3.6 scene at assumed_gamma 2.2, which POV-Ray lights in gamma space and writes to
// its linear image to the power 2.2. The power is the scene's output's, so the render goes
// through it: written as an EXR (half, as POV-Ray's), read back and compared, each value
// allowed the two half roundings.
// gamma_off: the same scene without its assumed_gamma, which POV-Ray renders with gamma
// correction off and writes decoded by the sRGB curve (the output's decode "srgb"); 2.2's
// power would be off by up to 1% (0.0117 at a value of 1.27).
class PovShadingGamma : public testing::TestWithParam<const char*> {};

TEST_P(PovShadingGamma, ALegacyGammaSceneIsLitInGammaSpaceAndWrittenThroughItsCurve) {
    const std::string name = GetParam();
    Reference ref = readReference(kDir + name + ".exr");
    glint::SceneDescription s = importAtSizeOf(name, ref);
    ASSERT_TRUE(s.output);
    glint::RenderResult r = render(s, 1);
    const std::string written = glint::test::makeTempDir() + "/" + name + ".exr";
    s.output->write(r.image, glint::RenderMetadata{}, written);
    Reference out = readReference(written);
    ASSERT_EQ(out.rgb.size(), ref.rgb.size());
    int mismatched = 0;
    double squared = 0;
    for (size_t i = 0; i < ref.rgb.size(); ++i) {
        const float d = std::abs(out.rgb[i] - ref.rgb[i]);
        squared += double(d) * d;
        if (d > std::abs(ref.rgb[i]) * 2 * kHalfRounding + kAbsolute) ++mismatched;
    }
    const double psnr = -10 * std::log10(squared / double(ref.rgb.size()));
    EXPECT_LE(mismatched, kEdgePixels * 3) << "values off; PSNR " << psnr << " dB";
    EXPECT_GE(psnr, 70);
}

INSTANTIATE_TEST_SUITE_P(Cases, PovShadingGamma, testing::Values("gamma", "gamma_off"),
                         [](const testing::TestParamInfo<const char*>& p) {
                             return std::string(p.param);
                         });

// Normal perturbations (normal { }), read by the importer: a reflective sphere whose texture
// has the normal and whose object is moved and scaled after it, over a plane with a #declared
// normal placed where it is used. Each case allows `edgePixels` pixels off (kEdgePixels but
// where said) and needs `minPsnr` dB against POV-Ray's image.
struct NormalCase {
    const char* name;
    int edgePixels = kEdgePixels;
    double minPsnr = 75;
};

// Names the case in gtest's messages (instead of its bytes).
void PrintTo(const NormalCase& c, std::ostream* os) {
    *os << c.name;
}

class PovShadingNormals : public testing::TestWithParam<NormalCase> {};

TEST_P(PovShadingNormals, MatchesPovRaysRender) {
    const NormalCase& c = GetParam();
    Comparison cmp = compareWithPov(std::string("normal_") + c.name, true);
    EXPECT_LE(cmp.mismatched, c.edgePixels) << cmp.first << " (PSNR " << cmp.psnr() << " dB)";
    EXPECT_GE(cmp.psnr(), c.minPsnr);
    std::cout << "normal_" << c.name << ": " << cmp.mismatched << " pixels off, PSNR " << cmp.psnr()
              << " dB\n";
}

// bumps: DNoise, scaled. dents: its amount after a comma, the noise cubed. ripples: frequency,
// phase and bump_size. waves: the sources' own frequencies. wrinkles: ten octaves of DNoise,
// turbulence on the point. hexagon: a slope pattern's gradient, with accuracy. slope: slope_map
// on a gradient (a repeated entry for a crease) and on a turbulent marble; the marble's far
// plane, near the horizon, is where Glint's single-precision hit point (POV-Ray's is double)
// moves a turbulent pattern by its rounding: a dozen pixels there are off by under 0.001.
INSTANTIATE_TEST_SUITE_P(Cases, PovShadingNormals,
                         testing::Values(NormalCase{"bumps"}, NormalCase{"dents"},
                                         NormalCase{"ripples"}, NormalCase{"waves"},
                                         NormalCase{"wrinkles"}, NormalCase{"hexagon"},
                                         NormalCase{"slope", 16, 80}),
                         [](const testing::TestParamInfo<NormalCase>& p) {
                             return std::string(p.param.name);
                         });

}  // namespace
