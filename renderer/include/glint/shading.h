// SPDX-License-Identifier: Apache-2.0
// Optics helpers shared by integrators.
#pragma once

#include <glint/math.h>

#include <cmath>

namespace glint {

/// Mirror direction of `wo` (pointing away from the surface) about `n`.
inline Vec3f reflect(const Vec3f& wo, const Vec3f& n) {
    return -wo + n * (2 * dot(wo, n));
}

/// Refracts `wo` (unit, pointing away from the surface, on the side of `n`) through a boundary
/// with relative index `eta` = n_transmitted / n_incident. Returns false on total internal
/// reflection. Snell's law in vector form (pbrt-v4 Refract).
inline bool refract(const Vec3f& wo, const Vec3f& n, float eta, Vec3f* wt) {
    float cosThetaI = dot(n, wo);
    float sin2ThetaI = std::max(0.f, 1 - cosThetaI * cosThetaI);
    float sin2ThetaT = sin2ThetaI / (eta * eta);
    if (sin2ThetaT >= 1) return false;
    float cosThetaT = std::sqrt(1 - sin2ThetaT);
    *wt = -wo / eta + n * (cosThetaI / eta - cosThetaT);
    return true;
}

/// Unpolarised Fresnel reflectance of a dielectric boundary; cosThetaI > 0 on the incident side,
/// eta = n_transmitted / n_incident. Returns 1 under total internal reflection.
inline float fresnelDielectric(float cosThetaI, float eta) {
    cosThetaI = std::clamp(cosThetaI, 0.f, 1.f);
    float sin2ThetaT = (1 - cosThetaI * cosThetaI) / (eta * eta);
    if (sin2ThetaT >= 1) return 1.f;
    float cosThetaT = std::sqrt(1 - sin2ThetaT);
    float rParl = (eta * cosThetaI - cosThetaT) / (eta * cosThetaI + cosThetaT);
    float rPerp = (cosThetaI - eta * cosThetaT) / (cosThetaI + eta * cosThetaT);
    return (rParl * rParl + rPerp * rPerp) / 2;
}

}  // namespace glint
