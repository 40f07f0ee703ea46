// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <glint/math.h>
#include <glint/object.h>

namespace glint {

struct LightSample {
    /// Unit direction from the shaded point towards the light.
    Vec3f wi;
    /// Distance to the light along wi; infinity for lights at infinity.
    float distance = 0;
    /// Radiance arriving at the shaded point, before any shadowing.
    Colour radiance;
};

class GLINT_API Light : public Object {
  public:
    /// False when the light does not reach `p` at all (outside a spot cone, say).
    virtual bool sample(const Vec3f& p, LightSample* sample) const = 0;
    /// False for lights that trace no shadow rays (POV-Ray's shadowless).
    virtual bool castsShadows() const { return true; }
};

}  // namespace glint
