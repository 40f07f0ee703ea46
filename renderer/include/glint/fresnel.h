// SPDX-License-Identifier: Apache-2.0
// Fresnel reflectance beyond the dielectric one of glint/shading.h: conductors, whose index is
// complex (pbrt-v4 FrComplex), and Schlick's approximation from the normal-incidence
// reflectance, which glTF's metallic-roughness model is defined with.
#pragma once

#include <glint/math.h>

#include <complex>

namespace glint {

/// Unpolarised Fresnel reflectance of a boundary with complex relative index eta = n + i k (a
/// conductor seen from a dielectric), cosThetaI > 0 on the incident side: Fresnel's equations with
/// a complex angle of refraction (pbrt-v4 FrComplex). With k = 0 it is fresnelDielectric.
inline float fresnelComplex(float cosThetaI, std::complex<float> eta) {
    // The arithmetic is written out: std::complex's operators go through the checks of C's
    // Annex G for infinities (__mulsc3, __divsc3), which cost more than the rest together, and
    // only the norms of the two reflection coefficients are needed, which takes no division.
    float n = eta.real(), k = eta.imag();
    // eta = 1 is no boundary at all, and the only index for which a denominator below can vanish
    // (at grazing incidence: 0 / 0); eta = 0 would divide by zero. Neither is a material.
    if (n == 1 && k == 0) return 0;
    float etaNorm2 = n * n + k * k;
    if (etaNorm2 == 0) return 1;
    cosThetaI = std::clamp(cosThetaI, 0.f, 1.f);
    float sin2ThetaI = 1 - cosThetaI * cosThetaI;
    // cos theta_t = sqrt(1 - sin^2 theta_i / eta^2), the principal root; 1 / eta^2 is
    // conj(eta)^2 / |eta|^4.
    float invEta2Re = (n * n - k * k) / (etaNorm2 * etaNorm2);
    float invEta2Im = -2 * n * k / (etaNorm2 * etaNorm2);
    float zRe = 1 - sin2ThetaI * invEta2Re, zIm = -sin2ThetaI * invEta2Im;
    float zAbs = std::sqrt(zRe * zRe + zIm * zIm);
    float root = std::sqrt((zAbs + std::abs(zRe)) / 2);
    float ctRe, ctIm;
    if (root == 0) {
        ctRe = ctIm = 0;
    } else if (zRe >= 0) {
        ctRe = root;
        ctIm = zIm / (2 * root);
    } else {
        ctRe = std::abs(zIm) / (2 * root);
        ctIm = std::copysign(root, zIm);
    }
    // r_parl = (eta cos_i - cos_t) / (eta cos_i + cos_t), r_perp = (cos_i - eta cos_t) /
    // (cos_i + eta cos_t): |r|^2 as the ratio of the norms.
    auto norm2 = [](float re, float im) { return re * re + im * im; };
    float ecRe = n * cosThetaI, ecIm = k * cosThetaI;
    float etRe = n * ctRe - k * ctIm, etIm = n * ctIm + k * ctRe;
    float parl = norm2(ecRe - ctRe, ecIm - ctIm) / norm2(ecRe + ctRe, ecIm + ctIm);
    float perp = norm2(cosThetaI - etRe, -etIm) / norm2(cosThetaI + etRe, etIm);
    return (parl + perp) / 2;
}

/// fresnelComplex per colour channel: eta and k are the real and imaginary parts of the
/// conductor's index relative to the outside medium, one per channel.
inline Colour fresnelConductor(float cosThetaI, const Colour& eta, const Colour& k) {
    return {fresnelComplex(cosThetaI, {eta.r, k.r}), fresnelComplex(cosThetaI, {eta.g, k.g}),
            fresnelComplex(cosThetaI, {eta.b, k.b})};
}

/// Schlick's approximation F0 + (1 - F0) (1 - cos)^5 of the reflectance at incidence cosTheta from
/// the reflectance F0 at normal incidence (the grazing reflectance F90 is 1). |cosTheta| is used:
/// glTF evaluates it at |V.H|, on either side.
inline float fresnelSchlick(float cosTheta, float f0) {
    float m = std::clamp(1 - std::abs(cosTheta), 0.f, 1.f);
    float m2 = m * m;
    return f0 + (1 - f0) * (m2 * m2 * m);
}
inline Colour fresnelSchlick(float cosTheta, const Colour& f0) {
    return {fresnelSchlick(cosTheta, f0.r), fresnelSchlick(cosTheta, f0.g),
            fresnelSchlick(cosTheta, f0.b)};
}

/// Normal-incidence reflectance ((ior - 1) / (ior + 1))^2 of a dielectric of index `ior` relative
/// to the outside medium (glTF: 0.04 for the default ior 1.5).
constexpr float dielectricF0(float ior) {
    float r = (ior - 1) / (ior + 1);
    return r * r;
}

}  // namespace glint
