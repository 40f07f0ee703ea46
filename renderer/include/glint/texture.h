// SPDX-License-Identifier: Apache-2.0
// Textures: values that vary over a surface, looked up at a hit from its uv, its position and
// the footprint of the ray that found it, so that a lookup can be filtered over the area a
// pixel sees instead of point-sampled (which aliases). Footprints come from ray cones (Amanatides
// 1984; Akenine-Moller et al., "Texture Level of Detail Strategies for Real-Time Ray Tracing",
// Ray Tracing Gems, 2019): a camera ray starts as a cone as wide as one pixel, and integrators
// carry its width along the path.
#pragma once

#include <glint/math.h>
#include <glint/object.h>

#include <algorithm>
#include <cmath>

namespace glint {

struct SurfaceHit;

/// A colour with coverage: textures return both (glTF's base colour texture holds alpha).
/// `filter` and `transmit` are POV-Ray's two kinds of transparency of a pigment (light passing
/// through tinted by the colour, and untinted); textures that do not have them leave them 0.
struct Rgba {
    Colour rgb;
    float a = 1;
    float filter = 0;
    float transmit = 0;
};

/// The cone a ray stands for: `width` across at its origin, widening by `spread` (radians, the
/// cone's full angle, small) per unit of distance along a unit direction.
struct RayCone {
    float width = 0;
    float spread = 0;
    /// The width at distance t along the ray.
    float widthAt(float t) const { return width + spread * t; }
};

/// Where a texture is looked up: texture coordinates, their derivatives across the footprint
/// (one pixel of the image, as the ray cone maps it onto the surface), and the render-space
/// point, for solid (3D) textures. Zero derivatives mean a point lookup.
struct TextureQuery {
    Vec2f uv;
    Vec2f duvdx, duvdy;
    Vec3f p;
    /// The second texture-coordinate set and its derivatives (since ABI 9.0; glTF's
    /// TEXCOORD_1), for textures that ask for it: the first set's where the surface has no
    /// second (SurfaceHit::textureQuery()).
    Vec2f uv1, duv1dx, duv1dy;
};

class GLINT_API Texture : public Object {
  public:
    /// The texture's value at `q`, filtered over q's footprint. Colours are scene-linear
    /// (Rec. 709 primaries, as the rest of Glint): image textures are converted on load.
    virtual Rgba eval(const TextureQuery& q) const = 0;
    /// The shading normal `n` (unit, render space, on the side the ray came from) as this
    /// texture perturbs it at `q` (since ABI 10.0): what a bump texture, POV-Ray's `normal { }`,
    /// gives the classic material's `normal` parameter. The result is unit; the default, for
    /// textures that only colour, returns n.
    virtual Vec3f perturbNormal(const TextureQuery& /*q*/, const Vec3f& n) const { return n; }
};

/// The longest a footprint may be stretched relative to its width at grazing incidence. The
/// elongation 1 / |cos theta| grows without bound there; OpenImageIO's filter stops following
/// past its own maximum anisotropy (32 by default), so the footprint is capped at the same
/// ratio and stays finite.
inline constexpr float kMaxFootprintAnisotropy = 32;

/// Texture-coordinate derivatives across a footprint: the ray cone of width `width` arriving
/// along unit `d` meets the surface (normal `n`, tangents dpdu, dpdv) in an ellipse, `width`
/// across perpendicular to the plane of d and n and width / |cos theta| along it. Each axis of
/// the ellipse is projected onto (dpdu, dpdv) by least squares (pbrt-v4's
/// SurfaceInteraction::ComputeDifferentials). Zero when the tangents are degenerate.
inline void footprintDerivatives(const Vec3f& d, const Vec3f& n, const Vec3f& dpdu,
                                 const Vec3f& dpdv, float width, Vec2f* duvdx, Vec2f* duvdy) {
    *duvdx = *duvdy = {0, 0};
    if (!(width > 0)) return;
    float cosTheta = std::abs(dot(d, n));
    Vec3f across = cross(d, n);
    float acrossLength = length(across);
    // Head-on, every tangent direction is "across": take one of the surface's own.
    across = acrossLength > 0 ? across / acrossLength : normalize(dpdu);
    Vec3f along = cross(n, across);
    float stretch =
        std::min(1 / std::max(cosTheta, 1 / kMaxFootprintAnisotropy), kMaxFootprintAnisotropy);
    Vec3f dpdx = across * width, dpdy = along * (width * stretch);

    float a00 = dot(dpdu, dpdu), a01 = dot(dpdu, dpdv), a11 = dot(dpdv, dpdv);
    float det = a00 * a11 - a01 * a01;
    if (!(det > 0) || !std::isfinite(det)) return;
    float invDet = 1 / det;
    auto solve = [&](const Vec3f& dp) {
        float b0 = dot(dpdu, dp), b1 = dot(dpdv, dp);
        Vec2f duv{(a11 * b0 - a01 * b1) * invDet, (a00 * b1 - a01 * b0) * invDet};
        return std::isfinite(duv.x) && std::isfinite(duv.y) ? duv : Vec2f{0, 0};
    };
    *duvdx = solve(dpdx);
    *duvdy = solve(dpdy);
}

}  // namespace glint
