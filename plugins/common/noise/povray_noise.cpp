// SPDX-License-Identifier: Apache-2.0
#include "povray_noise.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

namespace glint::povray {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766560;

// |d sum / dx| of generator 1's lattice sum, on any axis (noiseAxisSlopeBound derives it).
constexpr double kLatticeAxisSlope = 7;

// POV-Ray's texture tables draw from its one linear congruential generator, the same in every
// place it is used: x <- x * 1812433253 + 12345 in 32 bits, 15 bits taken from bits 16 to 30.
struct Lcg {
    uint32_t state;
    int next() {
        state = state * 1812433253u + 12345u;
        return int((state >> 16) & 0x7FFF);
    }
};

// The gradient table's entries: the CRC-16 (ARC polynomial, as POV-Ray's crctab) of the three
// doubles (0.12345 i, 0.12345 i, 0.12345 i) laid out big-endian, scaled into [-1, 1]. POV-Ray
// 3.7 compiles the values in as literals printed with six significant digits from a table made
// that way on a big-endian machine, so each is rounded to six digits here as well.
double gradientEntry(int i) {
    static const std::array<uint16_t, 256> crcTable = [] {
        std::array<uint16_t, 256> t{};
        for (unsigned n = 0; n < 256; ++n) {
            unsigned c = n;
            for (int k = 0; k < 8; ++k) c = (c & 1) ? (c >> 1) ^ 0xA001u : c >> 1;
            t[n] = uint16_t(c);
        }
        return t;
    }();
    double v = i * 0.12345;
    uint64_t bits;
    static_assert(sizeof bits == sizeof v);
    std::memcpy(&bits, &v, sizeof v);
    unsigned crc = 0;
    for (int component = 0; component < 3; ++component)
        for (int byte = 7; byte >= 0; --byte)
            crc = (crc >> 8) ^ crcTable[(crc ^ unsigned(bits >> (8 * byte))) & 0xFF];
    double value = crc * (2.0 / 65535.0) - 1.0;
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return std::strtod(text, nullptr);
}

constexpr int kSolidEntries = 2048;  // generator 3's lattice period (a power of two)
// Crackle's random sequence: a power of two, so that an index wraps by a mask (crackle draws
// 243 of them per lookup, where a 64-bit modulus would be most of the pattern's cost).
constexpr size_t kPatternRands = 32768;

struct Tables {
    std::array<uint16_t, 8192> hash{};
    // Entry 2k is gradient k, entry 2k + 1 its half: the interleaved layout POV-Ray indexes.
    std::array<double, 267 * 2> rtable{};
    std::array<int, 2 * (kSolidEntries + 1)> permutation{};
    std::array<Vec3d, 2 * (kSolidEntries + 1)> gradients{};
    std::array<double, kPatternRands> patternRands{};

    Tables() {
        // The hash: a Fisher-Yates shuffle of 0..4095 by the generator seeded with 0, repeated
        // once so that a hashed value plus a coordinate can index it without a modulus.
        for (int i = 0; i < 4096; ++i) hash[i] = uint16_t(i);
        Lcg lcg{0};
        for (int i = 4095; i >= 0; --i) std::swap(hash[i], hash[lcg.next() % 4096]);
        for (int i = 0; i < 4096; ++i) hash[4096 + i] = hash[i];

        for (int i = 0; i < 267; ++i) {
            rtable[2 * i] = gradientEntry(i);
            rtable[2 * i + 1] = rtable[2 * i] * 0.5;
        }

        // Generator 3: unit gradients by rejection from the cube, then a shuffle of every
        // other entry, from the generator seeded with 1 (POV-Ray's InitSolidNoise).
        Lcg solid{1};
        for (int i = 0; i < kSolidEntries; ++i) {
            Vec3d v;
            double s;
            do {
                for (int j = 0; j < 3; ++j)
                    v[j] = double(solid.next() % (kSolidEntries << 1) - kSolidEntries) /
                           double(kSolidEntries);
                s = dot(v, v);
            } while (s > 1.0 || s < 1.0e-5);
            gradients[i] = v * (1.0 / std::sqrt(s));
        }
        for (int i = 0; i < kSolidEntries; ++i) permutation[i] = i;
        for (int i = kSolidEntries; i > 0; i -= 2) {
            int k = permutation[i];
            int j = solid.next() % kSolidEntries;
            permutation[i] = permutation[j];
            permutation[j] = k;
        }
        for (int i = 0; i < kSolidEntries + 2; ++i) {
            permutation[kSolidEntries + i] = permutation[i];
            gradients[kSolidEntries + i] = gradients[i];
        }

        // Crackle's points: POV-Ray's RandomDoubleSequence(0, 1, 32768), the first 32768
        // outputs of a default-seeded 32-bit Mersenne Twister, each divided by 2^32 (as Boost's
        // uniform_real maps an engine's integers).
        std::mt19937 mt;
        for (double& r : patternRands) r = double(mt()) / 4294967296.0;
    }
};

const Tables& tables() {
    static const Tables t;
    return t;
}

// A coordinate's lattice cell, as POV-Ray's noise finds it: the integer below x (stepping just
// off integers below zero), taken modulo 4096 after an offset of 10000, and x's place in it.
// In 64 bits, so that far coordinates wrap as 32-bit POV-Ray's do without overflowing.
void latticeCell(double x, int* cell, double* fraction) {
    auto below = x >= 0 ? int64_t(x) : int64_t(x - (1 - kPovEpsilon));
    *cell = int((below + 10000) & 0xFFF);
    *fraction = x - double(below);
}

double scurve(double a) {
    return a * a * (3.0 - 2.0 * a);
}

// The lattice set-up Noise() and DNoise() share: the cell of p, its fractions and their
// s-curves, and the four (x, y) corner hashes.
struct Lattice {
    int iz;
    double x0, y0, z0, x1, y1, z1;  // offsets from the cell's low and high corners
    double sx, sy, sz, tx, ty, tz;
    int h00, h10, h01, h11;

    explicit Lattice(const Vec3d& p) {
        const auto& hash = tables().hash;
        int ix, iy;
        latticeCell(p.x, &ix, &x0);
        latticeCell(p.y, &iy, &y0);
        latticeCell(p.z, &iz, &z0);
        x1 = x0 - 1;
        y1 = y0 - 1;
        z1 = z0 - 1;
        sx = scurve(x0);
        sy = scurve(y0);
        sz = scurve(z0);
        tx = 1 - sx;
        ty = 1 - sy;
        tz = 1 - sz;
        auto hash2 = [&](int a, int b) { return int(hash[hash[a] ^ b]); };
        h00 = hash2(ix, iy);
        h10 = hash2(ix + 1, iy);
        h01 = hash2(ix, iy + 1);
        h11 = hash2(ix + 1, iy + 1);
    }

    // The gradient entry of corner hash h at height z.
    static const double* entry(int h, int z) {
        const Tables& t = tables();
        return &t.rtable[(t.hash[h ^ z] & 0xFF) * 2];
    }
    static double sum(const double* m, double s, double x, double y, double z) {
        return s * (m[1] + m[2] * x + m[4] * y + m[6] * z);
    }
};

bool finite(const Vec3d& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// Perlin's improved noise as POV-Ray's SolidNoise(): about [-1, 1].
double solidNoise(const Vec3d& p) {
    const Tables& t = tables();
    constexpr double kRollover = 10000000.023157213;
    int b0[3], b1[3];
    double r0[3], r1[3];
    for (int i = 0; i < 3; ++i) {
        double v = p[i] + kRollover;
        auto it = int64_t(std::floor(v));
        b0[i] = int(it & (kSolidEntries - 1));
        b1[i] = (b0[i] + 1) & (kSolidEntries - 1);
        r0[i] = v - double(it);
        r1[i] = r0[i] - 1.0;
    }
    const auto& perm = t.permutation;
    int i = perm[b0[0]], j = perm[b1[0]];
    int b00 = perm[i + b0[1]], b10 = perm[j + b0[1]];
    int b01 = perm[i + b1[1]], b11 = perm[j + b1[1]];
    double sx = scurve(r0[0]), sy = scurve(r0[1]), sz = scurve(r0[2]);
    auto at = [&](int g, double rx, double ry, double rz) {
        const Vec3d& q = t.gradients[g];
        return rx * q.x + ry * q.y + rz * q.z;
    };
    auto lerp = [](double s, double a, double b) { return a + s * (b - a); };
    double c = lerp(
        sy, lerp(sx, at(b00 + b0[2], r0[0], r0[1], r0[2]), at(b10 + b0[2], r1[0], r0[1], r0[2])),
        lerp(sx, at(b01 + b0[2], r0[0], r1[1], r0[2]), at(b11 + b0[2], r1[0], r1[1], r0[2])));
    double d = lerp(
        sy, lerp(sx, at(b00 + b1[2], r0[0], r0[1], r1[2]), at(b10 + b1[2], r1[0], r0[1], r1[2])),
        lerp(sx, at(b01 + b1[2], r0[0], r1[1], r1[2]), at(b11 + b1[2], r1[0], r1[1], r1[2])));
    return lerp(sz, c, d);
}

// Generators 1 and 2: the lattice sum over the cell's eight corners, each weighted by the
// s-curves of p's fractions, and (when `gradient` is given) its analytic gradient. The value is
// summed in POV-Ray's order whether or not the gradient is wanted, so that noise() and
// noiseWithGradient() agree bit for bit.
double latticeNoise(const Vec3d& p, int generator, Vec3d* gradient) {
    Lattice l(p);
    using L = Lattice;
    double sum = L::sum(L::entry(l.h00, l.iz), l.tx * l.ty * l.tz, l.x0, l.y0, l.z0);
    sum += L::sum(L::entry(l.h10, l.iz), l.sx * l.ty * l.tz, l.x1, l.y0, l.z0);
    sum += L::sum(L::entry(l.h01, l.iz), l.tx * l.sy * l.tz, l.x0, l.y1, l.z0);
    sum += L::sum(L::entry(l.h11, l.iz), l.sx * l.sy * l.tz, l.x1, l.y1, l.z0);
    sum += L::sum(L::entry(l.h00, l.iz + 1), l.tx * l.ty * l.sz, l.x0, l.y0, l.z1);
    sum += L::sum(L::entry(l.h10, l.iz + 1), l.sx * l.ty * l.sz, l.x1, l.y0, l.z1);
    sum += L::sum(L::entry(l.h01, l.iz + 1), l.tx * l.sy * l.sz, l.x0, l.y1, l.z1);
    sum += L::sum(L::entry(l.h11, l.iz + 1), l.sx * l.sy * l.sz, l.x1, l.y1, l.z1);
    double scale = 1;
    if (generator == 2) {
        // Generator 1's sums span [-1.05242, 0.988997]: generator 2 stretches that onto [0, 1].
        sum += 1.05242;
        sum *= 0.48985582;
        scale = 0.48985582;
    } else {
        sum += 0.5;
    }
    if (gradient) {
        // A corner's term is w(x) w(y) w(z) (m1 + m2 x + m4 y + m6 z) with x, y, z its offsets
        // (x0 or x1, both of slope 1) and w the s-curve s or 1 - s of the fraction, whose slope
        // is +-s'(f) = +-6 f (1 - f).
        auto slope = [](double f) { return 6 * f * (1 - f); };
        double dsx = slope(l.x0), dsy = slope(l.y0), dsz = slope(l.z0);
        Vec3d g{0, 0, 0};
        auto corner = [&](int h, int z, bool hx, bool hy, bool hz) {
            const double* m = L::entry(h, z);
            double ox = hx ? l.x1 : l.x0, oy = hy ? l.y1 : l.y0, oz = hz ? l.z1 : l.z0;
            double wx = hx ? l.sx : l.tx, wy = hy ? l.sy : l.ty, wz = hz ? l.sz : l.tz;
            double dwx = hx ? dsx : -dsx, dwy = hy ? dsy : -dsy, dwz = hz ? dsz : -dsz;
            double v = m[1] + m[2] * ox + m[4] * oy + m[6] * oz;
            g.x += dwx * wy * wz * v + wx * wy * wz * m[2];
            g.y += wx * dwy * wz * v + wx * wy * wz * m[4];
            g.z += wx * wy * dwz * v + wx * wy * wz * m[6];
        };
        for (int k = 0; k < 2; ++k) {
            corner(l.h00, l.iz + k, false, false, k == 1);
            corner(l.h10, l.iz + k, true, false, k == 1);
            corner(l.h01, l.iz + k, false, true, k == 1);
            corner(l.h11, l.iz + k, true, true, k == 1);
        }
        // Where the value is clamped it is constant.
        *gradient = sum > 0 && sum < 1 ? g * scale : Vec3d{0, 0, 0};
    }
    return std::clamp(sum, 0.0, 1.0);
}

}  // namespace

double noise(const Vec3d& p, int generator) {
    if (!finite(p)) return 0;
    if (generator == 3) {
        // POV-Ray's correction of generator 3's bias: mean 0.49, a little beyond [0, 1].
        return std::clamp(0.5 * (1.59 * solidNoise(p) + 0.985), 0.0, 1.0);
    }
    return latticeNoise(p, generator, nullptr);
}

double noiseWithGradient(const Vec3d& p, int generator, Vec3d* gradient) {
    if (!finite(p)) {
        *gradient = {0, 0, 0};
        return 0;
    }
    return latticeNoise(p, generator == 2 ? 2 : 1, gradient);
}

double noiseAxisSlopeBound(int generator) {
    return generator == 2 ? kLatticeAxisSlope * 0.48985582 : kLatticeAxisSlope;
}

double noiseEvaluationError(double magnitude, int generator) {
    double slope = noiseAxisSlopeBound(generator);
    // The sum's own rounding: eight terms of at most 3.5 in magnitude (|m1| <= 0.5 and three
    // offsets of at most 1 times gradient entries of at most 1), each after at most 16
    // roundings (the s-curves, their product, the corner's dot product), added in 7 more;
    // generator 2's shift and scale round twice more.
    double sumError = 8 * 3.5 * gammaD(24) + gammaD(2) * 2;
    // The fractions: x minus its lattice cell rounds to an ulp of x, which the value follows
    // at the slope bound.
    double ulp = kMachineEpsilonD * (magnitude + 1);
    double fractionError = 3 * slope * ulp;
    // Below zero a cell begins kPovEpsilon (and a rounding of x) before its integer: over that
    // step delta the value comes from the next cell's polynomial, which meets the right one in
    // value and slope at the integer (the noise is C1), so they differ by at most delta^2 times
    // the second derivative's bound: 6 (the s-curve's) times the weighted corner values' 4,
    // plus twice 1.5 times two gradient entries, 30, scaled as the slope.
    double delta = kPovEpsilon + 2 * ulp;
    double curvature = generator == 2 ? 30 * 0.48985582 : 30;
    double jump = 3 * curvature * delta * delta;
    return sumError + fractionError + jump;
}

Vec3d dnoise(const Vec3d& p) {
    if (!finite(p)) return {0, 0, 0};
    Lattice l(p);
    Vec3d r{0, 0, 0};
    // Each corner's three components come from consecutive gradient entries, 4 apart.
    auto corner = [&](int h, int z, double s, double x, double y, double zz) {
        const double* m = Lattice::entry(h, z);
        r.x += Lattice::sum(m, s, x, y, zz);
        r.y += Lattice::sum(m + 8, s, x, y, zz);
        r.z += Lattice::sum(m + 16, s, x, y, zz);
    };
    // POV-Ray's order of the eight corners (the sums round in this order).
    corner(l.h00, l.iz, l.tx * l.ty * l.tz, l.x0, l.y0, l.z0);
    corner(l.h10, l.iz, l.sx * l.ty * l.tz, l.x1, l.y0, l.z0);
    corner(l.h11, l.iz, l.sx * l.sy * l.tz, l.x1, l.y1, l.z0);
    corner(l.h01, l.iz, l.tx * l.sy * l.tz, l.x0, l.y1, l.z0);
    corner(l.h01, l.iz + 1, l.tx * l.sy * l.sz, l.x0, l.y1, l.z1);
    corner(l.h11, l.iz + 1, l.sx * l.sy * l.sz, l.x1, l.y1, l.z1);
    corner(l.h10, l.iz + 1, l.sx * l.ty * l.sz, l.x1, l.y0, l.z1);
    corner(l.h00, l.iz + 1, l.tx * l.ty * l.sz, l.x0, l.y0, l.z1);
    return r;
}

double turbulence(const Vec3d& p, const Turbulence& t, int generator) {
    // Generators 2 and 3 centre each octave's noise on 0.5 and double it; only the first
    // octave is clamped to [0, 1] (as POV-Ray does).
    auto octave = [&](const Vec3d& q) {
        return generator > 1 ? 2.0 * noise(q, generator) - 0.5 : noise(q, generator);
    };
    double value = generator > 1 ? std::clamp(octave(p), 0.0, 1.0) : octave(p);
    double l = t.lambda, o = t.omega;
    for (int i = 2; i <= t.octaves; ++i) {
        value += o * octave(p * l);
        if (i < t.octaves) {
            l *= t.lambda;
            o *= t.omega;
        }
    }
    return value;
}

Vec3d dturbulence(const Vec3d& p, const Turbulence& t) {
    Vec3d result = dnoise(p);
    double l = t.lambda, o = t.omega;
    for (int i = 2; i <= t.octaves; ++i) {
        result = result + dnoise(p * l) * o;
        if (i < t.octaves) {
            l *= t.lambda;
            o *= t.omega;
        }
    }
    return result;
}

uint16_t hash3d(int a, int b, int c) {
    const auto& h = tables().hash;
    return h[h[h[a & 0xFFF] ^ (b & 0xFFF)] ^ (c & 0xFFF)];
}

double patternRand(size_t i) {
    static_assert((kPatternRands & (kPatternRands - 1)) == 0);
    return tables().patternRands[i & (kPatternRands - 1)];
}

double cycloidal(double v) {
    if (v >= 0.0) return std::sin((v - std::floor(v)) * 50000.0 / 50000.0 * kTwoPi);
    return 0.0 - std::sin((0.0 - (v + std::floor(0.0 - v))) * 50000.0 / 50000.0 * kTwoPi);
}

double triangleWave(double v) {
    double offset = v >= 0.0 ? v - std::floor(v) : v + 1.0 + std::floor(std::abs(v));
    return offset >= 0.5 ? 2.0 * (1.0 - offset) : 2.0 * offset;
}

}  // namespace glint::povray
