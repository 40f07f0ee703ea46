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
 * Shades POV-Ray 3.7's classic finish as POV-Ray's tracer does, term for term:
 *  - local terms: pigment * (ambient * ambient_light + emission) and the Lambert term (with
 *    brilliance) are scaled by the opacity 1 - filter - transmit; the Phong and Blinn highlights
 *    are not, and `metallic` tints them towards the pigment by POV-Ray's empirical Fresnel curve.
 *    One shadow ray per delta light (point, spot, directional: area and environment lights are
 *    the path tracer's), or one per point of a POV-Ray area_light's grid that POV-Ray's adaptive
 *    walk visits (glint/area_grid.h); it keeps filter * pigment + transmit (+ transmission) of the
 * light at each surface it crosses, so coloured glass casts coloured shadows and opaque surfaces
 * block.
 *  - what passes through, P = filter * pigment + transmit + transmission, times 1 - reflection
 *    with conserve_energy, is traced on when POV-Ray's greyscale of P exceeds min_weight, with
 *    weight max(P): refracted by the ratio of indices, straight on where it is 1. A ray leaving
 *    an interior is faded by fade_distance / fade_power / fade_colour over its length inside.
 *    Total internal reflection traces the mirror ray instead and adds it unfiltered (and the
 *    mirror term below is skipped), as POV-Ray does.
 *  - reflection: reflection_min to reflection_max by (1 - cos)^reflection_falloff or, with
 *    reflection_fresnel, by the Fresnel term of ior; tinted by reflection_metallic; the reflected
 *    colour raised to 1 / reflection_exponent. Its ray carries the weight POV-Ray gives it: the
 *    larger of max(reflection_min) and max(reflection_max) without Fresnel, max of the blend
 *    with it.
 *    Glint's `fresnel` moves the Fresnel share of `transmission` to the same mirror ray.
 *  - layered textures (a material whose ClassicShading::layered() is true: `layered`, `blend`)
 *    are shaded as POV-Ray 3.7's ComputeLightedTexture shades them: classicLayers() gives
 *    weighted stacks of layers, top first, each layer with its own finish and shading normal.
 *    Each layer's local terms above are scaled by F, the product of what the layers above it let
 *    through (P of each, with its conserve_energy), and the layers stop after the first below
 *    which POV-Ray's greyscale of F falls to min_weight; one ray passes through with weight
 *    max(F) about the top layer's normal and interior, filtered by the final F; each layer's
 *    mirror ray about its own normal adds its reflection unscaled (POV-Ray does not dim it by
 *    the layers above) but carries the weight of what reaches the layer, and total internal
 *    reflection skips the mirror rays of the layers whose normal is the top one's. The stacks
 *    (a texture_map's entries) are each shaded so, with the ray's whole weight, and summed by
 *    their weights. A single layer is exactly the classic finish above.
 * A ray that leaves the scene returns what the scene's lights at infinity show along it (an
 * `environment`: POV-Ray's sky_sphere), or the background when it has none. Levels are POV-Ray's
 * max_trace_level: camera rays are level 1, reflected and refracted rays one level more, a ray
 * passing straight through an index-1 surface stays on its level (POV-Ray continues it), and a ray
 * beyond max_depth returns black. A ray whose weight is below min_weight (adc_bailout) is not
 * traced. Shadow rays are faded inside interiors too, as POV-Ray fades them: when some material of
 * the scene fades (SceneView::materials), every shadow ray that reaches its light is walked again,
 * crossing by crossing; scenes without fading interiors skip the walk. Not modelled: POV-Ray's fake
 * caustics and dispersion.
 */
#include "../materials/common/classic_terms.h"

#include <glint/glint.h>

#include <algorithm>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace {

using glint::Colour;
using glint::Vec3f;
namespace gm = glint::materials;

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

    // The shadow-fade walk costs about 40% of a scene's trace: only scenes that fade pay it.
    void prepare(const glint::SceneView& scene) override {
        infinite_.clear();
        for (const glint::Light* l : scene.lights())
            if (l->isInfinite()) infinite_.push_back(l);
        shadowsFade_ = false;
        for (const glint::Material* m : scene.materials()) {
            const glint::ClassicShading* classic = m ? m->classicShading() : nullptr;
            if (!classic) continue;
            // Fade distance and power are per material, not per hit: any hit tells.
            glint::ClassicFinish f = classic->classic(glint::SurfaceHit{});
            if (f.fadeDistance > 0 && f.fadePower > 0) shadowsFade_ = true;
        }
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
        if (!scene.intersect(ray, std::numeric_limits<float>::infinity(), &hit)) {
            if (infinite_.empty()) return scene.background(ray);
            Colour sky;
            for (const glint::Light* l : infinite_) sky += l->radiance(ray);
            return sky;
        }
        // POV-Ray turns the surface's normal towards the ray before a normal pattern bends it,
        // and shades with the bent normal as it comes out, even where the bending turned it away
        // from the viewer: the side is taken from the normal before the material bends it.
        Surface s{hit, ray, {}, {}, 1.f, false, cone, depth, weight};
        s.side = glint::dot(hit.ns, ray.d) > 0 ? -1.f : 1.f;
        s.raw = hit.ns * s.side;
        Vec3f unbent = hit.ns;
        glint::prepareHit(&hit, ray.d, cone);
        s.cone.width = cone.widthAt(hit.t);
        s.wo = -glint::normalize(ray.d);
        s.entering = glint::dot(s.wo, hit.ng) > 0;

        const glint::ClassicShading* classic = hit.material->classicShading();
        if (!classic || !classic->layered()) {
            glint::ClassicLayer one{classicFinish(*hit.material, hit), hit.ns};
            recordAov(s, one.finish, ctx);
            return shadeStack(s, &one, 1, ctx);
        }
        // POV-Ray's layered textures and texture_map: each texture's stack of layers is shaded
        // in full, reflected and refracted rays included, and the results are blended.
        LevelScratch level;
        glint::ClassicLayers& layers = level.layers();
        layers.clear();
        classic->classicLayers(hit, unbent, 1.f, &layers);
        if (layers.layers.empty()) return {};
        recordAov(s, layers.layers.front().finish, ctx);
        Colour L;
        for (const glint::ClassicLayers::Stack& stack : layers.stacks)
            if (stack.end > stack.begin)
                L += shadeStack(s, &layers.layers[stack.begin], stack.end - stack.begin, ctx) *
                     stack.weight;
        return L;
    }

    // A hit and the ray that found it, as every layer of its texture sees them.
    struct Surface {
        const glint::SurfaceHit& hit;
        const glint::Ray& ray;
        Vec3f wo;    // towards the viewer
        Vec3f raw;   // the shading normal before the material bent it, turned to the viewer
        float side;  // -1 where the ray hits the back of the shading normal
        bool entering;
        glint::RayCone cone;  // the ray's, as wide as at the hit
        int depth;
        float weight;
    };

    // One ClassicLayers per nesting of trace() on each thread: a layered hit reuses the storage
    // of the last one at its level, and the levels below keep theirs while it recurses.
    class LevelScratch {
      public:
        LevelScratch() { ++level(); }
        ~LevelScratch() { --level(); }
        LevelScratch(const LevelScratch&) = delete;
        LevelScratch& operator=(const LevelScratch&) = delete;
        glint::ClassicLayers& layers() {
            thread_local std::vector<std::unique_ptr<glint::ClassicLayers>> pool;
            while (pool.size() < level()) pool.push_back(std::make_unique<glint::ClassicLayers>());
            return *pool[level() - 1];
        }

      private:
        static size_t& level() {
            thread_local size_t n = 0;
            return n;
        }
    };

    static void recordAov(const Surface& s, const glint::ClassicFinish& f,
                          glint::TraceContext& ctx) {
        if (s.depth != 1 || !ctx.aov) return;
        ctx.aov->albedo = f.pigment;
        ctx.aov->normal = s.hit.ns;
        ctx.aov->depth = s.hit.t * glint::length(s.ray.d);
    }

    // What one layer reflects and lets through, seen from the viewer with its own normal.
    struct LayerTerms {
        Vec3f n;  // the layer's shading normal, turned to the viewer
        float cosI;
        gm::Reflectivity refl;
        Colour kr;    // Glint's Fresnel share of the layer's transmission, sent to its mirror ray
        Colour pass;  // what the layer lets through (POV-Ray's filter * pigment + transmit)
    };

    LayerTerms layerTerms(const Surface& s, const glint::ClassicLayer& layer) const {
        const glint::ClassicFinish& f = layer.finish;
        LayerTerms t;
        // Shade with the normal on the viewer's side: surfaces are two-sided for lighting.
        t.n = layer.ns * s.side;
        t.cosI = glint::dot(s.wo, t.n);
        t.refl = gm::reflectivity(f, t.cosI, s.entering);
        if (f.reflectionMetallic != 0) {
            float k = f.reflectionMetallic * (1 - gm::metallicFresnel(t.cosI));
            t.refl.colour *= gm::oneMinus(gm::oneMinus(f.pigment) * k);
        }
        Colour kt = f.transmission;
        if (f.fresnel && !kt.isBlack()) {
            float eta = s.entering ? f.ior : 1 / f.ior;
            Vec3f wt;
            if (glint::refract(s.wo, t.n, eta, &wt)) {
                float F = glint::fresnelDielectric(t.cosI, eta);
                t.kr = kt * F;
                kt *= 1 - F;
            }
        }
        t.pass = f.pigment * f.filter + Colour(f.transmit) + kt;
        if (f.conserveEnergy) {
            Colour keep = gm::oneMinus(t.refl.colour);
            t.pass *= Colour(std::max(0.f, keep.r), std::max(0.f, keep.g), std::max(0.f, keep.b));
        }
        return t;
    }

    // POV-Ray's ComputeLightedTexture over one texture's layers, top first: each layer's own
    // terms, dimmed by what the layers above let through (`filter`), until that falls to
    // min_weight; one refracted ray through all of them with the top layer's normal and
    // interior, filtered by them all; each layer's mirror ray with its own normal, at the full
    // strength of its reflection (POV-Ray does not dim it by the layers above) but the weight
    // of what reaches it. A single layer is the classic finish shaded term for term.
    Colour shadeStack(const Surface& s, const glint::ClassicLayer* layers, uint32_t count,
                      glint::TraceContext& ctx) const {
        const glint::SceneView& scene = *ctx.scene;
        const glint::SurfaceHit& hit = s.hit;
        Colour L;
        Colour filter(1);
        uint32_t used = 0;
        for (; used < count; ++used) {
            const glint::ClassicFinish& f = layers[used].finish;
            LayerTerms t = layerTerms(s, layers[used]);
            // POV-Ray lets filter + transmit exceed 1; a negative opacity would subtract light.
            float opacity = std::max(0.f, 1 - f.filter - f.transmit);
            Colour local = f.pigment * (f.ambient * scene.ambientLight() + f.emission) * opacity;
            for (const glint::Light* light : scene.lights())
                local += direct(*light, hit, f, t.n, s.wo, opacity, ctx);
            L += local * filter;
            filter *= t.pass;
            if (!(std::min(1.f, gm::povGreyscale(filter)) > minWeight_)) {
                ++used;
                break;
            }
        }

        const glint::ClassicFinish& top = layers[0].finish;
        Vec3f n = layers[0].ns * s.side;
        float eta =
            s.entering ? top.ior : 1 / top.ior;  // n_transmitted / n_incident; outside is air
        Vec3f wt;
        bool refracts = glint::refract(s.wo, n, eta, &wt);
        bool tir = false;
        bool canRecurse = s.depth < maxDepth_;
        if (std::min(1.f, gm::povGreyscale(filter)) > minWeight_ && !filter.isBlack()) {
            float passWeight = s.weight * filter.maxComponent();
            Colour through;
            if (canRecurse && passWeight >= minWeight_) {
                glint::Ray r = hit.spawnRay(refracts ? wt : mirror(s.wo, n, s.raw));
                if (refracts) {
                    ++ctx.stats->refraction;
                } else {
                    ++ctx.stats->reflection;
                    tir = true;
                }
                // POV-Ray continues a ray through an index-1 surface on the same level.
                int next = refracts && eta == 1 ? s.depth : s.depth + 1;
                through = trace(r, s.cone, next, passWeight, ctx);
            } else {
                tir = !refracts;
            }
            if (!s.entering) through *= gm::interiorFade(top, hit.t * glint::length(s.ray.d));
            L += tir ? through : through * filter;
        }
        if (!canRecurse) return L;

        // Each layer's mirror ray, weighted by what the layers above it let through. After
        // total internal reflection POV-Ray adds no mirror term about the top layer's normal.
        Colour above(1);
        float reach = 1;  // POV-Ray's greyscale of `above`, at most 1
        for (uint32_t i = 0; i < used; ++i) {
            LayerTerms t = layerTerms(s, layers[i]);
            float layerReach = reach;
            above *= t.pass;
            reach = std::min(1.f, gm::povGreyscale(above));
            if (tir && t.n == n) continue;
            if (t.refl.colour.isBlack() && t.kr.isBlack()) continue;
            float reflectedWeight =
                s.weight * layerReach * std::max(t.refl.weight, t.kr.maxComponent());
            if (!(reflectedWeight >= minWeight_ && reflectedWeight > 0)) continue;
            ++ctx.stats->reflection;
            glint::Ray r = hit.spawnRay(mirror(s.wo, t.n, s.raw));
            Colour c = trace(r, s.cone, s.depth + 1, reflectedWeight, ctx);
            // POV-Ray's `exponent e` raises the reflected colour to 1 / e.
            float power = 1 / layers[i].finish.reflectionExponent;
            Colour raised = power == 1 ? c
                                       : Colour(std::pow(std::max(0.f, c.r), power),
                                                std::pow(std::max(0.f, c.g), power),
                                                std::pow(std::max(0.f, c.b), power));
            L += t.refl.colour * raised + t.kr * c;
        }
        return L;
    }

    // The mirror direction about the shading normal n, kept above the surface as POV-Ray keeps
    // it (its "reflection bugfix"): where a bent normal would send it below the unbent one,
    // `raw` (both turned to the viewer), it is mirrored about raw instead when it also lies
    // below n, and mirrored back up through raw's plane otherwise.
    static Vec3f mirror(const Vec3f& wo, const Vec3f& n, const Vec3f& raw) {
        Vec3f r = glint::reflect(wo, n);
        float below = glint::dot(r, raw);
        if (below >= 0) return r;
        if (glint::dot(r, n) < 0) return glint::reflect(wo, raw);
        return glint::normalize(r - raw * (2 * below));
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
        f.ambient = Colour(0);
        return f;
    }

    Colour direct(const glint::Light& light, const glint::SurfaceHit& hit,
                  const glint::ClassicFinish& f, const Vec3f& n, const Vec3f& wo, float opacity,
                  glint::TraceContext& ctx) const {
        glint::LightSample ls;
        // Whitted shades with delta lights only (points, spots, directions, as POV-Ray's
        // light_source); area and environment lights reach it only as what rays see.
        if (!light.sample(hit.p, {0.5f, 0.5f}, &ls) || !ls.delta) return {};
        float cosL = glint::dot(n, ls.wi);
        if (cosL <= 0) return {};
        // Each shadow ray (one, or one per point of an area_light's grid) fades through the
        // interiors it crosses.
        Colour Li = glint::shadowedRadianceOnGrid(
            light, ls, hit, ctx, [&](const glint::LightSample& s, const Colour& c) {
                return shadowsFade_ && light.castsShadows() ? c * shadowFade(s, hit, *ctx.scene)
                                                            : c;
            });
        if (Li.isBlack()) return {};
        // brilliance 1 (the default) is plain Lambert: skip the pow.
        float diffuseCos = f.brilliance == 1 ? cosL : std::pow(cosL, f.brilliance);
        Colour c = f.pigment * Li * (f.diffuse * diffuseCos * opacity);
        if (f.phong <= 0 && f.specular <= 0) return c;
        Colour highlight = gm::metallicTint(Li, f.pigment, f.metallic, cosL);
        if (f.phong > 0) {
            float cosR = glint::dot(glint::reflect(wo, n), ls.wi);
            // POV-Ray drops tight highlights below 0.0008, where pow would only add noise.
            if (cosR > 0 && (f.phongSize < 60 || cosR > 0.0008f))
                c += highlight * (f.phong * std::pow(cosR, f.phongSize));
        }
        if (f.specular > 0) {
            Vec3f h = glint::normalize(ls.wi + wo);
            float cosH = glint::dot(n, h);
            if (cosH > 0) c += highlight * (f.specular * std::pow(cosH, 1 / f.roughness));
        }
        return c;
    }

    // POV-Ray fades a shadow ray inside an interior as it fades a refracted one: where the ray
    // leaves a fading solid, by the distance from the crossing before. The shadow ray's
    // transmittance has no order along the ray, so the crossings are walked here, closest
    // first; only shadow rays that reached the light are walked.
    static Colour shadowFade(const glint::LightSample& ls, const glint::SurfaceHit& hit,
                             const glint::SceneView& scene) {
        bool infinite = std::isinf(ls.distance);
        glint::Ray r = infinite ? hit.spawnRay(ls.wi) : hit.spawnRayTo(hit.p + ls.wi * ls.distance);
        float tMax = infinite ? ls.distance : 1.f;
        float unit = glint::length(r.d);
        Colour fade(1);
        glint::SurfaceHit h;
        while (tMax > 0 && scene.intersect(r, tMax, &h)) {
            const glint::ClassicShading* classic =
                h.material ? h.material->classicShading() : nullptr;
            if (classic && glint::dot(r.d, h.ng) > 0) {
                glint::ClassicFinish f = classic->classic(h);
                // POV-Ray skips a fade_power of 0 here, though not on refracted rays.
                if (f.fadeDistance > 0 && f.fadePower > 0) fade *= gm::interiorFade(f, h.t * unit);
            }
            if (!infinite) tMax -= h.t;
            r = h.spawnRay(r.d);
        }
        return fade;
    }

    int maxDepth_ = 5;
    float minWeight_ = 1.f / 255;
    bool shadowsFade_ = true;  // until prepare() has looked at the scene's materials
    std::vector<const glint::Light*> infinite_;  // what rays that leave the scene see
};

constexpr glint::ParamSpec kParams[] = {
    {"max_depth", glint::ParamType::Int, "5", "deepest ray level; camera rays are level 1"},
    {"min_weight", glint::ParamType::Float, "0.00392156862745098",
     "stop when a ray's accumulated weight falls below this (1/255)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Integrator, "whitted", "Whitted ray tracer (POV-Ray classic finish)",
             kParams, Whitted::create)
