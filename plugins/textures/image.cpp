// SPDX-License-Identifier: Apache-2.0
/**
 * image — an image file looked up through OpenImageIO's TextureSystem: MIP-mapped, tiled,
 * cached, filtered over each lookup's footprint.
 *
 * | parameter    | type    | default  | meaning                                            |
 * |--------------|---------|----------|----------------------------------------------------|
 * | file         | path    | required | any image OpenImageIO reads (PNG, JPEG, EXR, ...)  |
 * | colour_space | string  | "auto"   | what the file's values are: "sRGB", "linear",      |
 * |              |         |          | "raw" (data: normals, roughness; never converted), |
 * |              |         |          | another colour space of Glint's OpenColorIO config |
 * |              |         |          | (ACES2065-1), or "auto": sRGB for 8- and 16-bit    |
 * |              |         |          | integer files, linear for float ones               |
 * | wrap_u       | string  | "repeat" | outside [0, 1): "repeat", "mirror", "clamp" or     |
 * |              |         |          | "black"                                            |
 * | wrap_v       | string  | "repeat" | the same across v                                  |
 * | filter       | string  | "smart"  | "smart" (bicubic when magnified), "bilinear",      |
 * |              |         |          | "closest" (glTF's NEAREST)                         |
 * | uv_offset    | float[] | [0, 0]   | KHR_texture_transform's offset                     |
 * | uv_scale     | float[] | [1, 1]   | its scale                                          |
 * | uv_rotation  | float   | 0        | its rotation, degrees, counter-clockwise           |
 * | scale        | colour  | [1,1,1]  | multiplies the colour (after conversion)           |
 * | uv_set       | int     | 0        | texture coordinates: 0 the hit's uv, 1 its second  |
 * |              |         |          | set (glTF's texCoord 1, a mesh's uvs1)             |
 *
 * Glint's texture coordinates are OBJ's: (0, 0) is the image's bottom-left corner and v grows
 * upwards (the glTF importer flips glTF's v into them). The transform acts in the image's own
 * coordinates, glTF's, (s, t) = (u, 1 - v) with the origin top left: (s', t') = offset +
 * R(rotation) S(scale) (s, t), as KHR_texture_transform defines it, and the footprint's
 * derivatives go through it too.
 *
 * Colour conversion and MIP-mapping happen once per file, on first use: the file is read with
 * its alpha unassociated (glTF's base colour alpha is coverage, not a premultiplier), converted
 * to scene-linear through Glint's OpenColorIO config (share/glint/ocio/config.ocio, whose
 * "sRGB - Texture" space decodes the sRGB curve) and made a tiled, MIP-mapped file in the cache
 * directory (glint/files.h: cacheDirectory): OpenEXR in half float when converted, else a TIFF
 * .tx in the file's own format. It is keyed by the file's path, size, modification time and
 * colour space; later renders read it directly.
 * Every image texture shares OpenImageIO's one TextureSystem; the render setting
 * texture_cache_mb bounds the memory its tile cache holds.
 */
#include <glint/glint.h>

#include <OpenImageIO/color.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/texture.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace {

namespace fs = std::filesystem;
using glint::Colour;
using glint::Vec2f;

// Bumped when what a cached .tx holds changes, so that stale ones are not reused.
constexpr int kTxVersion = 1;

OIIO::TextureSystem& textureSystem() {
    static OIIO::TextureSystem* ts = [] {
        OIIO::TextureSystem* t = OIIO::TextureSystem::create(/*shared=*/true);
        // glTF's alpha is coverage: keep colours as written, not premultiplied on read.
        t->attribute("unassociatedalpha", 1);
        return t;
    }();
    return *ts;
}

// Not const: ImageBufAlgo::colorconvert takes it mutable (it caches processors).
OIIO::ColorConfig& colourConfig() {
    static OIIO::ColorConfig config(glint::dataDirectory() + "/ocio/config.ocio");
    return config;
}

uint64_t fnv1a(const std::string& s) {
    uint64_t h = 0xcbf29ce484222325ull;
    for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
    return h;
}

OIIO::TextureOpt::Wrap wrapMode(const glint::ParamDict& params, const char* name) {
    std::string w = params.getString(name);
    if (w == "repeat") return OIIO::TextureOpt::WrapPeriodic;
    if (w == "mirror") return OIIO::TextureOpt::WrapMirror;
    if (w == "clamp") return OIIO::TextureOpt::WrapClamp;
    if (w == "black") return OIIO::TextureOpt::WrapBlack;
    params.error(name, "must be \"repeat\", \"mirror\", \"clamp\" or \"black\", not \"" + w + "\"");
}

// The colour space the file's values are in, as named in Glint's config; empty for data and
// scene-linear files, which are not converted.
std::string sourceSpace(const glint::ParamDict& params, const OIIO::ImageSpec& spec) {
    std::string cs = params.getString("colour_space");
    if (cs == "auto") cs = spec.format.is_floating_point() ? "linear" : "sRGB";
    if (cs == "linear" || cs == "raw") return {};
    if (cs == "sRGB") return "sRGB - Texture";
    std::vector<std::string> names = colourConfig().getColorSpaceNames();
    if (std::find(names.begin(), names.end(), cs) == names.end())
        params.error("colour_space",
                     "\"" + cs + "\" is neither sRGB, linear, raw, auto nor a colour space of " +
                         "Glint's OpenColorIO config");
    return cs;
}

// The tiled, MIP-mapped, scene-linear copy of `file` that lookups read, made on first use.
std::string textureFile(const glint::ParamDict& params, const std::string& file, int* channels) {
    std::error_code ec;
    auto size = fs::file_size(file, ec);
    if (ec) params.error("file", "cannot read '" + file + "': " + ec.message());
    auto mtime = fs::last_write_time(file, ec).time_since_epoch().count();

    OIIO::ImageSpec readConfig;
    readConfig.attribute("oiio:UnassociatedAlpha", 1);
    OIIO::ImageBuf source(file, 0, 0, nullptr, &readConfig);
    if (!source.init_spec(file, 0, 0))
        params.error("file", "cannot read '" + file + "': " + source.geterror());
    *channels = source.spec().nchannels;
    std::string space = sourceSpace(params, source.spec());

    std::string key = fs::absolute(file).string() + "|" + std::to_string(size) + "|" +
                      std::to_string(mtime) + "|" + space + "|" + std::to_string(kTxVersion);
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a(key)));
    std::string stem = fs::path(file).stem().string();
    // Converted values go to OpenEXR, which stores half float (TIFF would widen it to float);
    // data keeps its own format in a TIFF .tx.
    std::string ext = space.empty() ? ".tx" : ".exr";
    fs::path target = fs::path(glint::cacheDirectory("textures")) / (stem + "-" + hash + ext);
    if (fs::exists(target, ec)) return target.string();

    // In float when converting: linearised values quantised back to the file's 8 bits would
    // lose the dark end, which is what the conversion is for.
    OIIO::TypeDesc readAs = space.empty() ? source.spec().format : OIIO::TypeDesc::FLOAT;
    if (!source.read(0, 0, true, readAs))
        params.error("file", "cannot read '" + file + "': " + source.geterror());
    OIIO::ImageBuf linear = source;
    OIIO::ImageSpec config;
    config.format = source.spec().format;
    if (!space.empty()) {
        linear = OIIO::ImageBufAlgo::colorconvert(source, space, "linear", /*unpremult=*/false, "",
                                                  "", &colourConfig());
        if (linear.has_error())
            params.error("colour_space", "converting '" + file + "': " + linear.geterror());
        // Linearised 8-bit values need more than 8 bits: half keeps the dark end.
        config.format = OIIO::TypeDesc::HALF;
    }
    config.tile_width = config.tile_height = 64;
    config.attribute("maketx:filtername", "box");
    config.attribute("oiio:UnassociatedAlpha", 1);
    // Written beside the target and renamed onto it, so that a render running at the same time
    // never reads half a file. The extension picks OpenImageIO's writer: keep it last.
    fs::path temporary = target;
    temporary.replace_extension(".tmp-" + std::to_string(getpid()) + ext);
    if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, linear,
                                          temporary.string(), config)) {
        fs::remove(temporary, ec);
        params.error("file", "cannot make a texture of '" + file + "': " + OIIO::geterror());
    }
    fs::rename(temporary, target, ec);
    if (ec) {
        fs::remove(temporary, ec);
        params.error("file", "cannot write the cached texture '" + target.string() + "'");
    }
    return target.string();
}

class Image final : public glint::Texture {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto t = std::make_unique<Image>();
        std::string file = params.getPath("file");
        std::string tx = textureFile(params, file, &t->channels_);
        OIIO::TextureSystem& ts = textureSystem();
        t->handle_ = ts.get_texture_handle(OIIO::ustring(tx));
        if (!t->handle_ || !ts.good(t->handle_))
            params.error("file", "OpenImageIO cannot open '" + tx + "': " + ts.geterror());
        t->options_.swrap = wrapMode(params, "wrap_u");
        t->options_.twrap = wrapMode(params, "wrap_v");
        std::string filter = params.getString("filter");
        if (filter == "smart")
            t->options_.interpmode = OIIO::TextureOpt::InterpSmartBicubic;
        else if (filter == "bilinear")
            t->options_.interpmode = OIIO::TextureOpt::InterpBilinear;
        else if (filter == "closest")
            t->options_.interpmode = OIIO::TextureOpt::InterpClosest;
        else
            params.error("filter",
                         "must be \"smart\", \"bilinear\" or \"closest\", not \"" + filter + "\"");
        // Channels the file lacks read as 1: an RGB file is opaque.
        t->options_.fill = 1;

        auto pair = [&](const char* name) {
            std::vector<float> v = params.getFloats(name);
            if (v.size() != 2 || !std::isfinite(v[0]) || !std::isfinite(v[1]))
                params.error(name, "needs two finite numbers [u, v]");
            return Vec2f{v[0], v[1]};
        };
        Vec2f offset = pair("uv_offset"), scale = pair("uv_scale");
        float rotation = glint::radians(params.getFloat("uv_rotation"));
        if (!std::isfinite(rotation)) params.error("uv_rotation", "must be finite");
        // KHR_texture_transform: T * R * S with R = [cos sin; -sin cos] (rows), the rotation
        // counter-clockwise in an image whose v grows downwards.
        float c = std::cos(rotation), s = std::sin(rotation);
        t->m_[0][0] = c * scale.x;
        t->m_[0][1] = s * scale.y;
        t->m_[1][0] = -s * scale.x;
        t->m_[1][1] = c * scale.y;
        t->offset_ = offset;
        t->scale_ = params.getColour("scale");
        t->secondSet_ = params.getInt("uv_set") == 1;
        if (int set = params.getInt("uv_set"); set != 0 && set != 1)
            params.error("uv_set", "must be 0 or 1, not " + std::to_string(set));
        return t.release();
    }

    glint::Rgba eval(const glint::TextureQuery& q) const override {
        // Into the image's coordinates (t down), then through the transform.
        const Vec2f& at = secondSet_ ? q.uv1 : q.uv;
        const Vec2f& duvdx = secondSet_ ? q.duv1dx : q.duvdx;
        const Vec2f& duvdy = secondSet_ ? q.duv1dy : q.duvdy;
        Vec2f uv = apply({at.x, 1 - at.y}) + offset_;
        Vec2f dx = apply({duvdx.x, -duvdx.y}), dy = apply({duvdy.x, -duvdy.y});
        float out[4] = {0, 0, 0, 1};
        OIIO::TextureSystem& ts = textureSystem();
        // A copy per lookup: TextureSystem writes into the options it is handed.
        OIIO::TextureOpt options = options_;
        ts.texture(handle_, ts.get_perthread_info(), options, uv.x, uv.y, dx.x, dx.y, dy.x, dy.y, 4,
                   out);
        glint::Rgba v;
        // Grey files: one channel of value (and a second of alpha) stands for all three.
        if (channels_ <= 2)
            v = {Colour(out[0]), channels_ == 2 ? out[1] : 1.f};
        else
            v = {{out[0], out[1], out[2]}, channels_ >= 4 ? out[3] : 1.f};
        v.rgb = v.rgb * scale_;
        return v;
    }

  private:
    Vec2f apply(const Vec2f& d) const {
        return {m_[0][0] * d.x + m_[0][1] * d.y, m_[1][0] * d.x + m_[1][1] * d.y};
    }

    OIIO::TextureSystem::TextureHandle* handle_ = nullptr;
    OIIO::TextureOpt options_;
    int channels_ = 3;
    float m_[2][2] = {{1, 0}, {0, 1}};
    Vec2f offset_;
    Colour scale_{1, 1, 1};
    bool secondSet_ = false;
};

constexpr glint::ParamSpec kParams[] = {
    {"file", glint::ParamType::Path, nullptr, "any image OpenImageIO reads"},
    {"colour_space", glint::ParamType::String, "\"auto\"",
     "\"sRGB\", \"linear\", \"raw\", a colour space of Glint's OCIO config, or \"auto\""},
    {"wrap_u", glint::ParamType::String, "\"repeat\"",
     "\"repeat\", \"mirror\", \"clamp\", \"black\""},
    {"wrap_v", glint::ParamType::String, "\"repeat\"",
     "\"repeat\", \"mirror\", \"clamp\", \"black\""},
    {"filter", glint::ParamType::String, "\"smart\"", "\"smart\", \"bilinear\" or \"closest\""},
    {"uv_offset", glint::ParamType::FloatArray, "[0, 0]", "KHR_texture_transform offset"},
    {"uv_scale", glint::ParamType::FloatArray, "[1, 1]", "KHR_texture_transform scale"},
    {"uv_rotation", glint::ParamType::Float, "0", "KHR_texture_transform rotation, degrees"},
    {"scale", glint::ParamType::Colour, "[1, 1, 1]", "multiplies the colour"},
    {"uv_set", glint::ParamType::Int, "0", "0: uv, 1: the second set (uv1)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Texture, "image", "an image file through OpenImageIO's TextureSystem",
             kParams, Image::create)
