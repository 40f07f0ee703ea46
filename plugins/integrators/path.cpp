// SPDX-License-Identifier: Apache-2.0
/**
 * path — unidirectional path tracer with next-event estimation and multiple importance sampling.
 *
 * | parameter | type   | default | meaning                                                   |
 * |-----------|--------|---------|-----------------------------------------------------------|
 * | max_depth | int    | 8       | most bounces on a path (1: direct light only), 1..1024    |
 * | rr_depth  | int    | 3       | Russian roulette from this many bounces on                |
 * | clamp     | float  | 0       | largest radiance one sample may carry (0: no clamp;       |
 * |           |        |         | biased when set)                                          |
 * | strategy  | string | "mis"   | "mis"; "light" or "bsdf" use one strategy alone for area  |
 * |           |        |         | and environment light (delta lights are always sampled),  |
 * |           |        |         | to compare them: all three converge to the same image     |
 * | light_sampler | string | "auto" | how next-event estimation chooses a light: "power", |
 * |           |        |         | "bvh" (a light BVH; see below) or "auto"                  |
 *
 * At every vertex with a non-specular lobe, one light is chosen and sampled (next-event
 * estimation): in proportion to its power ("power"), or ("bvh") by pbrt-v4's light BVH over
 * the lights' bounds, power and cones of normals (common/light_bvh.h), which weighs each for
 * the vertex by distance and orientation; an emissive mesh is one entry per triangle there, and
 * lights without bounds (environments, directions) are chosen apart, each as likely as the
 * whole BVH. "auto" (the default) takes the BVH where the lights have 256 bounded parts or more
 * (emissive triangles, point and spot lights, shape lights): under a ceiling of 512 emissive
 * triangles it has 0.056 of power's relMSE at 16 spp, while with a few lights it gains little,
 * so scenes lit by a few lamps keep their images. The direction the BSDF samples next also finds
 * emitters, and the two estimates of light from an emitter that both can reach are combined with
 * the power heuristic (Veach 1997). Delta lights (point, spot, directional) are reached by
 * next-event estimation alone, specular lobes by BSDF sampling alone. Lights report a delta light's
 * arriving light as the radiance of a white Lambertian surface facing it (glint/light.h), so
 * its irradiance is pi times that: a classic scene keeps its brightness under both integrators.
 * Emissive triangle meshes are area lights (sampled by area), and so are emissive spheres (by
 * the cone of directions they subtend), disks (by area) and four-point polygons that are
 * rectangles (by the solid angle they subtend) or parallelograms (by area) under transforms
 * that keep angles; other emissive shapes are found by BSDF sampling alone. A ray that
 * leaves the scene sees the environment lights, or the scene's background when it has none.
 * The path keeps the stack of media (solid dielectrics) it has entered, so that a boundary
 * refracts against the medium outside it, not against air: glass in water bends light by
 * 1.5 / 1.33 (media must nest; there are no priorities for coincident boundaries).
 * After rr_depth events a path survives with probability min(1, its throughput's largest
 * channel, eta-scaled as pbrt-v4 does), and its survivors are weighted up: unbiased.
 */
#include <glint/bsdf.h>
#include <glint/glint.h>

#include "common/light_selection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace {

using glint::Colour;
using glint::Vec3f;

constexpr float kInfinity = std::numeric_limits<float>::infinity();

float powerHeuristic(float pdfA, float pdfB) {
    float a = pdfA * pdfA, b = pdfB * pdfB;
    if (std::isinf(a)) return 1;
    return a + b > 0 ? a / (a + b) : 0;
}

// A colour with any NaN or infinite channel is dropped rather than let into the image: one bad
// sample must not blacken or whiten a pixel.
bool finite(const Colour& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
}

enum class Strategy { Mis, Light, Bsdf };

// The media (solid dielectrics) a path is inside, innermost last: nested glass and water.
class MediumStack {
  public:
    /// The index of refraction outside `m`'s boundary at a hit: the medium entered last when
    /// the path enters `m`, the one it returns to when it leaves.
    float outsideOf(const glint::Material& m, bool entering) const {
        int top = count_ - 1;
        if (!entering && top >= 0 && media_[top] == &m) --top;
        return top >= 0 ? media_[top]->interiorIor() : 1.f;
    }
    /// A refraction through `m`'s boundary.
    void cross(const glint::Material& m, bool entering) {
        if (entering) {
            // Deeper than this, media stop being tracked (the outside is taken as the 8th).
            if (count_ < kMax) media_[count_++] = &m;
            return;
        }
        for (int i = count_ - 1; i >= 0; --i)
            if (media_[i] == &m) {
                for (int j = i; j + 1 < count_; ++j) media_[j] = media_[j + 1];
                --count_;
                return;
            }
    }

  private:
    static constexpr int kMax = 8;
    const glint::Material* media_[kMax] = {};
    int count_ = 0;
};

class PathTracer final : public glint::Integrator {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto p = std::make_unique<PathTracer>();
        p->maxDepth_ = params.getInt("max_depth");
        p->rrDepth_ = params.getInt("rr_depth");
        p->clamp_ = params.getFloat("clamp");
        std::string strategy = params.getString("strategy");
        if (strategy == "mis")
            p->strategy_ = Strategy::Mis;
        else if (strategy == "light")
            p->strategy_ = Strategy::Light;
        else if (strategy == "bsdf")
            p->strategy_ = Strategy::Bsdf;
        else
            params.error("strategy", "must be \"mis\", \"light\" or \"bsdf\"");
        std::string sampler = params.getString("light_sampler");
        if (sampler == "power")
            p->lightMode_ = glint::integrators::LightSelection::Mode::Power;
        else if (sampler == "bvh")
            p->lightMode_ = glint::integrators::LightSelection::Mode::Bvh;
        else if (sampler == "auto")
            p->lightMode_ = glint::integrators::LightSelection::Mode::Auto;
        else
            params.error("light_sampler", "must be \"auto\", \"power\" or \"bvh\"");
        if (p->maxDepth_ < 1 || p->maxDepth_ > 1024)
            params.error("max_depth", "must be from 1 to 1024");
        if (p->rrDepth_ < 1) params.error("rr_depth", "must be at least 1");
        if (!(p->clamp_ >= 0) || std::isinf(p->clamp_))
            params.error("clamp", "must be zero (off) or a positive radiance");
        return p.release();
    }

    void prepare(const glint::SceneView& scene) override {
        auto lights = scene.lights();
        infinite_.clear();
        for (const glint::Light* l : lights)
            if (l->isInfinite()) infinite_.push_back(l);
        selection_.prepare(lights, scene.bounds(), lightMode_);
    }

    Colour radiance(const glint::Ray& cameraRay, glint::TraceContext& ctx) const override {
        ++ctx.stats->camera;
        Colour L = trace(cameraRay, ctx);
        if (!finite(L)) return {};
        if (clamp_ > 0) {
            float m = L.maxComponent();
            if (m > clamp_) L *= clamp_ / m;
        }
        return L;
    }

  private:
    Colour trace(glint::Ray ray, glint::TraceContext& ctx) const {
        const glint::SceneView& scene = *ctx.scene;
        glint::Sampler& sampler = *ctx.sampler;
        Colour L, beta{1, 1, 1};
        bool specularBounce = true;  // the camera ray: emitters it sees count in full
        float prevPdf = 0;           // of the BSDF sample that made `ray`
        Vec3f prevP, prevN;          // where it left from, and the shading normal there
        float etaScale = 1;
        // The ray's cone keeps the camera's spread along the path: reflection off curved
        // surfaces, which would widen it, is not modelled, so indirect lookups err on the sharp
        // side (a little noise, no blur).
        glint::RayCone cone = ctx.cameraCone;
        MediumStack media;
        for (int depth = 0;; ++depth) {
            ctx.stats->maxDepth = std::max(ctx.stats->maxDepth, uint32_t(depth + 1));
            glint::SurfaceHit hit;
            if (!scene.intersect(ray, kInfinity, &hit)) {
                L += beta * escaped(ray, specularBounce, prevPdf, prevP, scene);
                break;
            }
            ++ctx.stats->pathVertices;
            glint::prepareHit(&hit, ray.d, cone);
            cone.width = cone.widthAt(hit.t);
            Vec3f wWorld = -glint::normalize(ray.d);
            glint::Frame frame = glint::Frame::fromNormal(hit.ns);
            Vec3f wo = frame.toLocal(wWorld);
            const glint::Material& m = *hit.material;
            // A boundary of a medium refracts against the medium outside it.
            const bool medium = m.interiorIor() > 0;
            const bool entering = glint::dot(wWorld, hit.ng) > 0;
            if (medium) hit.outsideIor = media.outsideOf(m, entering);
            if (depth == 0 && ctx.aov) {
                if (ctx.aov->albedoWanted) ctx.aov->albedo = m.albedo(hit, wo);
                ctx.aov->normal = hit.ns;
                ctx.aov->depth = hit.t * glint::length(ray.d);
            }
            if (m.isEmissive())
                L += beta * m.emitted(hit, wo) *
                     emitterWeight(hit, specularBounce, prevPdf, prevP, prevN);
            if (depth == maxDepth_) break;

            glint::BsdfFlags flags = m.flags();
            if (glint::isNonSpecular(flags)) L += beta * direct(m, hit, frame, wo, ctx);

            glint::BsdfSample bs;
            float uLobe = sampler.get1D();
            glint::Vec2f u = sampler.get2D();
            if (!m.sample(hit, wo, uLobe, u, &bs) || !(bs.pdf > 0) || bs.f.isBlack()) break;
            beta *= bs.f * (glint::absCosTheta(bs.wi) / bs.pdf);
            if (!finite(beta)) return {};
            specularBounce = bs.isSpecular();
            prevPdf = bs.pdf;
            prevP = hit.p;
            prevN = hit.ns;
            if (bs.isTransmission()) {
                ++ctx.stats->refraction;
                etaScale *= bs.eta * bs.eta;
                if (medium) media.cross(m, entering);
            } else {
                ++ctx.stats->reflection;
            }
            ray = hit.spawnRay(frame.fromLocal(bs.wi));

            if (depth + 1 >= rrDepth_) {
                float q = std::max(0.f, 1 - (beta * etaScale).maxComponent());
                if (sampler.get1D() < q) {
                    ++ctx.stats->rouletteTerminations;
                    break;
                }
                beta *= 1 / (1 - q);
            }
        }
        return L;
    }

    // What a ray leaving the scene brings back: the environment lights, weighted against their
    // own sampling unless the ray came from a specular lobe, or the background without them.
    Colour escaped(const glint::Ray& ray, bool specularBounce, float prevPdf, const Vec3f& prevP,
                   const glint::SceneView& scene) const {
        if (infinite_.empty()) return scene.background(ray);
        Colour Le;
        auto lights = scene.lights();
        for (size_t i = 0; i < lights.size(); ++i) {
            if (!lights[i]->isInfinite()) continue;
            Colour c = lights[i]->radiance(ray);
            if (c.isBlack()) continue;
            if (specularBounce || strategy_ == Strategy::Bsdf) {
                Le += c;
            } else if (strategy_ == Strategy::Light) {
                continue;
            } else {
                float lightPdf =
                    selection_.pmfOfInfinite(i) * lights[i]->pdf(prevP, glint::normalize(ray.d));
                Le += c * powerHeuristic(prevPdf, lightPdf);
            }
        }
        return Le;
    }

    // The MIS weight of emission found by BSDF sampling on an area light, against the chance that
    // next-event estimation picked the same point; emitters that are not lights, and what a
    // camera ray or a specular bounce sees, count in full.
    float emitterWeight(const glint::SurfaceHit& hit, bool specularBounce, float prevPdf,
                        const Vec3f& prevP, const Vec3f& prevN) const {
        if (specularBounce || !hit.light) return 1;
        if (strategy_ == Strategy::Bsdf) return 1;
        if (strategy_ == Strategy::Light) return 0;
        if (!selection_.chooses(hit.light)) return 1;
        float lightPdf = selection_.pdfOfHit(prevP, prevN, hit);
        return powerHeuristic(prevPdf, lightPdf);
    }

    // One light, chosen by the light sampler, sampled and weighted against the BSDF's sampling.
    Colour direct(const glint::Material& m, const glint::SurfaceHit& hit, const glint::Frame& frame,
                  const Vec3f& wo, glint::TraceContext& ctx) const {
        auto lights = ctx.scene->lights();
        if (lights.empty()) return {};
        float uLight = ctx.sampler->get1D();
        glint::Vec2f u = ctx.sampler->get2D();
        auto choice = selection_.sample(hit.p, hit.ns, uLight);
        if (!choice) return {};
        const glint::Light& light = *choice->light;
        const float selectPdf = choice->pmf;
        ++ctx.stats->lightSamples;
        glint::LightSample ls;
        if (!glint::integrators::LightSelection::sampleChoice(*choice, hit.p, u, &ls) ||
            ls.radiance.isBlack() || !(ls.pdf > 0))
            return {};
        Vec3f wi = frame.toLocal(ls.wi);
        Colour f = m.eval(hit, wo, wi);
        if (f.isBlack()) return {};
        // A POV-Ray area_light's grid (ls.grid) is sampled POV-Ray's way here too: a biased
        // soft shadow, but the one its scenes were made for.
        Colour Li = glint::shadowedRadianceOnGrid(
            light, ls, hit, ctx, [](const glint::LightSample&, const Colour& c) { return c; });
        if (Li.isBlack()) return {};
        float cos = glint::absCosTheta(wi);
        if (ls.delta) return f * Li * (glint::kPi * cos / selectPdf);
        if (strategy_ == Strategy::Bsdf) return {};
        float lightPdf = selectPdf * ls.pdf;
        float w = strategy_ == Strategy::Light ? 1.f : powerHeuristic(lightPdf, m.pdf(hit, wo, wi));
        return f * Li * (cos * w / lightPdf);
    }

    int maxDepth_ = 8, rrDepth_ = 3;
    float clamp_ = 0;
    std::vector<const glint::Light*> infinite_;
    glint::integrators::LightSelection selection_;
    glint::integrators::LightSelection::Mode lightMode_ =
        glint::integrators::LightSelection::Mode::Auto;
    Strategy strategy_ = Strategy::Mis;
};

constexpr glint::ParamSpec kParams[] = {
    {"max_depth", glint::ParamType::Int, "8", "most bounces on a path (1: direct light only)"},
    {"rr_depth", glint::ParamType::Int, "3", "Russian roulette from this many events on"},
    {"clamp", glint::ParamType::Float, "0", "largest radiance of one sample (0: off)"},
    {"strategy", glint::ParamType::String, "\"mis\"",
     "mis, or light / bsdf: one strategy alone, for comparisons"},
    {"light_sampler", glint::ParamType::String, "\"auto\"",
     "how a light is chosen: power, bvh (a light BVH weighing distance and orientation), or "
     "auto (bvh from 256 emissive triangles and bounded lights on)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Integrator, "path",
             "path tracer: next-event estimation, MIS, Russian roulette", kParams,
             PathTracer::create)
