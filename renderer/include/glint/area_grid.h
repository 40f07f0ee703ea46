// SPDX-License-Identifier: Apache-2.0
// POV-Ray's `area_light`: a point or spot light whose shadow is sampled on a grid of points
// around it, while its shading (direction, distance, falloff, highlights) comes from its centre,
// as POV-Ray 3.7 does unless `area_illumination` is given. The grid is sampled POV-Ray's way,
// corners first and subdivided where they disagree, so that a scene's soft shadows come out as
// POV-Ray draws them, its blockiness at low `adaptive` levels included.
#pragma once

#include <glint/integrator.h>
#include <glint/light.h>
#include <glint/math.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace glint {

/// size1 x size2 points spread over axis1 and axis2 about a light's centre, in render space:
/// POV-Ray's `area_light axis1, axis2, size1, size2` with `adaptive`, `circular` and `orient`.
struct AreaGrid {
    Vec3f centre, axis1, axis2;
    uint32_t size1 = 1, size2 = 1;
    /// Levels of subdivision taken whatever the corners say (POV-Ray's `adaptive`).
    uint32_t adaptive = 0;
    /// Squeezes the square grid into a disc (POV-Ray's `circular`).
    bool circular = false;
    /// Turns the grid square to the direction of each shaded point (POV-Ray's `orient`).
    bool orient = false;

    /// Grid point (u, v) on the axes a1, a2 (the grid's own, or turned by `orient`).
    Vec3f point(uint32_t u, uint32_t v, const Vec3f& a1, const Vec3f& a2) const {
        if (circular && size1 > 1 && size2 > 1) {
            // POV-Ray's mapping of the square onto the disc: each ring of the grid is pushed out to
            // its radius, the max norm over the Euclidean one. The 0.001 keeps the centre point
            // off 0/0, and is POV-Ray's, so the points lie where its points lie.
            double ju = double(u) / double(size1 - 1) - 0.5 + 0.001;
            double jv = double(v) / double(size2 - 1) - 0.5 + 0.001;
            double scale = std::max(std::fabs(ju), std::fabs(jv)) / std::sqrt(ju * ju + jv * jv);
            return centre + a1 * float(ju * scale) + a2 * float(jv * scale);
        }
        float fu = size1 > 1 ? float(double(u) / double(size1 - 1) - 0.5) : 0.f;
        float fv = size2 > 1 ? float(double(v) / double(size2 - 1) - 0.5) : 0.f;
        return centre + a1 * fu + a2 * fv;
    }

    /// The axes for a point lit along `wi` (unit, towards the centre): the grid's own, or with
    /// `orient` two axes square to wi, both as long as axis1, as POV-Ray turns them.
    void axesFor(const Vec3f& wi, Vec3f* a1, Vec3f* a2) const {
        if (!orient) {
            *a1 = axis1;
            *a2 = axis2;
            return;
        }
        Vec3f fromLight = -wi;  // POV-Ray's light ray runs from the light to the point
        // Too near the z axis for the cross product with z: take the one with y.
        Vec3f helper =
            std::fabs(std::fabs(fromLight.z) - 1) < 0.01f ? Vec3f(0, 1, 0) : Vec3f(0, 0, 1);
        float length1 = length(axis1);
        Vec3f u = normalize(cross(fromLight, helper));
        Vec3f v = normalize(cross(fromLight, u));
        *a1 = u * length1;
        *a2 = v * length1;
    }
};

namespace detail {

// POV-Ray's adaptive sampling of the grid (its TraceAreaLightSubsetShadowRay): the four corners
// of a region are traced (each grid point once, kept for the regions that share it); a region
// wider than one cell is split into four while levels of `adaptive` remain or two neighbouring
// corners differ by more than 0.1 in the sum of their channels' differences; a region's value is
// the mean of its four corners or of its four quarters.
template <typename Arrival>
class AreaGridWalk {
  public:
    AreaGridWalk(const AreaGrid& grid, const Vec3f& a1, const Vec3f& a2, Arrival& arrival)
        : grid_(grid),
          a1_(a1),
          a2_(a2),
          arrival_(arrival),
          known_(size_t(grid.size1) * grid.size2, 0),
          values_(known_.size()) {}

    Colour region(uint32_t u1, uint32_t v1, uint32_t u2, uint32_t v2, uint32_t level) {
        Colour c[4] = {at(u1, v1), at(u2, v1), at(u1, v2), at(u2, v2)};
        bool wide = u2 - u1 > 1 || v2 - v1 > 1;
        if (wide && (level < grid_.adaptive || differ(c[0], c[1]) || differ(c[1], c[3]) ||
                     differ(c[3], c[2]) || differ(c[2], c[0]))) {
            // The halves overlap on the middle line when a region spans an even number of cells,
            // as POV-Ray's floor and ceil of the midpoint make them.
            uint32_t lo_u = (u1 + u2) / 2, hi_u = (u1 + u2 + 1) / 2;
            uint32_t lo_v = (v1 + v2) / 2, hi_v = (v1 + v2 + 1) / 2;
            c[0] = region(u1, v1, lo_u, lo_v, level + 1);
            c[1] = region(hi_u, v1, u2, lo_v, level + 1);
            c[2] = region(u1, hi_v, lo_u, v2, level + 1);
            c[3] = region(hi_u, hi_v, u2, v2, level + 1);
        }
        return (c[0] + c[1] + c[2] + c[3]) * 0.25f;
    }

  private:
    static bool differ(const Colour& a, const Colour& b) {
        return std::fabs(a.r - b.r) + std::fabs(a.g - b.g) + std::fabs(a.b - b.b) > 0.1f;
    }
    Colour at(uint32_t u, uint32_t v) {
        size_t i = size_t(u) * grid_.size2 + v;
        if (!known_[i]) {
            values_[i] = arrival_(grid_.point(u, v, a1_, a2_));
            known_[i] = 1;
        }
        return values_[i];
    }

    const AreaGrid& grid_;
    Vec3f a1_, a2_;
    Arrival& arrival_;
    std::vector<uint8_t> known_;
    std::vector<Colour> values_;
};

}  // namespace detail

/// What arrives at a shaded point from a light with a grid: `arrival(q)` gives the radiance that
/// reaches the point from grid point q (the centre's radiance, shadowed on the way from q), and
/// the grid is walked POV-Ray's way (detail::AreaGridWalk). `wi` is the unit direction to the
/// centre. A grid of one point is one call.
template <typename Arrival>
Colour sampleAreaGrid(const AreaGrid& grid, const Vec3f& wi, Arrival&& arrival) {
    Vec3f a1, a2;
    grid.axesFor(wi, &a1, &a2);
    detail::AreaGridWalk<Arrival> walk(grid, a1, a2, arrival);
    return walk.region(0, 0, grid.size1 - 1, grid.size2 - 1, 0);
}

/// shadowedRadiance() for a light sample that may carry a grid: one shadow ray to the centre
/// without one, else one to each grid point the walk visits, each carrying the centre's radiance
/// (POV-Ray attenuates the light once, at its centre). `alsoAlong(s, c)` may scale what one
/// shadow ray `s` delivered, `c` (the Whitted integrator fades it through interiors there).
template <typename AlsoAlong>
Colour shadowedRadianceOnGrid(const Light& light, const LightSample& ls, const SurfaceHit& hit,
                              TraceContext& ctx, AlsoAlong&& alsoAlong) {
    if (!ls.grid || !light.castsShadows()) {
        Colour c = shadowedRadiance(light, ls, hit, ctx);
        return c.isBlack() ? c : alsoAlong(ls, c);
    }
    auto arrival = [&](const Vec3f& q) {
        LightSample s = ls;
        s.grid = nullptr;
        Vec3f d = q - hit.p;
        float dist = length(d);
        // A grid point at the shaded point itself lights it unshadowed, as the centre would.
        if (!(dist > 0)) return ls.radiance;
        s.wi = d / dist;
        s.distance = dist;
        Colour c = shadowedRadiance(light, s, hit, ctx);
        return c.isBlack() ? c : alsoAlong(s, c);
    };
    return sampleAreaGrid(*ls.grid, ls.wi, arrival);
}

}  // namespace glint
