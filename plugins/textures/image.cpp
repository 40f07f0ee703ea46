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
 * |              |         |          | (ACES2065-1), "auto": sRGB for 8- and 16-bit       |
 * |              |         |          | integer files, linear for float ones, or "file":   |
 * |              |         |          | a PNG's gAMA power law, else as auto               |
 * | wrap_u       | string  | "repeat" | outside [0, 1): "repeat", "mirror", "clamp" or     |
 * |              |         |          | "black"                                            |
 * | wrap_v       | string  | "repeat" | the same across v                                  |
 * | filter       | string  | "smart"  | "smart" (bicubic when magnified), "bilinear",      |
 * |              |         |          | "closest" (glTF's NEAREST), or POV-Ray's           |
 * |              |         |          | interpolate 4 and 3: "normalized_distance",        |
 * |              |         |          | "catmull_rom"                                      |
 * | uv_offset    | float[] | [0, 0]   | KHR_texture_transform's offset                     |
 * | uv_scale     | float[] | [1, 1]   | its scale                                          |
 * | uv_rotation  | float   | 0        | its rotation, degrees, counter-clockwise           |
 * | scale        | colour  | [1,1,1]  | multiplies the colour (after conversion)           |
 * | uv_set       | int     | 0        | texture coordinates: 0 the hit's uv, 1 its second  |
 * |              |         |          | set (glTF's texCoord 1, a mesh's uvs1)             |
 * | exponent     | float   | 1        | the decoded colour is raised to it on load (alpha  |
 * |              |         |          | is not): POV-Ray's file and working gammas         |
 * | projection   | string  | "uv"     | "uv" (the hit's uv, through the transform above),  |
 * |              |         |          | or POV-Ray's image_map map_type: "planar" (0),     |
 * |              |         |          | "spherical" (1), "cylindrical" (2), "torus" (5)    |
 * | transform    | transform | []     | projections: world from the image's space (the     |
 * |              |         |          | pigment's and its object's transformations)        |
 * | uv_mapping   | bool    | false    | projections: project the point (u, v, 0) instead   |
 * |              |         |          | of the hit's position (POV-Ray's uv_mapping)       |
 * | once         | bool    | false    | projections: no repeats; outside the image the     |
 * |              |         |          | texture is clear (white, transmit 1)               |
 * | alpha        | string  | "coverage" | "coverage" (the file's alpha is Rgba's a) or     |
 * |              |         |          | "transmit" (POV-Ray's: 1 - alpha is transmit)      |
 * | filter_all   | float   | 0        | added to every texel's filter (POV-Ray's `filter   |
 * |              |         |          | all`)                                              |
 * | transmit_all | float   | 0        | added to every texel's transmit (`transmit all`)   |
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
 * texture_cache_mb bounds the memory its tile cache holds. colour_space "file" is what the file
 * says of itself, as POV-Ray 3.7 reads it: a PNG's gAMA chunk as that power law, else sRGB for
 * integer files and linear for float ones.
 *
 * POV-Ray's image_map lives here rather than in the `pattern` texture because it needs all of
 * this one's file handling (OpenImageIO's cache, colour conversion, MIP levels, wraps) and
 * none of the pattern's (noise, turbulence, colour maps); only where a hit lands in the image
 * is POV-Ray's. A projection other than "uv" takes the hit's position into the image's space
 * (the inverse of `transform`; with uv_mapping the point (u, v, 0)) and maps it as POV-Ray
 * 3.7's image_map does (its imageutil.cpp): planar takes x, y of the unit square, x to the
 * right and y up (the image's top row at y = 1), repeating unless `once`; spherical the
 * longitude about +y from +x towards +z and the latitude (v = 1/2 + asin(y / |p|) / pi);
 * cylindrical that longitude and y, repeating along y unless `once`; torus the longitude and
 * the angle about the tube of major radius 1. Outside a `once` image, and at the centre of
 * the spherical and cylindrical maps, the value is clear, as POV-Ray's. A projection is looked
 * up at a point of the finest level, as POV-Ray looks its images up (a hit carries no
 * footprint in the image's space; with uv_mapping the uv footprint would blur silhouettes
 * POV-Ray shows sharp), the footprint's filtering left to "uv"; "closest" is POV-Ray's default
 * (no interpolate), "bilinear" interpolate 2, and the other two are POV-Ray's weights of the
 * 2 x 2 and 4 x 4 texels around the point, fetched through the TextureSystem one by one, with
 * POV-Ray's wrap: around the image, or clamped to its edge with `once`.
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
using glint::Vec3d;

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
// scene-linear files, which are not converted. `power` gets the power law a "file" colour space
// decodes by (a PNG's gAMA), 1 otherwise.
std::string sourceSpace(const glint::ParamDict& params, const OIIO::ImageSpec& spec, float* power) {
    std::string cs = params.getString("colour_space");
    *power = 1;
    if (cs == "file") {
        float gamma = spec.get_float_attribute("oiio:Gamma", 0);
        if (gamma > 0 && std::isfinite(gamma)) {
            *power = gamma;
            return {};
        }
        cs = "auto";
    }
    if (cs == "auto") cs = spec.format.is_floating_point() ? "linear" : "sRGB";
    if (cs == "linear" || cs == "raw") return {};
    if (cs == "sRGB") return "sRGB - Texture";
    std::vector<std::string> names = colourConfig().getColorSpaceNames();
    if (std::find(names.begin(), names.end(), cs) == names.end())
        params.error("colour_space",
                     "\"" + cs + "\" is neither sRGB, linear, raw, auto, file nor a colour " +
                         "space of Glint's OpenColorIO config");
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
    float power = 1;
    std::string space = sourceSpace(params, source.spec(), &power);
    power *= params.getFloat("exponent");
    if (!(power > 0) || !std::isfinite(power)) params.error("exponent", "must be positive");
    // A power is applied in float and kept in half, as a conversion is.
    bool converted = !space.empty() || power != 1;

    std::string key = fs::absolute(file).string() + "|" + std::to_string(size) + "|" +
                      std::to_string(mtime) + "|" + space + "|" + std::to_string(power) + "|" +
                      std::to_string(kTxVersion);
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a(key)));
    std::string stem = fs::path(file).stem().string();
    // Converted values go to OpenEXR, which stores half float (TIFF would widen it to float);
    // data keeps its own format in a TIFF .tx.
    std::string ext = converted ? ".exr" : ".tx";
    fs::path target = fs::path(glint::cacheDirectory("textures")) / (stem + "-" + hash + ext);
    if (fs::exists(target, ec)) return target.string();

    // In float when converting: linearised values quantised back to the file's 8 bits would
    // lose the dark end, which is what the conversion is for.
    OIIO::TypeDesc readAs = converted ? OIIO::TypeDesc::FLOAT : source.spec().format;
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
    }
    if (power != 1) {
        // The colour channels only: alpha is coverage or transmit, never gamma-encoded.
        int colours = std::min(linear.nchannels(), linear.spec().alpha_channel >= 0 ? 3 : 4);
        if (linear.nchannels() == 2) colours = 1;
        std::vector<float> exponents(size_t(linear.nchannels()), 1.f);
        for (int c = 0; c < colours; ++c) exponents[size_t(c)] = power;
        linear = OIIO::ImageBufAlgo::pow(linear, exponents);
        if (linear.has_error())
            params.error("exponent", "converting '" + file + "': " + linear.geterror());
    }
    // Linearised 8-bit values need more than 8 bits: half keeps the dark end.
    if (converted) config.format = OIIO::TypeDesc::HALF;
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

enum class Projection { Uv, Planar, Spherical, Cylindrical, Torus };
// Interpolations the TextureSystem has not: POV-Ray's weights over texels fetched one by one.
enum class Gather { None, NormalizedDistance, CatmullRom };

// POV-Ray's longitude of (x, z) about +y, from +x towards +z, as a fraction of a turn in
// [0, 1); `len` is |(x, z)|, nonzero.
double longitude(double x, double z, double len) {
    if (z == 0) return x > 0 ? 0 : 0.5;
    double theta = std::acos(std::clamp(x / len, -1.0, 1.0));
    if (z < 0) theta = 2 * glint::kPiD - theta;
    return theta / (2 * glint::kPiD);
}

// Where POV-Ray 3.7's image_map puts the point `p` of the image's space, as (s, t) with t down
// from the image's top row; false where the image is clear (outside a `once` image, or where
// the map has no direction).
bool project(Projection projection, bool once, const Vec3d& p, double* s, double* t) {
    auto fraction = [](double x) { return x - std::floor(x); };
    switch (projection) {
        case Projection::Planar:
            if (once && (p.x < 0 || p.x > 1 || p.y < 0 || p.y > 1)) return false;
            *s = fraction(p.x);
            *t = 1 - fraction(p.y);
            return true;
        case Projection::Spherical: {
            double len = glint::length(p);
            if (len == 0) return false;
            Vec3d d = p / len;
            double around = std::sqrt(d.x * d.x + d.z * d.z);
            *s = around == 0 ? 0 : longitude(d.x, d.z, around);
            *t = 1 - (0.5 + std::asin(std::clamp(d.y, -1.0, 1.0)) / glint::kPiD);
            return true;
        }
        case Projection::Cylindrical: {
            if (once && (p.y < 0 || p.y > 1)) return false;
            double around = std::sqrt(p.x * p.x + p.z * p.z);
            if (around == 0) return false;
            *s = longitude(p.x, p.z, around);
            *t = 1 - fraction(p.y);
            return true;
        }
        case Projection::Torus: {
            // POV-Ray's torus map, of major radius 1 (its image's default gradient x).
            double around = std::sqrt(p.x * p.x + p.z * p.z);
            if (around == 0) return false;
            *s = longitude(p.x, p.z, around);
            double x = around - 1, tube = std::sqrt(x * x + p.y * p.y);
            if (tube == 0) return false;
            double phi = std::acos(std::clamp(-x / tube, -1.0, 1.0));
            if (p.y > 0) phi = 2 * glint::kPiD - phi;
            *t = 1 - phi / (2 * glint::kPiD);
            return true;
        }
        case Projection::Uv:
            break;
    }
    return false;
}

// POV-Ray's cubic weights of the four texels around fraction p (Keys' a = -1/2: Catmull-Rom).
void catmullRom(double p, double w[4]) {
    double q = 1 - p;
    w[0] = -0.5 * p * q * q;
    w[1] = 0.5 * q * (q * (3 * p + 1) + 1);
    w[2] = 0.5 * p * (p * (3 * q + 1) + 1);
    w[3] = -0.5 * q * p * p;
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
        int resolution[2] = {0, 0};
        if (!ts.get_texture_info(t->handle_, nullptr, 0, OIIO::ustring("resolution"),
                                 OIIO::TypeDesc(OIIO::TypeDesc::INT, 2), resolution) ||
            resolution[0] < 1 || resolution[1] < 1)
            params.error("file", "OpenImageIO gives no resolution for '" + tx + "'");
        t->width_ = resolution[0];
        t->height_ = resolution[1];

        std::string projection = params.getString("projection");
        if (projection == "uv")
            t->projection_ = Projection::Uv;
        else if (projection == "planar")
            t->projection_ = Projection::Planar;
        else if (projection == "spherical")
            t->projection_ = Projection::Spherical;
        else if (projection == "cylindrical")
            t->projection_ = Projection::Cylindrical;
        else if (projection == "torus")
            t->projection_ = Projection::Torus;
        else
            params.error("projection",
                         "must be \"uv\", \"planar\", \"spherical\", \"cylindrical\" or "
                         "\"torus\", not \"" +
                             projection + "\"");
        bool projected = t->projection_ != Projection::Uv;
        if (!projected)
            for (const char* key : {"transform", "uv_mapping", "once"})
                if (params.given(key))
                    params.error(key,
                                 "is for the projections (planar, spherical, cylindrical, "
                                 "torus), not \"uv\"");
        t->once_ = params.getBool("once");
        t->uvMapping_ = params.getBool("uv_mapping");
        glint::Transform worldFromImage = params.getTransform("transform");
        t->imageFromUv_ = worldFromImage.inverse();
        t->imageFromRender_ = t->imageFromUv_ * params.renderFromWorld().inverse();

        if (t->once_ && (params.given("wrap_u") || params.given("wrap_v")))
            params.error("once", "clamps the image to its edge: leave out wrap_u and wrap_v");
        t->options_.swrap = t->once_ ? OIIO::TextureOpt::WrapClamp : wrapMode(params, "wrap_u");
        t->options_.twrap = t->once_ ? OIIO::TextureOpt::WrapClamp : wrapMode(params, "wrap_v");
        std::string filter = params.getString("filter");
        if (filter == "smart")
            t->options_.interpmode = OIIO::TextureOpt::InterpSmartBicubic;
        else if (filter == "bilinear")
            t->options_.interpmode = OIIO::TextureOpt::InterpBilinear;
        else if (filter == "closest")
            t->options_.interpmode = OIIO::TextureOpt::InterpClosest;
        else if (filter == "normalized_distance")
            t->gather_ = Gather::NormalizedDistance;
        else if (filter == "catmull_rom")
            t->gather_ = Gather::CatmullRom;
        else
            params.error("filter",
                         "must be \"smart\", \"bilinear\", \"closest\", \"normalized_distance\" "
                         "or \"catmull_rom\", not \"" +
                             filter + "\"");
        // Channels the file lacks read as 1: an RGB file is opaque.
        t->options_.fill = 1;
        t->texelOptions_ = t->options_;
        t->texelOptions_.interpmode = OIIO::TextureOpt::InterpClosest;

        std::string alpha = params.getString("alpha");
        if (alpha != "coverage" && alpha != "transmit")
            params.error("alpha", "must be \"coverage\" or \"transmit\", not \"" + alpha + "\"");
        t->alphaTransmits_ = alpha == "transmit";
        t->filterAll_ = params.getFloat("filter_all");
        t->transmitAll_ = params.getFloat("transmit_all");
        if (!std::isfinite(t->filterAll_)) params.error("filter_all", "must be finite");
        if (!std::isfinite(t->transmitAll_)) params.error("transmit_all", "must be finite");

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
        const Vec2f& at = secondSet_ ? q.uv1 : q.uv;
        const Vec2f& duvdx = secondSet_ ? q.duv1dx : q.duvdx;
        const Vec2f& duvdy = secondSet_ ? q.duv1dy : q.duvdy;
        Vec2f st, dx, dy;
        if (projection_ == Projection::Uv) {
            // Into the image's coordinates (t down), then through the transform.
            st = apply({at.x, 1 - at.y}) + offset_;
            dx = apply({duvdx.x, -duvdx.y});
            dy = apply({duvdy.x, -duvdy.y});
        } else {
            Vec3d p = uvMapping_ ? imageFromUv_.point(Vec3d{at.x, at.y, 0})
                                 : imageFromRender_.point(Vec3d(q.p));
            double s = 0, t = 0;
            if (!project(projection_, once_, p, &s, &t)) return {glint::Colour(1), 1, 0, 1};
            // A point lookup, as POV-Ray's: its images are not filtered, and a silhouette's
            // wide uv footprint would blur what POV-Ray shows sharp.
            st = apply({float(s), float(t)}) + offset_;
        }
        float out[4] = {0, 0, 0, 1};
        if (gather_ == Gather::None) {
            OIIO::TextureSystem& ts = textureSystem();
            // A copy per lookup: TextureSystem writes into the options it is handed.
            OIIO::TextureOpt options = options_;
            ts.texture(handle_, ts.get_perthread_info(), options, st.x, st.y, dx.x, dx.y, dy.x,
                       dy.y, 4, out);
        } else {
            gatherAt(st, out);
        }
        glint::Rgba v;
        // Grey files: one channel of value (and a second of alpha) stands for all three.
        if (channels_ <= 2)
            v = {Colour(out[0]), channels_ == 2 ? out[1] : 1.f};
        else
            v = {{out[0], out[1], out[2]}, channels_ >= 4 ? out[3] : 1.f};
        v.rgb = v.rgb * scale_;
        if (alphaTransmits_) {
            v.transmit = 1 - v.a;
            v.a = 1;
        }
        v.filter += filterAll_;
        v.transmit += transmitAll_;
        return v;
    }

  private:
    Vec2f apply(const Vec2f& d) const {
        return {m_[0][0] * d.x + m_[0][1] * d.y, m_[1][0] * d.x + m_[1][1] * d.y};
    }

    // Texel (i, j) of the finest level, wrapped around the image as POV-Ray wraps it, or
    // clamped to its edge once.
    void texel(long i, long j, float out[4]) const {
        auto wrap = [&](long k, long n) {
            if (once_) return std::clamp(k, 0L, n - 1);
            k %= n;
            return k < 0 ? k + n : k;
        };
        i = wrap(i, width_);
        j = wrap(j, height_);
        OIIO::TextureSystem& ts = textureSystem();
        OIIO::TextureOpt options = texelOptions_;
        ts.texture(handle_, ts.get_perthread_info(), options, (float(i) + 0.5f) / float(width_),
                   (float(j) + 0.5f) / float(height_), 0, 0, 0, 0, 4, out);
    }

    // POV-Ray's Interp (normalized distance) and InterpolateBicubic at (s, t): its texel
    // coordinates shifted by half a texel, so that the integer part names the texel whose
    // centre is at or before the point, the fraction the way on to the next.
    void gatherAt(const Vec2f& st, float out[4]) const {
        double x = double(st.x) * width_ + 0.5, y = double(st.y) * height_ + 0.5;
        double fx = std::floor(x), fy = std::floor(y);
        long ix = long(fx), iy = long(fy);
        double p = x - fx, q = y - fy;
        double sum[4] = {0, 0, 0, 0};
        float v[4];
        auto add = [&](long i, long j, double w) {
            texel(i, j, v);
            for (int c = 0; c < 4; ++c) sum[c] += double(v[c]) * w;
        };
        if (gather_ == Gather::NormalizedDistance) {
            // Each of the four texels weighted by the inverse of its squared distance; on a
            // texel's centre, that texel alone (POV-Ray divides by zero there).
            if (p == 0 && q == 0) {
                add(ix - 1, iy - 1, 1);
            } else {
                double w[4] = {1 / ((1 - p) * (1 - p) + (1 - q) * (1 - q)),
                               1 / (p * p + (1 - q) * (1 - q)), 1 / ((1 - p) * (1 - p) + q * q),
                               1 / (p * p + q * q)};
                double total = w[0] + w[1] + w[2] + w[3];
                add(ix, iy, w[0] / total);
                add(ix - 1, iy, w[1] / total);
                add(ix, iy - 1, w[2] / total);
                add(ix - 1, iy - 1, w[3] / total);
            }
        } else {
            double wx[4], wy[4];
            catmullRom(p, wx);
            catmullRom(q, wy);
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) add(ix + i - 2, iy + j - 2, wx[i] * wy[j]);
        }
        for (int c = 0; c < 4; ++c) out[c] = float(sum[c]);
    }

    OIIO::TextureSystem::TextureHandle* handle_ = nullptr;
    OIIO::TextureOpt options_, texelOptions_;
    int channels_ = 3;
    long width_ = 1, height_ = 1;
    float m_[2][2] = {{1, 0}, {0, 1}};
    Vec2f offset_;
    Colour scale_{1, 1, 1};
    bool secondSet_ = false;
    Projection projection_ = Projection::Uv;
    Gather gather_ = Gather::None;
    bool once_ = false, uvMapping_ = false, alphaTransmits_ = false;
    float filterAll_ = 0, transmitAll_ = 0;
    glint::Transform imageFromRender_, imageFromUv_;
};

constexpr glint::ParamSpec kParams[] = {
    {"file", glint::ParamType::Path, nullptr, "any image OpenImageIO reads"},
    {"colour_space", glint::ParamType::String, "\"auto\"",
     "\"sRGB\", \"linear\", \"raw\", a colour space of Glint's OCIO config, \"auto\", \"file\""},
    {"wrap_u", glint::ParamType::String, "\"repeat\"",
     "\"repeat\", \"mirror\", \"clamp\", \"black\""},
    {"wrap_v", glint::ParamType::String, "\"repeat\"",
     "\"repeat\", \"mirror\", \"clamp\", \"black\""},
    {"filter", glint::ParamType::String, "\"smart\"",
     "\"smart\", \"bilinear\", \"closest\", \"normalized_distance\", \"catmull_rom\""},
    {"uv_offset", glint::ParamType::FloatArray, "[0, 0]", "KHR_texture_transform offset"},
    {"uv_scale", glint::ParamType::FloatArray, "[1, 1]", "KHR_texture_transform scale"},
    {"uv_rotation", glint::ParamType::Float, "0", "KHR_texture_transform rotation, degrees"},
    {"scale", glint::ParamType::Colour, "[1, 1, 1]", "multiplies the colour"},
    {"uv_set", glint::ParamType::Int, "0", "0: uv, 1: the second set (uv1)"},
    {"exponent", glint::ParamType::Float, "1", "the decoded colour to this power, on load"},
    {"projection", glint::ParamType::String, "\"uv\"",
     "\"uv\", or POV-Ray's \"planar\", \"spherical\", \"cylindrical\", \"torus\""},
    {"transform", glint::ParamType::Transform, "[]", "projections: world from the image's space"},
    {"uv_mapping", glint::ParamType::Bool, "false", "projections: project (u, v, 0), not the hit"},
    {"once", glint::ParamType::Bool, "false", "projections: no repeats, clear outside"},
    {"alpha", glint::ParamType::String, "\"coverage\"",
     "\"coverage\" (Rgba's a) or \"transmit\" (1 - alpha is transmit)"},
    {"filter_all", glint::ParamType::Float, "0", "added to every texel's filter"},
    {"transmit_all", glint::ParamType::Float, "0", "added to every texel's transmit"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Texture, "image", "an image file through OpenImageIO's TextureSystem",
             kParams, Image::create)
