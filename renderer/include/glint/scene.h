// SPDX-License-Identifier: Apache-2.0
// What an integrator sees of the scene: closest-hit and shadow queries in render space.
#pragma once

#include <glint/math.h>
#include <glint/texture.h>

#include <cstdint>
#include <limits>
#include <span>

namespace glint {

class Light;
class Material;

/// An intersection in render space, with everything needed to shade and to spawn rays from it.
struct SurfaceHit {
    float t = 0;
    Vec3f p;
    /// Conservative per-axis bound on the absolute error of p.
    Vec3f pError;
    /// Unit geometric normal as the shape defines it (outward for closed solids).
    Vec3f ng;
    /// Unit shading normal on the same side as ng.
    Vec3f ns;
    Vec2f uv;
    /// The mesh's per-vertex colour and coverage at the hit (since ABI 9.0; glTF's COLOR_0),
    /// which materials multiply into their base colour and alpha; white and opaque elsewhere.
    Colour vertexColour{1, 1, 1};
    float vertexAlpha = 1;
    /// Render-space derivatives of p with respect to u and v (zero when the shape has none).
    Vec3f dpdu, dpdv;
    /// The mesh's per-vertex tangent interpolated at the hit (since ABI 12.0; glTF's TANGENT,
    /// TriangleMesh::tangents) in render space, transformed as a vector as dpdu is: neither unit
    /// nor orthogonal to ns, which a normal map makes it before use. tangentSign is the
    /// bitangent's sign in render space, -1 or 1 (a mirroring placement flips it), the
    /// bitangent being cross(ns, tangent) * tangentSign. Both zero where the shape has none.
    Vec3f tangent;
    float tangentSign = 0;
    /// The second texture-coordinate set at the hit and dp/du, dp/dv for it (since ABI 9.0;
    /// glTF's TEXCOORD_1), set where hasUv1 (meshes with `uvs1`).
    Vec2f uv1;
    Vec3f dpdu1, dpdv1;
    bool hasUv1 = false;
    /// The cone of the ray that found the hit (one pixel of the image wide): its unit direction
    /// and its width at the hit, set by the integrator (setFootprint); zero width for a point
    /// lookup. The uv derivatives are derived from it only when a texture is looked up
    /// (textureQuery()), not on every hit of every ray.
    Vec3f footprintDirection;
    float footprintWidth = 0;
    const Material* material = nullptr;
    /// The light this surface is, when its material emits and the host samples it as an area
    /// light: the path tracer weights emission found by BSDF sampling against that light's own
    /// sampling (Light::pdfOfHit). Null otherwise.
    const Light* light = nullptr;
    uint32_t geometryId = 0;
    uint32_t primitiveId = 0;

    /// Set by the host for hits on solids: moves a spawned ray's origin along the ray until the
    /// solid's exact inside() test puts it on the side the ray is going to. Near an edge (a
    /// cylinder's rim) the error box crosses onto the other face, and an offset along ng alone
    /// can leave the origin outside that face.
    /// It moves the origin by less than `reach` (half the way to a target, so that a shadow
    /// ray's origin never passes its light).
    Vec3f (*settleOrigin)(const SurfaceHit& hit, const Vec3f& origin, const Vec3f& d,
                          float reach) = nullptr;
    /// Index of refraction of the medium on the outside of the surface here, for materials
    /// that bound a medium (Material::interiorIor()): 1 in vacuum or air, another dielectric's
    /// index where the path tracer finds this surface inside it (glass in water).
    float outsideIor = 1;
    const void* solid = nullptr;  // the host's record for settleOrigin

    /// Sets the footprint of a ray cone `width` wide at the hit, arriving along unit `d`.
    void setFootprint(const Vec3f& d, float width) {
        footprintDirection = d;
        footprintWidth = width;
    }
    /// Where textures are looked up at this hit, with the footprint's uv derivatives.
    TextureQuery textureQuery() const {
        TextureQuery q{uv, {}, {}, p, {}, {}, {}};
        footprintDerivatives(footprintDirection, ng, dpdu, dpdv, footprintWidth, &q.duvdx,
                             &q.duvdy);
        if (hasUv1) {
            q.uv1 = uv1;
            footprintDerivatives(footprintDirection, ng, dpdu1, dpdv1, footprintWidth, &q.duv1dx,
                                 &q.duv1dy);
        } else {
            q.uv1 = q.uv;
            q.duv1dx = q.duvdx;
            q.duv1dy = q.duvdy;
        }
        return q;
    }

    /// A ray leaving the surface in direction `d`, its origin offset by the hit's error bound to
    /// the side `d` points to, so it cannot hit the surface it starts on.
    Ray spawnRay(const Vec3f& d) const {
        Vec3f o = offsetRayOrigin(p, pError, ng, d);
        if (settleOrigin) o = settleOrigin(*this, o, d, std::numeric_limits<float>::infinity());
        return {o, d};
    }
    /// A ray towards the point `target`: its direction is target - origin, so t = 1 at target.
    Ray spawnRayTo(const Vec3f& target) const {
        Vec3f o = offsetRayOrigin(p, pError, ng, target - p);
        if (settleOrigin) o = settleOrigin(*this, o, target - p, 0.5f * length(target - p));
        return {o, target - o};
    }
};

class GLINT_API SceneView {
  public:
    virtual ~SceneView() = default;
    /// Closest hit with t in (0, tMax).
    virtual bool intersect(const Ray& ray, float tMax, SurfaceHit* hit) const = 0;
    /// The fraction of light that reaches ray.o + tMax * ray.d from ray.o: zero when an opaque
    /// surface is in the way, the product of the transmission of each transmissive one otherwise.
    virtual Colour transmittance(const Ray& ray, float tMax) const = 0;
    /// transmittance() of a shadow ray towards a point on an area light, found by
    /// light.sample(): primitive `primitive` of `light` (LightSample::primitive) does not
    /// occlude it. The default, for views without area lights, is transmittance().
    virtual Colour transmittanceTo(const Ray& ray, float tMax, const Light* /*light*/,
                                   uint32_t /*primitive*/) const {
        return transmittance(ray, tMax);
    }
    virtual std::span<const Light* const> lights() const = 0;
    /// Every material of the scene, for an integrator that prepares for what they need (Whitted
    /// walks shadow rays only when some interior fades). Empty for views without a scene.
    virtual std::span<const Material* const> materials() const { return {}; }
    /// Render-space bounds of the bounded geometry (infinite planes excluded); empty when none.
    virtual Bounds3f bounds() const = 0;
    /// Radiance of a ray that leaves the scene.
    virtual Colour background(const Ray& ray) const = 0;
    /// POV-Ray's global ambient_light, multiplied into every finish's ambient term.
    virtual Colour ambientLight() const = 0;
};

}  // namespace glint
