// SPDX-License-Identifier: Apache-2.0
// A box in double, for front ends and the scene builder: placements and pivots are worked out
// in double before anything is rounded to the render's float.
#pragma once

#include <glint/math.h>

#include <limits>

namespace glint {

struct Bounds3d {
    static constexpr double kInf = std::numeric_limits<double>::infinity();
    Vec3d lower{kInf, kInf, kInf}, upper{-kInf, -kInf, -kInf};
    void extend(const Vec3d& p) {
        lower = min(lower, p);
        upper = max(upper, p);
    }
    /// Nothing added yet (or only NaN).
    bool empty() const { return !(lower.x <= upper.x && lower.y <= upper.y && lower.z <= upper.z); }
    bool contains(const Vec3d& p) const {
        return p.x >= lower.x && p.x <= upper.x && p.y >= lower.y && p.y <= upper.y &&
               p.z >= lower.z && p.z <= upper.z;
    }
};

}  // namespace glint
