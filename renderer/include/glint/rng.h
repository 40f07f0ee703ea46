// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>

namespace glint {

/// 64-bit mixing function (SplitMix64 finaliser); used to derive independent streams.
constexpr uint64_t mixBits(uint64_t v) {
    v ^= v >> 31;
    v *= 0x7fb5d329728ea185ull;
    v ^= v >> 27;
    v *= 0x81dadef4bc2dd44dull;
    v ^= v >> 33;
    return v;
}

/// PCG32 (O'Neill 2014). Seeded per pixel and sample from the render seed, so the sequence a
/// pixel sees never depends on which thread renders it.
class Rng {
  public:
    constexpr Rng() = default;
    constexpr Rng(uint64_t seqIndex, uint64_t seed) { setSequence(seqIndex, seed); }
    constexpr void setSequence(uint64_t seqIndex, uint64_t seed) {
        state_ = 0u;
        inc_ = (seqIndex << 1u) | 1u;
        next();
        state_ += seed;
        next();
    }
    constexpr uint32_t next() {
        uint64_t old = state_;
        state_ = old * 0x5851f42d4c957f2dULL + inc_;
        uint32_t xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
        uint32_t rot = uint32_t(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((~rot + 1u) & 31));
    }
    /// Uniform in [0, 1).
    constexpr float uniform() { return float(next() >> 8) * 0x1p-24f; }

  private:
    uint64_t state_ = 0x853c49e6748fea9bULL, inc_ = 0xda3e39cb94b95bdbULL;
};

}  // namespace glint
