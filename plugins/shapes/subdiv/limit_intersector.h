// SPDX-License-Identifier: Apache-2.0
// Rays against OpenSubdiv's limit surface itself, for measuring the other methods against: one
// primitive per patch of the feature-adaptive table, bounded by its control hull, intersected
// by Newton's method on o + t d = S(u, v) from the hits of a coarse dicing of the patch.
#pragma once

#include "limit_surface.h"

#include <glint/shape.h>

#include <memory>
#include <vector>

namespace glint::shapes::subdiv {

class LimitIntersector {
  public:
    explicit LimitIntersector(std::unique_ptr<const LimitSurface> surface);

    uint32_t primitiveCount() const { return uint32_t(surface_->patchCount()); }
    Bounds3f bounds(uint32_t patch) const;
    /// The nearest crossing of patch `patch` with t in (tMin, tMax), to which Newton's method
    /// converged (the residual |o + t d - S(u, v)| down to the evaluation's rounding) with
    /// (u, v) in the patch; `hit->p` is S(u, v) in float, `pError` bounds its distance from the
    /// surface as evaluated. Starts that diverge, leave the patch or stall give way to the next.
    bool intersect(uint32_t patch, const Ray& ray, float tMin, float tMax, ShapeHit* hit) const;

    const LimitSurface& surface() const { return *surface_; }

  private:
    struct Solution {
        double t, u, v;
    };
    bool newton(uint32_t patch, const Vec3d& o, const Vec3d& d, Solution start,
                Solution* out) const;

    std::unique_ptr<const LimitSurface> surface_;
    // Each patch's coarse dicing: (kStartCells + 1)^2 points of the limit surface.
    std::vector<Vec3d> starts_;
};

}  // namespace glint::shapes::subdiv
