// SPDX-License-Identifier: Apache-2.0
// Emissive analytic shapes as lights: a placed shape that can sample itself (Shape::sampleFrom:
// a sphere by its cone of directions, a disk by area), under a transform that keeps angles.
#pragma once

#include <glint/glint.h>
#include <glint/light_parts.h>

#include <optional>

namespace glint {

class ShapeAreaLight final : public Light, public LightParts {
  public:
    /// Nothing when the shape cannot be sampled or the transform does not keep angles (a
    /// non-uniform scale or a shear would make object-space solid angles wrong in render space).
    static std::optional<ShapeAreaLight> make(const Shape& shape, const Transform& renderFromObject,
                                              const Material& material);

    bool sample(const Vec3f& p, Vec2f u, LightSample* sample) const override;
    float pdfOfHit(const Vec3f& p, const SurfaceHit& onLight) const override;
    float power(const Bounds3f& sceneBounds) const override;

    // One part, whose normals a light BVH takes to point every way (the shape's own are not
    // known here).
    uint32_t partCount() const override { return 1; }
    LightBounds partBounds(uint32_t part) const override;
    bool samplePart(uint32_t, const Vec3f& p, Vec2f u, LightSample* s) const override {
        return sample(p, u, s);
    }
    uint32_t partOf(const SurfaceHit&) const override { return 0; }
    float pdfOfHitInPart(const Vec3f& p, const SurfaceHit& onLight) const override {
        return pdfOfHit(p, onLight);
    }

  private:
    ShapeAreaLight(const Shape& shape, const Transform& renderFromObject, double scale,
                   const Material& material);
    const Shape& shape_;
    Transform renderFromObject_, objectFromRender_;
    float area_;       // in render space
    Bounds3f bounds_;  // in render space
    const Material& material_;
    Colour meanRadiance_;
};

}  // namespace glint
