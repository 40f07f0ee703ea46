// SPDX-License-Identifier: Apache-2.0
// What a light BVH needs of a light: where and how it emits, part by part. An optional
// interface beside Light, found by dynamic_cast (as ClassicShading is beside Material), so that
// lights and integrators that do not know it are unchanged: a light without it is chosen apart
// from the BVH, as lights at infinity are.
#pragma once

#include <glint/api.h>
#include <glint/math.h>

#include <cstdint>

namespace glint {

struct SurfaceHit;
struct LightSample;

/// Where and how a light, or one part of it, emits: what a light BVH weighs it by for a shaded
/// point (pbrt-v4's LightBounds). Every emitting point lies in `bounds`, every emitting normal
/// within the cone about `w` of half-angle acos(cosThetaO), and the emission about a normal
/// within acos(cosThetaE) of it (a Lambertian surface: cos(pi / 2) = 0).
struct LightBounds {
    /// Render-space box of the emitting points.
    Bounds3f bounds;
    /// Emitted power, luminance-weighted, as Light::power() measures it; 0: never chosen.
    float phi = 0;
    /// Unit axis of the normals' cone.
    Vec3f w{0, 0, 1};
    /// Cosine of the normals' cone's half-angle: -1 for normals in every direction (a sphere,
    /// a point light).
    float cosThetaO = -1;
    /// Cosine of the spread of emission about a normal: 0 for a hemisphere.
    float cosThetaE = 0;
    /// Emits on both sides of each normal.
    bool twoSided = false;
};

/// A light made of parts a light sampler chooses among (a mesh light's triangles; one part for
/// a sphere or a point), each with its bounds and sampled alone.
class GLINT_API LightParts {
  public:
    virtual ~LightParts() = default;
    /// At least 1.
    virtual uint32_t partCount() const = 0;
    /// The bound of part `part`, in render space.
    virtual LightBounds partBounds(uint32_t part) const = 0;
    /// Light::sample() from part `part` alone: the density is that of wi given the part.
    virtual bool samplePart(uint32_t part, const Vec3f& p, Vec2f u, LightSample* s) const = 0;
    /// The part that `onLight`, a hit on this light's surface (SurfaceHit::light), is on.
    virtual uint32_t partOf(const SurfaceHit& onLight) const = 0;
    /// The density per unit solid angle with which samplePart(partOf(onLight), p) picks the
    /// direction to `onLight`.
    virtual float pdfOfHitInPart(const Vec3f& p, const SurfaceHit& onLight) const = 0;
};

}  // namespace glint
