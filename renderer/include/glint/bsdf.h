// SPDX-License-Identifier: Apache-2.0
// The vocabulary of physically based shading that materials and integrators share: the local
// shading frame, the lobe flags and what sampling a BSDF returns. Conventions are pbrt-v4's:
// directions point away from the surface, are unit, and are given in the local frame, whose z
// axis is the shading normal; f(wo, wi) excludes the cosine; a specular lobe's f is the reflected
// or transmitted fraction divided by |cos wi|, and its pdf is the probability of choosing it.
#pragma once

#include <glint/math.h>

#include <cmath>
#include <cstdint>

namespace glint {

/// An orthonormal frame (s, t, n). Built from a unit normal alone with Duff et al.'s
/// branchless basis (2017): continuous except across n.z = 0 where its sign flips, which only
/// rotates a frame that isotropic BSDFs do not see.
struct Frame {
    Vec3f s{1, 0, 0}, t{0, 1, 0}, n{0, 0, 1};

    static Frame fromNormal(const Vec3f& n) {
        float sign = std::copysign(1.f, n.z);
        float a = -1 / (sign + n.z);
        float b = n.x * n.y * a;
        return {{1 + sign * n.x * n.x * a, sign * b, -sign * n.x}, {b, sign + n.y * n.y * a, -n.y}, n};
    }
    Vec3f toLocal(const Vec3f& v) const { return {dot(v, s), dot(v, t), dot(v, n)}; }
    Vec3f fromLocal(const Vec3f& v) const { return s * v.x + t * v.y + n * v.z; }
};

/// Trigonometry of a local-frame direction.
inline float cosTheta(const Vec3f& w) {
    return w.z;
}
inline float absCosTheta(const Vec3f& w) {
    return std::abs(w.z);
}
inline bool sameHemisphere(const Vec3f& a, const Vec3f& b) {
    return a.z * b.z > 0;
}

/// What kind of scattering a lobe does. A BSDF's flags are the union of its lobes'.
enum class BsdfFlags : uint32_t {
    None = 0,
    Reflection = 1 << 0,
    Transmission = 1 << 1,
    Diffuse = 1 << 2,
    Glossy = 1 << 3,
    Specular = 1 << 4,
    DiffuseReflection = Diffuse | Reflection,
    DiffuseTransmission = Diffuse | Transmission,
    GlossyReflection = Glossy | Reflection,
    GlossyTransmission = Glossy | Transmission,
    SpecularReflection = Specular | Reflection,
    SpecularTransmission = Specular | Transmission,
    All = Reflection | Transmission | Diffuse | Glossy | Specular,
};
constexpr BsdfFlags operator|(BsdfFlags a, BsdfFlags b) {
    return BsdfFlags(uint32_t(a) | uint32_t(b));
}
constexpr BsdfFlags operator&(BsdfFlags a, BsdfFlags b) {
    return BsdfFlags(uint32_t(a) & uint32_t(b));
}
constexpr bool any(BsdfFlags f) {
    return f != BsdfFlags::None;
}
constexpr bool isSpecular(BsdfFlags f) {
    return any(f & BsdfFlags::Specular);
}
/// True when some lobe is not specular: next-event estimation can reach it.
constexpr bool isNonSpecular(BsdfFlags f) {
    return any(f & (BsdfFlags::Diffuse | BsdfFlags::Glossy));
}
constexpr bool isTransmission(BsdfFlags f) {
    return any(f & BsdfFlags::Transmission);
}

/// A direction sampled from a BSDF.
struct BsdfSample {
    /// f(wo, wi), cosine excluded (see the header comment for specular lobes).
    Colour f;
    /// Unit, local frame, pointing away from the surface.
    Vec3f wi;
    /// Density of wi per unit solid angle; for a specular lobe, the probability of choosing it.
    float pdf = 0;
    /// The lobe that produced wi.
    BsdfFlags flags = BsdfFlags::None;
    /// Relative index of refraction across a transmission (n_inside / n_outside when entering),
    /// 1 for reflection: the path tracer tracks radiance scaling and nested media with it.
    float eta = 1;
    bool isSpecular() const { return glint::isSpecular(flags); }
    bool isTransmission() const { return glint::isTransmission(flags); }
};

}  // namespace glint
