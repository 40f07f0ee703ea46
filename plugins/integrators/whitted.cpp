// SPDX-License-Identifier: Apache-2.0
/**
 * whitted — Whitted-style recursive ray tracer over POV-Ray's classic finish.
 *
 * | parameter  | type  | default             | meaning                                      |
 * |------------|-------|---------------------|----------------------------------------------|
 * | max_depth  | int   | 5                   | deepest ray level (camera rays are level 1), |
 * |            |       |                     | 1..64                                        |
 * | min_weight | float | 0.00392156862745098 | stop when a ray's accumulated weight falls   |
 * |            |       |                     | below this (1/255)                           |
 *
 * Local illumination: ambient, Lambert diffuse with brilliance, Phong and Blinn highlights, one
 * shadow ray per delta light (point, spot, directional: area and environment lights are the path
 * tracer's), which opaque occluders block and transmissive ones attenuate. Mirror reflection and
 * Snell refraction, with total internal reflection sending the transmitted share
 * into the reflected ray, and Fresnel weighting where the material asks for it. A ray that leaves
 * the scene returns the background; one that would exceed max_depth returns black (POV-Ray's
 * max_trace_level); one whose weight drops below min_weight is not traced (adc_bailout).
 */
#include <glint/glint.h>

#include <cmath>
#include <limits>
#include <memory>

namespace {

using glint::Colour;
using glint::Vec3f;

class Whitted final : public glint::Integrator {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto w = std::make_unique<Whitted>();
        w->maxDepth_ = params.getInt("max_depth");
        w->minWeight_ = params.getFloat("min_weight");
        if (w->maxDepth_ < 1 || w->maxDepth_ > 64)
            params.error("max_depth", "must be from 1 to 64");
        if (!(w->minWeight_ >= 0 && w->minWeight_ < 1))
            params.error("min_weight", "must be in [0, 1)");
        return w.release();
    }

    Colour radiance(const glint::Ray& ray, glint::TraceContext& ctx) const override {
        ++ctx.stats->camera;
        return trace(ray, ctx.cameraCone, 1, 1.f, ctx);
    }

  private:
    // `cone` is the ray's (glint/texture.h): mirror and refracted rays keep its spread and start
    // as wide as it has grown, so textures seen in a mirror are filtered as finely as the mirror
    // is sampled.
    Colour trace(const glint::Ray& ray, glint::RayCone cone, int depth, float weight,
                 glint::TraceContext& ctx) const {
        ctx.stats->maxDepth = std::max(ctx.stats->maxDepth, uint32_t(depth));
        const glint::SceneView& scene = *ctx.scene;
        glint::SurfaceHit hit;
        if (!scene.intersect(ray, std::numeric_limits<float>::infinity(), &hit))
            return scene.background(ray);
        glint::prepareHit(&hit, ray.d, cone);
        cone.width = cone.widthAt(hit.t);

        glint::ClassicFinish f = classicFinish(*hit.material, hit);
        Vec3f wo = -glint::normalize(ray.d);
        if (depth == 1 && ctx.aov) {
            ctx.aov->albedo = f.pigment;
            ctx.aov->normal = hit.ns;
            ctx.aov->depth = hit.t * glint::length(ray.d);
        }
        bool entering = glint::dot(wo, hit.ng) > 0;
        // Shade with the normal on the viewer's side: surfaces are two-sided for lighting.
        Vec3f n = glint::faceForward(hit.ns, wo);

        Colour L = f.pigment * scene.ambientLight() * f.ambient;
        for (const glint::Light* light : scene.lights()) L += direct(*light, hit, f, n, wo, ctx);

        Colour kr = f.reflection, kt = f.transmission;
        Vec3f wt;
        bool refracts = false;
        if (!kt.isBlack()) {
            float eta = entering ? f.ior : 1 / f.ior;  // n_transmitted / n_incident; outside is air
            float cosI = glint::dot(wo, n);
            refracts = glint::refract(wo, n, eta, &wt);
            // Without Fresnel, only total internal reflection moves light to the mirror ray.
            float F = refracts ? (f.fresnel ? glint::fresnelDielectric(cosI, eta) : 0.f) : 1.f;
            kr += kt * F;
            kt *= 1 - F;
        }
        if (depth < maxDepth_) {
            float reflectedWeight = weight * kr.maxComponent();
            if (reflectedWeight >= minWeight_ && reflectedWeight > 0) {
                ++ctx.stats->reflection;
                glint::Ray r = hit.spawnRay(glint::reflect(wo, n));
                L += kr * trace(r, cone, depth + 1, reflectedWeight, ctx);
            }
            float transmittedWeight = weight * kt.maxComponent();
            if (refracts && transmittedWeight >= minWeight_ && transmittedWeight > 0) {
                ++ctx.stats->refraction;
                glint::Ray r = hit.spawnRay(wt);
                L += kt * trace(r, cone, depth + 1, transmittedWeight, ctx);
            }
        }
        return L;
    }

    // Every material of Glint's has a classic finish; one that does not (an out-of-tree plugin)
    // is shaded as a matte surface of its normal-incidence albedo, from a fixed set of BSDF
    // samples, so that Whitted still renders it.
    static glint::ClassicFinish classicFinish(const glint::Material& m,
                                              const glint::SurfaceHit& hit) {
        if (const glint::ClassicShading* classic = m.classicShading()) return classic->classic(hit);
        glint::ClassicFinish f;
        constexpr int n = 4;
        for (int a = 0; a < n; ++a)
            for (int b = 0; b < n; ++b) {
                glint::BsdfSample bs;
                glint::Vec2f u{(a + 0.5f) / n, (b + 0.5f) / n};
                if (m.sample(hit, {0, 0, 1}, (a * n + b + 0.5f) / (n * n), u, &bs) && bs.pdf > 0)
                    f.pigment += bs.f * (glint::absCosTheta(bs.wi) / bs.pdf * (1.f / (n * n)));
            }
        f.diffuse = 1;
        f.ambient = 0;
        return f;
    }

    Colour direct(const glint::Light& light, const glint::SurfaceHit& hit,
                  const glint::ClassicFinish& f, const Vec3f& n, const Vec3f& wo,
                  glint::TraceContext& ctx) const {
        glint::LightSample ls;
        // Whitted shades with delta lights only (points, spots, directions, as POV-Ray's
        // light_source); area and environment lights reach it only as what rays see.
        if (!light.sample(hit.p, {0.5f, 0.5f}, &ls) || !ls.delta) return {};
        float cosL = glint::dot(n, ls.wi);
        if (cosL <= 0) return {};
        Colour Li = glint::shadowedRadiance(light, ls, hit, ctx);
        if (Li.isBlack()) return {};
        // brilliance 1 (the default) is plain Lambert: skip the pow.
        float diffuseCos = f.brilliance == 1 ? cosL : std::pow(cosL, f.brilliance);
        Colour c = f.pigment * Li * (f.diffuse * diffuseCos);
        if (f.phong > 0) {
            float cosR = glint::dot(glint::reflect(wo, n), ls.wi);
            if (cosR > 0) c += Li * (f.phong * std::pow(cosR, f.phongSize));
        }
        if (f.specular > 0) {
            Vec3f h = glint::normalize(ls.wi + wo);
            float cosH = glint::dot(n, h);
            if (cosH > 0) c += Li * (f.specular * std::pow(cosH, 1 / f.roughness));
        }
        return c;
    }

    int maxDepth_ = 5;
    float minWeight_ = 1.f / 255;
};

constexpr glint::ParamSpec kParams[] = {
    {"max_depth", glint::ParamType::Int, "5", "deepest ray level; camera rays are level 1"},
    {"min_weight", glint::ParamType::Float, "0.00392156862745098",
     "stop when a ray's accumulated weight falls below this (1/255)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Integrator, "whitted", "Whitted ray tracer (POV-Ray classic finish)",
             kParams, Whitted::create)
