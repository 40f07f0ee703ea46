// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <glint/math.h>
#include <glint/object.h>

namespace glint {

struct SurfaceHit;
struct AreaGrid;

/// A direction towards a light from a point it illuminates.
struct LightSample {
    /// Unit direction from the shaded point towards the light.
    Vec3f wi;
    /// Distance to the light along wi; infinity for lights at infinity.
    float distance = 0;
    /// Radiance arriving at the shaded point, before any shadowing. For a delta light (a point,
    /// a spot, a direction), the irradiance it delivers there on a surface facing it.
    Colour radiance;
    /// Density of wi per unit solid angle; 1 for delta lights, whose one direction is certain.
    float pdf = 1;
    /// True for lights that only sample() can reach (points, spots, directions): no ray hits
    /// them, so multiple importance sampling gives them the whole weight.
    bool delta = true;
    /// For area lights: which of the light's primitives (its mesh's triangle index) the point
    /// is on. A shadow ray towards it ignores that primitive: a flat primitive cannot hide its
    /// own point, and a ray grazing it would otherwise hit it just short of its end, within the
    /// intersector's rounding. kNoPrimitive for other lights.
    uint32_t primitive = kNoPrimitive;
    static constexpr uint32_t kNoPrimitive = 0xffffffffu;
    /// For a delta light with POV-Ray's `area_light` (since ABI 9.0): the grid of points its
    /// shadow is sampled at (glint/area_grid.h). wi and distance still lead to its centre, which
    /// is where the shading takes its direction from. Null for every other light.
    const AreaGrid* grid = nullptr;
};

class GLINT_API Light : public Object {
  public:
    /// Samples a direction from `p` towards the light; u in [0, 1)^2 (delta lights ignore it).
    /// False when the light does not reach `p` at all (outside a spot cone, say).
    virtual bool sample(const Vec3f& p, Vec2f u, LightSample* sample) const = 0;
    /// The density per unit solid angle with which sample() from `p` picks wi; zero for delta
    /// lights.
    virtual float pdf(const Vec3f& /*p*/, const Vec3f& /*wi*/) const { return 0; }
    /// For area lights: the density per unit solid angle with which sample() from `p` picks the
    /// direction to `onLight`, a hit on this light's surface (whose `light` is this).
    virtual float pdfOfHit(const Vec3f& /*p*/, const SurfaceHit& /*onLight*/) const { return 0; }
    /// True for lights at infinity (environments): a ray leaving the scene sees radiance().
    virtual bool isInfinite() const { return false; }
    /// Radiance along a ray that leaves the scene; zero unless isInfinite().
    virtual Colour radiance(const Ray& /*ray*/) const { return {}; }
    /// Total emitted power (luminance-weighted), for choosing lights in proportion to it; lights
    /// at infinity measure it over the disc of the scene's bounding sphere.
    virtual float power(const Bounds3f& sceneBounds) const = 0;
    /// False for lights that trace no shadow rays (POV-Ray's shadowless).
    virtual bool castsShadows() const { return true; }
};

}  // namespace glint
