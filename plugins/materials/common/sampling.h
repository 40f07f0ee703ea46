// SPDX-License-Identifier: Apache-2.0
// What the lobes of Glint's materials share: mirroring through the tangent plane, which makes
// a one-sided lobe two-sided, and the cosine-weighted hemisphere that Lambert's lobe samples.
#pragma once

#include <glint/bsdf.h>
#include <glint/math.h>

#include <algorithm>
#include <cmath>

namespace glint::materials {

/// A direction mirrored through the tangent plane (z -> -z). A lobe written for wo above the
/// surface is evaluated for wo below by mirroring wo and wi, as pbrt-v4's two-sided lobes are:
/// unlike -w, the mirror keeps the frame's s and t axes, which anisotropic roughness is along.
constexpr Vec3f mirrorZ(const Vec3f& v) {
    return {v.x, v.y, -v.z};
}

/// Shirley and Chiu's concentric map of [0, 1)^2 onto the unit disc: it preserves area, and its
/// low distortion keeps stratified samples stratified.
inline Vec2f sampleConcentricDisc(Vec2f u) {
    float ux = 2 * u.x - 1, uy = 2 * u.y - 1;
    if (ux == 0 && uy == 0) return {0, 0};
    float r, theta;
    if (std::abs(ux) > std::abs(uy)) {
        r = ux;
        theta = kPi / 4 * (uy / ux);
    } else {
        r = uy;
        theta = kPi / 2 - kPi / 4 * (ux / uy);
    }
    return {r * std::cos(theta), r * std::sin(theta)};
}

/// A direction on the upper hemisphere with density cos(theta) / pi (Malley's method: a uniform
/// point of the disc, projected up).
inline Vec3f sampleCosineHemisphere(Vec2f u) {
    Vec2f d = sampleConcentricDisc(u);
    return {d.x, d.y, std::sqrt(std::max(0.f, 1 - d.x * d.x - d.y * d.y))};
}

}  // namespace glint::materials
