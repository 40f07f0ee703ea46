// SPDX-License-Identifier: Apache-2.0
// A BVH over the bounds of lights (or of their parts: a mesh light's triangles) that chooses one
// for a shaded point in proportion to an estimate of what it contributes there: pbrt-v4's
// BVHLightSampler (Conty Estevez and Kulla's light tree, 2018, as pbrt builds and weighs it).
#pragma once

#include <glint/light_parts.h>
#include <glint/math.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <optional>
#include <vector>

namespace glint::integrators {

namespace light_bvh {

inline float safeSqrt(float x) {
    return std::sqrt(std::max(0.f, x));
}
inline float safeAcos(float x) {
    return std::acos(std::clamp(x, -1.f, 1.f));
}

inline Bounds3f unionOf(const Bounds3f& a, const Bounds3f& b) {
    return {min(a.lower, b.lower), max(a.upper, b.upper)};
}

inline float surfaceArea(const Bounds3f& b) {
    Vec3f d = max(b.upper - b.lower, Vec3f{0, 0, 0});
    return 2 * (d.x * d.y + d.y * d.z + d.z * d.x);
}

// The smallest cone about a direction that holds two cones of directions (pbrt-v4's
// Union(DirectionCone, DirectionCone)); cosTheta -1 is every direction.
inline void unionCones(const Vec3f& wa, float cosA, const Vec3f& wb, float cosB, Vec3f* w,
                       float* cosTheta) {
    float thetaA = safeAcos(cosA), thetaB = safeAcos(cosB);
    float thetaD = safeAcos(dot(wa, wb));
    if (std::min(thetaD + thetaB, kPi) <= thetaA) {
        *w = wa;
        *cosTheta = cosA;
        return;
    }
    if (std::min(thetaD + thetaA, kPi) <= thetaB) {
        *w = wb;
        *cosTheta = cosB;
        return;
    }
    float thetaO = (thetaA + thetaD + thetaB) / 2;
    Vec3f axis = cross(wa, wb);
    if (thetaO >= kPi || !(dot(axis, axis) > 0)) {
        *w = wa;
        *cosTheta = -1;
        return;
    }
    // wa turned by thetaO - thetaA towards wb, about their common normal (Rodrigues).
    float thetaR = thetaO - thetaA;
    Vec3f k = normalize(axis);
    Vec3f r = wa * std::cos(thetaR) + cross(k, wa) * std::sin(thetaR) +
              k * (dot(k, wa) * (1 - std::cos(thetaR)));
    *w = normalize(r);
    *cosTheta = std::cos(thetaO);
}

/// The bound of two bounds (pbrt-v4's Union(LightBounds, LightBounds)); one of no power is none.
inline LightBounds unionOf(const LightBounds& a, const LightBounds& b) {
    if (a.phi == 0) return b;
    if (b.phi == 0) return a;
    LightBounds u;
    u.bounds = unionOf(a.bounds, b.bounds);
    u.phi = a.phi + b.phi;
    unionCones(a.w, a.cosThetaO, b.w, b.cosThetaO, &u.w, &u.cosThetaO);
    u.cosThetaE = std::min(a.cosThetaE, b.cosThetaE);
    u.twoSided = a.twoSided || b.twoSided;
    return u;
}

/// What the lights in `b` may contribute at `p`, on a surface of normal `n` (zero: none, a
/// point in a medium): power over squared distance times the largest cosines the bound allows,
/// at the light (between the direction to p and the normals' cone, widened by the angle the box
/// subtends, then by the emission's spread) and at p (pbrt-v4's LightBounds::Importance).
/// Zero only where no light in `b` can reach p.
inline float importance(const LightBounds& b, const Vec3f& p, const Vec3f& n) {
    Vec3f pc = (b.bounds.lower + b.bounds.upper) * 0.5f;
    Vec3f toP = p - pc;
    float d2 = dot(toP, toP);
    // Within the box's bounding sphere, no nearer than its surface: the distance to the centre
    // says nothing about the distance to a light there.
    Vec3f half = (b.bounds.upper - b.bounds.lower) * 0.5f;
    float r2 = dot(half, half);
    d2 = std::max(d2, r2);
    // cos(max(0, a - b)) and sin of it, from the sines and cosines of a and b.
    auto cosSub = [](float sinA, float cosA, float sinB, float cosB) {
        return cosA > cosB ? 1.f : cosA * cosB + sinA * sinB;
    };
    auto sinSub = [](float sinA, float cosA, float sinB, float cosB) {
        return cosA > cosB ? 0.f : sinA * cosB - cosA * sinB;
    };
    Vec3f wi = d2 > 0 && dot(toP, toP) > 0 ? normalize(toP) : Vec3f{0, 0, 1};
    float cosW = dot(b.w, wi);
    if (b.twoSided) cosW = std::abs(cosW);
    float sinW = safeSqrt(1 - cosW * cosW);
    // The half-angle the box's bounding sphere subtends at p: every direction from inside it.
    float cosB = dot(toP, toP) > r2 ? safeSqrt(1 - r2 / dot(toP, toP)) : -1.f;
    float sinB = safeSqrt(1 - cosB * cosB);
    float sinO = safeSqrt(1 - b.cosThetaO * b.cosThetaO);
    float cosX = cosSub(sinW, cosW, sinO, b.cosThetaO);
    float sinX = sinSub(sinW, cosW, sinO, b.cosThetaO);
    float cosP = cosSub(sinX, cosX, sinB, cosB);
    // Strictly outside the spread only: a hard-edged spot (cosThetaE = 1) lights its cone with
    // cosP = 1 exactly.
    if (cosP < b.cosThetaE) return 0;
    float result = b.phi * cosP / d2;
    if (n.x != 0 || n.y != 0 || n.z != 0) {
        float cosI = std::abs(dot(wi, n));
        float sinI = safeSqrt(1 - cosI * cosI);
        result *= cosSub(sinI, cosI, sinB, cosB);
    }
    return std::isfinite(result) ? std::max(result, 0.f) : 0.f;
}

/// pbrt-v4's split cost: power times the solid angle the normals' cone and emission sweep
/// (M_omega) times the box's surface area, penalising boxes thin along the split axis.
inline float splitCost(const LightBounds& b, const Bounds3f& parent, int axis) {
    float thetaO = safeAcos(b.cosThetaO), thetaE = safeAcos(b.cosThetaE);
    float thetaW = std::min(thetaO + thetaE, kPi);
    float sinO = safeSqrt(1 - b.cosThetaO * b.cosThetaO);
    float mOmega =
        2 * kPi * (1 - b.cosThetaO) +
        kPi / 2 *
            (2 * thetaW * sinO - std::cos(thetaO - 2 * thetaW) - 2 * thetaO * sinO + b.cosThetaO);
    Vec3f d = parent.upper - parent.lower;
    float kr = maxComponent(d) / d[axis];
    return b.phi * mOmega * kr * surfaceArea(b.bounds);
}

}  // namespace light_bvh

/// The BVH over a fixed list of bounds ("entries"; those of no power are never chosen). Built
/// once, in a fixed order: the same entries give the same tree on every run.
class LightBvh {
  public:
    struct Choice {
        uint32_t entry;
        float pmf;
    };

    explicit LightBvh(const std::vector<LightBounds>& entries) : trails_(entries.size(), 0) {
        std::vector<uint32_t> order;
        for (uint32_t i = 0; i < entries.size(); ++i)
            if (entries[i].phi > 0 && std::isfinite(entries[i].phi)) order.push_back(i);
        leafOf_.assign(entries.size(), kNone);
        if (!order.empty()) build(entries, order, 0, order.size(), 0, 0);
    }

    bool empty() const { return nodes_.empty(); }

    /// One entry for the point `p` with normal `n` (zero: none), u in [0, 1); nothing when no
    /// entry can reach p.
    std::optional<Choice> sample(const Vec3f& p, const Vec3f& n, float u) const {
        if (nodes_.empty()) return std::nullopt;
        uint32_t node = 0;
        float pmf = 1;
        if (!(light_bvh::importance(nodes_[0].bounds, p, n) > 0)) return std::nullopt;
        while (!nodes_[node].leaf) {
            const Node& nd = nodes_[node];
            float c0 = light_bvh::importance(nodes_[node + 1].bounds, p, n);
            float c1 = light_bvh::importance(nodes_[nd.index].bounds, p, n);
            if (!(c0 + c1 > 0)) return std::nullopt;
            float p0 = c0 / (c0 + c1);
            if (u < p0) {
                node = node + 1;
                u = std::min(u / p0, kOneMinusEpsilon);
                pmf *= p0;
            } else {
                node = nd.index;
                u = std::min((u - p0) / (1 - p0), kOneMinusEpsilon);
                pmf *= 1 - p0;
            }
        }
        return Choice{nodes_[node].index, pmf};
    }

    /// The probability with which sample() at (p, n) chooses `entry`, by the path its bit trail
    /// records: the same products in the same order, so the two agree exactly.
    float pmf(const Vec3f& p, const Vec3f& n, uint32_t entry) const {
        if (entry >= leafOf_.size() || leafOf_[entry] == kNone) return 0;
        if (!(light_bvh::importance(nodes_[0].bounds, p, n) > 0)) return 0;
        uint64_t trail = trails_[entry];
        uint32_t node = 0;
        float pmf = 1;
        while (!nodes_[node].leaf) {
            const Node& nd = nodes_[node];
            float c0 = light_bvh::importance(nodes_[node + 1].bounds, p, n);
            float c1 = light_bvh::importance(nodes_[nd.index].bounds, p, n);
            if (!(c0 + c1 > 0)) return 0;
            float p0 = c0 / (c0 + c1);
            if (trail & 1) {
                node = nd.index;
                pmf *= 1 - p0;
            } else {
                node = node + 1;
                pmf *= p0;
            }
            trail >>= 1;
        }
        return pmf;
    }

  private:
    struct Node {
        LightBounds bounds;
        bool leaf = false;
        uint32_t index = 0;  // the second child (the first follows the node), or the entry
    };
    static constexpr uint32_t kNone = 0xffffffffu;
    static constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;
    static constexpr int kBuckets = 12;
    // Bit trails hold 64 levels: from this depth on, ranges are halved, which reaches one entry
    // within 32 more levels for any count below 2^32.
    static constexpr int kSahDepth = 32;

    uint32_t build(const std::vector<LightBounds>& entries, std::vector<uint32_t>& order,
                   size_t start, size_t end, uint64_t trail, int depth) {
        uint32_t self = uint32_t(nodes_.size());
        nodes_.emplace_back();
        if (end - start == 1) {
            uint32_t e = order[start];
            nodes_[self].bounds = entries[e];
            nodes_[self].leaf = true;
            nodes_[self].index = e;
            leafOf_[e] = self;
            trails_[e] = trail;
            return self;
        }
        LightBounds all;
        Bounds3f centroids;
        for (size_t i = start; i < end; ++i) {
            const LightBounds& b = entries[order[i]];
            all = light_bvh::unionOf(all, b);
            Vec3f c = (b.bounds.lower + b.bounds.upper) * 0.5f;
            centroids = light_bvh::unionOf(centroids, Bounds3f{c, c});
        }
        size_t mid = depth < kSahDepth ? sahSplit(entries, order, start, end, all, centroids) : 0;
        if (mid <= start || mid >= end) mid = start + (end - start) / 2;
        build(entries, order, start, mid, trail, depth + 1);
        uint32_t second =
            build(entries, order, mid, end, trail | (uint64_t(1) << depth), depth + 1);
        nodes_[self].bounds = all;
        nodes_[self].index = second;
        return self;
    }

    // The bucketed split of least cost over the three axes, partitioning order[start, end) by
    // it; start when there is none (every centroid the same).
    static size_t sahSplit(const std::vector<LightBounds>& entries, std::vector<uint32_t>& order,
                           size_t start, size_t end, const LightBounds& all,
                           const Bounds3f& centroids) {
        float bestCost = INFINITY;
        int bestAxis = -1, bestBucket = -1;
        auto bucketOf = [&](const LightBounds& b, int axis) {
            Vec3f c = (b.bounds.lower + b.bounds.upper) * 0.5f;
            float extent = centroids.upper[axis] - centroids.lower[axis];
            int k = int(float(kBuckets) * ((c[axis] - centroids.lower[axis]) / extent));
            return std::clamp(k, 0, kBuckets - 1);
        };
        for (int axis = 0; axis < 3; ++axis) {
            if (!(centroids.upper[axis] > centroids.lower[axis])) continue;
            std::array<LightBounds, kBuckets> bucket{};
            std::array<size_t, kBuckets> count{};
            for (size_t i = start; i < end; ++i) {
                const LightBounds& b = entries[order[i]];
                int k = bucketOf(b, axis);
                bucket[size_t(k)] = light_bvh::unionOf(bucket[size_t(k)], b);
                ++count[size_t(k)];
            }
            for (int split = 0; split + 1 < kBuckets; ++split) {
                LightBounds below, above;
                size_t nBelow = 0, nAbove = 0;
                for (int k = 0; k <= split; ++k) {
                    below = light_bvh::unionOf(below, bucket[size_t(k)]);
                    nBelow += count[size_t(k)];
                }
                for (int k = split + 1; k < kBuckets; ++k) {
                    above = light_bvh::unionOf(above, bucket[size_t(k)]);
                    nAbove += count[size_t(k)];
                }
                if (nBelow == 0 || nAbove == 0) continue;
                float cost = light_bvh::splitCost(below, all.bounds, axis) +
                             light_bvh::splitCost(above, all.bounds, axis);
                if (cost < bestCost) {
                    bestCost = cost;
                    bestAxis = axis;
                    bestBucket = split;
                }
            }
        }
        if (bestAxis < 0) return start;
        // A stable partition keeps the build independent of anything but the entries' order.
        auto first = order.begin() + std::ptrdiff_t(start),
             last = order.begin() + std::ptrdiff_t(end);
        auto midIt = std::stable_partition(
            first, last, [&](uint32_t e) { return bucketOf(entries[e], bestAxis) <= bestBucket; });
        return size_t(midIt - order.begin());
    }

    std::vector<Node> nodes_;
    std::vector<uint64_t> trails_;
    std::vector<uint32_t> leafOf_;
};

}  // namespace glint::integrators
