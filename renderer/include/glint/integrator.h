// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <glint/light.h>
#include <glint/material.h>
#include <glint/math.h>
#include <glint/object.h>
#include <glint/rng.h>
#include <glint/sampler.h>
#include <glint/scene.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace glint {

/// Rays traced, by purpose. Each render thread owns one; the host adds them up.
struct RayStats {
    uint64_t camera = 0, shadow = 0, reflection = 0, refraction = 0;
    /// Deepest recursion level reached (camera rays are level 1).
    uint32_t maxDepth = 0;
    /// Path integrators: surface vertices of all paths, paths ended by Russian roulette, and
    /// light samples taken (next-event estimation).
    uint64_t pathVertices = 0, rouletteTerminations = 0, lightSamples = 0;
    void merge(const RayStats& o) {
        camera += o.camera;
        shadow += o.shadow;
        reflection += o.reflection;
        refraction += o.refraction;
        maxDepth = std::max(maxDepth, o.maxDepth);
        pathVertices += o.pathVertices;
        rouletteTerminations += o.rouletteTerminations;
        lightSamples += o.lightSamples;
    }
    uint64_t total() const { return camera + shadow + reflection + refraction; }
};

/// Auxiliary values of the first hit of a camera ray. The integrator writes them when the
/// camera ray hits something; `depth` stays negative for a miss, which is also how the render
/// loop computes alpha (coverage).
struct AovSample {
    Colour albedo;
    Vec3f normal;
    float depth = -1;
    /// False when no output writes the albedo: an integrator may then skip Material::albedo,
    /// which costs a material without a closed form sixteen sample() calls.
    bool albedoWanted = true;
};

/// Per-sample state handed to the integrator.
struct TraceContext {
    const SceneView* scene = nullptr;
    /// Seeded from (render seed, pixel, sample): deterministic for any thread count.
    Rng* rng = nullptr;
    RayStats* stats = nullptr;
    AovSample* aov = nullptr;
    /// This sample's stream of random dimensions (glint/sampler.h); integrators draw from it.
    /// `rng` is the independent sampler's generator, kept for integrators that want raw bits.
    Sampler* sampler = nullptr;
    /// The cone of the camera ray (Camera::pixelCone): integrators widen it along the path and
    /// hand each hit its footprint (prepareHit), so that textures are filtered.
    RayCone cameraCone;
};

/// Readies a hit found by a ray of unit direction `d`, `cone` being the ray's cone: sets the
/// footprint textures are filtered over and lets the material perturb the shading normal
/// (normal maps). Integrators call it once per hit, before shading it.
inline void prepareHit(SurfaceHit* hit, const Vec3f& d, const RayCone& cone) {
    hit->setFootprint(d, cone.widthAt(hit->t));
    if (hit->material) hit->material->perturbShading(hit);
}

/// What a light sample delivers to `hit` once shadowed: its radiance times the transmittance of
/// a shadow ray from the hit (its origin offset off the surface) to the light, counted in
/// ctx.stats; the radiance alone for lights that cast no shadows.
inline Colour shadowedRadiance(const Light& light, const LightSample& ls, const SurfaceHit& hit,
                               TraceContext& ctx) {
    Colour Li = ls.radiance;
    if (!light.castsShadows()) return Li;
    ++ctx.stats->shadow;
    Ray shadow =
        std::isinf(ls.distance) ? hit.spawnRay(ls.wi) : hit.spawnRayTo(hit.p + ls.wi * ls.distance);
    float tMax = std::isinf(ls.distance) ? ls.distance : 1.f;
    Li *= ctx.scene->transmittanceTo(shadow, tMax, &light, ls.primitive);
    return Li;
}

class GLINT_API Integrator : public Object {
  public:
    /// Called once per render, before any radiance() call and from one thread: the place to
    /// precompute what depends on the scene (light selection, say).
    virtual void prepare(const SceneView& /*scene*/) {}
    /// Radiance along a camera ray. Must never return NaN or infinity.
    virtual Colour radiance(const Ray& cameraRay, TraceContext& ctx) const = 0;
};

}  // namespace glint
