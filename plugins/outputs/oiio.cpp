// SPDX-License-Identifier: Apache-2.0
/**
 * oiio -- image output (OpenEXR, libpng, OpenImageIO), display encoding through OpenColorIO
 * =========================================================================================
 *
 * The file format follows the extension of the output path (case-insensitive):
 *
 * - `.exr`: scene-linear, premultiplied RGBA as rendered, no colour transform, plus the AOV
 *   layers listed in `aovs`.
 * - `.png`, `.jpg`/`.jpeg`, `.tif`/`.tiff`: RGB goes through the OpenColorIO display/view
 *   transform from the config's `scene_linear` role, is clamped to [0, 1] and quantised with
 *   rounding to 8 bits (PNG, JPEG) or 16 bits (TIFF). PNG and TIFF keep alpha, un-premultiplied
 *   before the transform (a non-linear transform of premultiplied colour darkens edges) and
 *   stored as unassociated alpha. JPEG has no alpha: it gets the premultiplied colour, which is
 *   the image composited over black.
 *
 * Parameters
 * ----------
 * | name        | type     | default    | meaning                                               |
 * |-------------|----------|------------|-------------------------------------------------------|
 * | display     | string   | "sRGB"     | OpenColorIO display for PNG/JPEG/TIFF.                |
 * | view        | string   | "Standard" | View of `display`: in Glint's config "Standard"       |
 * |             |          |            | (sRGB curve, clips above 1), "ACES" (ACES 1.0 SDR     |
 * |             |          |            | video, filmic) or "Raw" (no transform).               |
 * | aovs        | string[] | []         | Extra EXR layers: "albedo" (albedo.R/G/B), "normal"   |
 * |             |          |            | (N.X/N.Y/N.Z), "depth" (Z), "spp" (spp: the samples   |
 * |             |          |            | each pixel took). Ignored by other formats.           |
 * | half        | bool     | true       | EXR colour, albedo and normal channels as 16-bit      |
 * |             |          |            | half (false: 32-bit float). Z and spp are always      |
 * |             |          |            | float: half has a step of 0.5 at 1000.                |
 * | quality     | int      | 95         | JPEG quality, 1..100.                                 |
 * | power       | float    | 1          | Colour raised to this power before it is written or   |
 * |             |          |            | displayed: POV-Ray's legacy assumed_gamma (a scene    |
 * |             |          |            | lit in gamma space; its linear image is that render   |
 * |             |          |            | to the power of the gamma). 0.1..10.                  |
 * | decode      | string   | "none"     | "srgb": colour decoded by the sRGB curve before it    |
 * |             |          |            | is written or displayed, POV-Ray 3.7's image of a     |
 * |             |          |            | scene before 3.7 without assumed_gamma (gamma         |
 * |             |          |            | correction off). Only with power 1.                   |
 * | ocio_config | path     | ""         | Path of an OpenColorIO config; a relative path is     |
 * |             |          |            | taken from the scene file's directory. Empty: $OCIO   |
 * |             |          |            | if set, else Glint's own share/glint/ocio/config.ocio.|
 *
 * The display and view are checked against the config when the output is created; an unknown
 * one is an error that lists those the config offers.
 *
 * Metadata written to every file (as far as the format keeps it)
 * ---------------------------------------------------------------
 * | attribute           | type   | value                                                      |
 * |---------------------|--------|------------------------------------------------------------|
 * | Software            | string | RenderMetadata::software, e.g. "Glint 0.1.0"               |
 * | ImageDescription    | string | all of the below in one line, for formats that keep only   |
 * |                     |        | standard tags (JPEG, TIFF)                                 |
 * | glint:scene         | string | scene file                                                 |
 * | glint:integrator    | string | integrator type                                            |
 * | glint:spp           | int    | samples per pixel                                          |
 * | glint:seed          | string | the 64-bit seed in decimal (no format has a 64-bit integer |
 * |                     |        | attribute OIIO writes everywhere)                          |
 * | glint:renderSeconds | float  | wall-clock render time                                     |
 * | oiio:ColorSpace     | string | "linear"-role colour space (EXR) or the view's display     |
 * |                     |        | colour space (others)                                      |
 *
 * EXR keeps all of them; PNG keeps the strings as text chunks; JPEG and TIFF keep Software and
 * ImageDescription.
 *
 * Non-finite values never reach a file: NaN becomes 0; infinities and values beyond the
 * channel type's range become its largest finite value of the same sign (half: 65504), so a
 * firefly stays visibly bright. Depth (Z) is the exception: a camera ray that hits nothing has
 * depth infinity, written as 0 ("no hit"; real hits have depth > 0).
 *
 * A file is encoded in memory and written with the core's glint::writeFileAtomically (a hidden
 * temporary in the destination directory, flushed to disk and renamed onto the target), so a
 * failed or interrupted write never leaves a truncated file and never touches an existing one.
 * Writing the bytes through the core rather than in a library is what makes a full disk an
 * error: OpenImageIO 2.4's PNG writer reports success when its writes fail, and libjpeg calls
 * exit().
 *
 * EXR and PNG are encoded with OpenEXR and libpng, the libraries OpenImageIO writes them with,
 * called directly (the same channels, types, compression and attributes OpenImageIO wrote);
 * JPEG and TIFF with OpenImageIO, from a module of the plugin's own (oiio/glint_oiio_encoder.so)
 * opened on the first such write. Debian's OpenImageIO takes some 0.4 s to load (about 260
 * libraries, bound at load time), longer than a small render; OpenEXR and libpng about 1.5 ms.
 */
#include <glint/error.h>
#include <glint/files.h>
#include <glint/output.h>
#include <glint/params.h>
#include <glint/plugin.h>

#include "oiio/image_files.h"

#include <OpenColorIO/OpenColorIO.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace OCIO = OCIO_NAMESPACE;
namespace fs = std::filesystem;

namespace {

enum class Format { Exr, Png, Jpeg, Tiff };

/// The format an extension names, or nothing when this output cannot write it.
std::optional<Format> formatForPath(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".exr") return Format::Exr;
    if (ext == ".png") return Format::Png;
    if (ext == ".jpg" || ext == ".jpeg") return Format::Jpeg;
    if (ext == ".tif" || ext == ".tiff") return Format::Tiff;
    return std::nullopt;
}

/// A display view transform built from a config: what the output keeps of it.
struct ViewTransform {
    // A CPU processor is immutable once built and safe to apply from several threads.
    OCIO::ConstCPUProcessorRcPtr processor;
    std::string sceneLinearSpace, displaySpace;
};

/// A parsed config and the view transforms built from it so far.
struct LoadedConfig {
    OCIO::ConstConfigRcPtr config;
    std::mutex mutex;
    std::map<std::pair<std::string, std::string>, ViewTransform> transforms;  // (display, view)
};

/// The config at `path`, parsed once per process while the file holds the same text. Parsing
/// one (YAML, then OCIO's checks) and building a processor cost far more than anything else in
/// creating this output, and a process that loads many scenes (the test suite, a farm worker, a
/// fuzzer) paid it for each. The file is read each time and compared with the text that was
/// parsed, so an edited config is parsed again (a timestamp would miss an edit within its
/// tick). A config that fails to load is not cached: the error is thrown every time.
std::shared_ptr<LoadedConfig> loadConfig(const std::string& path) {
    struct Entry {
        std::string text;
        std::shared_ptr<LoadedConfig> loaded;
    };
    static std::mutex mutex;
    static std::map<std::string, Entry> cache;
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    if (in) text << in.rdbuf();
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(path);
    if (in && it != cache.end() && it->second.text == text.view()) return it->second.loaded;
    auto loaded = std::make_shared<LoadedConfig>();
    loaded->config = OCIO::Config::CreateFromFile(path.c_str());
    if (in) cache[path] = Entry{std::move(text).str(), loaded};
    return loaded;
}

// Largest finite value of the EXR channel types; anything larger converts to infinity.
constexpr float kHalfMax = 65504.0f;
constexpr float kFloatMax = std::numeric_limits<float>::max();

/// NaN to 0, everything else clamped into [-limit, limit] (infinities included).
inline float finiteOr0(float v, float limit) {
    if (std::isnan(v)) return 0.0f;
    return std::clamp(v, -limit, limit);
}

/// Display-referred value to an unsigned integer code with rounding, NaN as 0.
template <typename T>
inline T quantise(float v) {
    constexpr float kMaxCode = float(std::numeric_limits<T>::max());
    if (!(v > 0.0f)) return 0;  // also NaN
    if (v >= 1.0f) return std::numeric_limits<T>::max();
    return T(std::lround(v * kMaxCode));
}

struct AovNames {
    static constexpr std::string_view kAlbedo = "albedo";
    static constexpr std::string_view kNormal = "normal";
    static constexpr std::string_view kDepth = "depth";
    static constexpr std::string_view kSpp = "spp";
};

class OiioOutput : public glint::Output {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc& loc);

    void checkPath(const std::string& path) const override;
    bool writesAlbedo() const override { return s_.albedo; }
    void write(const glint::Image& image, const glint::RenderMetadata& meta,
               const std::string& path) const override;

  private:
    struct Settings {
        std::string display, view, configPath, sceneLinearSpace, displaySpace;
        bool albedo = false, normal = false, depth = false, spp = false;
        bool half = true;
        int quality = 95;
        float power = 1;
        bool decodeSrgb = false;
    };
    OiioOutput(Settings settings, OCIO::ConstCPUProcessorRcPtr processor)
        : s_(std::move(settings)), processor_(std::move(processor)) {}

    void validate(const glint::Image& image, const std::string& path) const;
    static std::vector<glint::outputs::Attribute> metadata(const glint::RenderMetadata& meta,
                                                           const char* descriptionName);
    std::vector<unsigned char> encodeExr(const glint::Image& image,
                                         const glint::RenderMetadata& meta,
                                         const std::string& path) const;
    std::vector<unsigned char> encodeDisplay(const glint::Image& image,
                                             const glint::RenderMetadata& meta, Format format,
                                             const std::string& path) const;

    /// A colour component to `power`, or decoded by the sRGB curve (values above 1 by its
    /// extension, as POV-Ray decodes them); zero, negative and NaN values as they are.
    float powered(float v) const {
        if (!(v > 0)) return v;
        if (s_.decodeSrgb) {
            constexpr float kLinearEnd = 0.04045f, kSlope = 12.92f, kOffset = 0.055f;
            return v <= kLinearEnd ? v / kSlope : std::pow((v + kOffset) / (1 + kOffset), 2.4f);
        }
        return s_.power == 1 ? v : std::pow(v, s_.power);
    }

    Settings s_;
    // A CPU processor is immutable once built and safe to apply from several threads.
    OCIO::ConstCPUProcessorRcPtr processor_;
};

constexpr glint::ParamSpec kParams[] = {
    {"display", glint::ParamType::String, R"("sRGB")", "OpenColorIO display for PNG/JPEG/TIFF"},
    {"view", glint::ParamType::String, R"("Standard")",
     "view of the display: Standard, ACES or Raw in Glint's config"},
    {"aovs", glint::ParamType::StringArray, "[]",
     "extra EXR layers: any of \"albedo\", \"normal\", \"depth\", \"spp\""},
    {"half", glint::ParamType::Bool, "true", "EXR colour/albedo/normal as half (false: float)"},
    {"quality", glint::ParamType::Int, "95", "JPEG quality, 1..100"},
    {"power", glint::ParamType::Float, "1",
     "colour to this power before writing: POV-Ray's legacy assumed_gamma, 0.1..10"},
    {"decode", glint::ParamType::String, R"("none")",
     "\"srgb\": colour decoded by the sRGB curve before writing (POV-Ray's gamma off)"},
    {"ocio_config", glint::ParamType::Path, R"("")",
     "OpenColorIO config path; empty: $OCIO, else Glint's share/glint/ocio/config.ocio"},
};

glint::Object* OiioOutput::create(const glint::ParamDict& params, const glint::FileLoc&) {
    Settings s;
    s.display = params.getString("display");
    s.view = params.getString("view");
    const std::vector<std::string> aovs = params.getStrings("aovs");
    s.half = params.getBool("half");
    s.quality = params.getInt("quality");
    s.power = params.getFloat("power");
    const std::string decode = params.getString("decode");
    const std::string ocioConfig = params.getPath("ocio_config");

    for (const std::string& aov : aovs) {
        bool* flag = aov == AovNames::kAlbedo   ? &s.albedo
                     : aov == AovNames::kNormal ? &s.normal
                     : aov == AovNames::kDepth  ? &s.depth
                     : aov == AovNames::kSpp    ? &s.spp
                                                : nullptr;
        if (!flag)
            params.error("aovs", "unknown AOV '" + aov +
                                     "'; available: \"albedo\", \"normal\", \"depth\", \"spp\"");
        if (*flag) params.error("aovs", "AOV '" + aov + "' is listed twice");
        *flag = true;
    }

    // JPEG's own scale: 1 is the smallest file, 100 the least loss.
    constexpr int kMinQuality = 1, kMaxQuality = 100;
    if (s.quality < kMinQuality || s.quality > kMaxQuality)
        params.error("quality", "must be between 1 and 100, got " + std::to_string(s.quality));
    // Wide enough for any gamma a scene states; past it the image is black or white.
    constexpr float kMinPower = 0.1f, kMaxPower = 10.0f;
    if (!(s.power >= kMinPower && s.power <= kMaxPower))
        params.error("power", "must be between 0.1 and 10, got " + std::to_string(s.power));
    if (decode != "none" && decode != "srgb")
        params.error("decode", "must be \"none\" or \"srgb\", got \"" + decode + "\"");
    s.decodeSrgb = decode == "srgb";
    if (s.decodeSrgb && s.power != 1) params.error("decode", "\"srgb\" needs power 1");

    // Where the config comes from, for messages: a user who set $OCIO long ago may not expect it.
    std::string origin;
    if (!ocioConfig.empty()) {
        s.configPath = ocioConfig;
        origin = "parameter 'ocio_config'";
    } else if (const char* env = std::getenv("OCIO"); env && *env) {
        s.configPath = env;
        origin = "$OCIO";
    } else {
        s.configPath = glint::dataDirectory() + "/ocio/config.ocio";
        origin = "Glint's default";
    }

    std::shared_ptr<LoadedConfig> loaded;
    try {
        loaded = loadConfig(s.configPath);
    } catch (const OCIO::Exception& e) {
        params.error("ocio_config", "cannot load OpenColorIO config '" + s.configPath + "' (" +
                                        origin + "): " + e.what());
    }
    std::lock_guard<std::mutex> lock(loaded->mutex);
    const std::pair<std::string, std::string> key{s.display, s.view};
    auto known = loaded->transforms.find(key);
    if (known != loaded->transforms.end()) {
        s.sceneLinearSpace = known->second.sceneLinearSpace;
        s.displaySpace = known->second.displaySpace;
        return new OiioOutput(std::move(s), known->second.processor);
    }
    const OCIO::ConstConfigRcPtr& config = loaded->config;
    auto joinNames = [](int count, auto nameAt) {
        std::string list;
        for (int i = 0; i < count; ++i) list += (i ? ", " : "") + std::string(nameAt(i));
        return list.empty() ? std::string("none") : list;
    };
    bool displayFound = false;
    for (int i = 0; i < config->getNumDisplays(); ++i)
        displayFound = displayFound || s.display == config->getDisplay(i);
    if (!displayFound)
        params.error("display",
                     "unknown display '" + s.display + "' in OpenColorIO config '" + s.configPath +
                         "'; available: " + joinNames(config->getNumDisplays(), [&](int i) {
                             return config->getDisplay(i);
                         }));
    const char* display = s.display.c_str();
    bool viewFound = false;
    for (int i = 0; i < config->getNumViews(display); ++i)
        viewFound = viewFound || s.view == config->getView(display, i);
    if (!viewFound)
        params.error("view", "unknown view '" + s.view + "' for display '" + s.display +
                                 "' in OpenColorIO config '" + s.configPath + "'; available: " +
                                 joinNames(config->getNumViews(display),
                                           [&](int i) { return config->getView(display, i); }));

    OCIO::ConstCPUProcessorRcPtr processor;
    try {
        OCIO::ConstColorSpaceRcPtr linear = config->getColorSpace(OCIO::ROLE_SCENE_LINEAR);
        if (!linear) throw OCIO::Exception("the config has no 'scene_linear' role");
        s.sceneLinearSpace = linear->getName();
        s.displaySpace = config->getDisplayViewColorSpaceName(display, s.view.c_str());

        OCIO::DisplayViewTransformRcPtr transform = OCIO::DisplayViewTransform::Create();
        transform->setSrc(OCIO::ROLE_SCENE_LINEAR);
        transform->setDisplay(display);
        transform->setView(s.view.c_str());
        processor = config->getProcessor(transform)->getDefaultCPUProcessor();
    } catch (const OCIO::Exception& e) {
        params.error("view", "cannot build the OpenColorIO transform for display '" + s.display +
                                 "', view '" + s.view + "' from config '" + s.configPath +
                                 "': " + e.what());
    }
    loaded->transforms.emplace(key, ViewTransform{processor, s.sceneLinearSpace, s.displaySpace});
    return new OiioOutput(std::move(s), std::move(processor));
}

void OiioOutput::checkPath(const std::string& path) const {
    if (!formatForPath(path)) {
        const std::string ext = fs::path(path).extension().string();
        throw glint::Error(
            glint::FileLoc{path},
            "the oiio output writes .exr, .png, .jpg/.jpeg and .tif/.tiff files; " +
                (ext.empty() ? std::string("this name has no extension") : "not '" + ext + "'"));
    }
    fs::path dir = fs::path(path).parent_path();
    if (dir.empty()) dir = ".";
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw glint::Error(glint::FileLoc{path},
                           "output directory '" + dir.string() + "' does not exist");
    // The temporary is created in this directory, so it is the directory that must be writable.
    if (::access(dir.c_str(), W_OK | X_OK) != 0)
        throw glint::Error(glint::FileLoc{path},
                           "output directory '" + dir.string() + "' is not writable");
    if (fs::is_directory(path, ec))
        throw glint::Error(glint::FileLoc{path}, "output path is a directory");
}

void OiioOutput::validate(const glint::Image& image, const std::string& path) const {
    auto fail = [&](const std::string& message) {
        throw glint::Error(glint::FileLoc{path}, "cannot write image: " + message);
    };
    if (image.width <= 0 || image.height <= 0)
        fail("size " + std::to_string(image.width) + "x" + std::to_string(image.height));
    const size_t pixels = size_t(image.width) * size_t(image.height);
    auto checkSize = [&](const std::vector<float>& buffer, size_t perPixel, const char* what) {
        if (buffer.size() != pixels * perPixel)
            fail(std::string(what) + " buffer holds " + std::to_string(buffer.size()) +
                 " values, expected " + std::to_string(pixels * perPixel) + " for " +
                 std::to_string(image.width) + "x" + std::to_string(image.height));
    };
    checkSize(image.rgba, 4, "rgba");
    const Format format = *formatForPath(path);
    // libjpeg's limit (JPEG_MAX_DIMENSION); beyond it libjpeg calls exit() inside OpenImageIO,
    // which would take the whole render down with it.
    constexpr int kJpegMaxDimension = 65500;
    if (format == Format::Jpeg &&
        (image.width > kJpegMaxDimension || image.height > kJpegMaxDimension))
        fail("JPEG images are at most " + std::to_string(kJpegMaxDimension) + " pixels wide and " +
             "high, this one is " + std::to_string(image.width) + "x" +
             std::to_string(image.height) + "; write .png, .tif or .exr");
    // AOVs only matter for EXR; a PNG from a render without them is fine.
    if (format != Format::Exr) return;
    if (s_.albedo) checkSize(image.albedo, 3, "albedo AOV");
    if (s_.normal) checkSize(image.normal, 3, "normal AOV");
    if (s_.depth) checkSize(image.depth, 1, "depth AOV");
    if (s_.spp) checkSize(image.spp, 1, "spp AOV");
}

std::vector<glint::outputs::Attribute> OiioOutput::metadata(const glint::RenderMetadata& meta,
                                                            const char* descriptionName) {
    using glint::outputs::Attribute;
    auto text = [](std::string name, std::string value) {
        return Attribute{std::move(name), Attribute::Type::String, std::move(value)};
    };
    std::ostringstream description;
    description << meta.software << "; scene " << meta.sceneFile << "; integrator "
                << meta.integrator << "; " << meta.spp << " spp; seed " << meta.seed << "; "
                << meta.renderSeconds << " s";
    std::vector<Attribute> attributes = {
        text("Software", meta.software),
        text("glint:scene", meta.sceneFile),
        text("glint:integrator", meta.integrator),
        Attribute{"glint:spp", Attribute::Type::Int, {}, meta.spp},
        text("glint:seed", std::to_string(meta.seed)),
        Attribute{"glint:renderSeconds", Attribute::Type::Float, {}, 0, float(meta.renderSeconds)},
        text(descriptionName, description.str()),
    };
    return attributes;
}

std::vector<unsigned char> OiioOutput::encodeExr(const glint::Image& image,
                                                 const glint::RenderMetadata& meta,
                                                 const std::string& path) const {
    std::vector<std::string> names = {"R", "G", "B", "A"};
    if (s_.albedo) names.insert(names.end(), {"albedo.R", "albedo.G", "albedo.B"});
    if (s_.normal) names.insert(names.end(), {"N.X", "N.Y", "N.Z"});
    if (s_.depth) names.push_back("Z");
    if (s_.spp) names.push_back("spp");
    const int channels = int(names.size());
    const float limit = s_.half ? kHalfMax : kFloatMax;
    // Z and spp, last, stay float.
    const int floatChannels = int(s_.depth) + int(s_.spp);

    const size_t pixels = size_t(image.width) * size_t(image.height);
    std::vector<float> data(pixels * size_t(channels));
    for (size_t p = 0; p < pixels; ++p) {
        float* out = &data[p * channels];
        for (int c = 0; c < 3; ++c) *out++ = finiteOr0(powered(image.rgba[p * 4 + c]), limit);
        *out++ = finiteOr0(image.rgba[p * 4 + 3], limit);
        if (s_.albedo)
            for (int c = 0; c < 3; ++c) *out++ = finiteOr0(image.albedo[p * 3 + c], limit);
        if (s_.normal)
            for (int c = 0; c < 3; ++c) *out++ = finiteOr0(image.normal[p * 3 + c], limit);
        // No hit (infinite depth) is written as 0; see the doc block.
        if (s_.depth) *out++ = std::isfinite(image.depth[p]) ? image.depth[p] : 0.0f;
        if (s_.spp) *out++ = image.spp[p];
    }
    // OpenEXR's name for the description is "comments" (OpenImageIO reads it as
    // ImageDescription); the colour space is implied by the scene-linear role, as OpenImageIO
    // wrote it (nothing).
    return glint::outputs::encodeExr(image.width, image.height, names, data, s_.half, floatChannels,
                                     metadata(meta, "comments"), path);
}

std::vector<unsigned char> OiioOutput::encodeDisplay(const glint::Image& image,
                                                     const glint::RenderMetadata& meta,
                                                     Format format, const std::string& path) const {
    const bool alpha = format != Format::Jpeg;
    const size_t pixels = size_t(image.width) * size_t(image.height);

    // Sanitise before the transform: an infinity through a matrix gives NaN, and NaN spreads.
    std::vector<float> rgb(pixels * 3);
    std::vector<float> a(pixels);
    for (size_t p = 0; p < pixels; ++p) {
        a[p] = std::clamp(finiteOr0(image.rgba[p * 4 + 3], 1.0f), 0.0f, 1.0f);
        // Un-premultiply only where a stored alpha will multiply it back; a == 0 keeps the
        // colour (emission with no coverage) rather than dividing by zero.
        const float scale = alpha && a[p] > 0.0f ? 1.0f / a[p] : 1.0f;
        for (int c = 0; c < 3; ++c)
            rgb[p * 3 + c] = finiteOr0(powered(image.rgba[p * 4 + c] * scale), kFloatMax);
    }
    try {
        OCIO::PackedImageDesc desc(rgb.data(), image.width, image.height, 3);
        processor_->apply(desc);
    } catch (const OCIO::Exception& e) {
        throw glint::Error(glint::FileLoc{path}, std::string("OpenColorIO: ") + e.what());
    }

    const int channels = alpha ? 4 : 3;
    // Quantised here rather than by the writer so that the rounding is known (and tested).
    auto quantised = [&](auto zero) {
        using T = decltype(zero);
        std::vector<T> codes(pixels * size_t(channels));
        for (size_t p = 0; p < pixels; ++p) {
            for (int c = 0; c < 3; ++c) codes[p * channels + c] = quantise<T>(rgb[p * 3 + c]);
            if (alpha) codes[p * channels + 3] = quantise<T>(a[p]);
        }
        return codes;
    };
    if (format == Format::Png) {
        // The text chunks OpenImageIO wrote: the strings, the description as "Description",
        // and the display colour space; the sRGB chunk when that space is sRGB.
        std::vector<glint::outputs::Attribute> attributes = metadata(meta, "Description");
        glint::outputs::Attribute space;
        space.name = "oiio:ColorSpace";
        space.text = s_.displaySpace;
        attributes.push_back(std::move(space));
        const bool srgb = s_.displaySpace == "sRGB";
        return glint::outputs::encodePng(image.width, image.height, channels, quantised(uint8_t{}),
                                         srgb, attributes, path);
    }
    glint::outputs::DisplayImage display;
    display.width = image.width;
    display.height = image.height;
    display.channels = channels;
    display.tiff = format == Format::Tiff;
    display.quality = s_.quality;
    display.colourSpace = s_.displaySpace;
    const std::vector<glint::outputs::Attribute> attributes = metadata(meta, "ImageDescription");
    if (display.tiff) {
        const std::vector<uint16_t> codes = quantised(uint16_t{});
        display.codes = codes.data();
        return glint::outputs::encodeWithOpenImageIO(display, attributes, path);
    }
    const std::vector<uint8_t> codes = quantised(uint8_t{});
    display.codes = codes.data();
    return glint::outputs::encodeWithOpenImageIO(display, attributes, path);
}

void OiioOutput::write(const glint::Image& image, const glint::RenderMetadata& meta,
                       const std::string& path) const {
    checkPath(path);
    validate(image, path);
    const Format format = *formatForPath(path);

    glint::writeFileAtomically(path, format == Format::Exr
                                         ? encodeExr(image, meta, path)
                                         : encodeDisplay(image, meta, format, path));
}

}  // namespace

GLINT_PLUGIN(glint::Kind::Output, "oiio",
             "EXR (OpenEXR), PNG (libpng), JPEG and TIFF (OpenImageIO), display via OpenColorIO",
             kParams, OiioOutput::create)
