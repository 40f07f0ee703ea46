// SPDX-License-Identifier: Apache-2.0
// The oiio output plugin: files are read back with OpenImageIO and checked value by value.
#include <glint/error.h>
#include <glint/output.h>

#include "file_size_limit.h"
#include "test_support.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <cstdlib>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
// Largest finite half: what an out-of-range or infinite colour becomes in a half EXR.
constexpr float kHalfMax = 65504.0f;
// sRGB encoding of linear 0.18 (IEC 61966-2-1): 1.055 * 0.18^(1/2.4) - 0.055.
constexpr float kSrgbOf018 = 0.46136f;
// Relative precision of half: 10 mantissa bits.
constexpr float kHalfRelTol = 1.0f / 1024.0f;

enum Pixel {
    kGrey,         // 0.18, the mid-grey every view is judged by
    kWhite,        // 1.0
    kNaNRed,       // NaN in red
    kInfRed,       // +Inf red, -Inf green
    kEmpty,        // alpha 0, no hit (infinite depth)
    kBright,       // above 1: clips in Standard
    kHuge,         // finite in float, beyond half's range
    kHalfCovered,  // premultiplied 0.18 grey at alpha 0.5
    kPixelCount
};

/// 4x2 pixels, one per case above, with AOVs whose values say which pixel they belong to.
glint::Image testImage() {
    glint::Image image;
    image.width = 4;
    image.height = 2;
    const float rgba[kPixelCount][4] = {{0.18f, 0.18f, 0.18f, 1},
                                        {1, 1, 1, 1},
                                        {kNaN, 0.5f, 0.5f, 1},
                                        {kInf, -kInf, 0.25f, 1},
                                        {0, 0, 0, 0},
                                        {2, 0.5f, 0.1f, 1},
                                        {1e5f, 0, 0, 1},
                                        {0.09f, 0.09f, 0.09f, 0.5f}};
    for (int p = 0; p < kPixelCount; ++p) {
        image.rgba.insert(image.rgba.end(), std::begin(rgba[p]), std::end(rgba[p]));
        image.albedo.insert(image.albedo.end(), {0.1f * p, 0.5f, 0.75f});
        image.normal.insert(image.normal.end(), {0, 0, 1});
        image.depth.push_back(1.0f + p);
    }
    image.albedo[kNaNRed * 3] = kNaN;
    image.depth[kEmpty] = kInf;
    image.depth[kNaNRed] = kNaN;
    return image;
}

/// Every pixel the same linear grey, opaque: JPEG's blocks then have nothing to smear.
glint::Image uniformImage(float value) {
    glint::Image image;
    image.width = 8;
    image.height = 8;
    for (int p = 0; p < image.width * image.height; ++p)
        image.rgba.insert(image.rgba.end(), {value, value, value, 1});
    return image;
}

glint::RenderMetadata testMeta() {
    glint::RenderMetadata meta;
    meta.software = "Glint 0.1.0";
    meta.sceneFile = "scenes/cornell.json";
    meta.integrator = "whitted";
    meta.spp = 16;
    meta.seed = 0x123456789abcdefULL;  // needs all 64 bits: must not be truncated to int
    meta.renderSeconds = 1.5;
    return meta;
}

std::shared_ptr<glint::Output> makeOutput(const std::string& paramsJson = "{}") {
    auto output = std::dynamic_pointer_cast<glint::Output>(
        glint::test::createObject(glint::Kind::Output, "oiio", paramsJson));
    if (!output) throw std::runtime_error("the oiio type did not create a glint::Output");
    return output;
}

std::string readBytes(const fs::path& path) {
    return glint::test::readFile(path.string());
}

std::vector<std::string> listDirectory(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

/// A file read back as float, whatever its stored type, with its spec.
struct ReadBack {
    OIIO::ImageSpec spec;
    std::vector<float> pixels;

    int channel(const std::string& name) const {
        for (int c = 0; c < spec.nchannels; ++c)
            if (spec.channelnames[c] == name) return c;
        ADD_FAILURE() << "no channel " << name;
        return 0;
    }
    float at(int pixel, const std::string& name) const {
        return pixels[size_t(pixel) * spec.nchannels + channel(name)];
    }
    /// The stored integer code of an 8- or 16-bit file.
    long code(int pixel, int c) const {
        const double maxCode = spec.format == OIIO::TypeUInt16 ? 65535.0 : 255.0;
        return std::lround(pixels[size_t(pixel) * spec.nchannels + c] * maxCode);
    }
};

ReadBack readImage(const fs::path& path) {
    // Display files keep unassociated alpha; without this hint OIIO would premultiply on read.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path.string(), &config);
    if (!in)
        throw std::runtime_error("cannot read back " + path.string() + ": " + OIIO::geterror());
    ReadBack result;
    result.spec = in->spec();
    result.pixels.resize(result.spec.image_pixels() * result.spec.nchannels);
    if (!in->read_image(0, 0, 0, result.spec.nchannels, OIIO::TypeFloat, result.pixels.data()))
        throw std::runtime_error("cannot read pixels of " + path.string() + ": " + in->geterror());
    return result;
}

class OiioOutputTest : public ::testing::Test {
  protected:
    void SetUp() override {
        std::string pattern = (fs::temp_directory_path() / "glint-oiio-test-XXXXXX").string();
        ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
        dir_ = pattern;
        // The tests expect Glint's own config; a developer's $OCIO would replace it.
        if (const char* ocio = std::getenv("OCIO")) savedOcio_ = ocio;
        ::unsetenv("OCIO");
    }
    void TearDown() override {
        if (savedOcio_)
            ::setenv("OCIO", savedOcio_->c_str(), 1);
        else
            ::unsetenv("OCIO");
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    fs::path dir_;
    std::optional<std::string> savedOcio_;
};

TEST_F(OiioOutputTest, ExrKeepsLinearValuesAovsAndMetadata) {
    auto output = makeOutput(R"({"aovs": ["albedo", "normal", "depth"]})");
    const fs::path path = dir_ / "out.exr";
    output->write(testImage(), testMeta(), path.string());
    const ReadBack exr = readImage(path);

    ASSERT_EQ(exr.spec.width, 4);
    ASSERT_EQ(exr.spec.height, 2);
    for (const char* name :
         {"R", "G", "B", "A", "albedo.R", "albedo.G", "albedo.B", "N.X", "N.Y", "N.Z", "Z"})
        EXPECT_NE(std::find(exr.spec.channelnames.begin(), exr.spec.channelnames.end(), name),
                  exr.spec.channelnames.end())
            << "missing channel " << name;
    EXPECT_EQ(exr.spec.nchannels, 11);

    // Colour in half (the default), depth always in float.
    EXPECT_EQ(exr.spec.channelformat(exr.channel("R")), OIIO::TypeHalf);
    EXPECT_EQ(exr.spec.channelformat(exr.channel("Z")), OIIO::TypeFloat);

    EXPECT_NEAR(exr.at(kGrey, "R"), 0.18f, 0.18f * kHalfRelTol);
    EXPECT_NEAR(exr.at(kGrey, "A"), 1.0f, 0.0f);
    EXPECT_FLOAT_EQ(exr.at(kWhite, "G"), 1.0f);
    EXPECT_NEAR(exr.at(kHalfCovered, "B"), 0.09f, 0.09f * kHalfRelTol);
    EXPECT_FLOAT_EQ(exr.at(kHalfCovered, "A"), 0.5f);
    EXPECT_FLOAT_EQ(exr.at(kBright, "R"), 2.0f);

    // Non-finite and out-of-range values, as documented: NaN -> 0, +-Inf and beyond-half -> +-max.
    EXPECT_EQ(exr.at(kNaNRed, "R"), 0.0f);
    EXPECT_FLOAT_EQ(exr.at(kNaNRed, "G"), 0.5f);
    EXPECT_EQ(exr.at(kInfRed, "R"), kHalfMax);
    EXPECT_EQ(exr.at(kInfRed, "G"), -kHalfMax);
    EXPECT_EQ(exr.at(kHuge, "R"), kHalfMax);
    EXPECT_EQ(exr.at(kNaNRed, "albedo.R"), 0.0f);
    for (float v : exr.pixels) EXPECT_TRUE(std::isfinite(v)) << v;

    // AOVs.
    EXPECT_NEAR(exr.at(kWhite, "albedo.R"), 0.1f, 0.1f * kHalfRelTol);
    EXPECT_FLOAT_EQ(exr.at(kWhite, "albedo.B"), 0.75f);
    EXPECT_EQ(exr.at(kGrey, "N.Z"), 1.0f);
    EXPECT_EQ(exr.at(kGrey, "N.X"), 0.0f);
    EXPECT_EQ(exr.at(kGrey, "Z"), 1.0f);
    EXPECT_EQ(exr.at(kHuge, "Z"), 7.0f);
    EXPECT_EQ(exr.at(kEmpty, "Z"), 0.0f) << "no hit (infinite depth) is written as 0";
    EXPECT_EQ(exr.at(kNaNRed, "Z"), 0.0f);

    EXPECT_EQ(exr.spec.get_string_attribute("Software"), "Glint 0.1.0");
    EXPECT_EQ(exr.spec.get_int_attribute("glint:spp"), 16);
    EXPECT_EQ(exr.spec.get_string_attribute("glint:seed"), "81985529216486895");
    EXPECT_FLOAT_EQ(exr.spec.get_float_attribute("glint:renderSeconds"), 1.5f);
    EXPECT_EQ(exr.spec.get_string_attribute("glint:scene"), "scenes/cornell.json");
    EXPECT_EQ(exr.spec.get_string_attribute("glint:integrator"), "whitted");

    EXPECT_EQ(listDirectory(dir_), std::vector<std::string>{"out.exr"}) << "temporary left over";
}

TEST_F(OiioOutputTest, ExrFloatKeepsFullPrecision) {
    glint::Image image = testImage();
    image.rgba[kGrey * 4] = 0.123456789f;
    const fs::path path = dir_ / "out.exr";
    makeOutput(R"({"half": false})")->write(image, testMeta(), path.string());
    const ReadBack exr = readImage(path);

    EXPECT_EQ(exr.spec.nchannels, 4) << "no AOVs unless asked for";
    EXPECT_EQ(exr.spec.channelformat(exr.channel("R")), OIIO::TypeFloat);
    EXPECT_EQ(exr.at(kGrey, "R"), 0.123456789f);
    EXPECT_EQ(exr.at(kHuge, "R"), 1e5f) << "finite in float: kept";
    EXPECT_EQ(exr.at(kInfRed, "R"), std::numeric_limits<float>::max());
    EXPECT_EQ(exr.at(kNaNRed, "R"), 0.0f);
    for (float v : exr.pixels) EXPECT_TRUE(std::isfinite(v)) << v;
}

TEST_F(OiioOutputTest, PngGoesThroughTheStandardView) {
    const fs::path path = dir_ / "out.png";
    makeOutput()->write(testImage(), testMeta(), path.string());
    const ReadBack png = readImage(path);

    ASSERT_EQ(png.spec.nchannels, 4);
    EXPECT_EQ(png.spec.format, OIIO::TypeUInt8);
    const long grey = std::lround(kSrgbOf018 * 255);  // 118
    EXPECT_NEAR(png.code(kGrey, 0), grey, 1);
    EXPECT_NEAR(png.code(kGrey, 2), grey, 1);
    EXPECT_EQ(png.code(kGrey, 3), 255);
    EXPECT_EQ(png.code(kWhite, 0), 255);
    EXPECT_EQ(png.code(kBright, 0), 255) << "Standard clips above 1";
    EXPECT_EQ(png.code(kNaNRed, 0), 0);
    EXPECT_EQ(png.code(kInfRed, 0), 255);
    EXPECT_EQ(png.code(kInfRed, 1), 0);
    EXPECT_EQ(png.code(kEmpty, 3), 0);
    // Premultiplied 0.09 at alpha 0.5 is the 0.18 grey, half covered: un-premultiplied before
    // the sRGB curve, with alpha stored unassociated.
    EXPECT_NEAR(png.code(kHalfCovered, 0), grey, 1);
    EXPECT_NEAR(png.code(kHalfCovered, 3), 128, 1);

    EXPECT_EQ(png.spec.get_string_attribute("Software"), "Glint 0.1.0");
    EXPECT_EQ(listDirectory(dir_), std::vector<std::string>{"out.png"});
}

TEST_F(OiioOutputTest, AcesViewRollsHighlightsOff) {
    const fs::path path = dir_ / "aces.png";
    makeOutput(R"({"view": "ACES"})")->write(testImage(), testMeta(), path.string());
    const ReadBack png = readImage(path);

    // The ACES 1.0 SDR video output transform as OCIO 2.1 computes it: 0.18 -> 0.356,
    // 1.0 -> 0.812, 2.0 -> 0.904. Darker than Standard at mid-grey, and 1.0 no longer clips.
    EXPECT_NEAR(png.code(kGrey, 0), std::lround(0.356 * 255), 2);
    EXPECT_NEAR(png.code(kWhite, 0), std::lround(0.812 * 255), 2);
    EXPECT_LT(png.code(kWhite, 0), 255);
    EXPECT_GT(png.code(kBright, 0), png.code(kWhite, 0));
}

TEST_F(OiioOutputTest, RawViewWritesLinearValues) {
    const fs::path path = dir_ / "raw.png";
    makeOutput(R"({"view": "Raw"})")->write(testImage(), testMeta(), path.string());
    EXPECT_EQ(readImage(path).code(kGrey, 0), std::lround(0.18 * 255));
}

TEST_F(OiioOutputTest, JpegDropsAlphaAndHonoursQuality) {
    const glint::Image image = uniformImage(0.18f);
    const fs::path good = dir_ / "good.jpg", poor = dir_ / "poor.JPEG";
    makeOutput(R"({"quality": 100})")->write(image, testMeta(), good.string());
    makeOutput(R"({"quality": 1})")->write(image, testMeta(), poor.string());
    const ReadBack jpg = readImage(good);

    EXPECT_EQ(jpg.spec.nchannels, 3);
    EXPECT_NEAR(jpg.code(0, 0), std::lround(kSrgbOf018 * 255), 2);
    EXPECT_EQ(jpg.spec.get_string_attribute("Software"), "Glint 0.1.0");
    EXPECT_NE(jpg.spec.get_string_attribute("ImageDescription").find("16 spp"), std::string::npos);
    EXPECT_GT(fs::file_size(good), fs::file_size(poor));
}

TEST_F(OiioOutputTest, TiffIsSixteenBit) {
    const fs::path path = dir_ / "out.tif";
    makeOutput()->write(testImage(), testMeta(), path.string());
    const ReadBack tif = readImage(path);

    EXPECT_EQ(tif.spec.format, OIIO::TypeUInt16);
    ASSERT_EQ(tif.spec.nchannels, 4);
    // 16 bits resolve the curve far beyond 8: allow OCIO's float error, about 5e-5.
    EXPECT_NEAR(tif.code(kGrey, 0), std::lround(kSrgbOf018 * 65535), 4);
    EXPECT_EQ(tif.code(kWhite, 1), 65535);
    EXPECT_EQ(tif.code(kNaNRed, 0), 0);
    EXPECT_EQ(tif.spec.get_string_attribute("Software"), "Glint 0.1.0");
}

TEST_F(OiioOutputTest, UnsupportedExtensionFailsBeforeWriting) {
    auto output = makeOutput();
    for (const char* name : {"out.bmp", "out", "out.exr.gz"}) {
        const std::string path = (dir_ / name).string();
        EXPECT_THROW(output->checkPath(path), glint::Error) << name;
        EXPECT_THROW(output->write(testImage(), testMeta(), path), glint::Error) << name;
    }
    try {
        output->checkPath((dir_ / "out.bmp").string());
    } catch (const glint::Error& e) {
        EXPECT_EQ(e.loc().file, (dir_ / "out.bmp").string());
        EXPECT_NE(e.message().find(".bmp"), std::string::npos) << e.message();
    }
    EXPECT_TRUE(listDirectory(dir_).empty());
    for (const char* name : {"a.EXR", "a.Png", "a.jpeg", "a.JPG", "a.tif", "a.TIFF"})
        EXPECT_NO_THROW(output->checkPath((dir_ / name).string())) << name;
}

TEST_F(OiioOutputTest, MissingDirectoryFails) {
    auto output = makeOutput();
    const std::string path = (dir_ / "no-such-dir" / "out.exr").string();
    EXPECT_THROW(output->checkPath(path), glint::Error);
    EXPECT_THROW(output->write(testImage(), testMeta(), path), glint::Error);
    EXPECT_FALSE(fs::exists(dir_ / "no-such-dir"));
}

TEST_F(OiioOutputTest, BadImageLeavesExistingFileUntouched) {
    const fs::path path = dir_ / "out.exr";
    const std::string precious = "an earlier render, not to be lost";
    std::ofstream(path, std::ios::binary) << precious;

    auto output = makeOutput(R"({"aovs": ["depth"]})");
    glint::Image shortRgba = testImage();
    shortRgba.rgba.pop_back();
    EXPECT_THROW(output->write(shortRgba, testMeta(), path.string()), glint::Error);
    glint::Image noDepth = testImage();
    noDepth.depth.clear();
    EXPECT_THROW(output->write(noDepth, testMeta(), path.string()), glint::Error);

    EXPECT_EQ(readBytes(path), precious);
    EXPECT_EQ(listDirectory(dir_), std::vector<std::string>{"out.exr"});
}

using glint::test::FileSizeLimit;

/// Noise does not compress, so its file is about as large as its pixels.
glint::Image noiseImage(int size) {
    glint::Image image;
    image.width = image.height = size;
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    image.rgba.resize(size_t(size) * size * 4);
    for (float& v : image.rgba) v = uniform(rng);
    return image;
}

TEST_F(OiioOutputTest, FailureWhileWritingRemovesTemporaryAndKeepsExistingFile) {
    constexpr int kSize = 256;            // 1 MiB of float RGBA
    constexpr rlim_t kLimit = 64 * 1024;  // far below what the image needs
    const std::string precious = "an earlier render, not to be lost";
    const glint::Image image = noiseImage(kSize);
    auto output = makeOutput(R"({"half": false})");
    for (const char* name : {"out.exr", "out.png", "out.tif", "out.jpg"}) {
        const fs::path path = dir_ / name;
        std::ofstream(path, std::ios::binary) << precious;
        {
            FileSizeLimit limit(kLimit);
            EXPECT_THROW(output->write(image, testMeta(), path.string()), glint::Error) << name;
        }
        EXPECT_TRUE(readBytes(path) == precious) << name << ": the existing file was replaced";
        EXPECT_EQ(listDirectory(dir_), std::vector<std::string>{name}) << "temporary left over";
        fs::remove(path);
    }
}

TEST_F(OiioOutputTest, JpegBeyondLibjpegLimitIsAnError) {
    // libjpeg would call exit() on this; the output must refuse it first.
    glint::Image wide;
    wide.width = 70000;
    wide.height = 1;
    wide.rgba.assign(size_t(wide.width) * 4, 0.5f);
    EXPECT_THROW(makeOutput()->write(wide, testMeta(), (dir_ / "wide.jpg").string()), glint::Error);
    EXPECT_TRUE(listDirectory(dir_).empty());
}

TEST_F(OiioOutputTest, LongFileNameFitsItsTemporary) {
    // 255 bytes is the file-name limit; the temporary adds a dot, pid and counter.
    const std::string name = std::string(251, 'n') + ".png";
    makeOutput()->write(testImage(), testMeta(), (dir_ / name).string());
    EXPECT_EQ(listDirectory(dir_), std::vector<std::string>{name});
}

TEST_F(OiioOutputTest, SuccessfulWriteReplacesExistingFile) {
    const fs::path path = dir_ / "out.png";
    std::ofstream(path, std::ios::binary) << "old";
    makeOutput()->write(testImage(), testMeta(), path.string());
    EXPECT_EQ(readImage(path).spec.width, 4);
    EXPECT_EQ(listDirectory(dir_), std::vector<std::string>{"out.png"});
}

TEST_F(OiioOutputTest, UnknownViewOrDisplayIsAnErrorListingTheChoices) {
    try {
        makeOutput(R"({"view": "Filmic"})");
        FAIL() << "an unknown view was accepted";
    } catch (const glint::Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("Filmic"), std::string::npos) << message;
        EXPECT_NE(message.find("Standard"), std::string::npos) << message;
        EXPECT_NE(message.find("ACES"), std::string::npos) << message;
    }
    try {
        makeOutput(R"({"display": "Rec.2020"})");
        FAIL() << "an unknown display was accepted";
    } catch (const glint::Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("Rec.2020"), std::string::npos) << message;
        EXPECT_NE(message.find("sRGB"), std::string::npos) << message;
    }
}

TEST_F(OiioOutputTest, BadParametersAreErrors) {
    EXPECT_THROW(makeOutput(R"({"aovs": ["specular"]})"), glint::Error);
    EXPECT_THROW(makeOutput(R"({"aovs": ["depth", "depth"]})"), glint::Error);
    EXPECT_THROW(makeOutput(R"({"quality": 0})"), glint::Error);
    EXPECT_THROW(makeOutput(R"({"quality": 101})"), glint::Error);
    EXPECT_THROW(makeOutput(R"({"decode": "gamma"})"), glint::Error);
    EXPECT_THROW(makeOutput(R"({"decode": "srgb", "power": 2.2})"), glint::Error);
    const std::string missing = (dir_ / "missing.ocio").string();
    try {
        makeOutput(R"({"ocio_config": ")" + missing + R"("})");
        FAIL() << "a missing config was accepted";
    } catch (const glint::Error& e) {
        EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
    }
}

// A config with one display, "Mine", whose only view writes linear values unchanged.
constexpr const char* kOtherConfig = R"(ocio_profile_version: 2.1
roles:
  default: lin
  scene_linear: lin
displays:
  Mine:
    - !<View> {name: Linear, colorspace: lin}
colorspaces:
  - !<ColorSpace> {name: lin}
)";

TEST_F(OiioOutputTest, OcioConfigParameterAndEnvironmentChooseTheConfig) {
    const fs::path config = dir_ / "other.ocio";
    std::ofstream(config) << kOtherConfig;
    const std::string params =
        R"({"display": "Mine", "view": "Linear", "ocio_config": ")" + config.string() + R"("})";
    const fs::path path = dir_ / "other.png";
    makeOutput(params)->write(testImage(), testMeta(), path.string());
    EXPECT_EQ(readImage(path).code(kGrey, 0), std::lround(0.18 * 255));

    // Glint's own config has no such display; $OCIO, when set, replaces it.
    EXPECT_THROW(makeOutput(R"({"display": "Mine", "view": "Linear"})"), glint::Error);
    ::setenv("OCIO", config.c_str(), 1);  // TearDown restores it
    EXPECT_NO_THROW(makeOutput(R"({"display": "Mine", "view": "Linear"})"));
    EXPECT_THROW(makeOutput(), glint::Error) << "the default display sRGB is not in $OCIO's config";
}

TEST_F(OiioOutputTest, AnEditedConfigIsReadAgain) {
    // Configs are parsed once per process and kept; an edit to the file must still be seen, even
    // one that keeps its size (the display renamed "Mine" -> "Ours") within a timestamp's tick.
    const fs::path config = dir_ / "edited.ocio";
    std::ofstream(config) << kOtherConfig;
    const std::string where = R"(", "ocio_config": ")" + config.string() + R"("})";
    EXPECT_NO_THROW(makeOutput(R"({"view": "Linear", "display": "Mine)" + where));
    std::string renamed = kOtherConfig;
    renamed.replace(renamed.find("Mine"), 4, "Ours");
    std::ofstream(config, std::ios::trunc) << renamed;
    EXPECT_THROW(makeOutput(R"({"view": "Linear", "display": "Mine)" + where), glint::Error);
    EXPECT_NO_THROW(makeOutput(R"({"view": "Linear", "display": "Ours)" + where));
    // A config that cannot be read is an error each time, not a stale success.
    fs::remove(config);
    EXPECT_THROW(makeOutput(R"({"view": "Linear", "display": "Ours)" + where), glint::Error);
}

}  // namespace

namespace {

TEST_F(OiioOutputTest, TheRenderComputesTheAlbedoAovOnlyForAnOutputThatWritesIt) {
    // The output tells the render whether it writes the albedo (Output::writesAlbedo), and the
    // path tracer then fills it: a Lambert plane of reflectance 0.3 has albedo 0.3.
    EXPECT_TRUE(makeOutput(R"({"aovs": ["albedo"]})")->writesAlbedo());
    EXPECT_FALSE(makeOutput(R"({"aovs": ["depth"]})")->writesAlbedo());
    const fs::path scene = dir_ / "plane.json", out = dir_ / "plane.exr";
    glint::test::writeFile(scene.string(), R"({"render": {"resolution": [2, 2]},
      "camera": {"type": "orthographic", "position": [0, 5, 0], "look_at": [0, 0, 0],
                 "up": [0, 0, -1], "height": 1},
      "integrator": {"type": "path"},
      "output": {"type": "oiio", "aovs": ["albedo"], "half": false},
      "lights": [{"type": "point", "position": [0, 1, 0]}],
      "materials": [{"name": "m", "type": "diffuse", "reflectance": 0.3}],
      "shapes": [{"type": "mesh", "material": "m",
                  "positions": [[-9, 0, -9], [9, 0, -9], [9, 0, 9], [-9, 0, 9]],
                  "indices": [0, 2, 1, 0, 3, 2]}]})");
    glint::test::CommandResult r =
        glint::test::runGlint("render " + scene.string() + " -o " + out.string() + " --quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    ReadBack exr = readImage(out);
    for (int p = 0; p < 4; ++p) EXPECT_FLOAT_EQ(exr.at(p, "albedo.R"), 0.3f) << "pixel " << p;
}

}  // namespace
