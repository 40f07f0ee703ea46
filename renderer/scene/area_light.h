// SPDX-License-Identifier: Apache-2.0
// Emissive triangle meshes as lights. The scene builder makes one for every placement of a
// triangle mesh whose material emits, so that the path tracer samples emitters directly instead
// of waiting for paths to hit them.
#pragma once

#include <glint/glint.h>
#include <glint/light_parts.h>

#include <memory>
#include <vector>

namespace glint {

/// A placed emissive triangle mesh, sampled uniformly by area: a triangle chosen in proportion
/// to its render-space area, then a point uniform on it. The radiance is the material's
/// emitted() at that point towards the shaded point, so one-sided and textured emission work.
/// Its parts (LightParts) are its triangles, each sampled uniformly by area, for a light BVH.
class MeshAreaLight final : public Light, public LightParts {
  public:
    MeshAreaLight(const TriangleMesh& mesh, const Transform& renderFromObject,
                  const Material& material);

    bool sample(const Vec3f& p, Vec2f u, LightSample* sample) const override;
    float pdfOfHit(const Vec3f& p, const SurfaceHit& onLight) const override;
    float power(const Bounds3f& sceneBounds) const override;
    float area() const { return totalArea_; }

    uint32_t partCount() const override { return uint32_t(triangles_.size()); }
    LightBounds partBounds(uint32_t part) const override;
    bool samplePart(uint32_t part, const Vec3f& p, Vec2f u, LightSample* sample) const override;
    uint32_t partOf(const SurfaceHit& onLight) const override;
    float pdfOfHitInPart(const Vec3f& p, const SurfaceHit& onLight) const override;

  private:
    struct Triangle {
        Vec3f p0, p1, p2;
        Vec3f n;         // unit geometric normal, by the winding
        uint32_t index;  // in the mesh (degenerate triangles are left out here)
        float area;
    };
    // A point uniform on triangle `t` (u in [0, 1)^2) as a sample for p, whose density per unit
    // solid angle is that of the point on an emitter of area `area`.
    bool sampleTriangle(const Triangle& t, float area, const Vec3f& p, Vec2f u,
                        LightSample* s) const;
    std::vector<uint32_t> partOfTriangle_;  // by mesh index; kNoPart for degenerate ones
    static constexpr uint32_t kNoPart = 0xffffffffu;
    bool twoSided_ = false;
    std::vector<Triangle> triangles_;
    std::vector<float> cdf_;  // of area, ending at exactly 1
    float totalArea_ = 0;
    const Material& material_;
    Colour meanRadiance_;
};

}  // namespace glint
