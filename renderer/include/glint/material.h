// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <glint/math.h>
#include <glint/object.h>

namespace glint {

struct SurfaceHit;

/// POV-Ray's classic finish at one surface point: what the Whitted integrator shades with.
/// Defaults are POV-Ray 3.7's.
struct ClassicFinish {
    Colour pigment{0, 0, 0};
    float ambient = 0.1f;
    float diffuse = 0.6f;
    float brilliance = 1.0f;
    float phong = 0.0f;
    float phongSize = 40.0f;
    float specular = 0.0f;
    float roughness = 0.05f;
    Colour reflection{0, 0, 0};
    /// Fraction of light passing through the surface (POV-Ray's transmit, per channel).
    Colour transmission{0, 0, 0};
    float ior = 1.0f;
    /// Weight reflection and refraction by the dielectric Fresnel term.
    bool fresnel = false;
};

class GLINT_API Material : public Object {
  public:
    virtual ClassicFinish classic(const SurfaceHit& hit) const = 0;
    /// How much light a shadow ray keeps when it crosses this surface (zero: opaque).
    virtual Colour shadowTransmission(const SurfaceHit& hit) const = 0;
    /// False when shadowTransmission() is zero everywhere; lets the host skip shadow filtering.
    virtual bool mayTransmit() const = 0;
};

}  // namespace glint
