// SPDX-License-Identifier: Apache-2.0
/**
 * environment — light arriving from every direction at infinity: one radiance, or an
 * equirectangular (latitude-longitude) image of it.
 *
 * | parameter | type   | default      | meaning                                             |
 * |-----------|--------|--------------|-----------------------------------------------------|
 * | colour    | colour | [1, 1, 1]    | radiance from every angle; multiplies the map       |
 * | intensity | float  | 1            | multiplier of colour (> 0)                          |
 * | file      | path   | ""           | equirectangular map: a float image OpenImageIO      |
 * |           |        |              | reads (OpenEXR, Radiance HDR, float TIFF); "": none |
 * | rotation  | float  | 0            | turns the map about +Y, degrees (right-handed)      |
 * | sampling  | string | "importance" | "importance" (by the map's luminance) or "uniform"  |
 * |           |        |              | (over the sphere): a measurement aid, both converge |
 * | texture   | texture | null        | radiance by direction: the texture looked up at the |
 * |           |        |              | unit direction taken as a point (POV-Ray's          |
 * |           |        |              | sky_sphere); times colour; not with `file`          |
 *
 * The radiance is file × colour × intensity, or colour × intensity without a file. A ray that
 * leaves the scene sees it (the path tracer weights what it sees against sampling it, and the
 * scene's background is not added where an environment is).
 *
 * Map convention (Mitsuba 3's, for a +Y-up world): image column u and row v in [0, 1), v = 0 at
 * the top, give phi = 2 pi u and theta = pi v, and the direction
 *     (x, y, z) = (sin phi sin theta, cos theta, -cos phi sin theta),
 * so u = atan2(x, -z) / (2 pi) and v = acos(y) / pi: the top row is +Y (up), the bottom row -Y,
 * the image's centre looks along +Z, a quarter of the way from the left edge along +X, three
 * quarters along -X, and the left and right edges meet at -Z. Seen from inside the sphere the
 * image is not mirrored. `rotation` turns the map's directions by that many degrees about +Y
 * (90: the image's centre looks along +X), then the world-to-render transform applies (a
 * translation, which leaves directions as they are). Each pixel is a constant radiance over its
 * patch of the sphere (no filtering), so what sampling and lookup see is exactly one function.
 *
 * With a `texture` (a solid texture such as `pattern`, evaluated in the world space its own
 * transform gives), the radiance along a unit world direction d is the texture's colour at the
 * point d times colour x intensity, as POV-Ray colours its sky_sphere (the pigment at the ray's
 * direction); it is sampled uniformly over the sphere, and its power() is estimated from 1024
 * directions.
 *
 * Files are read once, whole, with OpenImageIO as float, and taken as scene-linear radiance
 * without any colour conversion; integer files (8- or 16-bit PNG, JPEG, ...) are refused, since
 * their values are display-referred and clip at 1 where a sky's sun does not: convert them, e.g.
 * `oiiotool in.png --colorconvert sRGB linear -d half -o out.exr`. One- or two-channel files
 * are grey (their first channel); otherwise the first three channels are RGB and the rest
 * (alpha) is ignored. Negative values count as zero; NaN or infinite ones are an error.
 *
 * Sampling: without a file, uniformly over the sphere (for a constant radiance every direction
 * is as bright as every other, and the BSDF's own sampling covers what the cosine favours,
 * through MIS). With a file, by a piecewise-constant 2D distribution over the pixels
 * (common/distribution_2d.h): a row by its summed weight, a pixel in it by its weight, a point
 * uniformly inside the pixel, each pixel weighted by its luminance times the sine of its row
 * centre's theta (the solid angle a pixel covers). The density per unit solid angle is then
 * pdf_uv / (2 pi^2 sin theta), zero at the poles themselves. "uniform" samples a map over the
 * sphere instead, to compare the two.
 *
 * power(): pbrt-v4's Phi of an infinite light: the luminance integrated over the sphere of
 * directions (pixels weighted by their exact solid angle), through the disc of the scene's
 * bounding sphere, pi r^2; for a constant radiance L that is 4 pi L pi r^2.
 */
#include <glint/glint.h>

#include "common/distribution_2d.h"

#include <OpenImageIO/imagebuf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace {

using glint::Colour;
using glint::Vec3f;

constexpr float kInvFourPi = 1 / (4 * glint::kPi);

// A row-major 3x3 linear map, applied in float (directions need no double).
struct Linear3 {
    float m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    static Linear3 of(const glint::Matrix4& a) {
        Linear3 l;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) l.m[i][j] = float(a.m[i][j]);
        return l;
    }
    Vec3f operator()(const Vec3f& v) const {
        return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
                m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
                m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
    }
};

Vec3f uniformSphere(glint::Vec2f u) {
    float z = 1 - 2 * u.x;
    float r = std::sqrt(std::max(0.f, 1 - z * z));
    float phi = 2 * glint::kPi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

class EnvironmentLight final : public glint::Light {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto l = std::make_unique<EnvironmentLight>();
        Colour colour = params.getColour("colour");
        float intensity = params.getFloat("intensity");
        if (!(colour.r >= 0 && colour.g >= 0 && colour.b >= 0) ||
            !std::isfinite(colour.maxComponent()))
            params.error("colour", "must be finite and not negative");
        if (!(intensity > 0) || !std::isfinite(intensity))
            params.error("intensity", "must be positive and finite");
        l->radiance_ = colour * intensity;
        if (!std::isfinite(l->radiance_.maxComponent()))
            params.error("intensity", "colour times intensity overflows");

        std::string file = params.getPath("file");
        l->texture_ = params.getTexture("texture");
        if (l->texture_) {
            if (!file.empty()) params.error("texture", "give a texture or a file, not both");
            l->renderFromWorld_ = params.renderFromWorld();
            l->worldFromRender_ = Linear3::of(l->renderFromWorld_.inverseMatrix());
        }
        float rotation = params.getFloat("rotation");
        if (!std::isfinite(rotation)) params.error("rotation", "must be finite");
        std::string sampling = params.getString("sampling");
        if (sampling == "importance")
            l->importance_ = true;
        else if (sampling == "uniform")
            l->importance_ = false;
        else
            params.error("sampling",
                         "must be \"importance\" or \"uniform\", not \"" + sampling + "\"");
        if (file.empty()) return l.release();

        glint::Transform renderFromMap =
            params.renderFromWorld() * glint::Transform::rotate(rotation, {0, 1, 0});
        l->renderFromMap_ = Linear3::of(renderFromMap.matrix());
        l->mapFromRender_ = Linear3::of(renderFromMap.inverseMatrix());
        l->readMap(params, file);
        return l.release();
    }

    bool sample(const Vec3f& p, glint::Vec2f u, glint::LightSample* s) const override {
        s->distance = std::numeric_limits<float>::infinity();
        s->delta = false;
        if (texture_) {
            s->wi = uniformSphere(u);
            s->radiance = lookupTexture(s->wi);
            s->pdf = kInvFourPi;
            return true;
        }
        if (!hasMap()) {
            s->wi = uniformSphere(u);
            s->radiance = radiance_;
            s->pdf = kInvFourPi;
            return true;
        }
        if (importance_) {
            glint::Vec2f uv = distribution_.sample(u);
            float theta = glint::kPi * uv.y, phi = 2 * glint::kPi * uv.x;
            float sinTheta = std::sin(theta);
            if (!(sinTheta > 0)) return false;
            Vec3f dMap{std::sin(phi) * sinTheta, std::cos(theta), -std::cos(phi) * sinTheta};
            s->wi = glint::normalize(renderFromMap_(dMap));
        } else {
            s->wi = uniformSphere(u);
        }
        // Radiance and density from the direction itself, as radiance() and pdf() compute them:
        // the three agree exactly, even where rounding moves a point across a pixel's edge.
        s->radiance = lookup(s->wi);
        s->pdf = pdf(p, s->wi);
        return s->pdf > 0;
    }

    float pdf(const Vec3f&, const Vec3f& wi) const override {
        if (!hasMap() || !importance_) return kInvFourPi;
        Vec3f d = glint::normalize(mapFromRender_(wi));
        float y = std::clamp(d.y, -1.f, 1.f);
        float sinTheta = std::sqrt(std::max(0.f, 1 - y * y));
        if (!(sinTheta > 0)) return 0;
        float pdfUv = distribution_.pdf(uvOf(d));
        return pdfUv / (2 * glint::kPi * glint::kPi * sinTheta);
    }

    bool isInfinite() const override { return true; }
    Colour radiance(const glint::Ray& ray) const override {
        if (texture_) return lookupTexture(glint::normalize(ray.d));
        return hasMap() ? lookup(glint::normalize(ray.d)) : radiance_;
    }

    float power(const glint::Bounds3f& sceneBounds) const override {
        float radius = 0;
        if (!sceneBounds.empty()) radius = glint::length(sceneBounds.upper - sceneBounds.lower) / 2;
        float sphereIntegral = hasMap()   ? float(luminanceIntegral_)
                               : texture_ ? textureLuminanceIntegral()
                                          : 4 * glint::kPi * glint::luminance(radiance_);
        return glint::kPi * radius * radius * sphereIntegral;
    }

  private:
    bool hasMap() const { return width_ > 0; }

    // The texture's radiance along a unit render-space direction: looked up at the world
    // direction taken as a world point, which the texture maps into its own space.
    Colour lookupTexture(const Vec3f& wi) const {
        glint::Vec3d dWorld(worldFromRender_(wi));
        glint::TextureQuery q;
        q.p = Vec3f(renderFromWorld_.point(dWorld));
        Colour c = texture_->eval(q).rgb;
        c = Colour{std::max(c.r, 0.f), std::max(c.g, 0.f), std::max(c.b, 0.f)} * radiance_;
        return std::isfinite(c.maxComponent()) ? c : Colour{};
    }

    // The luminance over the sphere, by a Fibonacci lattice of directions (equal areas): an
    // estimate, which is all choosing lights by power needs.
    float textureLuminanceIntegral() const {
        constexpr int kDirections = 1024;
        double sum = 0;
        for (int i = 0; i < kDirections; ++i) {
            float z = 1 - (2 * float(i) + 1) / float(kDirections);
            float r = std::sqrt(std::max(0.f, 1 - z * z));
            float phi = 2.39996323f * float(i);  // the golden angle
            sum += glint::luminance(lookupTexture({r * std::cos(phi), r * std::sin(phi), z}));
        }
        return float(4 * glint::kPiD * sum / kDirections);
    }

    // Map space direction (unit) to the image's (u, v) in [0, 1)^2.
    static glint::Vec2f uvOf(const Vec3f& d) {
        float u = std::atan2(d.x, -d.z) * (1 / (2 * glint::kPi));
        if (u < 0) u += 1;
        if (!(u < 1)) u = 0;  // -0 + 1 rounding, or +-pi exactly
        float v = std::acos(std::clamp(d.y, -1.f, 1.f)) * (1 / glint::kPi);
        return {u, std::min(v, std::nextafter(1.f, 0.f))};
    }

    // The map's radiance along a unit render-space direction.
    Colour lookup(const Vec3f& wi) const {
        glint::Vec2f uv = uvOf(glint::normalize(mapFromRender_(wi)));
        int x = std::clamp(int(uv.x * float(width_)), 0, width_ - 1);
        int y = std::clamp(int(uv.y * float(height_)), 0, height_ - 1);
        return pixels_[size_t(y) * size_t(width_) + size_t(x)];
    }

    void readMap(const glint::ParamDict& params, const std::string& file) {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(file, ec))
            params.error("file", "'" + file + "' is not a readable file");
        OIIO::ImageBuf buf(file);
        if (!buf.init_spec(file, 0, 0))
            params.error("file", "cannot read '" + file + "': " + buf.geterror());
        const OIIO::ImageSpec& spec = buf.spec();
        OIIO::TypeDesc::BASETYPE base = OIIO::TypeDesc::BASETYPE(spec.format.basetype);
        if (base != OIIO::TypeDesc::FLOAT && base != OIIO::TypeDesc::HALF &&
            base != OIIO::TypeDesc::DOUBLE)
            params.error("file", "'" + file + "' holds " + std::string(spec.format.c_str()) +
                                     " values; an environment map must be a float image "
                                     "(OpenEXR, Radiance HDR) of scene-linear radiance");
        int w = spec.width, h = spec.height, nc = spec.nchannels;
        if (w < 1 || h < 1 || nc < 1) params.error("file", "'" + file + "' has no pixels");
        if (!buf.read(0, 0, /*force=*/true, OIIO::TypeDesc::FLOAT))
            params.error("file", "cannot read '" + file + "': " + buf.geterror());
        std::vector<float> data(size_t(w) * size_t(h) * size_t(nc));
        if (!buf.get_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, data.data()))
            params.error("file", "cannot read '" + file + "': " + buf.geterror());

        width_ = w;
        height_ = h;
        pixels_.resize(size_t(w) * size_t(h));
        std::vector<float> weight(pixels_.size());
        double integral = 0;
        for (int y = 0; y < h; ++y) {
            // The row's solid angle per pixel, exactly, and the sine at its centre for sampling.
            double theta0 = glint::kPiD * y / h, theta1 = glint::kPiD * (y + 1) / h;
            double solidAngle = 2 * glint::kPiD / w * (std::cos(theta0) - std::cos(theta1));
            float sinCentre = float(std::sin(glint::kPiD * (y + 0.5) / h));
            for (int x = 0; x < w; ++x) {
                size_t i = size_t(y) * size_t(w) + size_t(x);
                const float* px = &data[i * size_t(nc)];
                Colour c = nc >= 3 ? Colour{px[0], px[1], px[2]} : Colour{px[0]};
                if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b)) {
                    char where[64];
                    std::snprintf(where, sizeof where, " (%d, %d)", x, y);
                    params.error("file", "'" + file + "' has a NaN or infinite pixel at" + where);
                }
                c = Colour{std::max(c.r, 0.f), std::max(c.g, 0.f), std::max(c.b, 0.f)} * radiance_;
                if (!std::isfinite(c.maxComponent()))
                    params.error("intensity", "the map times colour times intensity overflows");
                pixels_[i] = c;
                float lum = glint::luminance(c);
                weight[i] = lum * sinCentre;
                integral += double(lum) * solidAngle;
            }
        }
        luminanceIntegral_ = integral;
        distribution_ = glint::lights::Distribution2D(weight, w, h);
    }

    Colour radiance_;  // colour * intensity
    bool importance_ = true;
    int width_ = 0, height_ = 0;
    std::vector<Colour> pixels_;  // row-major, top row first, times radiance_
    glint::lights::Distribution2D distribution_;
    double luminanceIntegral_ = 0;  // of the map's luminance over the sphere, per steradian
    Linear3 renderFromMap_, mapFromRender_;
    const glint::Texture* texture_ = nullptr;
    glint::Transform renderFromWorld_;
    Linear3 worldFromRender_;
};

constexpr glint::ParamSpec kParams[] = {
    {"colour", glint::ParamType::Colour, "[1, 1, 1]", "radiance from every angle (times the map)"},
    {"intensity", glint::ParamType::Float, "1", "multiplier of colour"},
    {"file", glint::ParamType::Path, "\"\"", "equirectangular float map (EXR, HDR); \"\": none"},
    {"rotation", glint::ParamType::Float, "0", "turns the map about +Y, degrees"},
    {"sampling", glint::ParamType::String, "\"importance\"",
     "importance (by luminance) or uniform (a measurement aid)"},
    {"texture", glint::ParamType::Texture, "null",
     "radiance by direction, looked up at the unit direction (POV-Ray's sky_sphere)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Light, "environment",
             "light from every direction: uniform, or an equirectangular image", kParams,
             EnvironmentLight::create)
