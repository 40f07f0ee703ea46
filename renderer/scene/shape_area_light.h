// SPDX-License-Identifier: Apache-2.0
// Emissive analytic shapes as lights: a placed shape that can sample itself (Shape::sampleFrom:
// a sphere by its cone of directions, a disk by area), under a transform that keeps angles.
#pragma once

#include <glint/glint.h>

#include <optional>

namespace glint {

class ShapeAreaLight final : public Light {
  public:
    /// Nothing when the shape cannot be sampled or the transform does not keep angles (a
    /// non-uniform scale or a shear would make object-space solid angles wrong in render space).
    static std::optional<ShapeAreaLight> make(const Shape& shape, const Transform& renderFromObject,
                                              const Material& material);

    bool sample(const Vec3f& p, Vec2f u, LightSample* sample) const override;
    float pdfOfHit(const Vec3f& p, const SurfaceHit& onLight) const override;
    float power(const Bounds3f& sceneBounds) const override;

  private:
    ShapeAreaLight(const Shape& shape, const Transform& renderFromObject, double scale,
                   const Material& material);
    const Shape& shape_;
    Transform renderFromObject_, objectFromRender_;
    float area_;  // in render space
    const Material& material_;
    Colour meanRadiance_;
};

}  // namespace glint
