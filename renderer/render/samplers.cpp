// SPDX-License-Identifier: Apache-2.0
#include "render/samplers.h"

#include <algorithm>
#include <bit>

namespace glint {

namespace {

uint32_t reverseBits(uint32_t v) {
    v = __builtin_bswap32(v);
    v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
    v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
    return ((v >> 4) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4);
}

// Sobol's generator matrix for dimension 1, column by column (bit i of the index selects column
// i), each column bit-reversed: the scrambler below works on reversed values, so the reversal of
// the XOR of columns is the XOR of reversed columns. Dimension 0 is the van der Corput radical
// inverse, whose matrix is the bit reversal itself. Dimension 1 comes from the primitive
// polynomial x + 1, whose direction numbers follow v_i = v_{i-1} ^ (v_{i-1} >> 1).
struct ReversedSobolDimension1 {
    uint32_t m[32];
    constexpr ReversedSobolDimension1() : m{} {
        uint32_t v = 0x80000000u;
        for (int i = 0; i < 32; ++i) {
            uint32_t r = 0;
            for (int b = 0; b < 32; ++b)
                if (v & (1u << b)) r |= 0x80000000u >> b;
            m[i] = r;
            v ^= v >> 1;
        }
    }
};
constexpr ReversedSobolDimension1 kSobol1;

// Laine and Karras's hash-based Owen scrambling in the form pbrt-v4 uses (FastOwenScrambler):
// each bit is flipped by a hash of the bits above it, which keeps the net's stratification. It
// takes and returns the point's bits reversed (pbrt-v4 reverses on the way in and out).
uint32_t owenScrambleReversed(uint32_t v, uint32_t seed) {
    v ^= v * 0x3d20adeau;
    v += seed;
    v *= (seed >> 16) | 1u;
    v ^= v * 0x05526c56u;
    v ^= v * 0x53a22864u;
    return v;
}

}  // namespace

float sobolOwen(uint32_t a, int dimension, uint32_t scramble) {
    // The point's bits reversed: for dimension 0 that is the index itself. The sampler's cost is
    // here, paid at every dimension of every path, hence the one reversal per point.
    uint32_t reversed = a;
    if (dimension != 0) {
        reversed = 0;
        for (; a != 0; a &= a - 1) reversed ^= kSobol1.m[std::countr_zero(a)];
    }
    uint32_t v = reverseBits(owenScrambleReversed(reversed, scramble));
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
