// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <glint/bsdf.h>
#include <glint/math.h>
#include <glint/object.h>
#include <glint/scene.h>

#include <cstdint>
#include <vector>

namespace glint {

/// POV-Ray's classic finish at one surface point: what the Whitted integrator shades with.
/// Defaults are POV-Ray 3.7's. How Whitted combines the terms, and which of them the path
/// tracer reads, is in plugins/integrators/whitted.cpp and plugins/materials/common/classic_bsdf.h.
struct ClassicFinish {
    Colour pigment{0, 0, 0};
    /// The pigment's filter and transmit channels (POV-Ray's rgbft): the surface lets
    /// filter * pigment + transmit of the light behind it through, and its own ambient, emission
    /// and diffuse terms shrink by 1 - filter - transmit.
    float filter = 0;
    float transmit = 0;
    Colour ambient{0.1f};
    /// Light the surface gives off, times the pigment (POV-Ray's finish emission).
    Colour emission{0};
    float diffuse = 0.6f;
    float brilliance = 1.0f;
    float phong = 0.0f;
    float phongSize = 40.0f;
    float specular = 0.0f;
    float roughness = 0.05f;
    /// How far highlights take the pigment's colour (POV-Ray's finish metallic).
    float metallic = 0;
    /// Mirror reflection: reflectionMin head-on, reflectionMax at grazing incidence, blended by
    /// (1 - cos)^reflectionFalloff, or by the interior's Fresnel term with reflectionFresnel.
    Colour reflectionMin{0};
    Colour reflectionMax{0};
    bool reflectionFresnel = false;
    float reflectionFalloff = 1;
    /// The reflected colour is raised to 1 / reflectionExponent before it is weighted, as
    /// POV-Ray's `exponent` does.
    float reflectionExponent = 1;
    /// How far the reflection takes the pigment's colour away from grazing incidence.
    float reflectionMetallic = 0;
    /// Light reflected is taken off what passes through (filter, transmit, transmission).
    bool conserveEnergy = false;
    /// Fraction of light passing through the surface on top of filter and transmit, per channel;
    /// unlike them it leaves the surface's own terms as they are (Glint's dielectrics use it).
    Colour transmission{0, 0, 0};
    float ior = 1.0f;
    /// Move the dielectric Fresnel share of `transmission` to the mirror ray.
    bool fresnel = false;
    /// Interior fade of light that crossed the inside (POV-Ray's interior fade_*): off while
    /// fadeDistance is 0.
    float fadeDistance = 0;
    float fadePower = 0;
    Colour fadeColour{0};

    /// POV-Ray's `reflection C`: the same reflection at every angle.
    void setReflection(const Colour& c) { reflectionMin = reflectionMax = c; }
};

/// One layer of a POV-Ray texture at a hit: its finish and its own shading normal (the unbent
/// normal bent by the layer's own `normal { }`), on the side of the geometric normal.
struct ClassicLayer {
    ClassicFinish finish;
    Vec3f ns;
};

/// What a surface shows the Whitted integrator at a hit, in POV-Ray's terms: a weighted sum of
/// textures (POV-Ray's texture_map blends fully lit textures, each with its own reflected and
/// refracted rays), each a stack of layers, top (the last written) first. A plain classic
/// finish is one stack of weight 1 with one layer. Filled by ClassicShading::classicLayers();
/// the integrator keeps one per ray level, so a hit allocates nothing once it has grown.
struct ClassicLayers {
    /// The layers of stacks[k] are layers[stacks[k].begin .. stacks[k].end).
    struct Stack {
        float weight;
        uint32_t begin, end;
    };
    std::vector<ClassicLayer> layers;
    std::vector<Stack> stacks;

    void clear() {
        layers.clear();
        stacks.clear();
    }
    /// Starts a stack of weight `weight`: the layers added next belong to it, top first.
    void beginStack(float weight) {
        auto at = uint32_t(layers.size());
        stacks.push_back({weight, at, at});
    }
    void add(const ClassicFinish& finish, const Vec3f& ns) {
        layers.push_back({finish, ns});
        stacks.back().end = uint32_t(layers.size());
    }
};

/// The optional interface the Whitted integrator shades with: POV-Ray's classic finish at a hit.
/// The classic material is its native form; physically based materials implement it with a
/// documented mapping, so every integrator renders every material.
class GLINT_API ClassicShading {
  public:
    virtual ~ClassicShading() = default;
    /// The finish at the hit: for a layered material its top layer's (or the texture_map entry
    /// that weighs most), which is what the integrator reads a surface's interior (ior, fade)
    /// and its albedo from.
    virtual ClassicFinish classic(const SurfaceHit& hit) const = 0;

    /// True when classicLayers() gives more than classic() with the hit's normal: POV-Ray's
    /// layered textures and texture_map (the `layered` and `blend` materials, since ABI 12.0).
    /// The integrator shades other materials from classic() alone.
    virtual bool layered() const { return false; }
    /// Appends this material's stacks at the hit to `out`, their weights times `weight`.
    /// `hit` has been prepared by this material (Material::perturbShading, so hit.ns is its
    /// bent normal); `unbent` is the shading normal before that, which a layer with a normal of
    /// its own bends afresh. The default is one stack of one layer: classic(hit) with hit.ns.
    virtual void classicLayers(const SurfaceHit& hit, const Vec3f& /*unbent*/, float weight,
                               ClassicLayers* out) const {
        out->beginStack(weight);
        out->add(classic(hit), hit.ns);
    }
};

/// A surface's scattering, emission and shadowing at a hit, evaluated in place (as Mitsuba 3's
/// BSDFs are) rather than through a BSDF object built per hit: nothing is allocated per hit,
/// and a material with textures reads them at the hit itself.
///
/// Directions are unit, point away from the surface and are given in the hit's shading frame,
/// Frame::fromNormal(hit.ns) (glint/bsdf.h): z is the shading normal, which is on the side of
/// the geometric normal (outward for closed solids, so wo.z < 0 means the ray came from inside).
/// Conventions are those of glint/bsdf.h.
class GLINT_API Material : public Object {
  public:
    /// The union of the flags of the lobes this material has anywhere.
    virtual BsdfFlags flags() const = 0;
    /// f(wo, wi), cosine excluded; zero for specular lobes, which only sample() reaches.
    virtual Colour eval(const SurfaceHit& hit, const Vec3f& wo, const Vec3f& wi) const = 0;
    /// Samples wi given wo: uLobe picks the lobe, u the direction within it (both in [0, 1)).
    /// False when no direction is produced (the path ends there).
    virtual bool sample(const SurfaceHit& hit, const Vec3f& wo, float uLobe, Vec2f u,
                        BsdfSample* sample) const = 0;
    /// The density per unit solid angle with which sample() picks wi; zero for specular lobes.
    virtual float pdf(const SurfaceHit& hit, const Vec3f& wo, const Vec3f& wi) const = 0;

    /// Radiance the surface emits towards wo. Zero unless isEmissive().
    virtual Colour emitted(const SurfaceHit&, const Vec3f& /*wo*/) const { return {}; }
    virtual bool isEmissive() const { return false; }

    /// How much light a shadow ray keeps when it crosses this surface (zero: opaque).
    virtual Colour shadowTransmission(const SurfaceHit& hit) const = 0;
    /// False when shadowTransmission() is zero everywhere; lets the host skip shadow filtering.
    virtual bool mayTransmit() const = 0;

    /// True when the material cuts holes in its surface (glTF's alpha MASK and BLEND): the host
    /// then asks cutsOut() for every hit on a triangle mesh made of it, before any ray stops.
    virtual bool hasCutouts() const { return false; }
    /// Whether the surface is absent at `hit`, for every kind of ray. Called from inside the
    /// intersector with only uv, the primitive and the geometric normal of the hit set; `u`,
    /// uniform in [0, 1) and fixed by the ray and the hit, lets a partly covering surface (alpha
    /// BLEND) be absent with the probability it is transparent, the same for every thread.
    virtual bool cutsOut(const SurfaceHit& /*hit*/, float /*u*/) const { return false; }

    /// Called once per hit, after its footprint is set and before any other call for it: the
    /// place to replace hit->ns by a normal-mapped one. The default leaves the hit as it is.
    virtual void perturbShading(SurfaceHit* /*hit*/) const {}

    /// The directional albedo towards wo: the fraction of light from all directions that
    /// leaves towards wo, what a denoiser's albedo guide wants. The default estimates it from
    /// sixteen BSDF samples of a fixed pattern (noise-free, but sixteen sample() calls a hit);
    /// a material that knows it in closed form (Lambert: its reflectance) says so instead.
    virtual Colour albedo(const SurfaceHit& hit, const Vec3f& wo) const;

    /// For a material that bounds a refracting medium (a non-thin dielectric): the index of
    /// refraction inside, relative to vacuum. The path tracer then keeps the stack of media a
    /// path is in and sets SurfaceHit::outsideIor, so that the boundary refracts by the ratio
    /// of the two (glass in water). 0, the default: no medium.
    virtual float interiorIor() const { return 0; }

    /// The classic finish for the Whitted integrator; every material plugin of Glint's gives one.
    virtual const ClassicShading* classicShading() const { return nullptr; }
};

}  // namespace glint
