// SPDX-License-Identifier: Apache-2.0
// Pixel reconstruction filters. Every sample lies in its own pixel and is splatted, with the
// filter's weight, into each pixel whose filter support holds it; a pixel's value is then
// sum(w f) / sum(w) over every sample that reaches it. A filter wider than a pixel thereby
// averages many more samples per pixel than it traces (Mitsuba 3 does the same): a Gaussian of
// sigma 0.5 has about a third of a box filter's variance at equal spp, where weighting only a
// pixel's own samples by it would triple the box's instead.
#pragma once

#include "scene/scene.h"

#include <algorithm>
#include <cmath>

namespace glint {

class PixelFilterWeights {
  public:
    explicit PixelFilterWeights(const RenderSettings& s) {
        if (s.filter == PixelFilter::Gaussian) {
            // Mitsuba's gaussian: support 4 sigma, shifted to reach 0 at its edge so that the
            // weight is continuous there.
            radius_ = 4 * s.gaussianSigma;
            invTwoSigma2_ = 1.f / (2 * s.gaussianSigma * s.gaussianSigma);
            floor_ = std::exp(-radius_ * radius_ * invTwoSigma2_);
            gaussian_ = true;
        }
        // A sample at x + u (u in [0, 1)) reaches the pixels whose centres lie within the radius.
        margin_ = std::max(0, int(std::ceil(radius_ - 0.5f)));
    }
    /// How many pixels beyond its own a sample reaches on each side.
    int margin() const { return margin_; }
    /// The weight, along one axis, of a sample `d` pixels from a pixel centre.
    float weight1D(float d) const {
        if (!gaussian_) return std::abs(d) <= 0.5f ? 1.f : 0.f;
        if (!(std::abs(d) < radius_)) return 0;
        return std::max(0.f, std::exp(-d * d * invTwoSigma2_) - floor_);
    }

  private:
    bool gaussian_ = false;
    float radius_ = 0.5f;
    float invTwoSigma2_ = 0, floor_ = 0;
    int margin_ = 0;
};

}  // namespace glint
