// SPDX-License-Identifier: Apache-2.0
#include "patterns.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <utility>

namespace glint::povray {

namespace {

constexpr double kPi = 3.1415926535897932384626;
constexpr double kTwoPi = 6.283185307179586476925286766560;

constexpr std::pair<std::string_view, PatternType> kNames[] = {
    {"checker", PatternType::Checker}, {"hexagon", PatternType::Hexagon},
    {"brick", PatternType::Brick},     {"gradient", PatternType::Gradient},
    {"radial", PatternType::Radial},   {"onion", PatternType::Onion},
    {"spiral1", PatternType::Spiral1}, {"spiral2", PatternType::Spiral2},
    {"leopard", PatternType::Leopard}, {"marble", PatternType::Marble},
    {"wood", PatternType::Wood},       {"agate", PatternType::Agate},
    {"granite", PatternType::Granite}, {"bozo", PatternType::Bozo},
    {"spotted", PatternType::Spotted}, {"wrinkles", PatternType::Wrinkles},
    {"crackle", PatternType::Crackle}, {"bumps", PatternType::Bumps},
    {"dents", PatternType::Dents},     {"ripples", PatternType::Ripples},
    {"waves", PatternType::Waves},
};

// POV-Ray truncates with (int) casts here and there; in 64 bits so that far points do not
// overflow, and equal to the 32-bit cast wherever that one is defined.
int64_t truncated(double x) {
    return int64_t(x);
}

double checker(const Vec3d& p) {
    int64_t v = int64_t(std::floor(p.x + kPovEpsilon) + std::floor(p.y + kPovEpsilon) +
                        std::floor(p.z + kPovEpsilon));
    return (v & 1) ? 1.0 : 0.0;
}

// Ernest MacDougal Campbell III's hexagons in the x-z plane, as POV-Ray computes them: the
// plane folded into a 6 x 6 grid of half-triangles, some of them split along their diagonal.
double hexagon(const Vec3d& p) {
    constexpr double xfactor = 0.5, zfactor = 0.866025404;
    double x = std::abs(p.x);
    // 5.196152424 is the grid's height, 6 sqrt(3) / 2: negative z is not mirrored.
    double z = p.z < 0.0 ? 5.196152424 - std::abs(p.z) : p.z;
    double xs = x / xfactor, zs = z / zfactor;
    xs -= std::floor(xs / 6.0) * 6.0;
    zs -= std::floor(zs / 6.0) * 6.0;
    int xm = int(std::floor(xs)) % 6, zm = int(std::floor(zs)) % 6;
    static constexpr int kPlain[2][6] = {{0, 1, 1, 2, 2, 0}, {2, 2, 0, 0, 1, 1}};
    static constexpr int kBelow[6] = {0, 2, 1, 0, 2, 1}, kAbove[6] = {2, 1, 0, 2, 1, 0};
    switch (xm) {
        case 0:
        case 5:
            return kPlain[0][zm];
        case 2:
        case 3:
            return kPlain[1][zm];
        default: {
            double xl = xs - xm, zl = zs - zm;
            if ((xm + zm) % 2 == 1) xl = 1.0 - xl;
            // POV-Ray's guard against dividing by zero on the block's edge.
            if (xl == 0.0) xl = 0.0001;
            return zl / xl < 1.0 ? kBelow[zm] : kAbove[zm];
        }
    }
}

double brick(const Vec3d& p, const Pattern& pat) {
    double fudge = kPovEpsilon + pat.mortar;
    double x = p.x + fudge, y = p.y + fudge, z = p.z + fudge;
    double mw = pat.mortar / pat.brickSize.x, mh = pat.mortar / pat.brickSize.y,
           md = pat.mortar / pat.brickSize.z;
    // The fraction of a / size, wrapped into [0, 1) the way POV-Ray does it (truncation, then
    // one step up below zero).
    auto frac = [](double a) {
        double f = a - double(truncated(a));
        return f < 0.0 ? f + 1.0 : f;
    };
    if (frac(y / pat.brickSize.y) <= mh) return 0.0;  // mortar between courses
    double course = frac(y / pat.brickSize.y * 0.5);  // odd or even course
    if (frac(x / pat.brickSize.x) <= mw && course <= 0.5) return 0.0;
    if (frac(x / pat.brickSize.x + 0.5) <= mw && course > 0.5) return 0.0;
    if (frac(z / pat.brickSize.z) <= md && course > 0.5) return 0.0;
    if (frac(z / pat.brickSize.z + 0.5) <= md && course <= 0.5) return 0.0;
    return 1.0;
}

// The angle about z that both spirals wind by, in [0, 2 pi).
double spiralAngle(double x, double y, double rad) {
    if (rad == 0.0) return 0.0;
    return x < 0.0 ? 3.0 * kPi / 2 - std::asin(y / rad) : kPi / 2 + std::asin(y / rad);
}

double granite(const Vec3d& p, int generator) {
    Vec3d base = p * 4.0;
    double value = 0.0, freq = 1.0;
    for (int i = 0; i < 6; freq *= 2.0, ++i) {
        double n = noise(base * freq, generator);
        double t = generator == 1 ? std::abs(0.5 - n) : std::min(std::abs(1.0 - 2.0 * n), 0.5);
        value += t / freq;
    }
    return value;
}

double wrinkles(const Vec3d& p, int generator) {
    auto octave = [&](const Vec3d& q) {
        double n = noise(q, generator);
        return generator > 1 ? std::clamp(n * 2.0 - 0.5, 0.0, 1.0) : n;
    };
    double value = octave(p), lambda = 2.0, omega = 0.5;
    for (int i = 1; i < 10; ++i) {
        value += omega * octave(p * lambda);
        lambda *= 2.0;
        omega *= 0.5;
    }
    return value / 2.0;
}

// The 81 unit cubes around a point's cube whose random points can be its nearest: those that
// differ by at most 2 along one axis and at most 1 along the others.
const std::array<std::array<int, 3>, 81>& crackleCubes() {
    static const auto cubes = [] {
        std::array<std::array<int, 3>, 81> c{};
        size_t n = 0;
        for (int dx = -2; dx <= 2; ++dx)
            for (int dy = -2; dy <= 2; ++dy)
                for (int dz = -2; dz <= 2; ++dz) {
                    int twos = (std::abs(dx) == 2) + (std::abs(dy) == 2) + (std::abs(dz) == 2);
                    if (twos <= 1) c[n++] = {dx, dy, dz};
                }
        return c;
    }();
    return cubes;
}

// Jim McElhiney's crackle: the distances to the nearest three of one random point per unit
// cube (POV-Ray's IntPickInCube), combined by `form`.
double crackle(const Vec3d& p, const Pattern& pat) {
    auto flo = [](double v) { return int64_t(std::floor(v - kPovEpsilon)); };
    int64_t fx = flo(p.x), fy = flo(p.y), fz = flo(p.z);
    double metric = pat.crackleMetric;
    auto distance = [&](const Vec3d& v) {
        if (metric == 2) return dot(v, v);
        if (metric == 1) return std::abs(v.x) + std::abs(v.y) + std::abs(v.z);
        return std::pow(std::abs(v.x), metric) + std::pow(std::abs(v.y), metric) +
               std::pow(std::abs(v.z), metric);
    };
    // The 81 points depend on the cell alone, and neighbouring lookups (the pixels of one
    // surface, a normal's gradient) mostly share it: each thread keeps its last cell's, as
    // POV-Ray keeps a cache of them.
    struct Cell {
        bool valid = false;
        int64_t x = 0, y = 0, z = 0;
        std::array<Vec3d, 81> points;
    };
    thread_local Cell cell;
    if (!cell.valid || cell.x != fx || cell.y != fy || cell.z != fz) {
        const auto& cubes = crackleCubes();
        for (size_t i = 0; i < 81; ++i) {
            const auto& c = cubes[i];
            int64_t cx = fx + c[0], cy = fy + c[1], cz = fz + c[2];
            size_t seed = hash3d(int(cx & 0xFFF), int(cy & 0xFFF), int(cz & 0xFFF));
            cell.points[i] = {double(cx) + patternRand(seed), double(cy) + patternRand(seed + 1),
                              double(cz) + patternRand(seed + 2)};
        }
        cell.valid = true;
        cell.x = fx, cell.y = fy, cell.z = fz;
    }
    // The three smallest distances, kept sorted as they come (as POV-Ray keeps them), and the
    // first point at the smallest, for `solid`.
    constexpr double inf = std::numeric_limits<double>::infinity();
    double m1 = inf, m2 = inf, m3 = inf;
    Vec3d nearest;
    for (const Vec3d& point : cell.points) {
        const double d = distance(point - p);
        if (!(d < m3)) continue;
        if (d < m2) {
            m3 = m2;
            if (d < m1) {
                m2 = m1;
                m1 = d;
                nearest = point;
            } else {
                m2 = d;
            }
        } else {
            m3 = d;
        }
    }
    if (pat.crackleOffset != 0) {
        double o = metric == 2   ? pat.crackleOffset * pat.crackleOffset
                   : metric == 1 ? pat.crackleOffset
                                 : std::pow(pat.crackleOffset, metric);
        m1 += o;
        m2 += o;
        m3 += o;
    }
    const Vec3d& f = pat.crackleForm;
    double t;
    if (pat.crackleSolid)
        t = noise(nearest, pat.noiseGenerator);
    else if (metric == 2)
        t = f.x * std::sqrt(m1) + f.y * std::sqrt(m2) + f.z * std::sqrt(m3);
    else if (metric == 1)
        t = f.x * m1 + f.y * m2 + f.z * m3;
    else
        t = f.x * std::pow(m1, 1.0 / metric) + f.y * std::pow(m2, 1.0 / metric) +
            f.z * std::pow(m3, 1.0 / metric);
    return std::clamp(t, 0.0, 1.0);
}

}  // namespace

std::optional<PatternType> patternByName(std::string_view name) {
    for (const auto& [n, t] : kNames)
        if (n == name) return t;
    return std::nullopt;
}

const char* patternNames() {
    return "checker, hexagon, brick, gradient, radial, onion, spiral1, spiral2, leopard, marble, "
           "wood, agate, granite, bozo, spotted, wrinkles, crackle, bumps, dents, ripples, waves";
}

bool isBlockPattern(PatternType type) {
    return type == PatternType::Checker || type == PatternType::Hexagon ||
           type == PatternType::Brick;
}

std::optional<Wave> waveByName(std::string_view name) {
    if (name == "ramp") return Wave::Ramp;
    if (name == "triangle") return Wave::Triangle;
    if (name == "sine") return Wave::Sine;
    if (name == "scallop") return Wave::Scallop;
    if (name == "cubic") return Wave::Cubic;
    if (name == "poly") return Wave::Poly;
    return std::nullopt;
}

const WaveSources& waveSources() {
    static const WaveSources w = [] {
        WaveSources s{};
        // POV-Ray's Initialize_Waves: directions from DNoise along x, frequencies from its
        // generator seeded with -560851967.
        uint32_t state = uint32_t(int32_t(-560851967));
        for (int i = 0; i < 10; ++i) {
            s.source[i] = normalize(dnoise(Vec3d{double(i), 0, 0}));
            state = state * 1812433253u + 12345u;
            s.frequency[i] = double((state >> 16) & 0x7FFF) * 0.000030518509476 + 0.01;
        }
        return s;
    }();
    return w;
}

double Pattern::raw(const Vec3d& p) const {
    int gen = noiseGenerator;
    // Marble, spiral and agate add the scalar turbulence of the pattern's own warp.
    auto turbValue = [&] { return hasTurbulence ? povray::turbulence(p, turbulence, gen) : 0.0; };
    switch (type) {
        case PatternType::Checker:
            return checker(p);
        case PatternType::Hexagon:
            return hexagon(p);
        case PatternType::Brick:
            return brick(p, *this);
        case PatternType::Gradient: {
            double r = dot(p, gradient);
            return r > 1.0 ? std::fmod(r, 1.0) : r;
        }
        case PatternType::Radial:
            if (std::abs(p.x) < 0.001 && std::abs(p.z) < 0.001) return 0.25;
            return 0.25 + (std::atan2(p.x, p.z) + kPi) / kTwoPi;
        case PatternType::Onion:
            return std::fmod(std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z), 1.0);
        case PatternType::Spiral1:
        case PatternType::Spiral2: {
            double t = hasTurbulence ? turbulence.amount.x * turbValue() : 0.0;
            double rad = std::sqrt(p.x * p.x + p.y * p.y);
            double s = p.z + rad + double(arms) * spiralAngle(p.x, p.y, rad) / kTwoPi + t;
            return type == PatternType::Spiral1 ? s : triangleWave(rad) + triangleWave(s);
        }
        case PatternType::Leopard: {
            double s = (std::sin(p.x) + std::sin(p.y) + std::sin(p.z)) / 3.0;
            return s * s;
        }
        case PatternType::Marble:
            return p.x + (hasTurbulence ? turbulence.amount.x * turbValue() : 0.0);
        case PatternType::Wood: {
            Vec3d q{0, 0, 0};
            if (hasTurbulence) {
                Vec3d w = dturbulence(p, turbulence);
                q.x = cycloidal((p.x + w.x) * turbulence.amount.x);
                q.y = cycloidal((p.y + w.y) * turbulence.amount.y);
            }
            q.x += p.x;
            q.y += p.y;
            return std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
        }
        case PatternType::Agate: {
            double n = 0.5 * (cycloidal(1.3 * agateTurb * turbValue() + 1.1 * p.z) + 1.0);
            return n < 0.0 ? 0.0 : std::pow(std::min(1.0, n), 0.77);
        }
        case PatternType::Granite:
            return granite(p, gen);
        case PatternType::Bozo:
        case PatternType::Spotted:
        case PatternType::Bumps:
            return noise(p, gen);
        case PatternType::Dents: {
            double n = noise(p, gen);
            return n * n * n;
        }
        case PatternType::Wrinkles:
            return wrinkles(p, gen);
        case PatternType::Crackle:
            return crackle(p, *this);
        case PatternType::Ripples:
        case PatternType::Waves: {
            const WaveSources& w = waveSources();
            double sum = 0.0;
            for (int i = 0; i < 10; ++i) {
                double len = length(p - w.source[i]);
                if (len == 0.0) len = 1.0;
                if (type == PatternType::Ripples) {
                    sum += cycloidal(len * frequency + phase);
                } else {
                    sum += cycloidal(len * frequency * w.frequency[i] + phase) / w.frequency[i];
                }
            }
            return type == PatternType::Ripples ? 0.5 * (1.0 + sum / 10.0)
                                                : 0.2 * (2.5 + sum / 10.0);
        }
    }
    return 0.0;
}

Vec3d Pattern::warp(const Vec3d& point) const {
    // POV-Ray's coordinate limit: beyond it the lattice arithmetic would overflow 64 bits.
    constexpr double kLimit = 1.0e17;
    Vec3d p{std::clamp(point.x, -kLimit, kLimit), std::clamp(point.y, -kLimit, kLimit),
            std::clamp(point.z, -kLimit, kLimit)};
    // The classic turbulence warp displaces the point, except for the patterns that read the
    // turbulence themselves instead (POV-Ray's Warp_EPoint).
    if (hasTurbulence && turbulence.given() && type != PatternType::Marble &&
        type != PatternType::Wood) {
        Vec3d d = dturbulence(p, turbulence);
        p.x += d.x * turbulence.amount.x;
        p.y += d.y * turbulence.amount.y;
        p.z += d.z * turbulence.amount.z;
    }
    return p;
}

double Pattern::valueAt(const Vec3d& warped) const {
    double v = raw(warped);
    // POV-Ray wraps by 1.00001 rather than 1, so that a value of exactly 1 keeps the map's
    // top colour instead of wrapping to its bottom one.
    if (frequency != 0.0) v = std::fmod(v * frequency + phase, 1.00001);
    if (v < 0.0) v -= std::floor(v);
    switch (wave) {
        case Wave::Ramp:
            break;
        case Wave::Sine:
            v = (1.0 + cycloidal(v)) * 0.5;
            break;
        case Wave::Triangle:
            v = triangleWave(v);
            break;
        case Wave::Scallop:
            v = std::abs(cycloidal(v * 0.5));
            break;
        case Wave::Cubic:
            v = v * v * (-2.0 * v + 3.0);
            break;
        case Wave::Poly:
            v = std::pow(v, exponent);
            break;
    }
    return v;
}

}  // namespace glint::povray
