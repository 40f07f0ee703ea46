// SPDX-License-Identifier: Apache-2.0
#include "render/samplers.h"

#include <algorithm>
#include <bit>

namespace glint {

namespace {

uint32_t reverseBits(uint32_t v) {
    v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
    v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
    v = ((v >> 4) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4);
    v = ((v >> 8) & 0x00ff00ffu) | ((v & 0x00ff00ffu) << 8);
    return (v >> 16) | (v << 16);
}

// Sobol's generator matrices for dimensions 0 and 1, column by column (bit i of the index
// selects column i). Dimension 0 is the van der Corput radical inverse; dimension 1 comes from
// the primitive polynomial x + 1, whose direction numbers follow v_i = v_{i-1} ^ (v_{i-1} >> 1).
struct SobolMatrices {
    uint32_t m[2][32];
    constexpr SobolMatrices() : m{} {
        uint32_t v = 0x80000000u;
        for (int i = 0; i < 32; ++i) {
            m[0][i] = 0x80000000u >> i;
            m[1][i] = v;
            v ^= v >> 1;
        }
    }
};
constexpr SobolMatrices kSobol;

// Laine and Karras's hash-based Owen scrambling in the form pbrt-v4 uses (FastOwenScrambler):
// each bit is flipped by a hash of the bits above it, which keeps the net's stratification.
uint32_t owenScramble(uint32_t v, uint32_t seed) {
    v = reverseBits(v);
    v ^= v * 0x3d20adeau;
    v += seed;
    v *= (seed >> 16) | 1u;
    v ^= v * 0x05526c56u;
    v ^= v * 0x53a22864u;
    return reverseBits(v);
}

}  // namespace

float sobolOwen(uint32_t a, int dimension, uint32_t scramble) {
    // Dimension 0's matrix is the bit reversal itself; dimension 1's columns are XORed for the
    // index's set bits only. The sampler's cost is here, paid at every dimension of every path.
    uint32_t v = 0;
    if (dimension == 0) {
        v = reverseBits(a);
    } else {
        for (; a != 0; a &= a - 1) v ^= kSobol.m[dimension][std::countr_zero(a)];
    }
    v = owenScramble(v, scramble);
    // The largest float below one: 0x1p-32 * v may round up to 1.
    return std::min(float(v) * 0x1p-32f, 0x1.fffffep-1f);
}

uint32_t permutationElement(uint32_t i, uint32_t n, uint32_t p) {
    const bool powerOfTwo = (n & (n - 1)) == 0;
    uint32_t w = n - 1;
    w |= w >> 1;
    w |= w >> 2;
    w |= w >> 4;
    w |= w >> 8;
    w |= w >> 16;
    // Cycle-walking over the smallest power of two that covers n: a bijection on [0, w] applied
    // until it lands in [0, n).
    do {
        i ^= p;
        i *= 0xe170893du;
        i ^= p >> 16;
        i ^= (i & w) >> 4;
        i ^= p >> 8;
        i *= 0x0929eb3fu;
        i ^= p >> 23;
        i ^= (i & w) >> 1;
        i *= 1 | p >> 27;
        i *= 0x6935fa69u;
        i ^= (i & w) >> 11;
        i *= 0x74dcb303u;
        i ^= (i & w) >> 2;
        i *= 0x9e501cc3u;
        i ^= (i & w) >> 2;
        i *= 0xc860a3dfu;
        i &= w;
        i ^= i >> 5;
    } while (i >= n);
    // The usual spp is a power of two: the modulo is then a mask, not a division.
    return powerOfTwo ? (i + p) & w : (i + p) % n;
}

float SobolSampler::get1D() {
    uint64_t h = hash(dimension_++);
    uint32_t index = permutationElement(index_, spp_, uint32_t(h));
    return sobolOwen(index, 0, uint32_t(h >> 32));
}

Vec2f SobolSampler::get2D() {
    uint64_t h = hash(dimension_);
    dimension_ += 2;
    uint32_t index = permutationElement(index_, spp_, uint32_t(h));
    // Both coordinates from one index: the pair is a scrambled (0, 2)-net, each coordinate with
    // a scramble of its own (the hash's high half, and that half mixed again by MurmurHash3's
    // 32-bit finaliser).
    uint32_t sx = uint32_t(h >> 32), sy = sx;
    sy ^= sy >> 16;
    sy *= 0x85ebca6bu;
    sy ^= sy >> 13;
    sy *= 0xc2b2ae35u;
    sy ^= sy >> 16;
    return {sobolOwen(index, 0, sx), sobolOwen(index, 1, sy)};
}

}  // namespace glint
