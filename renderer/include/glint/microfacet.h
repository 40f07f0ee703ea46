// SPDX-License-Identifier: Apache-2.0
// The Trowbridge-Reitz (GGX) microfacet distribution, as pbrt-v4's TrowbridgeReitzDistribution,
// in the local shading frame of glint/bsdf.h (z is the shading normal). Microfacet normals wm
// lie in the upper hemisphere; a direction w below the surface sees them as -w does, so that
// BSDFs built on the distribution are two-sided (pbrt-v4's convention).
#pragma once

#include <glint/bsdf.h>
#include <glint/math.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint {

/// GGX alpha from glTF 2.0's perceptual roughness in [0, 1]: alpha = roughness^2 (glTF 2.0,
/// Appendix B). Glint's materials use it for every `roughness` parameter.
constexpr float roughnessToAlpha(float roughness) {
    return roughness * roughness;
}

class TrowbridgeReitz {
  public:
    /// Below this alpha (in both directions) the lobes built on the distribution are a perfect
    /// mirror or refractor instead (pbrt-v4's threshold). Such a lobe spreads a ray by less than
    /// about a milliradian, which no image tells from a mirror; as a microfacet lobe its peak
    /// D ~ 1 / (pi alpha^2) would make next-event estimation through it a source of fireflies,
    /// while as a delta lobe it is sampled without noise and skipped by next-event estimation.
    static constexpr float kSmoothAlpha = 1e-3f;

    constexpr TrowbridgeReitz() = default;
    /// alpha >= 0 along the frame's s (x) and t (y) axes; 0 is a perfect mirror.
    constexpr TrowbridgeReitz(float alphaX, float alphaY)
        : alphaX_(std::max(alphaX, 0.f)), alphaY_(std::max(alphaY, 0.f)) {}
    constexpr explicit TrowbridgeReitz(float alpha) : TrowbridgeReitz(alpha, alpha) {}

    constexpr float alphaX() const { return alphaX_; }
    constexpr float alphaY() const { return alphaY_; }
    /// True when the lobes treat the surface as smooth (see kSmoothAlpha). The densities below
    /// are zero for such a distribution: its delta peak has no density.
    constexpr bool effectivelySmooth() const { return std::max(alphaX_, alphaY_) < kSmoothAlpha; }

    /// Density of microfacet normals per unit solid angle, normalised so that the projected
    /// area of the microfacets is that of the surface: the integral of D(wm) cos(theta_m) over
    /// the hemisphere is 1. Zero below the surface.
    float D(const Vec3f& wm) const {
        if (wm.z <= 0 || effectivelySmooth()) return 0;
        // 1 / (pi ax ay cos^4 (1 + tan^2 (cos^2 phi / ax^2 + sin^2 phi / ay^2))^2), multiplied
        // through by cos^4: finite at every wm, with no tangent to overflow near the horizon.
        float x = wm.x / alphaX_, y = wm.y / alphaY_;
        float s = x * x + y * y + wm.z * wm.z;
        return 1 / (kPi * alphaX_ * alphaY_ * s * s);
    }

    /// Smith's auxiliary function: the projected area of the microfacets that w sees backfacing,
    /// relative to the area of the surface seen from w. Unbounded at grazing w, where the largest
    /// float stands in for it (G1 and G below are formed without it and are exactly 0 there).
    float Lambda(const Vec3f& w) const {
        float a2 = alpha2Tan2Cos2(w);
        if (a2 == 0) return 0;
        float z = std::abs(w.z);
        // (sqrt(1 + alpha^2 tan^2) - 1) / 2 with the difference formed without cancellation.
        float s = std::sqrt(z * z + a2);
        return std::min(a2 / (2 * z * (s + z)), std::numeric_limits<float>::max());
    }

    /// Smith's masking: the fraction of the microfacets facing w that w sees, 1 / (1 + Lambda(w)).
    float G1(const Vec3f& w) const { return std::abs(w.z) * g1OverCos(w); }

    /// Height-correlated masking-shadowing 1 / (1 + Lambda(wo) + Lambda(wi)) (Heitz 2014),
    /// multiplied through by cos(theta_o) cos(theta_i) so that it stays finite at grazing.
    float G(const Vec3f& wo, const Vec3f& wi) const {
        float zo = std::abs(wo.z), zi = std::abs(wi.z);
        if (zo == 0 || zi == 0) return 0;
        float so = std::sqrt(zo * zo + alpha2Tan2Cos2(wo));
        float si = std::sqrt(zi * zi + alpha2Tan2Cos2(wi));
        return 2 * zo * zi / (so * zi + si * zo);
    }

    /// Distribution of the normals visible from w (Heitz 2014): G1(w) / |cos theta_w|
    /// max(0, w.wm) D(wm), with w taken on the upper side (-w when below). Integrates to 1 over wm.
    float D(const Vec3f& w, const Vec3f& wm) const {
        float cosM = w.z < 0 ? -dot(w, wm) : dot(w, wm);
        if (cosM <= 0) return 0;
        return g1OverCos(w) * cosM * D(wm);
    }

    /// The density per unit solid angle with which sampleVisibleNormal(w, u) returns wm.
    float pdf(const Vec3f& w, const Vec3f& wm) const { return D(w, wm); }

    /// Samples a microfacet normal wm visible from w with density D(w, wm), u in [0, 1)^2: Dupuy
    /// and Benyoub's spherical caps (2023), which sample the visible normals of the distribution
    /// stretched to alpha = 1 (a hemisphere) as a cap of the unit sphere around the stretched
    /// view direction, with no frame to build around it (Heitz 2018 needs one, and a special
    /// case where it degenerates). A smooth distribution returns the normal (0, 0, 1).
    Vec3f sampleVisibleNormal(const Vec3f& w, Vec2f u) const {
        if (effectivelySmooth()) return {0, 0, 1};
        Vec3f wu = w.z < 0 ? -w : w;
        Vec3f wh = normalize(Vec3f{alphaX_ * wu.x, alphaY_ * wu.y, wu.z});
        // A point of the cap z > -wh.z of the unit sphere, uniformly; with wh added it is a
        // visible normal of the stretched hemisphere.
        float phi = 2 * kPi * u.x;
        float z = (1 - u.y) * (1 + wh.z) - wh.z;
        float sinTheta = std::sqrt(std::clamp(1 - z * z, 0.f, 1.f));
        Vec3f h = Vec3f{sinTheta * std::cos(phi), sinTheta * std::sin(phi), z} + wh;
        // Unstretching maps normals by the inverse transpose of the stretch, diag(ax, ay, 1).
        Vec3f wm{alphaX_ * h.x, alphaY_ * h.y, std::max(h.z, 0.f)};
        float len2 = dot(wm, wm);
        // h = 0 only where the cap point is -wh, its excluded rim: no normal, so the normal.
        if (!(len2 > 0)) return {0, 0, 1};
        return wm / std::sqrt(len2);
    }

  private:
    // alpha^2 tan^2(theta) cos^2(theta) of w, for an anisotropic alpha along its azimuth.
    float alpha2Tan2Cos2(const Vec3f& w) const {
        float x = alphaX_ * w.x, y = alphaY_ * w.y;
        return x * x + y * y;
    }
    // G1(w) / |cos theta_w| = 2 / (|cos| + sqrt(cos^2 + alpha^2 sin^2)): finite but at w = 0.
    float g1OverCos(const Vec3f& w) const {
        float z = std::abs(w.z);
        float s = std::sqrt(z * z + alpha2Tan2Cos2(w));
        return s + z > 0 ? 2 / (s + z) : 0;
    }

    float alphaX_ = 0, alphaY_ = 0;
};

}  // namespace glint
