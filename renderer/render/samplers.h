// SPDX-License-Identifier: Apache-2.0
// The samplers the render loop offers (render setting "sampler"):
//   independent  PCG32 numbers, one stream per pixel (every sample of a pixel continues it);
//                with it the render loop stratifies the pixel positions itself, as it always has
//   sobol        padded, Owen-scrambled Sobol points (Kollig and Keller 2002; pbrt-v4's
//                PaddedSobolSampler): every pair of dimensions is a (0, 2)-sequence of its own,
//                scrambled and shuffled by a hash of (seed, pixel, dimension), so that pairs are
//                uncorrelated while each pair is stratified at every power-of-two prefix. For a
//                power-of-two spp its error falls faster than 1/sqrt(spp) on smooth integrands.
#pragma once

#include "scene/scene.h"

#include <glint/rng.h>
#include <glint/sampler.h>

#include <cstdint>

namespace glint {

class IndependentSampler final : public Sampler {
  public:
    explicit IndependentSampler(Rng& rng) : rng_(rng) {}
    float get1D() override { return rng_.uniform(); }
    Vec2f get2D() override {
        float u = rng_.uniform();  // sequenced: the first number is x
        return {u, rng_.uniform()};
    }

  private:
    Rng& rng_;
};

class SobolSampler final : public Sampler {
  public:
    SobolSampler(uint64_t seed, int samplesPerPixel)
        : seedHash_(mixBits(seed ^ 0x6a09e667f3bcc909ull)), spp_(uint32_t(samplesPerPixel)) {}
    /// Starts sample `index` of the pixel with linear index `pixel`, at dimension 0.
    void startPixelSample(uint64_t pixel, uint32_t index) {
        if (pixel != pixel_ || !started_) {
            pixelHash_ = mixBits(seedHash_ ^ (pixel * 0x9e3779b97f4a7c15ull));
            pixel_ = pixel;
            started_ = true;
        }
        index_ = index;
        dimension_ = 0;
    }
    float get1D() override;
    Vec2f get2D() override;

  private:
    // One 64-bit hash per draw, of (seed, pixel) hashed once per pixel and the dimension: the
    // sampler's cost is in these hashes, paid at every dimension of every path.
    uint64_t hash(uint32_t dimension) const {
        return mixBits(pixelHash_ + uint64_t(dimension) * 0xbf58476d1ce4e5b9ull);
    }
    uint64_t seedHash_, pixelHash_ = 0;
    uint32_t spp_;
    uint64_t pixel_ = 0;
    bool started_ = false;
    uint32_t index_ = 0, dimension_ = 0;
};

/// The first two Sobol dimensions of point `a`, Owen-scrambled by `scramble` (exposed for tests).
float sobolOwen(uint32_t a, int dimension, uint32_t scramble);
/// Element `i` of a pseudo-random permutation of [0, n) chosen by `p` (Kensler 2013).
uint32_t permutationElement(uint32_t i, uint32_t n, uint32_t p);

}  // namespace glint
