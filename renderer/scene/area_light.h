// SPDX-License-Identifier: Apache-2.0
// Emissive triangle meshes as lights. The scene builder makes one for every placement of a
// triangle mesh whose material emits, so that the path tracer samples emitters directly instead
// of waiting for paths to hit them.
#pragma once

#include <glint/glint.h>

#include <memory>
#include <vector>

namespace glint {

/// A placed emissive triangle mesh, sampled uniformly by area: a triangle chosen in proportion
/// to its render-space area, then a point uniform on it. The radiance is the material's
/// emitted() at that point towards the shaded point, so one-sided and textured emission work.
class MeshAreaLight final : public Light {
  public:
    MeshAreaLight(const TriangleMesh& mesh, const Transform& renderFromObject,
                  const Material& material);

    bool sample(const Vec3f& p, Vec2f u, LightSample* sample) const override;
    float pdfOfHit(const Vec3f& p, const SurfaceHit& onLight) const override;
    float power(const Bounds3f& sceneBounds) const override;
    float area() const { return totalArea_; }

  private:
    struct Triangle {
        Vec3f p0, p1, p2;
        Vec3f n;         // unit geometric normal, by the winding
        uint32_t index;  // in the mesh (degenerate triangles are left out here)
    };
    std::vector<Triangle> triangles_;
    std::vector<float> cdf_;  // of area, ending at exactly 1
    float totalArea_ = 0;
    const Material& material_;
    Colour meanRadiance_;
};

}  // namespace glint
