// SPDX-License-Identifier: Apache-2.0
// Where integrators get their random numbers: one sample's stream of dimensions. The render loop
// starts every sample of every pixel afresh from (seed, pixel, sample index) alone, so the
// numbers a pixel sees never depend on the thread or tile that renders it.
#pragma once

#include <glint/api.h>
#include <glint/math.h>

#include <cstdint>

namespace glint {

class GLINT_API Sampler {
  public:
    virtual ~Sampler() = default;
    /// The next dimension, uniform in [0, 1).
    virtual float get1D() = 0;
    /// The next two dimensions, uniform in [0, 1)^2, as one stratified pair where the sampler
    /// stratifies (draw a direction's two numbers with this, not with two get1D calls).
    virtual Vec2f get2D() = 0;
};

}  // namespace glint
